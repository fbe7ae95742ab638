/*  baseline.pl: the thesis's baseline episode, driven from Prolog.

    Run it with the EOS and its numeric core loaded (plain swipl cannot: the
    core is Python, see README "Prolog scripts"):

        .venv/bin/eos prolog examples/baseline.pl

    What it shows: eos:episode/2 called from a Prolog script with the setup
    of Section 5.1 (a sphere of radius 30, finger 3 touching it at position
    1, weights 0.30/0.70, seed 0), then the information board read back with
    bb_get/2: the cycles of each stage and each finger's final contact.
    Python only hosts the engine; the whole run is this goal.

    What it prints (the numbers are this rebuild's, the thesis's are 471 +
    208 = 679):

        outcome: tip_grasp
        cycles: info 450, grasp 229, total 679 (thesis: 471, 208, 679)
        finger 1: fingertip contact at [X, Y, Z]
        finger 2: ...
        finger 3: ...

    Its own check: the run must end in a tip grasp, the stages must add up
    to the total, and every finger must hold the sphere with its fingertip
    (link 3, tip status 1); otherwise it prints why and exits 1.
*/

:- use_module(library(apply)).
:- use_module(library(lists)).

%   The initial condition of Section 5.1 as eos_bridge.episode.scene builds it: the
%   wrist at the origin, fingers 1 and 2 straight (0, 360, 360), finger 3
%   straight (0, 0, 0), the sphere placed to touch finger 3's tip.

baseline_setup([ env-[[sphere, [150.0, 0.0, -40.0, 30.0]]],
                 wrist-[0.0, 0.0, 0.0],
                 angles-[[0, 360, 360], [0, 360, 360], [0, 0, 0]],
                 finger-3,
                 contact-[120.0, 0.0, -40.0],
                 weights-[0.30, 0.70],
                 seed-0,
                 max_cycles-2000
               ]).

main :-
    baseline_setup(Setup),
    eos:episode(Setup, Outcome),
    bb_get(info_cycles, Info),
    bb_get(cycle, Total),
    Grasp is Total - Info,
    format("outcome: ~w~n", [Outcome]),
    format("cycles: info ~d, grasp ~d, total ~d (thesis: 471, 208, 679)~n",
           [Info, Grasp, Total]),
    maplist(print_contact, [1, 2, 3]),
    check(Outcome == tip_grasp, "the run did not end in a tip grasp"),
    check(( controller:trace_entries(Entries),
            length(Entries, Total)
          ),
          "the trace does not have one entry per cycle"),
    forall(member(N, [1, 2, 3]),
           check(tip_contact(N, _), "a finger does not hold the sphere with its tip")).

print_contact(N) :-
    (   tip_contact(N, Point)
    ->  format("finger ~d: fingertip contact at ~w~n", [N, Point])
    ;   format("finger ~d: no fingertip contact~n", [N])
    ).

%   tip_contact(+N, -Point): finger N touches with link 3 and its tip status
%   is 1 (fN_contact is [Status, Link1, Link2, Link3], Listing 19).

tip_contact(N, [X, Y, Z]) :-
    atom_concat(f, N, F),
    atom_concat(F, '_contact', Label),
    bb_get(Label, [_Status, _L1, _L2, L3]),
    member([_Shape, [X0, Y0, Z0]], L3),
    !,
    atom_concat(tip, N, TipLabel),
    bb_get(TipLabel, 1),
    X is round(X0 * 10) / 10,
    Y is round(Y0 * 10) / 10,
    Z is round(Z0 * 10) / 10.

check(Goal, Message) :-
    (   call(Goal)
    ->  true
    ;   format(user_error, "baseline.pl: ~s~n", [Message]),
        halt(1)
    ).
