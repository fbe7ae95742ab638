:- module(controller,
          [ run/2,                      % +MaxCycles, -Outcome
            cycle/1,                    % +Cycle
            prune_agents/2,             % +Agents, -AgentsPre
            rate_agents/2,              % +AgentsPre, -Rating
            choose_agent/2,             % +Rating, -ExecuteAgent
            trace_entries/1,            % -Entries
            trace_reset/0
          ]).

/** <module> The EOS controller

The controller coordinates the agents through the rating system (thesis
Section 2.3.3, Figure 4).  One cycle:

  1. prune the IB's `agents` list by each agent's pre-condition into
     `agents_pre`;
  2. let each agent in `agents_pre` rate itself (Equation 2), giving the
     `rating` list `[[Agent, Rate], ...]`;
  3. call the body of the highest rated agent, the first in list order on
     a tie (Listing 13);
  4. run the simulation modules (Listings 19, 20): the goals of the IB's
     `simulation` list, none if it has no value;
  5. let the controller intervene by its stage plan (Listings 15 and 22):
     plan/1 clauses for the current stage, none if there are none;
  6. record one trace entry.

A run ends when the IB's `stop` is `true` (set by the `end` agent's body,
or by the controller when the goal is reached), or at the cycle limit, which
is an outcome of its own (`cycle_limit`), never a success.  The outcome of a
stopped run is the IB's `goal` if the goal was reached (`tip_grasp`), else
`ended`.

The trace is the controller's record of the run, not IB state: it is kept
private here and read with trace_entries/1.
*/

:- use_module(ib).
:- use_module(agents).

:- dynamic trace_entry/1.

%!  plan(+Stage) is semidet.
%
%   The controller's interventions in Stage (multifile: the stage plan of
%   an EOS adds clauses).  Called once per cycle after the simulation; the
%   first clause that succeeds is the cycle's intervention.

:- multifile plan/1.
:- dynamic plan/1.

%!  run(+MaxCycles, -Outcome) is det.
%
%   Run cycles until the run stops or MaxCycles cycles have run.  Outcome
%   is the IB's `goal` (e.g. `tip_grasp`) if the run stopped with the goal
%   reached, `ended` if it stopped without, `cycle_limit` at the limit.
%   The IB's `cycle` counts the cycles run.  MaxCycles = 0 runs none.
%
%   @error type_error(nonneg, MaxCycles) for a negative or non-integer
%          limit.

run(MaxCycles, Outcome) :-
    must_be(nonneg, MaxCycles),
    (   bb_get(cycle, _)
    ->  true
    ;   bb_put(cycle, 0)
    ),
    run_loop(MaxCycles, Outcome).

run_loop(MaxCycles, Outcome) :-
    bb_get(cycle, Cycle),
    (   bb_get(stop, true)
    ->  stop_outcome(Outcome)
    ;   Cycle >= MaxCycles
    ->  Outcome = cycle_limit
    ;   Next is Cycle + 1,
        bb_put(cycle, Next),
        cycle(Next),
        run_loop(MaxCycles, Outcome)
    ).

stop_outcome(Outcome) :-
    (   bb_get(goal, Goal)
    ->  Outcome = Goal
    ;   Outcome = ended
    ).

%!  cycle(+Cycle) is det.
%
%   Run cycle number Cycle: the six steps above.  A cycle in which no agent
%   passes its pre-condition executes `none`.

cycle(Cycle) :-
    bb_get(agents, Agents),
    prune_agents(Agents, AgentsPre),
    bb_put(agents_pre, AgentsPre),
    rate_agents(AgentsPre, Rating),
    bb_put(rating, Rating),
    (   choose_agent(Rating, ExecuteAgent)
    ->  agent_body(ExecuteAgent)
    ;   ExecuteAgent = none
    ),
    bb_put(executed, ExecuteAgent),
    simulate,
    intervene,
    record(Cycle, ExecuteAgent, Rating).

%!  prune_agents(+Agents, -AgentsPre) is det.
%
%   AgentsPre is Agents, in order, less those whose pre-condition fails.

prune_agents(Agents, AgentsPre) :-
    include(agent_pre, Agents, AgentsPre).

%!  rate_agents(+AgentsPre, -Rating) is det.
%
%   Rating is `[[Agent, Rate], ...]` in the order of AgentsPre, each Rate
%   from the agent's own rating/1.

rate_agents(AgentsPre, Rating) :-
    findall([Agent, Rate],
            ( member(Agent, AgentsPre),
              Agent:rating(Rate)
            ),
            Rating).

%!  choose_agent(+Rating, -ExecuteAgent) is semidet.
%
%   ExecuteAgent is the highest rated agent of Rating, the first in list
%   order on a tie (Listing 13).  Fails on an empty list.

choose_agent(Rating, ExecuteAgent) :-
    findall(Rate, member([_Agent, Rate], Rating), RateSet),
    max_list(RateSet, MaxRate),
    once(member([ExecuteAgent, MaxRate], Rating)).

simulate :-
    (   bb_get(simulation, Goals)
    ->  maplist(call, Goals)
    ;   true
    ).

intervene :-
    bb_get(stage, Stage),
    plan(Stage),
    !.
intervene.

%   record(+Cycle, +Executed, +Rating): one trace entry.  Besides the
%   cycle, stage, executed agent and ratings, it holds the value of each
%   label of the IB's `trace_labels`, as `[Label, Value]` (Value `none` if the
%   label has no value).

record(Cycle, Executed, Rating) :-
    (   bb_get(stage, Stage)
    ->  true
    ;   Stage = none
    ),
    (   bb_get(trace_labels, Labels)
    ->  snapshot(Labels, Snapshot)
    ;   Snapshot = []
    ),
    assertz(trace_entry(trace(Cycle, Stage, Executed, Rating, Snapshot))).

snapshot([], []).
snapshot([Label|Labels], [[Label, Value]|Pairs]) :-
    (   bb_get(Label, Value0)
    ->  Value = Value0
    ;   Value = none
    ),
    snapshot(Labels, Pairs).

%!  trace_entries(-Entries) is det.
%
%   Entries is the trace of the run so far, one
%   `trace(Cycle, Stage, Executed, Rating, Snapshot)` per cycle, in order.

trace_entries(Entries) :-
    findall(Entry, trace_entry(Entry), Entries).

%!  trace_reset is det.
%
%   Forget the trace: the start of a new run.

trace_reset :-
    retractall(trace_entry(_)).
