:- module(stansfield_cases,
          [ printed_case/3,             % ?Name, ?AspectPolyhedron, ?PrintedGrasps
            ellipsoid/1,                % -AspectPolyhedron
            gear_lying_flat/1,          % -AspectPolyhedron
            mirror/2,                   % +Term, -Mirrored
            rotate/3,                   % +QuarterTurns, +Term, -Rotated
            drop_side_relations/2       % +AspectPolyhedron, -AspectPolyhedron
          ]).

/** <module> Stansfield's six printed cases and the two described ones

Each perception dump of seed 001 typed in as an aspect polyhedron
(prolog/stansfield/stansfield.pl), beside the grasp set the paper prints for
it.  Line numbers are those of `seeds/001_1819f15ad9b3a3d0.txt`.  Where the
dump leaves something out, the comment says what was read and why
(docs/fidelity.md, "Stansfield's rules", has the same readings):

  * no dump prints a relation (144 says they are extracted); Figure 9's
    part is left of the body by the text (265), Figure 32's by its grasps
    (Figure 33's wrap of the part from the left, Figure 34's caption);
  * Figure 32's second surface frame carries an extra "object: obj" line,
    dropped.

mirror/2 and rotate/3 map an aspect polyhedron or a grasp set to the same
object reflected left to right or turned about the vertical: the symmetry
properties the inferred rules must keep.
*/

:- use_module(library(apply), [exclude/3, maplist/3]).
:- use_module(library(lists), [member/2]).
:- autoload(library(error), [domain_error/2, must_be/2, type_error/2]).
:- autoload(library(yall), [(>>)/3]).

%!  printed_case(?Name, ?AspectPolyhedron, ?PrintedGrasps) is nondet.
%
%   The six dumps with a printed grasp set, Name `fig9` ... `fig35`.

%   Figure 9 (156-186) and its grasp set, Figure 14 (275-300): a hollow
%   cylindrical tube, rim facing up, with a two-extended part on its left.
printed_case(fig9,
    aspect_polyhedron(
        object([81, 122, 98], 3, [body, part]),
        [ component(body, 255, [81, 80, 81]),
          component(part, 128, [37, 43, 98]) ],
        [ view(top,   [contour(body, rim, undetermined), part(part, one_extended)]),
          view(front, [surface(body, curved), part(part, two_extended)]),
          view(back,  [surface(body, curved), part(part, two_extended)]),
          view(right, [surface(body, curved)]) ],
        [ left_of(part, body) ]),                       % 265
    [ grasp(wrap, body, right, center_of(curved_surface),
            from(curved_surface, front)-from(curved_surface, back)),
      grasp(pinch, body, top, point_on(rim_contour),
            point_inside(rim_contour)-point_outside(rim_contour)),
      grasp(grip, body, top, center_of(contour),
            from(contour, left)-from(contour, right)),
      grasp(grip, body, top, center_of(contour),
            from(contour, front)-from(contour, back)),
      grasp(wrap, part, left, center_of(part),
            from(part, front)-from(part, back)) ]).
%   Figure 16 (309-324), Figure 17 (330-346): a polyhedron with an irregular
%   cut-out, one aspect.
printed_case(fig16,
    aspect_polyhedron(
        object([139, 232, 79], 3, [body]),
        [ component(body, 255, [139, 232, 79]) ],
        [ view(top, [contour(body, rim, undetermined)]) ],
        []),
    [ grasp(pinch, body, top, point_on(rim_contour),
            point_inside(rim_contour)-point_outside(rim_contour)),
      grasp(grip, body, top, center_of(contour),
            from(contour, front)-from(contour, back)) ]).
%   Figure 23 (395-424), Figure 24 (426-438): a freeform, four aspects.
printed_case(fig23,
    aspect_polyhedron(
        object([106, 95, 150], 3, [body]),
        [ component(body, 255, [106, 95, 150]) ],
        [ view(top,   [surface(body, curved)]),
          view(front, [surface(body, curved)]),
          view(back,  [surface(body, curved)]),
          view(left,  [surface(body, planar)]) ],
        []),
    [ grasp(wrap, body, top, center_of(curved_surface),
            from(curved_surface, front)-from(curved_surface, back)),
      grasp(grip, body, left, center_of(contour),
            from(contour, front)-from(contour, back)) ]).
