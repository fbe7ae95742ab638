:- module(palm_agent, []).

/** <module> palm: a new agent from outside the package

The palm agent presses the hand forward, toward the object, when exactly
two of the three fingertips touch it in the grasp stage: the palm closes
on the object so that the third finger, still reaching, has less far to
go.  It is a physical agent in the sense of Table 2 (it moves the wrist,
as the wrist agent does, through `wrist_target`, which the wrist
simulation module of Listing 20 follows at the end of the cycle).

The agent is the three clauses of Listing 1 in the module `palm`, and the
declaration of its two sub-ratings (Equation 2; Table 7 gives the
thesis's agents theirs):

  - default 0.50 and initial opportunistic 1.00: the first time two tips
    touch it out-rates every agent but `end` (0.3 * 0.50 + 0.7 * 1.00 =
    0.85 at the baseline's weights);
  - each press halves its opportunistic sub-rating (as the wrist lowers
    its own after a move), so it presses a few times and then gives way.

Its step is the wrist's grasp-stage step (`grasp_wrist_step` of
params.pl): the palm has no constant of its own to calibrate.

Nothing under prolog/ or eos_bridge/ knows of it: `eos run --agents-dir
examples/new_agent`, `run_episode(agents_dir=...)` or the setup key
`extra_agents-[palm]` of eos:episode/2 puts it at the end of the IB's
`agents` list for one run (run.pl).
*/

:- use_module(eos(ib)).
:- use_module(eos(params)).
:- use_module(eos(agents)).

agents:extra_agent(palm, 0.50, 1.00).

palm:pre :-
    bb_get(stage, grasp),
    \+ bb_get(wrist_contact, [true, _]),
    palm_agent:tips_touching(2).

palm:rating(Rating) :-
    agent_rating(palm, Rating).

palm:body :-
    param(grasp_wrist_step, Step),
    bb_get(wrist_target, [Wx, Wy, Wz]),
    Wx1 is Wx + Step,
    bb_put(wrist_target, [Wx1, Wy, Wz]),
    bb_get(palm:opportunistic, O0),
    O is O0 * 0.5,
    bb_put(palm:opportunistic, O).

%   tips_touching(?N): N fingertips touch the object (tipK = 1).

tips_touching(N) :-
    aggregate_all(count,
                  ( member(Label, [tip1, tip2, tip3]),
                    bb_get(Label, 1)
                  ),
                  N).
