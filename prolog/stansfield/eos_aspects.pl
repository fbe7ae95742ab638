:- module(stansfield_eos,
          [ aspects_from_eos/3,         % +EstShapes, +Contacts, -AspectPolyhedron
            aspects_from_eos/4,         % +EstShapes, +Contacts, +Options, -AspectPolyhedron
            eos_perception/2,           % -EstShapes, -Contacts
            eos_hand_span/1,            % -Span
            eos_stansfield_json/1,      % -Json
            eos_stansfield/1            % -Dict
          ]).

/** <module> Stansfield's aspect polyhedron from what the EOS perceived

Stansfield's representation "is easily extended to contain information from
other perceptual systems such as touch" (seed 001, 101).  This module builds
her aspect polyhedron (prolog/stansfield/stansfield.pl) from what the EOS
knows at the end of its info stage, so that her rules can be asked about
the object the EOS grasped:

  * the estimated shape of highest confidence (`best_shape/1`'s choice) is
    the body; every other estimated sphere or cylinder is a part (`part`,
    `part2`, ...); relations come from the secondary feature's location
    class of Table 5 (orientation_agent:secondary_location/3): above, below,
    left (left_of) and right (right_of); in front, behind and other have no
    name among Stansfield's relations (144) and give none;
  * views are in the hand's frame: front is -x (the side facing the wrist),
    back +x, left +y, right -y, top +z; bottom (-z) only with the setting
    support(none) (Stansfield never has one: her objects stand on a table,
    109, 467);
  * a component's view counts as sensed only where some contact on it has
    its outward normal within `stansfield_sense_angle` (45 degrees) of the
    view: her system does not place fingers on unsensed parts (188, 457).
    The setting views(all) (`stansfield_views`) treats every view as sensed;
  * a sphere is a curved surface in every view; a cylinder is curved across
    its axis and shows a planar cap in the views along it; a part is
    one-extended in a view when its longer extent there is at least
    `stansfield_part_elongation` times its shorter, else two-extended; a
    part that lies wholly on the far side of the body from a view (its
    Table 5 class is the opposite of the view) is hidden in it;
  * enclosing volumes are [front/back, left/right, up/down] = the x, y and z
    extents: a sphere's is 2R each way; a cylinder's is 2R across and, along
    its axis, the spread of its contacts (the EOS never measures a length;
    the same box as Table 5's).  The dimension is 3: the EOS's shapes are
    solids.

The module runs after the episode and reads only perceived state (the
actual-state rule of Section 2.3.1): `est_shape`, `foreign_pts` and the
finger contacts of the trace's last info-stage cycle.  The objects had been
moved by orientation before that cycle, so every point is in the frame of
the final `est_shape`.
*/

:- use_module(library(apply), [exclude/3, foldl/4, include/3, maplist/3,
                               maplist/4]).
:- use_module(library(lists), [append/3, last/2, max_list/2, max_member/3,
                               member/2, min_list/2, nth1/3, nth1/4]).
:- use_module(library(option), [option/3]).
:- use_module(library(http/json), [json_write_dict/3]).
:- autoload(library(error), [domain_error/2, must_be/2]).
:- autoload(library(yall), [(>>)/4, (>>)/5]).
:- use_module(eos(ib), [bb_get/2]).
:- use_module(eos(params), [param/2]).
:- use_module(eos(controller), [trace_entries/1]).
:- use_module(eos(agents/orientation), [secondary_location/3]).
:- use_module(stansfield, [aspect_polyhedron/1, grasp_dict/2, grasp_set/3]).

%!  aspects_from_eos(+EstShapes, +Contacts, -AspectPolyhedron) is det.
%
%   As aspects_from_eos/4 with the settings of params.pl.

aspects_from_eos(EstShapes, Contacts, AspectPolyhedron) :-
    aspects_from_eos(EstShapes, Contacts, [], AspectPolyhedron).

%!  aspects_from_eos(+EstShapes, +Contacts, +Options, -AspectPolyhedron) is det.
%
%   EstShapes is an `est_shape` list, `[Class, Params, Confidence, Points]`
%   each (Section 2.3.2); Contacts a list of contact points `[X, Y, Z]`,
%   each attributed to the component nearest to its surface.  Options:
%   `views(sensed|all)` (default `stansfield_views`), `support(table|none)`
%   (default `stansfield_support`).
%
%   @error domain_error(est_shape_with_sphere_or_cylinder, EstShapes) if no
%          estimated shape is a sphere or a cylinder.