%   Figure 28 (471-490), Figure 29 (492-508): a solid cylinder with a
%   one-extended part; front and back never sensed (457).  The object's 247
%   across is not the body's 98 plus the part's 77.
printed_case(fig28,
    aspect_polyhedron(
        object([125, 247, 45], 3, [body, part]),
        [ component(body, 128, [125, 98, 11]),
          component(part, 255, [33, 77, 4]) ],
        [ view(top,  [surface(body, planar), part(part, one_extended)]),
          view(left, [surface(body, curved)]) ],
        []),
    [ grasp(grip, body, top, center_of(contour),
            from(contour, left)-from(contour, right)),
      grasp(grip, body, top, center_of(contour),
            from(contour, front)-from(contour, back)),
      grasp(wrap, part, top, center_of(part),
            from(part, front)-from(part, back)) ]).
%   Figure 32 (526-551), Figure 33 (553-603): a solid polyhedron with a
%   two-extended part, left of the body (Figure 33, Figure 34's caption).
%   The object's 230 across is not the body's 99 plus the part's 97.
printed_case(fig32,
    aspect_polyhedron(
        object([87, 230, 154], 3, [body, part]),
        [ component(body, 255, [87, 99, 136]),
          component(part, 128, [32, 97, 144]) ],
        [ view(top,   [surface(body, planar), part(part, one_extended)]),
          view(back,  [surface(body, planar), part(part, two_extended)]),
          view(right, [surface(body, planar)]) ],
        [ left_of(part, body) ]),
    [ grasp(grip, body, back, center_of(contour),
            from(contour, left)-from(contour, right)),
      grasp(grip, body, right, center_of(contour),
            from(contour, front)-from(contour, back)),
      grasp(grip, body, top, center_of(contour),
            from(contour, front)-from(contour, back)),
      grasp(grip, body, top, center_of(contour),
            from(contour, left)-from(contour, right)),
      grasp(wrap, part, left, center_of(part),
            from(part, front)-from(part, back)),
      grasp(wrap, part, top, center_of(part),
            from(part, front)-from(part, back)) ]).
%   Figure 35 (612-626), Figure 36 (628-648): a gear standing on edge,
%   dimension 2.
printed_case(fig35,
    aspect_polyhedron(
        object([27, 83, 32], 2, [body]),
        [ component(body, 255, [27, 83, 32]) ],
        [ view(front, [surface(body, planar)]) ],
        []),
    [ grasp(grip, body, front, center_of(contour),
            from(contour, left)-from(contour, right)),
      grasp(pinch, body, top, body, from(body, front)-from(body, back)),
      grasp(pinch, body, left, body, from(body, front)-from(body, back)),
      grasp(pinch, body, right, body, from(body, front)-from(body, back)) ]).

%!  ellipsoid(-AspectPolyhedron) is det.
%
%   Experiment III (379-381): an ellipsoid, "only curved surfaces", whose
%   dump is lost; read as all five aspects curved, of a size that fits.

ellipsoid(aspect_polyhedron(
              object([90, 70, 120], 3, [body]),
              [ component(body, 255, [90, 70, 120]) ],
              [ view(top,   [surface(body, curved)]),
                view(front, [surface(body, curved)]),
                view(back,  [surface(body, curved)]),
                view(left,  [surface(body, curved)]),
                view(right, [surface(body, curved)]) ],
              [])).

%!  gear_lying_flat(-AspectPolyhedron) is det.
%
%   Experiment VI (467): Figure 35's gear "sensed laying flat" (its dump is
%   lost): the planar face seen from the top, thin up/down.

gear_lying_flat(aspect_polyhedron(
                    object([32, 83, 27], 2, [body]),
                    [ component(body, 255, [32, 83, 27]) ],
                    [ view(top, [surface(body, planar)]) ],
                    [])).

% --- Symmetries -------------------------------------------------------------

%!  mirror(+Term, -Mirrored) is det.
%
%   Term (an aspect polyhedron, a grasp or a list of them) reflected left to
%   right: left and right swap, and so do left_of and right_of; extents stay.

mirror(Term, Mirrored) :-
    map_views(mirror_view, Term, Mirrored).

