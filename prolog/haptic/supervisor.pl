:- module(haptic_supervisor,
          [ supervise/4,                % +Trial, +Policy, -Outcome, -Events
            next_action/3,              % +State, +Context, -Action
            converged/2,                % +State, +Context
            allocation_wanted/2,        % +State, +Context
            removal_chosen/3,           % +State, +Context, -Contact
            compensation_wanted/2       % +State, +Context
          ]).

/** <module> The supervisor of the control basis (seed 002, Figure 2 and Section 4)

The finite-state supervisor that composes the grasp controllers: it starts
Φ1 once every contact is formed, stops it when it has converged, and (when
the policy asks) compensates it (Section 4.1: a random control action while
the haptic models predict a poor outcome) and (de)allocates contacts
(Section 4.2: add a contact when every candidate object needs more friction
than the task allows; remove one when the worst case after the removal still
meets the task, the removal that eliminates most candidates).

The numbers are Python's (`eos_bridge/haptic/`), reached through foreign
predicates on a trial handle, an integer:

  - foreign:haptic_sense(+Trial, -State) is det: one probe of every contact;
    State = state(T, K, Eps, Rate, Step): the probe's index, the contacts,
    the sensed squared wrench residual, its change since the last probe
    (`none` at the first) and the largest contact step of the last Φ1 step
    (`none` before the first).
  - foreign:haptic_phi1(+Trial) is det: one step of Φ1 (gradient descent of
    Eps along the boundary).
  - foreign:haptic_random(+Trial) is det: Φ1's step with a random action
    superimposed (Section 4.1).
  - foreign:haptic_mu0(+Trial, -Mu) is det: the least friction for force
    closure of the sensed contacts (`inf` for none).
  - foreign:haptic_candidates(+Trial, -Names) is det: the candidate objects
    whose models are still consistent with the trace.
  - foreign:haptic_predicted(+Trial, +K, -Pairs) is det: Name-Mu0 per
    consistent candidate, the friction its K-contact model predicts from the
    current state (`inf` for none).
  - foreign:haptic_removals(+Trial, -Options) is det: removal(I, Worst,
    Eliminated) per contact I: the worst predicted friction after its removal
    and the candidates the removal would eliminate.
  - foreign:haptic_add(+Trial, -Theta) is det, foreign:haptic_remove(+Trial,
    +I) is det: change the contacts.

The policy is a list of options: mu_task(Mu) (default the constant
mu_task), allocate(Bool), compensate(Bool) (default false: the fixed
policy π_c of the model-building trials).  Events is the trial's log,
event(T, What) for every change of the candidates and every action other
than a plain Φ1 step.
*/

:- use_module(library(lists), [max_member/2, member/2]).
:- use_module(library(option), [option/3]).
:- use_module(library(error), [must_be/2]).
:- use_module(params, [haptic_param/2]).

%!  supervise(+Trial, +Policy, -Outcome, -Events) is det.
%
%   Run the trial to its end: Outcome is `converged` or `limit`.

supervise(Trial, Policy, Outcome, Events) :-
    must_be(integer, Trial),
    must_be(list, Policy),
    option(mu_task(MuTask), Policy, 0.1),
    option(allocate(Allocate), Policy, false),
    option(compensate(Compensate), Policy, false),
    must_be(number, MuTask),
    must_be(boolean, Allocate),
    must_be(boolean, Compensate),
    Context0 = context(Trial, MuTask, Allocate, Compensate, 0, false, []),
    run(Context0, Outcome, Events).

run(Context0, Outcome, Events) :-
    Context0 = context(Trial, _, _, _, _, _, Known),
    foreign:haptic_sense(Trial, State),
    State = state(T, _, _, _, _),
    quiet(State, Context0, Context1),
    foreign:haptic_candidates(Trial, Names),
    (   Names == Known
    ->  Events = Events1,
        Context2 = Context1
    ;   Events = [event(T, candidates(Names))|Events1],
        set_known(Context1, Names, Context2)
    ),
    next_action(State, Context2, Action),
    (   Action = stop(Outcome)
    ->  Events1 = [event(T, Outcome)]
    ;   perform(Action, Context2, Context3, Logged),
        (   Logged == true
        ->  Events1 = [event(T, Action)|Rest]
        ;   Events1 = Rest
        ),
        run(Context3, Outcome, Rest)
    ).

set_known(context(Tr, Mu, Al, Co, Q, Rm, _), Names, context(Tr, Mu, Al, Co, Q, Rm, Names)).

