:- module(orientation_agent, [secondary_location/3, grasp_choice/3]).

/** <module> The orientation agent: centring and orienting (Listing 11, Tables 5-6)

A task agent of the info stage.  Once a shape is known well enough (the
controller raises this agent's sub-rating, Listing 15) it centres the hand on
the primary feature, the estimated shape of highest confidence, and orients
it for the grasp; in fact it moves the objects, not the hand, "due to ease of
computation" (Section 2.3.2).  The move is recorded in `env_mod`
`[Transition, [Xo, Yo, Zo], RotAngle, RotationAxis]` (Section 3.2) and
applied to `env` by the simulation module; the agent moves its own
estimated shapes the same way.  Listing 11 for a sphere:

    member([sphere, [Xo, Yo, Zo, Radius]], Objects),
    eval(Xc + Radius, NewXc),
    add([NewXc, Yc, Zc], [-Xo, -Yo, -Zo], Transition),
    orientation:move(Transition, Objects, [], NewObjects),
    bb_put(env_mod, [Transition, [Xo, Yo, Zo], 0, x]),
    eval(Wx + Radius - 13, NewWx),
    bb_put(wrist_target, [NewWx, Yc, Zc])

`[Xc, Yc, Zc]` is read as the wrist centre moved forward to the open
fingertips (`centre_offset`, 120 units).  `[Xo, Yo, Zo, Radius]` is the
true object's (in both the Transition and the push when the named setting
`orientation_push` is `object`, as the listing binds them from one
`member/2`, the default; the push uses the estimated radius with
`estimate`) (the setting `orientation_centre` = `object`, the default):
the agent cannot read `env`, so the simulation computes the Transition;
`orientation_centre` = `estimate` centres on the estimated shape instead.  The orientation: a simple sphere
gets a Front Grasp (no rotation); a simple cylinder a Front Side Grasp, the
object turned by 90 degrees so that its axis lies along y, across the
fingers (Section 5.2.2: "cylinders are grasped by default head-on and by
rotating the wrist, or in this case the object, by 90"); with secondary
features the location classes of Table 5 pick a grasp of Table 6.  Ends the
shape description period: `shape_matching` becomes true.
*/

:- autoload(library(apply), [exclude/3, maplist/3]).
:- autoload(library(error), [must_be/2]).
:- autoload(library(lists), [max_list/2, min_list/2]).
:- use_module(eos(ib), [bb_get/2, bb_put/2]).
:- use_module(eos(params), [named_setting/2, param/2]).
:- use_module(eos(agents), [agent_rating/2]).
:- use_module(eos(hand), [best_shape/1, finger_agent/2, reset_finger/1]).
:- use_module(eos(geometry), [add/3, axis_put/4, axis_value/3,
                              move_shape/6]).

orientation:pre :-
    bb_get(stage, info),
    \+ bb_get(shape_matching, true),
    bb_get(est_shape, [_|_]).

orientation:rating(Rating) :-
    agent_rating(orientation, Rating).

orientation:body :-
    best_shape(Primary),
    Primary = [Class, [Xo, Yo, Zo, Radius|_], _, _],
    bb_get(est_shape, Shapes),
    exclude(==(Primary), Shapes, Secondaries),
    maplist(secondary_location([Xo, Yo, Zo]), Secondaries, Locations),
    grasp_choice(Primary, Locations, grasp(Grasp, RotAngle, RotAxis)),
    bb_get(wrist_coord, [Wx, Wy, Wz]),
    param(orientation_centre, Centre),
    must_be(oneof([object, estimate]), Centre),
    centre(Centre, Primary, [Wx, Wy, Wz], RotAngle, RotAxis),
    bb_put(env_mod_pending, true),
    (   Centre == object,
        named_setting(orientation_push, object)
    ->  true                    % pushed by the true radius: sim:apply_env_mod/0
    ;   param(wrist_push, Push),
        NewWx is Wx + Radius - Push,
        bb_put(wrist_target, [NewWx, Wy, Wz])
    ),
    forall(finger_agent(N, _), reset_finger(N)),
    bb_put(orientation:grasp, Grasp),
    bb_put(orientation:class, Class),
    bb_put(shape_matching, true),
    bb_put(orientation:opportunistic, 0.0).

%   centre(+Centre, +Primary, +Wrist, +RotAngle, +RotAxis): write env_mod.
%
%   `object` (Listing 11): the hand is centred on the true object the
%   primary feature is, `member([sphere, [Xo, Yo, Zo, Radius]], Objects)`.
%   The agent may not read `env`, so it hands the move to the simulation:
%   env_mod is `[centre_on(Class, [Xo, Yo, Zo]), Wrist, RotAngle, RotAxis]`,
%   which sim:apply_env_mod/0 turns into the Transition of the true object
%   and applies to the objects and to the estimated shapes.
%
%   `estimate` (Section 2.3.1, seed lines 985-987; the named setting): the
%   hand is centred on the estimated shape; the agent computes the
%   Transition itself and moves its estimated shapes.

centre(object, [Class, [Xo, Yo, Zo|_], _, _], Wrist, RotAngle, RotAxis) :-
    bb_put(env_mod, [centre_on(Class, [Xo, Yo, Zo]), Wrist, RotAngle, RotAxis]).
