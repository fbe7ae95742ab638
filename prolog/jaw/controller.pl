:- module(jaw_controller,
          [ jaw_run/2,                  % +MaxCycles, -Outcome
            jaw_cycle/2,                % +Cycle, -End
            jaw_choose/3,               % +AgentList, -Agent, -Rating
            jaw_trace_entries/1,        % -Entries
            jaw_trace_reset/0
          ]).

/** <module> The controller of the jaw gripper's EOS (Listing 29)

Section 6.2.3.  The controller picks the highest rated agent (the first in
list order on a tie, Listing 13) from the IB's `agent_list` and lets it act
at the current `rotary_angle`; the goal is reached when its pins make at
least 2 edge contacts and 1 face contact (`jaw_goal`); otherwise the disc
turns by Rstep (`jaw_rstep`).  Once the disc has turned through
`rotary_max` (360 degrees) without the goal, the controller takes the
agent off the list, sets `rotary_angle` back to 0.0 and so lets the next
highest rated agent act; the program ends when the goal is reached or no
agent is left.  Each call is one iteration, counted in the IB's `iter`.

The two conditions of Section 6.2.3 under which an agent "is deemed to have
been not successful", (i) a full turn without any pin contacts and (ii)
contacts short of the minimum, are both this one branch: the disc is
dropped after its full turn, whatever it touched on the way.  The thesis's
failing runs take all 631 cycles, four full turns, which an earlier drop
would shorten (docs/jaw.md).

As printed, Listing 29 tests `AgentList = []` before it removes the agent,
which would leave the next cycle nothing to choose; here the program ends
when the removal leaves the list empty.

The ratings are the agents' own (Equation 2, agent_rating/2) through the
hand's controller's rate_agents/2 and choose_agent/2.  The trace is this
controller's record, read with jaw_trace_entries/1.
*/

:- autoload(library(error), [must_be/2]).
:- autoload(library(lists), [selectchk/3]).
:- use_module(eos(ib), [bb_get/2, bb_put/2]).
:- use_module(eos(params), [param/2]).
:- use_module(eos(agents), [agent_body/1]).
:- use_module(eos(controller), [choose_agent/2, rate_agents/2]).

:- dynamic jaw_trace_entry/1.

%!  jaw_run(+MaxCycles, -Outcome) is det.
%
%   Run the controller until the program ends or MaxCycles iterations have
%   run.  Outcome is `grasp` (the goal reached), `ended` (no agent left)
%   or `cycle_limit`.  The IB's `iter` counts the iterations.
%
%   @error type_error(nonneg, MaxCycles) for a bad limit.

jaw_run(MaxCycles, Outcome) :-
    must_be(nonneg, MaxCycles),
    (   bb_get(iter, _)
    ->  true
    ;   bb_put(iter, 0)
    ),
    (   bb_get(agent_list, [])
    ->  Outcome = ended
    ;   controller(MaxCycles, Outcome)
    ),
    bb_put(outcome, Outcome).

controller(MaxCycles, Outcome) :-
    bb_get(iter, Num),
    (   Num >= MaxCycles
    ->  Outcome = cycle_limit
    ;   NewNum is Num + 1,
        bb_put(iter, NewNum),
        jaw_cycle(NewNum, End),
        (   End == true
        ->  end_outcome(Outcome)
        ;   controller(MaxCycles, Outcome)
        )
    ).

end_outcome(Outcome) :-
    (   bb_get(goal, grasp)
    ->  Outcome = grasp
    ;   Outcome = ended
    ).

%!  jaw_cycle(+Cycle, -End) is det.
%
%   One iteration of Listing 29.  End is `true` if the program ends here.

jaw_cycle(Cycle, End) :-
    %   Get the current rotary angle and the maximum allowable angle.
    bb_get(rotary_angle, Rangle),
    bb_get(rotary_max, MaxAngle),
    bb_get(agent_list, AgentList),
    jaw_choose(AgentList, Agent, Rating),
    (   Rangle < MaxAngle
    ->  %   Continue with the current agent.
        agent_body(Agent),
        %   Determine whether the resultant grasp is good.
        bb_get(edge_contacts, EdgeList),
        bb_get(face_contacts, FaceList),
        length(EdgeList, NumEs),
        length(FaceList, NumFs),
        param(jaw_goal, [MinEs, MinFs]),
        (   NumEs >= MinEs,
            NumFs >= MinFs
        ->  End = true,                     % have succeeded
            bb_put(goal, grasp)
        ;   End = fail,                     % not good enough, keep going
            param(jaw_rstep, Rstep),
            NewRangle is Rangle + Rstep,    % rotate the disc by Rstep
            bb_put(rotary_angle, NewRangle)
        ),
        record(Cycle, run, Agent, Rangle, EdgeList, FaceList, Rating)
    ;   %   Delete the highest rated agent from the agent list.
        selectchk(Agent, AgentList, NewAgentList),
        bb_put(agent_list, NewAgentList),
        bb_put(rotary_angle, 0.0),
        (   NewAgentList == []
        ->  End = true                      % must end
        ;   End = fail                      % continue
        ),
        record(Cycle, drop, Agent, Rangle, [], [], Rating)
    ).

%!  jaw_choose(+AgentList, -Agent, -Rating) is semidet.
%
%   Agent is the highest rated agent of AgentList, the first in list order
%   on a tie; Rating is `[[Agent, Rate], ...]`, every agent's own rating.
%   Fails for an empty list.

jaw_choose(AgentList, Agent, Rating) :-
    rate_agents(AgentList, Rating),
    bb_put(rating, Rating),
    choose_agent(Rating, Agent).

%   record(+Cycle, +Action, +Agent, +Rangle, +Edge, +Face, +Rating): one trace
%   entry.  Action is `run` (Agent acted at Rangle) or `drop` (Agent was
%   taken off the list, its disc at Rangle).

record(Cycle, Action, Agent, Rangle, Edge, Face, Rating) :-
    assertz(jaw_trace_entry(jaw_trace(Cycle, Action, Agent, Rangle, Edge, Face, Rating))).

%!  jaw_trace_entries(-Entries) is det.
%
%   Entries is the trace of the run so far, one
%   `jaw_trace(Cycle, Action, Agent, RotaryAngle, EdgeContacts,
%   FaceContacts, Rating)` per iteration, in order.

jaw_trace_entries(Entries) :-
    findall(Entry, jaw_trace_entry(Entry), Entries).

%!  jaw_trace_reset is det.
%
%   Forget the trace: the start of a new run.

jaw_trace_reset :-
    retractall(jaw_trace_entry(_)).
