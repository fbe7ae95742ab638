/*  Stansfield's Figure 9 (seed 001, lines 156-186): the final visual
    perception of a hollow cylindrical tube, rim facing up, with a
    two-extended part on its left (the relation is given in the text, 265).

    Its grasp set (Figure 14, lines 275-300):

        .venv/bin/eos stansfield examples/stansfield_fig9.pl

    or, in `eos prolog`:

        ?- consult('examples/stansfield_fig9.pl'),
           fig9(AP), stansfield:grasp_set(AP, Grasps).

    The term follows the paper's frames: the object frame (enclosing volume,
    dimension, components), the component frames, the features of each view
    (contour, surface and part frames) and the relations.  Enclosing volumes
    are [front/back, left/right, up/down].
*/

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