aspects_from_eos(EstShapes, Contacts, Options, AspectPolyhedron) :-
    must_be(list, EstShapes),
    must_be(list, Contacts),
    must_be(list, Options),
    param(stansfield_views, Views0),
    param(stansfield_support, Support0),
    option(views(Sensing), Options, Views0),
    option(support(Support), Options, Support0),
    must_be(oneof([sensed, all]), Sensing),
    must_be(oneof([table, none]), Support),
    include(solid, EstShapes, Solids),
    (   Solids = [_|_]
    ->  true
    ;   domain_error(est_shape_with_sphere_or_cylinder, EstShapes)
    ),
    best_of(Solids, Body),
    exclude(==(Body), Solids, Parts),
    part_names(Parts, 1, PartNames),
    Named = [body-Body | PartNames],
    attribute(Contacts, Named, Touched),
    maplist(component_frame, Named, Touched, Components),
    Body = [_, [Xo, Yo, Zo|_], _, _],
    relations(PartNames, [Xo, Yo, Zo], Relations, Classes),
    view_names(Support, ViewNames),
    findall(view(V, Features),
            ( member(V, ViewNames),
              view_features(V, Named, Touched, Classes, Components, Sensing, Features),
              Features \== []
            ),
            AspectViews),
    object_frame(Components, Object),
    AspectPolyhedron = aspect_polyhedron(Object, Components, AspectViews, Relations),
    aspect_polyhedron(AspectPolyhedron).

solid([sphere|_]).
solid([cylinder|_]).

%   The first shape of highest confidence, as hand:best_shape/1: max_member/3
%   keeps the best so far unless a later confidence is strictly higher.

best_of(Shapes, Best) :-
    max_member(confidence_at_most, Best, Shapes).

confidence_at_most([_, _, C, _], [_, _, C0, _]) :-
    C =< C0.

part_names([], _, []).
part_names([Shape|Shapes], N, [Name-Shape|Named]) :-
    (   N =:= 1
    ->  Name = part
    ;   atom_concat(part, N, Name)
    ),
    N1 is N + 1,
    part_names(Shapes, N1, Named).

%   Touched: for each component, its own points and the contacts nearest to
%   its surface.

attribute(Contacts, Named, Touched) :-
    foldl(attribute_one(Named), Contacts, [], Pairs),
    maplist(touched_points(Pairs), Named, Touched).

attribute_one(Named, Point, Pairs, [Name-Point|Pairs]) :-
    must_be(list(number), Point),
    findall(D-N,
            ( member(N-Shape, Named),
              surface_distance(Shape, Point, D)
            ),
            Ds),
    keysort(Ds, [_-Name|_]).

touched_points(Pairs, Name-[_, _, _, Own], Points) :-
    findall(P, member(Name-P, Pairs), Extra),
    append(Own, Extra, Points).

surface_distance(Shape, Point, D) :-
    radial(Shape, Point, V),
    Shape = [_, [_, _, _, R|_], _, _],
    norm(V, L),
    D is abs(L - R).

%   The vector from a shape's centre (a sphere) or axis (a cylinder) to a
%   point; normalised, the outward normal there.

radial([sphere, [Xc, Yc, Zc, _], _, _], [X, Y, Z], [Dx, Dy, Dz]) :-
    Dx is X - Xc,
    Dy is Y - Yc,
    Dz is Z - Zc.
radial([cylinder, [Xc, Yc, Zc, _, Axis], _, _], [X, Y, Z], V) :-
    Dx is X - Xc,
    Dy is Y - Yc,
    Dz is Z - Zc,
    axis_zero(Axis, [Dx, Dy, Dz], V).

axis_zero(x, [_, Y, Z], [0, Y, Z]).
axis_zero(y, [X, _, Z], [X, 0, Z]).
axis_zero(z, [X, Y, _], [X, Y, 0]).

norm([X, Y, Z], L) :-
    L is sqrt(X*X + Y*Y + Z*Z).

% --- Frames -------------------------------------------------------------------

component_frame(Name-Shape, Points, component(Name, Label, Volume)) :-
    Shape = [Class, _, _, _],
    format(atom(Label), "~w", [Class]),
    shape_box(Shape, Points, Min, Max),
    maplist([A, B, E]>>(E is B - A), Min, Max, Volume).

