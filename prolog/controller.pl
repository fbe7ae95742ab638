:- module(controller,
          [ run/2,                      % +MaxCycles, -Outcome
            cycle/1,                    % +Cycle
            prune_agents/2,             % +Agents, -AgentsPre
            rate_agents/2,              % +AgentsPre, -Rating
            choose_agent/2,             % +Rating, -ExecuteAgent
            trace_entries/1,            % -Entries
            trace_reset/0,
            set_trace_mode/1,           % +Mode
            set_progress/1,             % +Hook
            start_subratings/0,
            stage_count/2,              % +Stage, -Cycles
            executed_count/2            % +Agent, -Executions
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
private here and read with trace_entries/1.  What it keeps is set by
set_trace_mode/1: every entry in memory (the default), nothing, or each
entry handed to a goal as the cycle ends (the driver streams it to a file).
Whatever the mode, the controller counts the cycles of each stage and the
executions of each agent (stage_count/2, executed_count/2): the result of a
run needs no more than that.
*/

:- use_module(library(lists), [max_member/3, member/2]).
:- autoload(library(apply), [maplist/2]).
:- autoload(library(error), [domain_error/2, must_be/2]).
:- use_module(ib, [bb_get/2, bb_length/2, bb_put/2, ib_changes/1]).
:- use_module(agents, [agent_body/1, agent_pre/1, agent_rate/2]).
:- use_module(params, [named_setting/2, param/2]).
:- use_module(hand, [best_confidence/1, best_shape/1, finger_contact/2]).

:- dynamic trace_entry/1.
:- dynamic trace_mode/1.
:- dynamic counted/1.
:- dynamic progress_hook/1.

%!  plan(+Stage) is semidet.
%
%   The controller's interventions in Stage (multifile: the stage plan of
%   an EOS adds clauses).  Called once per cycle after the simulation; the
%   first clause that succeeds is the cycle's intervention.

:- multifile plan/1.
:- dynamic plan/1.

%   The stage plan of the three-fingered hand (Figures 2 and 3).
%
%   Info stage (Listings 15 and 22): once the best estimated shape's
%   confidence exceeds `confidence_goal` (0.75): if the object is too big
%   for the hand (Section 5.5) end the run; if the shape has been verified
%   by ep3, go to the grasp stage; else, if shape matching has not begun
%   (ep3's sub-rating is not above 0, Listing 15), raise orientation's and
%   ep3's sub-ratings.  The shape counts as verified once ep3 has verified
%   it (`shape_verify`), ep1 has probed every foreign point and post_shape
%   has read every reading.
%
%   Grasp stage (Section 4.4): every cycle in which every finger has a
%   fingertip contact, check active closure on the estimated shape; when it
%   holds, the goal is reached (`tip_grasp`) and end is raised.  Beyond the
%   thesis, `closure_acceptance` may ask more first (acceptance.pl; the
%   default, `thesis`, asks nothing).

plan(info) :-
    best_confidence(Prob),
    param(confidence_goal, Goal),
    Prob > Goal,
    (   too_big
    ->  param(end_trigger, End),
        bb_put(end:opportunistic, End)
    ;   shape_verified
    ->  start_grasp_stage
    ;   bb_get(ep3:opportunistic, Ep3RateO),
        Ep3RateO > 0
    ->  true
    ;   bb_get(shape_matching, true)
    ->  true
    ;   param(orientation_start, OrientationO),
        ep3_start(Ep3O),
        bb_put(orientation:opportunistic, OrientationO),
        bb_put(ep3:opportunistic, Ep3O)
    ).
plan(grasp) :-
    bb_get(tip1, 1),
    bb_get(tip2, 1),
    bb_get(tip3, 1),
    findall(Point,
            ( member(N, [1, 2, 3]),
              finger_contact(N, [_, _, _, [[_, Point]|_]])
            ),
            Contacts),
    best_shape([Class, Params, _, _]),
    shape_profile(Class, Params, Centre, Radius, Axis),
    param(mu, Mu),
    foreign:active_closure(Contacts, Centre, Radius, Mu, Axis, Closure),
    bb_put(closure, Closure),
    Closure = closure(_, _, _, _, _, true),
    acceptance:grasp_accepted(Contacts, Centre, Radius, Mu, Axis),
    bb_put(goal, tip_grasp),
    param(end_trigger, End),
    bb_put(end:opportunistic, End).

%   ep3_start(-Rate): NewEP3OppRate of Listing 22 (seed line 2375), which
%   the listing leaves without a value.  The named setting `ep3_start_rate`:
%   `assumed` takes `ep3_start`; `listing5` takes the one value the thesis
%   prints for ep3 coordinating the fingers, Listing 5's 0.20 (seed line
%   1253, `ep3_stimulate`).

ep3_start(Rate) :-
    (   named_setting(ep3_start_rate, listing5)
    ->  param(ep3_stimulate, Stimulate),
        memberchk(ep3-Rate, Stimulate)
    ;   param(ep3_start, Rate)
    ).

%   Section 5.5: within graspable_margin of the opening, not graspable.

too_big :-
    best_shape([_, [_, _, _, R|_], _, _]),
    param(max_opening, Opening),
    param(graspable_margin, Margin),
    2 * R >= (1 - Margin) * Opening.

shape_verified :-
    bb_get(shape_verify, true),
    bb_get(foreign_pts, []),
    bb_length(pshape, N),
    (   bb_get(post_shape:read, N)
    ->  true
    ;   N =:= 0
    ).

start_grasp_stage :-
    bb_get(cycle, Cycle),
    bb_put(info_cycles, Cycle),
    bb_put(stage, grasp),
    param(tip_start, TipO),
    bb_put(tip:opportunistic, TipO).

shape_profile(sphere, [X, Y, Z, R], [X, Y, Z], R, none) :- !.
shape_profile(cylinder, [X, Y, Z, R, Axis], [X, Y, Z], R, Axis) :- !.
shape_profile(_, [X, Y, Z, R|_], [X, Y, Z], R, none).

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
        progress(Next, MaxCycles),
        run_loop(MaxCycles, Outcome)
    ).

