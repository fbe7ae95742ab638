/*  Tests of the rating system (prolog/agents.pl) and the controller
    (prolog/controller.pl) with toy agents, design.md section 4.

    The toy agents stand for the six agents of the thesis's worked example
    (Section 2.4, Equation 3, Table 7: agents_pre = [end, finger1, finger2,
    finger3, wrist, tip], weights [0.50, 0.50]).  Only finger1's sub-ratings
    (0.60, 0.20) and wrist's total (0.65, the highest) survive in the scan;
    the others' sub-ratings here are assumed, chosen below 0.65.
*/

:- use_module(eos(ib)).
:- use_module(eos(agents)).
:- use_module(eos(controller)).

%   toy_agent(+Name, +Default, +Opportunistic, +Body)
%   An agent whose pre-condition holds while Name:active is true and whose
%   rating is the shared Equation (2).

toy_agent(Name, Default, Opportunistic, Body) :-
    forget_toy(Name),
    assertz(Name:(pre :- bb_get(Name:active, true))),
    assertz(Name:(rating(R) :- agent_rating(Name, R))),
    assertz(Name:(body :- Body)),
    bb_put(Name:active, true),
    bb_put(Name:default, Default),
    bb_put(Name:opportunistic, Opportunistic).

forget_toy(Name) :-
    abolish(Name:pre/0),
    abolish(Name:rating/1),
    abolish(Name:body/0).

toys([toy_end, toy_finger1, toy_finger2, toy_finger3, toy_wrist, toy_tip]).

%   table7: the worked example's IB.

table7 :-
    ib_reset,
    trace_reset,
    bb_put(weight, [0.50, 0.50]),
    bb_put(stage, toy),
    toy_agent(toy_end,     0.10, 0.00, bb_put(stop, true)),
    toy_agent(toy_finger1, 0.60, 0.20, true),
    toy_agent(toy_finger2, 0.60, 0.10, true),
    toy_agent(toy_finger3, 0.60, 0.00, true),
    toy_agent(toy_wrist,   0.70, 0.60, true),
    toy_agent(toy_tip,     0.50, 0.30, true),
    toys(Agents),
    bb_put(agents, Agents).

clean :-
    toys(Agents),
    maplist(forget_toy, [toy_worker|Agents]),
    retractall(controller:plan(toy)),
    ib_reset,
    trace_reset.

rating_of(Agent, Rating) :-
    toys(Agents),
    rate_agents(Agents, Ratings),
    memberchk([Agent, Rating], Ratings).

rating_close(X, Y) :-
    abs(X - Y) < 1.0e-9.

:- begin_tests(rating, [cleanup(clean)]).

test(equation3_finger1, [setup(table7), true(rating_close(R, 0.40))]) :-
    agent_rating(toy_finger1, R).

test(wrist_is_highest, [setup(table7), true(rating_close(R, 0.65))]) :-
    rating_of(toy_wrist, R).

test(wrist_executes, [setup(table7), A == toy_wrist]) :-
    toys(Agents),
    rate_agents(Agents, Rating),
    choose_agent(Rating, A).

test(case_i_rating, [setup(table7), true(rating_close(R, 0.80))]) :-
    bb_put(toy_finger1:opportunistic, 1.00),
    agent_rating(toy_finger1, R).

test(case_i_finger1_runs_next, [setup(table7), A == toy_finger1]) :-
    bb_put(toy_finger1:opportunistic, 1.00),
    toys(Agents),
    rate_agents(Agents, Rating),
    choose_agent(Rating, A).

test(case_ii_rating, [setup(table7), true(rating_close(R, 0.60))]) :-
    bb_put(toy_finger1:opportunistic, 0.60),
    agent_rating(toy_finger1, R).

test(case_ii_finger1_waits, [setup(table7), A == toy_wrist]) :-
    bb_put(toy_finger1:opportunistic, 0.60),
    toys(Agents),
    rate_agents(Agents, Rating),
    choose_agent(Rating, A).

test(weights_are_shared, [setup(table7)]) :-
    % "the weighting factors are not" agent specific (Section 2.4)
    bb_put(weight, [0.30, 0.70]),
    agent_rating(toy_finger1, R1),
    rating_close(R1, 0.60*0.30 + 0.20*0.70),
    agent_rating(toy_wrist, R2),
    rating_close(R2, 0.70*0.30 + 0.60*0.70).

test(missing_sub_rating,
     [setup(table7), error(existence_error(ib_label, toy_finger1:opportunistic))]) :-
    bb_del(toy_finger1:opportunistic),
    agent_rating(toy_finger1, _).

test(missing_weight,
     [setup(table7), error(existence_error(ib_label, weight))]) :-
    bb_del(weight),
    agent_rating(toy_finger1, _).

:- end_tests(rating).

