/*  Tests of the control basis's supervisor (prolog/haptic/supervisor.pl,
    seed 002): the order of next_action/3's rules under the fixed policy
    pi_c (no allocation, no compensation), which calls no foreign
    predicate, so the rules can be held beside the text without a trial.
    A trial's context is context(Trial, MuTask, Allocate, Compensate,
    Quiet, Removed, Known).  Run inside the embedded engine by
    tests/test_plunit.py.
*/

:- use_module(eos(haptic/params)).
:- use_module(eos(haptic/supervisor)).

:- begin_tests(haptic_supervisor).

%   converged_probes (3) probes in a row with small steps: converged.
test(converged_after_three_quiet_probes) :-
    next_action(state(10, 2, 0.01, -0.001, 0.1),
                context(0, 0.1, false, false, 3, false, []), Action),
    assertion(Action == stop(converged)).

test(two_quiet_probes_are_not_yet_convergence) :-
    next_action(state(10, 2, 0.01, -0.001, 0.1),
                context(0, 0.1, false, false, 2, false, []), Action),
    assertion(Action == descend).

%   max_probes (120): the limit, when not converged.
test(the_probe_limit_stops_a_trial) :-
    haptic_param(max_probes, Max),
    next_action(state(Max, 3, 0.5, 0.01, 2.0),
                context(0, 0.1, false, false, 0, false, []), Action),
    assertion(Action == stop(limit)).

%   converged is tested before the limit: a trial at rest at the limit
%   has converged.
test(convergence_comes_before_the_limit) :-
    haptic_param(max_probes, Max),
    next_action(state(Max, 3, 0.5, 0.0, 0.0),
                context(0, 0.1, false, false, 5, false, []), Action),
    assertion(Action == stop(converged)).

%   under pi_c nothing is allocated, removed or compensated
test(the_fixed_policy_only_descends) :-
    \+ allocation_wanted(state(1, 2, 1.0, none, none),
                         context(0, 0.1, false, false, 0, false, [])),
    \+ removal_chosen(state(1, 3, 1.0, none, none),
                      context(0, 0.1, false, false, 0, false, []), _),
    \+ compensation_wanted(state(1, 2, 1.0, none, none),
                           context(0, 0.1, false, false, 0, false, [])).

%   a contact is not added once one has been removed, nor with three
test(no_allocation_after_a_removal_or_with_three_contacts) :-
    \+ allocation_wanted(state(1, 2, 1.0, none, none),
                         context(0, 0.1, true, false, 0, true, [])),
    \+ allocation_wanted(state(1, 3, 1.0, none, none),
                         context(0, 0.1, true, false, 0, false, [])).

test(supervise_checks_its_arguments, [error(type_error(integer, x))]) :-
    supervise(x, [], _, _).

test(supervise_checks_its_policy, [error(type_error(boolean, maybe))]) :-
    supervise(0, [allocate(maybe)], _, _).

:- end_tests(haptic_supervisor).