%   progress(+Cycle, +MaxCycles): every 256 cycles, call the progress hook
%   (set_progress/1), if any, with the cycle and the limit.

progress(Cycle, MaxCycles) :-
    (   Cycle /\ 255 =:= 0,
        progress_hook(Goal)
    ->  call(Goal, Cycle, MaxCycles)
    ;   true
    ).

%!  set_progress(+Hook) is det.
%
%   From now on, call(Hook, Cycle, MaxCycles) every 256 cycles of a run
%   (the driver's progress line); `none` removes the hook.

set_progress(Hook) :-
    must_be(callable, Hook),
    retractall(progress_hook(_)),
    (   Hook == none
    ->  true
    ;   assertz(progress_hook(Hook))
    ).

stop_outcome(Outcome) :-
    (   bb_get(goal, Goal)
    ->  Outcome = Goal
    ;   Outcome = ended
    ).

%!  cycle(+Cycle) is det.
%
%   Run cycle number Cycle: the six steps above.  A cycle in which no agent
%   passes its pre-condition executes `none`.  Which agent executed is the
%   controller's record (the trace, executed_count/2), not an IB label:
%   no agent reads it, and the thesis names none (Section 2.3.3 puts
%   `agents_pre` and `rating` on the IB).

cycle(Cycle) :-
    (   bb_get(stage, Stage)
    ->  true
    ;   Stage = none
    ),
    bb_get(agents, Agents),
    prune_agents(Agents, AgentsPre),
    bb_put(agents_pre, AgentsPre),
    rate_agents(AgentsPre, Rating),
    bb_put(rating, Rating),
    (   choose_agent(Rating, ExecuteAgent)
    ->  run_body(ExecuteAgent, Changes)
    ;   ExecuteAgent = none,
        Changes = 0
    ),
    simulate,
    intervene,
    record(Cycle, Stage, ExecuteAgent, Rating, Changes).

%   run_body(+Agent, -Changes): run Agent's body.  Changes is the number of
%   IB changes the body made other than to Agent's own opportunistic
%   sub-rating (which an agent lowers each time it acts): what it did.
%   An agent whose pre-condition holds has something to do (Listing 1), so
%   Changes > 0 in every cycle; the trace records it (a test checks it).

run_body(Agent, Changes) :-
    ib_changes(Before),
    (   bb_get(Agent:opportunistic, Own0)
    ->  true
    ;   Own0 = none
    ),
    agent_body(Agent),
    ib_changes(After),
    (   bb_get(Agent:opportunistic, Own1)
    ->  true
    ;   Own1 = none
    ),
    (   Own0 == Own1
    ->  Own = 0
    ;   Own = 1
    ),
    Changes is After - Before - Own.

%!  prune_agents(+Agents, -AgentsPre) is det.
%
%   AgentsPre is Agents, in order, less those whose pre-condition fails.

prune_agents([], []).
prune_agents([Agent|Agents], AgentsPre) :-
    (   agent_pre(Agent)
    ->  AgentsPre = [Agent|AgentsPre1]
    ;   AgentsPre = AgentsPre1
    ),
    prune_agents(Agents, AgentsPre1).

%!  rate_agents(+AgentsPre, -Rating) is det.
%
%   Rating is `[[Agent, Rate], ...]` in the order of AgentsPre, each Rate
%   from the agent's own rating/1 (agents:agent_rate/2: a rating that
%   fails is an error naming the agent, never a silent skip).