%   A sphere: the cube of side 2R; a cylinder: 2R across, and along its axis
%   the spread of its points (Table 5's box, orientation.pl).

shape_box([sphere, [X, Y, Z, R], _, _], _, Min, Max) :-
    box_about([X, Y, Z], R, Min, Max).
shape_box([cylinder, [X, Y, Z, R, Axis], _, _], Points, Min, Max) :-
    axis_index(Axis, I),
    box_about([X, Y, Z], R, Min0, Max0),
    (   Points = [_|_]
    ->  maplist(nth1(I), Points, Along),
        min_list(Along, Lo),
        max_list(Along, Hi)
    ;   nth1(I, [X, Y, Z], Lo),
        Hi = Lo
    ),
    set_nth1(I, Min0, Lo, Min),
    set_nth1(I, Max0, Hi, Max).

box_about(Centre, R, Min, Max) :-
    maplist([C, A]>>(A is C - R), Centre, Min),
    maplist([C, B]>>(B is C + R), Centre, Max).

axis_index(x, 1).
axis_index(y, 2).
axis_index(z, 3).

set_nth1(I, List, Value, New) :-
    nth1(I, List, _, Rest),
    nth1(I, New, Value, Rest).

object_frame(Components, object(Volume, 3, Names)) :-
    findall(N, member(component(N, _, _), Components), Names),
    findall(V, member(component(_, _, V), Components), Volumes),
    maplist(nth1(1), Volumes, FBs),
    maplist(nth1(2), Volumes, LRs),
    maplist(nth1(3), Volumes, UDs),
    max_list(FBs, FB),
    max_list(LRs, LR),
    max_list(UDs, UD),
    Volume = [FB, LR, UD].

%   Relations and each part's Table 5 class.

relations(PartNames, Centre, Relations, Classes) :-
    findall(Name-Class,
            ( member(Name-Shape, PartNames),
              secondary_location(Centre, Shape, Class)
            ),
            Classes),
    findall(R,
            ( member(Name-Class, Classes),
              class_relation(Class, Name, R)
            ),
            Relations).

class_relation(above, P, above(P, body)).
class_relation(below, P, below(P, body)).
class_relation(left, P, left_of(P, body)).
class_relation(right, P, right_of(P, body)).

view_names(table, [top, front, back, left, right]).
view_names(none, [top, front, back, left, right, bottom]).

view_direction(front, [-1, 0, 0]).
view_direction(back, [1, 0, 0]).
view_direction(left, [0, 1, 0]).
view_direction(right, [0, -1, 0]).
view_direction(top, [0, 0, 1]).
view_direction(bottom, [0, 0, -1]).

%   The part of class Class is hidden from the view opposite to it.

hidden(left, right).
hidden(right, left).
hidden(above, bottom).
hidden(below, top).
hidden(in_front, back).
hidden(behind, front).

view_features(View, Named, Touched, Classes, Components, Sensing, Features) :-
    findall(Feature,
            ( nth1(I, Named, Name-Shape),
              nth1(I, Touched, Points),
              visible(Name, Classes, View),
              sensed(Sensing, Shape, Points, View),
              feature(Name, Shape, View, Components, Feature)
            ),
            Features).

visible(body, _, _) :- !.
visible(Name, Classes, View) :-
    \+ ( memberchk(Name-Class, Classes),
         hidden(Class, View)
       ).

sensed(all, _, _, _) :- !.
sensed(sensed, Shape, Points, View) :-
    view_direction(View, D),
    param(stansfield_sense_angle, Angle),
    Cos is cos(Angle * pi / 180),
    member(P, Points),
    radial(Shape, P, V),
    norm(V, L),
    L > 0,
    dot(V, D, Dot),
    Dot / L >= Cos - 1.0e-9,
    !.

dot([A, B, C], [X, Y, Z], D) :-
    D is A*X + B*Y + C*Z.

feature(body, [sphere|_], _View, _, surface(body, curved)).
feature(body, [cylinder, [_, _, _, _, Axis], _, _], View, _, surface(body, Shape)) :-
    (   along(Axis, View)
    ->  Shape = planar
    ;   Shape = curved
    ).
feature(Name, _, View, Components, part(Name, Shape)) :-
    Name \== body,
    memberchk(component(Name, _, Volume), Components),
    image_extents(View, Volume, A, B),
    param(stansfield_part_elongation, E),
    (   max(A, B) >= E * min(A, B)
    ->  Shape = one_extended
    ;   Shape = two_extended
    ).

along(x, front).
along(x, back).
along(y, left).
along(y, right).
along(z, top).
along(z, bottom).

%   The two extents a view sees of [FB, LR, UD].

image_extents(View, [FB, LR, UD], A, B) :-
    (   memberchk(View, [front, back])
    ->  A = LR, B = UD
    ;   memberchk(View, [left, right])
    ->  A = FB, B = UD
    ;   A = FB, B = LR
    ).

% --- After an episode -----------------------------------------------------------

%!  eos_perception(-EstShapes, -Contacts) is det.
%
%   What the EOS knows at the end of its info stage: `est_shape`, and as
%   contacts the finger contacts of the last info-stage cycle (the wrap of
%   shape matching, Listing 6) and any `foreign_pts`.

eos_perception(EstShapes, Contacts) :-
    bb_get(est_shape, EstShapes),
    (   bb_get(foreign_pts, Foreign)
    ->  true
    ;   Foreign = []
    ),
    trace_entries(Entries),
    (   last_info_snapshot(Entries, Snapshot)
    ->  findall(Point,
                ( member(Label, [f1_contact, f2_contact, f3_contact]),
                  memberchk([Label, [_ | Links]], Snapshot),
                  member(LinkContacts, Links),
                  member([_, Point], LinkContacts)
                ),
                Fingers)
    ;   Fingers = []
    ),
    append(Fingers, Foreign, Contacts).

last_info_snapshot(Entries, Snapshot) :-
    findall(S, member(trace(_, info, _, _, S), Entries), Snapshots),
    last(Snapshots, Snapshot).

%!  eos_hand_span(-Span) is det.
%
%   The EOS hand's span for Stansfield's "fits into span of hand": the
%   largest graspable size, `max_opening` less `graspable_margin` (Section
%   5.5: 80 units, within 5% not graspable), 76.

eos_hand_span(Span) :-
    param(max_opening, Opening),
    param(graspable_margin, Margin),
    Span is Opening * (1 - Margin).

%!  eos_stansfield(-Dict) is det.
%
%   Stansfield's grasp sets for the last episode's object, as the EOS
%   sensed it (`sensed`) and as modelled, every view sensed (`modelled`),
%   with the EOS hand's span and the support of params.pl, beside the grasp
%   the EOS reached (`eos`).  If the EOS estimated no sphere or cylinder
%   (a run stopped early), both sides are empty and say so in `note`.

eos_stansfield(Dict) :-
    eos_perception(EstShapes, Contacts),
    eos_hand_span(Span),
    param(stansfield_support, Support),
    Options = [span(Span), support(Support)],
    side(sensed, EstShapes, Contacts, Options, Sensed),
    side(all, EstShapes, Contacts, Options, Modelled),
    eos_grasp(EstShapes, Eos),
    Dict = _{ span: Span, support: Support,
              sensed: Sensed, modelled: Modelled, eos: Eos }.

side(_Sensing, EstShapes, _Contacts, _Options, Dict) :-
    \+ ( member(Shape, EstShapes),
         solid(Shape)
       ),
    !,
    Dict = _{ views: [], preshapes: [], grasps: [], aspect_polyhedron: null,
              note: "the EOS estimated no sphere or cylinder: no aspect polyhedron" }.
side(Sensing, EstShapes, Contacts, Options, Dict) :-
    aspects_from_eos(EstShapes, Contacts, [views(Sensing)|Options], AP),
    grasp_set(AP, Options, Grasps),
    maplist(grasp_dict, Grasps, GraspDicts),
    AP = aspect_polyhedron(_, _, Views, _),
    findall(V, member(view(V, _), Views), ViewNames),
    findall(P, member(grasp(P, _, _, _, _), Grasps), Ps0),
    sort(Ps0, Preshapes),
    term_string(AP, APString),
    Dict = _{ views: ViewNames, preshapes: Preshapes, grasps: GraspDicts,
              aspect_polyhedron: APString }.

%   The EOS's own grasp in the same words: its outcome, the approach (the
%   wrist faces the object's front, -x) and its opposition, fingers 1 and 2
%   against finger 3 by where the fingertips are beside the body's centre.

eos_grasp(EstShapes, _{ outcome: Outcome, preshape: Preshape, approach: front,
                        oppositions: Opp }) :-
    (   bb_get(outcome, Outcome)
    ->  true
    ;   Outcome = none
    ),
    (   Outcome == tip_grasp
    ->  Preshape = tip_prehension
    ;   Preshape = none
    ),
    include(solid, EstShapes, Solids),
    (   Solids = [_|_],
        best_of(Solids, [_, [_, _, Zo|_], _, _]),
        bb_get(f1_coord, [_, _, Z1]),
        bb_get(f2_coord, [_, _, Z2]),
        bb_get(f3_coord, [_, _, Z3]),
        Z1 > Zo,
        Z2 > Zo,
        Z3 < Zo
    ->  Opp = [top, bottom]
    ;   Opp = []
    ).

%!  eos_stansfield_json(-Json) is det.
%
%   eos_stansfield/1 as a JSON string.

eos_stansfield_json(Json) :-
    eos_stansfield(Dict),
    with_output_to(string(Json), json_write_dict(current_output, Dict, [width(0)])).