centre(estimate, [_, [Xo, Yo, Zo, Radius|_], _, _], [Wx, Wy, Wz], RotAngle, RotAxis) :-
    param(centre_offset, Offset),
    Xc is Wx + Offset,
    NewXc is Xc + Radius,
    add([NewXc, Wy, Wz], [-Xo, -Yo, -Zo], Transition),
    bb_put(env_mod, [Transition, [Xo, Yo, Zo], RotAngle, RotAxis]),
    bb_get(est_shape, Shapes),
    maplist(move_shape(Transition, [Xo, Yo, Zo], RotAngle, RotAxis), Shapes, Moved),
    bb_put(est_shape, Moved).

%!  secondary_location(+PrimaryCentre, +Shape, -Class) is det.
%
%   Table 5: where a secondary feature lies, by the box around it
%   `{Xmin..Zmax}` and the primary's centre `{Xo, Yo, Zo}`; the first class
%   whose condition holds (the scan's "Zmax >= Zo" for `above` is read as
%   Zmin >= Zo, the mirror of `below`).

secondary_location([Xo, Yo, Zo], Shape, Class) :-
    shape_box(Shape, [Xmin, Ymin, Zmin], [Xmax, Ymax, Zmax]),
    (   Zmin >= Zo -> Class = above
    ;   Zmax < Zo -> Class = below
    ;   Xmax < Xo -> Class = in_front
    ;   Xmin > Xo -> Class = behind
    ;   Ymax < Yo -> Class = right
    ;   Ymin > Yo -> Class = left
    ;   Class = other
    ).

shape_box([cylinder, [X, Y, Z, R, Axis], _, Points], Min, Max) :-
    !,
    maplist(axis_value(Axis), Points, Along),
    min_list(Along, Lo),
    max_list(Along, Hi),
    box_about([X, Y, Z], R, Min0, Max0),
    axis_put(Axis, Min0, Lo, Min),
    axis_put(Axis, Max0, Hi, Max).
shape_box([_, [X, Y, Z, R|_], _, _], Min, Max) :-
    box_about([X, Y, Z], R, Min, Max).

box_about([X, Y, Z], R, [X0, Y0, Z0], [X1, Y1, Z1]) :-
    X0 is X - R,
    Y0 is Y - R,
    Z0 is Z - R,
    X1 is X + R,
    Y1 is Y + R,
    Z1 is Z + R.

%!  grasp_choice(+Primary, +Locations, -Choice) is det.
%
%   Choice is `grasp(Grasp, RotAngle, RotAxis)`.  A simple sphere gets the
%   Front Grasp.  A cylinder gets the Front Side Grasp, turned by a quarter
%   turn so that its axis lies along y, across the fingers (Section 5.2.2,
%   seed lines 3222-3224).  A standing cylinder (axis z) is turned by -90
%   degrees about x, which brings what lies on its left (+y) under it, where
%   finger 3 meets it (Figure 38, cylinder cases II and III: "Sphere Contact
%   (Finger 3)").  "If secondary features are encountered, then alternate
%   rotation schemes are contemplated" (seed lines 3224-3225): a secondary
%   feature already known on the left is turned the other way, +90 degrees,
%   up between fingers 1 and 2, off the fingers' paths; a cylinder along x
%   turns about z so that a known feature goes behind it.  A complex
%   sphere: the grasps of Table 6 in its order of preference, the first
%   whose secondary-feature class occurs; `below` is never chosen ("can't
%   be done"); the Front Side variants turn the objects about z.
%   The named setting `table6_turn` = `plus90` restores the first pass's
%   turn, +90 degrees whatever the secondary features.

grasp_choice([sphere|_], [], grasp(front, 0, x)) :- !.
grasp_choice([cylinder, [_, _, _, _, Axis]|_], Locations,
             grasp(front_side, Angle, RotAxis)) :-
    !,
    axis_to_y(Axis, Locations, Angle, RotAxis).
grasp_choice(_, [], grasp(front, 0, x)) :- !.
grasp_choice(_, Locations, Choice) :-
    table6(Class, Choice),
    memberchk(Class, Locations),
    !.
grasp_choice(_, _, grasp(front_side, 0, z)).

axis_to_y(y, _, 0, x).
axis_to_y(z, Locations, Angle, x) :-
    (   named_setting(table6_turn, plus90)      % the first pass: always +90
    ->  Angle = 90
    ;   memberchk(left, Locations)
    ->  Angle = 90
    ;   Angle = -90
    ).
axis_to_y(x, Locations, Angle, z) :-
    (   named_setting(table6_turn, plus90)
    ->  Angle = 90
    ;   memberchk(left, Locations)
    ->  Angle = -90
    ;   Angle = 90
    ).

table6(above,    grasp(top, -90, y)).
table6(in_front, grasp(front_side, 0, z)).
table6(behind,   grasp(front_side, 180, z)).
table6(right,    grasp(front_side, -90, z)).
table6(left,     grasp(front_side, 90, z)).
table6(other,    grasp(front_side, 0, z)).