rate_agents([], []).
rate_agents([Agent|Agents], [Pair|Rating]) :-
    agent_rate(Agent, Pair),
    rate_agents(Agents, Rating).

%!  choose_agent(+Rating, -ExecuteAgent) is semidet.
%
%   ExecuteAgent is the highest rated agent of Rating, the first in list
%   order on a tie (Listing 13).  Fails on an empty list.

choose_agent(Rating, ExecuteAgent) :-
    max_member(rate_at_most, [ExecuteAgent, _], Rating).

%   rate_at_most(+Pair, +Best): Pair's rate is at most Best's.  max_member/3
%   keeps the maximum so far when this holds, so a later agent wins only
%   with a strictly higher rate and the first of a tie stays (Listing 13).

rate_at_most([_, Rate], [_, Best]) :-
    Rate =< Best.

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

%   record(+Cycle, +Stage, +Executed, +Rating, +Changes): count the cycle's
%   stage and its executed agent, then the trace entry, as the trace mode
%   says.  Stage is the stage the cycle ran in (the stage at its start).
%   Besides the cycle, stage, executed agent and ratings, an entry holds the
%   value of each label of the IB's `trace_labels`, as `[Label, Value]`
%   (Value `none` if the label has no value), after `[changes, Changes]`,
%   what the body did (run_body/2).

record(Cycle, Stage, Executed, Rating, Changes) :-
    count(stage, Stage),
    count(executed, Executed),
    (   trace_mode(Mode)
    ->  true
    ;   Mode = memory
    ),
    record(Mode, Cycle, Stage, Executed, Rating, Changes).

record(none, _, _, _, _, _) :-
    !.
record(Mode, Cycle, Stage, Executed, Rating, Changes) :-
    (   bb_get(trace_labels, Labels)
    ->  snapshot(Labels, Snapshot0)
    ;   Snapshot0 = []
    ),
    with_subratings(Snapshot0, Snapshot1),
    Snapshot = [[changes, Changes]|Snapshot1],
    Entry = trace(Cycle, Stage, Executed, Rating, Snapshot),
    (   Mode = call(Goal)
    ->  call(Goal, Entry)
    ;   assertz(trace_entry(Entry))
    ).

%!  start_subratings is det.
%
%   From now on (until trace_reset/0) every trace entry also holds
%   `[subratings, Subs]`: each agent of the IB's `agents` list as
%   `[Agent, Default, Opportunistic]`, the values its cycle rated it with
%   (Equation 2), `none` for a sub-rating with no value.  They are the IB's
%   values between two cycles: kept here at the start and at each record,
%   for the next cycle (no pre-condition writes a sub-rating; a test checks
%   every rating against them).  The driver calls it once the initial IB is
%   written, for a run that asks for the viewer's detail.