mirror_view(left, right).
mirror_view(right, left).
mirror_view(left_of, right_of).
mirror_view(right_of, left_of).

%!  rotate(+QuarterTurns, +Term, -Rotated) is det.
%
%   Term turned QuarterTurns x 90 degrees about the vertical: front -> right
%   -> back -> left -> front per turn.  Enclosing volumes swap front/back and
%   left/right on odd turns.  Half a turn swaps left_of and right_of; a
%   quarter turn has no name for them (Stansfield's relations are above,
%   below, left-of, right-of), so drop_side_relations/2 first.

rotate(Turns, Term, Rotated) :-
    must_be(integer, Turns),
    T is Turns mod 4,
    (   T mod 2 =:= 1,
        Term = aspect_polyhedron(_, _, _, Relations),
        member(R, Relations),
        ( R = left_of(_, _) ; R = right_of(_, _) )
    ->  domain_error(no_left_right_relations, R)
    ;   true
    ),
    rotate_(T, Term, Rotated0),
    (   T =:= 2
    ->  map_views(swap_sides, Rotated0, Rotated)
    ;   Rotated = Rotated0
    ).

swap_sides(left_of, right_of).
swap_sides(right_of, left_of).

rotate_(0, Term, Term) :- !.
rotate_(T, Term, Rotated) :-
    map_views(quarter_view, Term, Term1),
    T1 is T - 1,
    rotate_(T1, Term1, Rotated).

quarter_view(front, right).
quarter_view(right, back).
quarter_view(back, left).
quarter_view(left, front).

%   Rewrite the view atoms of Term by Map, and normalise each opposition
%   pair to front-back, left-right or top-bottom order.

map_views(Map, Term, Mapped) :-
    (   Term = aspect_polyhedron(object(V, D, N), Components, Views, Relations)
    ->  maplist(map_component(Map), Components, Components1),
        maplist(map_view(Map), Views, Views1),
        maplist(map_relation(Map), Relations, Relations1),
        map_volume(Map, V, V1),
        Mapped = aspect_polyhedron(object(V1, D, N), Components1, Views1, Relations1)
    ;   is_list(Term)
    ->  maplist(map_views(Map), Term, Mapped0),
        msort(Mapped0, Mapped)
    ;   Term = grasp(P, C, A, T, O1-O2)
    ->  map_atom(Map, A, A1),
        map_from(Map, O1, P1),
        map_from(Map, O2, P2),
        order_pair(P1-P2, Pair),
        Mapped = grasp(P, C, A1, T, Pair)
    ;   type_error(aspect_polyhedron_or_grasp, Term)
    ).

map_component(Map, component(N, L, V), component(N, L, V1)) :-
    map_volume(Map, V, V1).

%   A quarter turn swaps the front/back and left/right extents; a mirror
%   keeps them.

map_volume(Map, [FB, LR, UD], V1) :-
    (   call(Map, front, right)
    ->  V1 = [LR, FB, UD]
    ;   V1 = [FB, LR, UD]
    ).

map_view(Map, view(V, F), view(V1, F)) :-
    map_atom(Map, V, V1).

map_relation(Map, Relation, Relation1) :-
    Relation =.. [R, A, B],
    map_atom(Map, R, R1),
    Relation1 =.. [R1, A, B].

map_atom(Map, A, A1) :-
    (   call(Map, A, A0)
    ->  A1 = A0
    ;   A1 = A
    ).

map_from(Map, from(F, V), from(F, V1)) :-
    !,
    map_atom(Map, V, V1).
map_from(_, X, X).

order_pair(from(F, V1)-from(F, V2), Pair) :-
    (   memberchk(V1-V2, [back-front, right-left, bottom-top])
    ->  Pair = from(F, V2)-from(F, V1)
    ;   Pair = from(F, V1)-from(F, V2)
    ),
    !.
order_pair(Pair, Pair).

%!  drop_side_relations(+AspectPolyhedron, -Dropped) is det.
%
%   The same polyhedron without its left_of and right_of relations.

drop_side_relations(aspect_polyhedron(O, C, V, Relations),
                    aspect_polyhedron(O, C, V, Kept)) :-
    exclude([R]>>(R = left_of(_, _) ; R = right_of(_, _)), Relations, Kept).
