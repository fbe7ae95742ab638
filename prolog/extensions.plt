/*  Tests of the agent protocol's checks (extensions.pl, agents:agent_rate/2)
    and of agents added from outside the package by the setup key
    extra_agents.  The test agents (plt_good, plt_bad_rating, ...) are
    defined here, as a file outside the package defines its agent.
*/

:- use_module(eos(ib)).
:- use_module(eos(agents)).
:- use_module(eos(extensions)).

agents:extra_agent(plt_good, 0.40, 0.50).
agents:extra_agent(plt_high, 0.40, 0.50).
agents:extra_agent(plt_wide, 0.40, 1.50).

plt_good:pre.
plt_good:rating(R) :- agent_rating(plt_good, R).
plt_good:body.

plt_high:pre.
plt_high:rating(1.25).
plt_high:body.

plt_wide:pre.
plt_wide:rating(0.5).
plt_wide:body.

plt_norating:pre.
plt_norating:body.

plt_failing:pre.
plt_failing:rating(_) :- fail.
plt_failing:body.

extension_ib(Extra) :-
    ib_reset,
    bb_put(weight, [0.30, 0.70]),
    bb_put(agents, [end]),
    setup_agents([extra_agents-Extra]).

:- begin_tests(extensions).

test(thesis_agents_keep_the_protocol) :-
    forall(member(A, [end, finger1, finger2, finger3, wrist, ep3, tip, ep1_set, ep1,
                      post_shape, orientation]),
           check_agent(A)).

test(missing_rating, [throws(error(eos_error(agent_protocol(plt_norating,
                                                            missing(rating/1))), _))]) :-
    check_agent(plt_norating).

test(unknown_agent, [throws(error(eos_error(agent_protocol(plt_nowhere,
                                                           missing(pre/0))), _))]) :-
    check_agent(plt_nowhere).

%   Equation (2) with the declared sub-ratings: 0.3 * 0.40 + 0.7 * 0.50.
test(extra_agent_joins_the_list_with_its_sub_ratings,
     [ Agents-Rating == [end, plt_good]-[plt_good, 0.47] ]) :-
    extension_ib([plt_good]),
    bb_get(agents, Agents),
    agent_rate(plt_good, [plt_good, R]),
    Rating = [plt_good, Rounded],
    Rounded is round(R * 100) / 100.

test(undeclared, [throws(error(eos_error(agent_undeclared(plt_norating)), _))]) :-
    extension_ib([plt_norating]).

test(twice, [throws(error(eos_error(agent_twice(end)), _))]) :-
    extension_ib([end]).

test(sub_rating_range,
     [throws(error(eos_error(sub_rating_range(plt_wide, opportunistic, 1.5)), _))]) :-
    extension_ib([plt_wide]).

test(rating_range, [throws(error(eos_error(rating_range(plt_high, 1.25)), _))]) :-
    extension_ib([plt_high]),
    agent_rate(plt_high, _).

%   An agent of the package is not held to the range (Listing 8 can go
%   below 0); only the extension agents of the run are.
test(range_only_for_extension_agents, [Pair == [plt_high, 1.25]]) :-
    extension_ib([]),
    agent_rate(plt_high, Pair).

test(failing_rating, [throws(error(eos_error(rating_failed(plt_failing)), _))]) :-
    agent_rate(plt_failing, _).

:- end_tests(extensions).
