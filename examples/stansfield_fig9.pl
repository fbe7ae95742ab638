/*  stansfield_fig9.pl: Stansfield's Figure 9 typed in, and her grasp set for it.

    Seed 001 (S. Stansfield, Robotic Grasping of Unknown Objects), lines
    156-186: the final visual perception of a hollow cylindrical tube, rim
    facing up, with a two-extended part on its left (the relation is given
    in the text, 265).  Run it with the EOS loaded:

        .venv/bin/eos prolog examples/stansfield_fig9.pl

    or hand the file to `eos stansfield`, which reads its aspect_polyhedron/4
    term with read_term/3:

        .venv/bin/eos stansfield examples/stansfield_fig9.pl

    What it shows: the aspect polyhedron as a Prolog term following the
    paper's frames (the object frame: enclosing volume, dimension,
    components; the component frames; the features of each view: contour,
    surface and part frames; the relations), enclosing volumes read as
    [front/back, left/right, up/down], and stansfield:grasp_set/2 on it.

    What it prints: the five grasps of Figure 14 (lines 275-300), one line
    each, e.g.

        grasp(grip,body,top,center_of(contour),from(contour,front)-from(contour,back))
        ...
        5 grasps, as Figure 14 prints them

    Its own check: the set must be Figure 14's (stansfield_cases:printed_case/3
    holds the printed one); otherwise it says so and exits 1.
*/

:- use_module(library(lists)).

aspect_polyhedron(
    object([81, 122, 98], 3, [body, part]),
    [ component(body, 255, [81, 80, 81]),
      component(part, 128, [37, 43, 98]) ],
    [ view(top,   [contour(body, rim, undetermined), part(part, one_extended)]),
      view(front, [surface(body, curved), part(part, two_extended)]),
      view(back,  [surface(body, curved), part(part, two_extended)]),
      view(right, [surface(body, curved)]) ],
    [ left_of(part, body) ]).

fig9(aspect_polyhedron(O, C, V, R)) :-
    aspect_polyhedron(O, C, V, R).

main :-
    fig9(AP),
    stansfield:grasp_set(AP, Grasps),
    forall(member(G, Grasps),
           print_grasp(G)),
    length(Grasps, N),
    stansfield_cases:printed_case(fig9, _, Printed0),
    msort(Printed0, Printed),
    (   Grasps == Printed
    ->  format("~d grasps, as Figure 14 prints them~n", [N])
    ;   format(user_error, "stansfield_fig9.pl: the grasp set is not Figure 14's~n", []),
        halt(1)
    ).

print_grasp(G) :-
    format("~q~n", [G]).