% the probes in a row whose largest step was below converged_step
quiet(state(_, _, _, _, Step), context(Tr, Mu, Al, Co, Q0, Rm, Kn),
      context(Tr, Mu, Al, Co, Q, Rm, Kn)) :-
    haptic_param(converged_step, Small),
    (   number(Step), Step < Small
    ->  Q is Q0 + 1
    ;   Q = 0
    ).

%!  next_action(+State, +Context, -Action) is det.
%
%   The supervisor's rules, in order: stop when converged to a grasp that
%   meets the task (or under the fixed policy π_c, which only descends) or at
%   the probe limit; allocate a contact; remove one; compensate; else
%   descend (Φ1).

next_action(State, Context, stop(converged)) :-
    converged(State, Context),
    \+ unsuitable(State, Context), !.
next_action(state(T, _, _, _, _), _, stop(limit)) :-
    haptic_param(max_probes, Max),
    T >= Max, !.
next_action(State, Context, allocate) :-
    allocation_wanted(State, Context), !.
next_action(State, Context, remove(I)) :-
    removal_chosen(State, Context, I), !.
next_action(State, Context, compensate) :-
    compensation_wanted(State, Context), !.
next_action(State, Context, stop(converged)) :-
    converged(State, Context), !.
next_action(_, _, descend).

%!  converged(+State, +Context) is semidet.
%
%   Φ1 is at rest: its largest step stayed below converged_step for
%   converged_probes probes in a row.

converged(_, context(_, _, _, _, Quiet, _, _)) :-
    haptic_param(converged_probes, N),
    Quiet >= N.

% unsuitable(+State, +Context): converged, under a policy that can act on it,
% to a grasp needing more friction than the task allows (the sensed
% contacts' own mu0).
unsuitable(State, Context) :-
    Context = context(Trial, MuTask, Allocate, Compensate, _, _, _),
    ( Allocate == true ; Compensate == true ),
    converged(State, Context),
    foreign:haptic_mu0(Trial, Mu),
    above(Mu, MuTask).

% poor(+State, +Context): the outcome is poor, predicted (every consistent
% candidate's model predicts more friction than the task allows) or reached.
poor(state(_, K, _, _, _), context(Trial, MuTask, _, _, _, _, _)) :-
    foreign:haptic_predicted(Trial, K, Pairs),
    Pairs \== [],
    forall(member(_-Mu, Pairs), above(Mu, MuTask)), !.
poor(State, Context) :-
    unsuitable(State, Context).

%!  allocation_wanted(+State, +Context) is semidet.
%
%   Section 4.2: the outcome is poor (every consistent candidate needs more
%   friction than the task allows, or Φ1 converged to such a grasp), the
%   hand has a free finger (three in all) and no contact has been removed in
%   this trial (a removed contact is not put back).

allocation_wanted(State, Context) :-
    State = state(_, K, _, _, _),
    Context = context(_, _, true, _, _, false, _),
    K < 3,
    poor(State, Context).

%!  removal_chosen(+State, +Context, -Contact) is semidet.
%
%   Section 4.2: a contact whose removal leaves a worst-case predicted
%   friction within the task; of those, the one that eliminates most
%   candidates (the lowest index on a tie).

removal_chosen(state(_, K, _, _, _), context(Trial, MuTask, true, _, _, false, _), I) :-
    K > 2,
    foreign:haptic_removals(Trial, Options),
    findall(E-(-J), (member(removal(J, Worst, E), Options), \+ above(Worst, MuTask)), Good),
    Good \== [],
    max_member(_-(-I0), Good),
    I = I0.

%!  compensation_wanted(+State, +Context) is semidet.
%
%   Section 4.1: the outcome is poor (predicted by every consistent
%   candidate's model, or reached): a random action, until the trace enters
%   a state from which a good outcome is predicted.

compensation_wanted(State, Context) :-
    Context = context(_, _, _, true, _, _, _),
    poor(State, Context).

above(inf, _) => true.
above(Mu, MuTask) => Mu > MuTask.

% perform(+Action, +Context0, -Context, -Logged)
perform(descend, C, C, false) :-
    arg(1, C, Trial),
    foreign:haptic_phi1(Trial).
perform(compensate, C, C, true) :-
    arg(1, C, Trial),
    foreign:haptic_random(Trial).
perform(allocate, context(Tr, Mu, Al, Co, _, Rm, Kn), context(Tr, Mu, Al, Co, 0, Rm, Kn), true) :-
    foreign:haptic_add(Tr, _).
perform(remove(I), context(Tr, Mu, Al, Co, _, _, Kn), context(Tr, Mu, Al, Co, 0, true, Kn), true) :-
    foreign:haptic_remove(Tr, I).
