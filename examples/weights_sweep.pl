/*  weights_sweep.pl: a small Table 12 sweep written in Prolog.

        .venv/bin/eos prolog examples/weights_sweep.pl [-- WD ...]

    What it shows: an experiment as a Prolog script: forall/2 over the
    default weight Wd (the opportunistic weight is Wo = 1 - Wd, Equation
    23), one baseline episode per pair, each from a reset IB (eos:eos_reset/0,
    which eos:episode/2 also calls first), the results read off the IB and
    printed as a table beside the thesis's words on Table 12 (unstable for
    Wo =< Wd, fewest cycles at Wo = 0.80).  The weights come from the
    command line if given (current_prolog_flag(argv, ...)), else 0.20, 0.30,
    0.45.

    What it prints, one row per run and then the reset check:

          Wd    Wo  outcome      info  grasp  total
        0.20  0.80  tip_grasp     ...    ...    ...
        ...
        reset: the Wd 0.30 run again gives the same cycles

    Its own check: every row's stages add up to its total, and the first
    pair's run, repeated after the others, gives the same cycles (so each run
    really starts afresh); otherwise it exits 1.
*/

:- use_module(library(apply)).
:- use_module(library(lists)).

:- dynamic swept/1.

sweep_weights(Wds) :-
    current_prolog_flag(argv, Argv),
    (   Argv = [_|_]
    ->  maplist(atom_number, Argv, Wds)
    ;   Wds = [0.20, 0.30, 0.45]
    ).

setup(Wd, [ env-[[sphere, [150.0, 0.0, -40.0, 30.0]]],
            wrist-[0.0, 0.0, 0.0],
            angles-[[0, 360, 360], [0, 360, 360], [0, 0, 0]],
            finger-3,
            contact-[120.0, 0.0, -40.0],
            weights-[Wd, Wo],
            seed-0,
            max_cycles-2000
          ]) :-
    Wo is 1 - Wd.

%   sweep_run(+Wd, -Row): one episode from a reset IB; Row = row(Wd, Wo, Outcome,
%   Info, Grasp, Total).  A run that never reaches the grasp stage has no
%   info_cycles: all its cycles are info.

sweep_run(Wd, row(Wd, Wo, Outcome, Info, Grasp, Total)) :-
    eos:eos_reset,
    setup(Wd, Setup),
    memberchk(weights-[_, Wo], Setup),
    eos:episode(Setup, Outcome),
    bb_get(cycle, Total),
    (   bb_get(info_cycles, Info)
    ->  true
    ;   Info = Total
    ),
    Grasp is Total - Info.

main :-
    sweep_weights(Wds),
    format("~t~w~6|~t~w~12|  ~w~t~25|~t~w~31|~t~w~38|~t~w~45|~n",
           ['Wd', 'Wo', outcome, info, grasp, total]),
    forall(member(Wd, Wds),
           ( sweep_run(Wd, Row),
             print_row(Row),
             check(Row),
             assertz(swept(Row))
           )),
    Wds = [First|_],
    once(swept(row(First, _, _, Info1, Grasp1, _))),
    sweep_run(First, row(_, _, _, Info2, Grasp2, _)),
    (   Info1 == Info2,
        Grasp1 == Grasp2
    ->  format("reset: the Wd ~2f run again gives the same cycles~n", [First])
    ;   format(user_error, "weights_sweep.pl: a repeated run differs~n", []),
        halt(1)
    ),
    format("thesis (Table 12): unstable for Wo =< Wd; fewest cycles at Wo = 0.80~n").

print_row(row(Wd, Wo, Outcome, Info, Grasp, Total)) :-
    format("~t~2f~6|~t~2f~12|  ~w~t~25|~t~d~31|~t~d~38|~t~d~45|~n",
           [Wd, Wo, Outcome, Info, Grasp, Total]).

check(row(Wd, _, Outcome, Info, Grasp, Total)) :-
    (   Info + Grasp =:= Total,
        memberchk(Outcome, [tip_grasp, ended, cycle_limit])
    ->  true
    ;   format(user_error, "weights_sweep.pl: the run at Wd ~w does not add up~n", [Wd]),
        halt(1)
    ).