:- begin_tests(controller, [cleanup(clean)]).

test(prune_by_pre,
     [setup(table7), Pre == [toy_end, toy_finger1, toy_finger3, toy_wrist]]) :-
    bb_put(toy_finger2:active, false),
    bb_put(toy_tip:active, false),
    toys(Agents),
    prune_agents(Agents, Pre).

test(tie_first_in_list_order, [setup(table7), A == toy_finger1]) :-
    choose_agent([[toy_end, 0.1], [toy_finger1, 0.65], [toy_wrist, 0.65]], A).

test(tie_order_matters, [setup(table7), A == toy_wrist]) :-
    choose_agent([[toy_wrist, 0.65], [toy_finger1, 0.65]], A).

test(empty_rating_fails, [setup(table7), fail]) :-
    choose_agent([], _).

test(one_cycle_trace, [setup(table7)]) :-
    bb_put(toy_tip:active, false),
    run(1, cycle_limit),
    trace_entries([trace(1, toy, toy_wrist, Rating, [[changes, _]])]),
    length(Rating, 5),                  % every agent that passed its pre
    memberchk([toy_finger1, R1], Rating),
    rating_close(R1, 0.40),
    bb_get(agents_pre, Pre),
    Pre == [toy_end, toy_finger1, toy_finger2, toy_finger3, toy_wrist].

test(cycle_limit_is_an_outcome,
     [setup(table7), Outcome-N == cycle_limit-5]) :-
    run(5, Outcome),
    trace_entries(Entries),
    length(Entries, N).

test(zero_cycles, [setup(table7), Outcome-Entries == cycle_limit-[]]) :-
    run(0, Outcome),
    trace_entries(Entries).

test(negative_limit, [setup(table7), error(type_error(nonneg, -1))]) :-
    run(-1, _).

%   Listing 14's mechanism: the executing agent raises another's
%   opportunistic sub-rating; here a worker that, on its third execution,
%   sets end's to 1.00 (Section 2.3.2: "the opportunistic sub-rating of end
%   is set to 1.00"), so end runs in cycle 4 and the run ends.

worker_body :-
    bb_get(toy_worker:count, N0),
    N is N0 + 1,
    bb_put(toy_worker:count, N),
    (   N >= 3
    ->  bb_put(toy_end:opportunistic, 1.00)
    ;   true
    ).

with_worker :-
    table7,
    toy_agent(toy_worker, 0.90, 0.90, plunit_controller:worker_body),
    bb_put(toy_worker:count, 0),
    bb_put(toy_end:default, 1.00),
    bb_put(agents, [toy_end, toy_worker]).

test(end_ends_the_run,
     [ setup(with_worker),
       Outcome-Executed == ended-[toy_worker, toy_worker, toy_worker, toy_end]
     ]) :-
    run(100, Outcome),
    trace_entries(Entries),
    findall(A, member(trace(_, _, A, _, _), Entries), Executed),
    bb_get(cycle, 4).

test(goal_reached_is_the_outcome,
     [ setup(with_worker), Outcome == tip_grasp ]) :-
    bb_put(goal, tip_grasp),
    run(100, Outcome).

test(no_agent_executes_none, [setup(table7), Executed == none]) :-
    forall(member(A, [toy_end, toy_finger1, toy_finger2, toy_finger3,
                      toy_wrist, toy_tip]),
           bb_put(A:active, false)),
    run(1, _),
    trace_entries([trace(1, _, Executed, [], _)]).

test(failing_body,
     [setup(table7), error(eos_error(body_failed(toy_wrist)))]) :-
    toy_agent(toy_wrist, 0.70, 0.60, fail),
    run(1, _).

%   Listing 15's mechanism: the controller's stage plan sets a
%   sub-rating.  Here the plan of stage `toy` raises finger1's so that it
%   runs in cycle 2.

test(plan_sets_sub_rating,
     [ setup(( table7,
               assertz(controller:(plan(toy) :-
                           bb_put(toy_finger1:opportunistic, 1.0))) )),
       Executed == [toy_wrist, toy_finger1]
     ]) :-
    run(2, cycle_limit),
    trace_entries(Entries),
    findall(A, member(trace(_, _, A, _, _), Entries), Executed).

test(trace_snapshot,
     [ setup(table7),
       Snapshot == [[changes, 1], [toy_worker:count, 1], [absent, none]]
     ]) :-
    with_worker,
    bb_put(trace_labels, [toy_worker:count, absent]),
    run(1, _),
    trace_entries([trace(1, toy, toy_worker, _, Snapshot)]).

test(same_run_same_trace, [setup(table7), T1 == T2]) :-
    with_worker,
    run(100, _),
    trace_entries(T1),
    with_worker,
    run(100, _),
    trace_entries(T2).

:- end_tests(controller).
