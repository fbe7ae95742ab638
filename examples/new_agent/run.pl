/*  new_agent/run.pl: the baseline with a new agent, palm, added from outside.

        .venv/bin/eos prolog examples/new_agent/run.pl

    (or, without Prolog: .venv/bin/eos run --agents-dir examples/new_agent)

    What it shows: an agent slotting in as a file of its own (palm.pl, here,
    outside the package; nothing under prolog/ or eos_bridge/ changes).
    This script loads it, runs the baseline of Section 5.1 twice from a reset
    IB, once as the thesis has it and once with the setup key
    `extra_agents-[palm]`, which puts palm at the end of the IB's `agents`
    list for that run, and prints the two runs' cycles and executions per
    agent side by side.

    The prediction, which the script checks:
      1. the info stage is untouched, the same cycles and the same agent in
         every cycle: palm's pre-condition holds only in the grasp stage;
      2. palm acts at least once, and only in the grasp stage (when exactly
         two fingertips touch), a few times, as its sub-rating halves;
      3. the grasp stage gets longer, not shorter: pressing the palm forward
         pushes the grasp plane ahead of the object's estimated centre, and
         the wrist (Table 4: backward when the plane is in front of the
         centre) and the fingers must undo it before all three tips hold.
    Measured at seed 0: 475 + 188 = 663 cycles without palm, 475 + 206 = 681
    with it (palm 3, wrist 102 -> 104; measured after issue 8's readings; before
    them seeds 0-4 gave +1 to +63 grasp cycles).

    What it prints:

        agent        baseline  with palm
        end                 1          1
        ...
        palm                -          3
        ...
        cycles: info 475 -> 475, grasp 188 -> 206, total 663 -> 681
        prediction holds: info unchanged, palm 3 times in the grasp stage, grasp stage longer

    Its own check: if any of 1-3 fails it says which and exits 1.
*/

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(library(aggregate)).
:- use_module(palm).                    % the new agent: examples/new_agent/palm.pl

baseline_setup([ env-[[sphere, [150.0, 0.0, -40.0, 30.0]]],
                 wrist-[0.0, 0.0, 0.0],
                 angles-[[0, 360, 360], [0, 360, 360], [0, 0, 0]],
                 finger-3,
                 contact-[120.0, 0.0, -40.0],
                 weights-[0.30, 0.70],
                 seed-0,
                 max_cycles-2000
               ]).

%   episode_run(+Extra, -Run): one baseline episode with the extra agents
%   Extra; Run = run(Agents, Info, Grasp, Trace).

episode_run(Extra, run(Agents, Info, Grasp, Trace)) :-
    eos:eos_reset,
    baseline_setup(Setup),
    eos:episode([extra_agents-Extra|Setup], tip_grasp),
    bb_get(agents, Agents),
    bb_get(info_cycles, Info),
    bb_get(cycle, Total),
    Grasp is Total - Info,
    controller:trace_entries(Trace).

executions(Trace, Agent, N) :-
    aggregate_all(count, member(trace(_, _, Agent, _, _), Trace), N).

stage_agents(Trace, Stage, Agents) :-
    findall(Agent, member(trace(_, Stage, Agent, _, _), Trace), Agents).

main :-
    episode_run([], run(Agents0, Info0, Grasp0, Trace0)),
    episode_run([palm], run(Agents1, Info1, Grasp1, Trace1)),
    format("~w~t~13|~t~w~21|~t~w~32|~n", [agent, baseline, 'with palm']),
    msort(Agents1, Sorted),
    forall(member(Agent, Sorted),
           ( executions(Trace1, Agent, N1),
             (   memberchk(Agent, Agents0)
             ->  executions(Trace0, Agent, N0)
             ;   N0 = '-'
             ),
             format("~w~t~13|~t~w~21|~t~w~32|~n", [Agent, N0, N1])
           )),
    Total0 is Info0 + Grasp0,
    Total1 is Info1 + Grasp1,
    format("cycles: info ~d -> ~d, grasp ~d -> ~d, total ~d -> ~d~n",
           [Info0, Info1, Grasp0, Grasp1, Total0, Total1]),
    stage_agents(Trace0, info, InfoAgents0),
    stage_agents(Trace1, info, InfoAgents1),
    check(InfoAgents0 == InfoAgents1, "1: the info stage changed"),
    executions(Trace1, palm, Palm),
    stage_agents(Trace1, grasp, GraspAgents1),
    aggregate_all(count, member(palm, GraspAgents1), PalmGrasp),
    check(( Palm >= 1,
            PalmGrasp =:= Palm
          ),
          "2: palm did not act, or acted outside the grasp stage"),
    check(Grasp1 > Grasp0, "3: the grasp stage is not longer"),
    format("prediction holds: info unchanged, palm ~d times in the grasp stage, grasp stage longer~n",
           [Palm]).

check(Goal, Message) :-
    (   call(Goal)
    ->  true
    ;   format(user_error, "new_agent/run.pl: prediction ~s~n", [Message]),
        halt(1)
    ).