start_subratings :-
    sub_ratings(Subs),
    nb_setval('$eos_subratings', Subs).

with_subratings(Snapshot0, Snapshot) :-
    (   nb_current('$eos_subratings', Rated),
        Rated \== none
    ->  sub_ratings(Next),
        nb_setval('$eos_subratings', Next),
        Snapshot = [[subratings, Rated]|Snapshot0]
    ;   Snapshot = Snapshot0
    ).

sub_ratings(Subs) :-
    bb_get(agents, Agents),
    findall([Agent, Default, Opportunistic],
            ( member(Agent, Agents),
              ib_or_none(Agent:default, Default),
              ib_or_none(Agent:opportunistic, Opportunistic)
            ),
            Subs).

ib_or_none(Label, Value) :-
    (   bb_get(Label, Value0)
    ->  Value = Value0
    ;   Value = none
    ).

snapshot([], []).
snapshot([Label|Labels], [[Label, Value]|Pairs]) :-
    (   bb_get(Label, Value0)
    ->  Value = Value0
    ;   Value = none
    ),
    snapshot(Labels, Pairs).

%   count(+Kind, +Name): one more for Name (a stage or an agent), in a
%   global variable of its own, its key made once (count_key/3);
%   counted/1 remembers the variables to reset.

count(Kind, Name) :-
    count_key(Kind, Name, Key),
    (   nb_current(Key, N0)
    ->  N is N0 + 1
    ;   N = 1,
        assertz(counted(Key))
    ),
    nb_linkval(Key, N).                         % an integer: nothing to copy

:- dynamic known_key/3.

count_key(Kind, Name, Key) :-
    (   known_key(Kind, Name, Key0)
    ->  Key = Key0
    ;   atomic_list_concat(['$eos_', Kind, '_', Name], Key),
        assertz(known_key(Kind, Name, Key))
    ).

count_value(Kind, Name, N) :-
    count_key(Kind, Name, Key),
    (   nb_current(Key, N0)
    ->  N = N0
    ;   N = 0
    ).

%!  stage_count(+Stage, -Cycles) is det.
%
%   Cycles is the number of cycles run so far in Stage (the stage at the
%   start of each cycle).

stage_count(Stage, Cycles) :-
    count_value(stage, Stage, Cycles).

%!  executed_count(+Agent, -Executions) is det.
%
%   Executions is how often Agent's body ran so far (`none` counts the
%   cycles in which no agent passed its pre-condition).

executed_count(Agent, Executions) :-
    count_value(executed, Agent, Executions).

%!  set_trace_mode(+Mode) is det.
%
%   What the trace keeps from now on: `memory` (every entry, read with
%   trace_entries/1; the mode after trace_reset/0), `none` (no entry; the
%   counts only) or `call(Goal)` (call(Goal, Entry) for each entry as its
%   cycle ends, nothing kept).
%
%   @error domain_error(trace_mode, Mode) for another Mode.

set_trace_mode(Mode) :-
    must_be(nonvar, Mode),
    (   ( Mode == memory ; Mode == none ; Mode = call(_) )
    ->  retractall(trace_mode(_)),
        assertz(trace_mode(Mode))
    ;   domain_error(trace_mode, Mode)
    ).

%!  trace_entries(-Entries) is det.
%
%   Entries is the trace of the run so far, one
%   `trace(Cycle, Stage, Executed, Rating, Snapshot)` per cycle, in order
%   (empty unless the trace mode is `memory`).

trace_entries(Entries) :-
    findall(Entry, trace_entry(Entry), Entries).

%!  trace_reset is det.
%
%   Forget the trace, the counts and the progress hook, and keep the
%   trace in memory: the start of a new run.

trace_reset :-
    nb_setval('$eos_subratings', none),
    retractall(trace_entry(_)),
    retractall(trace_mode(_)),
    retractall(progress_hook(_)),
    forall(retract(counted(Key)),
           nb_delete(Key)).
