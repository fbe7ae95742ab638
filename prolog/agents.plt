/*  Tests of the hand's agents, held beside their listings, and of the
    controller's stage plan.  Each test writes the perceived state it needs
    on the IB (setup), runs one body or plan, and checks what the listing
    says should follow.  Run inside the embedded engine (tests/test_plunit.py):
    post_shape and ep1 call foreign predicates.
*/

:- use_module(eos(ib)).
:- use_module(eos(params)).
:- use_module(eos(hand)).
:- use_module(eos(agents)).
:- use_module(eos(geometry)).
:- use_module(eos(agents/ep3)).
:- use_module(eos(agents/post_shape)).
:- use_module(eos(agents/orientation)).

close_to(X, Y) :- abs(X - Y) < 1.0e-9.

%   A hand at rest: every agent's sub-ratings as at the start of a run.

hand_ib :-
    ib_reset,
    bb_put(weight, [0.30, 0.70]),
    param(default_sub_rating, Defaults),
    forall(member(A-D, Defaults), bb_put(A:default, D)),
    param(initial_opportunistic, Os),
    forall(member(A-O, Os), bb_put(A:opportunistic, O)),
    bb_put(f1_angles, [0, 360, 360]),
    bb_put(f2_angles, [0, 360, 360]),
    bb_put(f3_angles, [0, 0, 0]),
    forall(member(N, [1, 2, 3]),
           ( finger_label(N, contact, L), bb_put(L, [fail, [], [], []]) )),
    bb_put(wrist_target, [0, 0, 0]),
    bb_put(wrist_coord, [0, 0, 0]),
    bb_put(wrist_contact, [fail, []]),
    bb_put(est_shape, []),
    bb_put(pshape, []),
    bb_put(foreign_pts, []).

touch(N, L1, L2, L3) :-
    finger_label(N, contact, Label),
    bb_put(Label, [true, L1, L2, L3]).

pt(P, [[sphere, P]]).

:- begin_tests(fingers, [cleanup(ib_reset)]).

% Listing 2, info stage.

test(nothing_touches_close_joint2, [setup(hand_ib), A == [5.0, 0]]) :-
    bb_put(stage, info),
    finger3:body,
    actuation(3, A).

test(only_link2_close_joint3, [setup(hand_ib), A == [20, 5.0]]) :-
    bb_put(stage, info),
    set_actuation(3, 20, 0),
    pt([60, 0, -20], C),
    touch(3, [], C, []),
    finger3:body,
    actuation(3, A).

test(only_link3_start_over_wake_wrist, [setup(hand_ib)]) :-
    bb_put(stage, info),
    set_actuation(1, 30, 0),
    pt([110, -15, 10], C),
    touch(1, [], [], C),
    finger1:body,
    bb_get(f1_angles, [0, 360, 360]),
    bb_get(wrist:opportunistic, W),
    param(wrist_raise, Raise),
    close_to(W, Raise).

test(links2_and_3_done, [setup(hand_ib), A == [30, 20]]) :-
    bb_put(stage, info),
    set_actuation(2, 30, 20),
    pt([60, 15, 20], C2),
    pt([100, 15, 10], C3),
    touch(2, [], C2, C3),
    finger2:body,
    actuation(2, A).

% Listing 1: a finger with nothing to do is not triggered.

test(links2_and_3_not_triggered, [setup(hand_ib), fail]) :-
    bb_put(stage, info),
    set_actuation(2, 30, 20),
    pt([60, 15, 20], C2),
    pt([100, 15, 10], C3),
    touch(2, [], C2, C3),
    finger2:pre.

test(joint3_at_its_limit_not_triggered, [setup(hand_ib), fail]) :-
    bb_put(stage, info),
    param(joint_limit, Limit),
    set_actuation(3, 20, Limit),
    pt([60, 0, -20], C),
    touch(3, [], C, []),
    finger3:pre.

test(open_finger_triggered, [setup(hand_ib)]) :-
    bb_put(stage, info),
    finger1:pre.

test(body_decreases_own_sub_rating, [setup((hand_ib, set_overrides([])))]) :-
    bb_put(stage, info),
    bb_put(finger1:opportunistic, 0.85),
    finger1:body,
    bb_get(finger1:opportunistic, O),
    param(finger_decay, D),
    close_to(O, 0.85 - (1 - D)).                % decrease_rule = step (the default)

% Listing 3, grasp stage.

test(grasp_link2_start_over, [setup(hand_ib)]) :-
    bb_put(stage, grasp),
    set_actuation(3, 30, 30),
    pt([60, 0, -20], C),
    touch(3, [], C, []),
    finger3:body,
    bb_get(f3_angles, [0, 0, 0]),
    bb_get(wrist:opportunistic, W),
    W > 0.

test(grasp_fingertip_done, [setup(hand_ib), A == [10, 10]]) :-
    bb_put(stage, grasp),
    set_actuation(1, 10, 10),
    pt([150, -15, 30], C),
    touch(1, [], [], C),
    bb_put(tip1, 1),
    finger1:body,
    actuation(1, A).

test(grasp_fingertip_not_triggered, [setup(hand_ib), fail]) :-
    bb_put(stage, grasp),
    set_actuation(1, 10, 10),
    pt([150, -15, 30], C),
    touch(1, [], [], C),
    bb_put(tip1, 1),
    finger1:pre.

test(grasp_link3_side_back_off_joint2, [setup(hand_ib), A == [9.0, 10]]) :-
    bb_put(stage, grasp),
    set_actuation(1, 10, 10),
    pt([140, -15, 30], C),
    touch(1, [], [], C),
    bb_put(tip1, 0),
    finger1:body,
    actuation(1, A).

test(grasp_overlap_too_big_backs_off_too, [setup(hand_ib), A == [9.0, 10]]) :-
    bb_put(stage, grasp),
    set_actuation(1, 10, 10),
    pt([140, -15, 30], C),
    touch(1, [], [], C),
    bb_put(tip1, 2),
    finger1:body,
    actuation(1, A).

test(grasp_no_contact_close_both, [setup(hand_ib), A == [12.0, 12.0]]) :-
    bb_put(stage, grasp),
    set_actuation(2, 10, 10),
    finger2:body,
    actuation(2, A).

test(actuation_round_trip, [setup(hand_ib)]) :-
    forall(member(N, [1, 2, 3]),
           ( set_actuation(N, 25, 40), actuation(N, [25, 40]) )),
    bb_get(f1_angles, [0, 335, 320]),
    bb_get(f3_angles, [0, 25, 40]).

:- end_tests(fingers).

:- begin_tests(ep3, [cleanup(ib_reset)]).

test(keep_going_listing4, [setup(hand_ib)]) :-
    bb_put(stage, info),
    bb_put(shape_matching, true),
    ep3:body,
    forall(member(F, [finger1, finger2, finger3]),
           bb_get(F:opportunistic, 0.85)).

test(just_started_does_nothing, [setup(hand_ib)]) :-
    pt([100, 0, 0], C),
    forall(member(N, [1, 2, 3]), touch(N, [], [], C)),
    ep3:body,
    bb_get(wrist:opportunistic, W),
    close_to(W, 0.0),
    bb_get(ep3:iterations, 1).

test(stimulate_listing5, [setup(hand_ib)]) :-
    bb_put(ep3:iterations, 3),
    set_actuation(1, 30, 0),
    pt([100, 0, 0], C),
    forall(member(N, [1, 2, 3]), touch(N, [], [], C)),
    ep3:body,
    bb_get(wrist:opportunistic, W), close_to(W, 1.0),
    bb_get(ep3:opportunistic, E), close_to(E, 0.20),
    bb_get(ep1_set:opportunistic, S), close_to(S, 0.0),
    bb_get(f1_angles, [0, 360, 360]).

test(verify_listing6, [setup(hand_ib), Foreign == [[100, 0, 80]]]) :-
    bb_put(est_shape, [[sphere, [100, 0, 0, 30], 0.8, []]]),
    pt([100, 0, 30], On),
    pt([100, 0, 80], Off),
    touch(1, [], On, On),
    touch(2, [], On, On),
    touch(3, [], On, Off),
    ep3:body,
    bb_get(foreign_pts, Foreign),
    bb_get(ep1:opportunistic, 1.0),
    bb_get(ep3:opportunistic, 0.0),
    bb_get(finger1:opportunistic, 0.0),
    bb_get(finger3:opportunistic, 0.0),
    bb_get(shape_verify, true).

%   Equation (16): each wrap contact the shape claims is a contact with it,
%   n + 1, adding c_d x c_i (0.25 x 0.80); the five points on the sphere
%   raise 0.8 to 1.8, the point off it adds nothing.

test(verify_counts_contacts_equation16, [setup(hand_ib)]) :-
    bb_put(est_shape, [[sphere, [100, 0, 0, 30], 0.8, []]]),
    pt([100, 0, 30], On),
    pt([100, 0, 80], Off),
    touch(1, [], On, On),
    touch(2, [], On, On),
    touch(3, [], On, Off),
    ep3:body,
    bb_get(est_shape, [[sphere, [100, 0, 0, 30], C, []]]),
    close_to(C, 0.8 + 5 * 0.25 * 0.80).

test(find_foreign_no_shapes, F == [[1, 2, 3]]) :-       % case (i)
    find_foreign([[1, 2, 3]], [], F).

test(find_foreign_no_contacts, F == []) :-              % case (ii)
    find_foreign([], [[sphere, [0, 0, 0, 10], 1, []]], F).

test(find_foreign_two_shapes, F == [[0, 50, 0]]) :-
    Shapes = [ [sphere, [0, 0, 0, 10], 1, []],
               [cylinder, [40, 0, 0, 5, y], 1, []] ],
    find_foreign([[10, 0, 0], [35, 7, 0], [0, 50, 0], [40, 100, 5]], Shapes, F).

:- end_tests(ep3).

:- begin_tests(post_shape, [cleanup(ib_reset)]).

reading(R, [Ku, Ku, [-1, 0, 0], [0, -1, 0], [0, 0, 1]]) :-
    Ku is 1 / R.

test(first_reading_new_sphere, [setup(hand_ib)]) :-
    reading(30, Reading),
    translate([s, [120, 0, 0], Reading], [], [[sphere, [Xc, Yc, Zc, R], C, [[120, 0, 0]]]]),
    close_to(R, 30), close_to(Xc, 150), close_to(Yc, 0), close_to(Zc, 0),
    param(confidence_contact, Cd),
    param(confidence_reading, Cs),
    memberchk(sphere-Ci, Cs),
    close_to(C, Cd * Ci).                              % Equation (16)

test(matching_reading_adds_confidence, [setup(hand_ib)]) :-
    reading(30, R1),
    reading(32, R2),
    translate([s, [120, 0, 0], R1], [], S1),
    translate([s, [120, 0, 0], R2], S1, [[sphere, [_, _, _, R], C, Points]]),
    close_to(R, 31),
    close_to(C, 0.40),
    length(Points, 2).

test(other_radius_new_shape, [setup(hand_ib), N == 2]) :-
    reading(30, R1),
    reading(60, R2),
    translate([s, [120, 0, 0], R1], [], S1),
    translate([s, [120, 0, 0], R2], S1, S2),
    length(S2, N).

test(cylinder_axis_from_flat_roll, [setup(hand_ib), Axis == z]) :-
    translate([c, [120, 0, 0], [0.0333333, 0.0, [-1, 0, 0], [0, -1, 0], [0, 0, 1]]], [],
              [[cylinder, [_, _, _, R, Axis], _, _]]),
    abs(R - 30) < 0.01.

test(body_listing10, [setup(hand_ib)]) :-
    bb_put(stage, info),
    reading(30, Reading),
    bb_put(pshape, [[s, [120, 0, 0], Reading]]),
    bb_put(post_shape:opportunistic, 1.0),
    post_shape:body,
    bb_get(est_shape, [[sphere|_]]),
    bb_get(ep1_set:opportunistic, 1.0),
    bb_get(post_shape:opportunistic, 0.0),
    \+ post_shape:pre,                                  % nothing new to read
    post_shape:body,
    bb_get(est_shape, [[sphere, _, C, _]]),
    close_to(C, 0.2).

test(no_ep1_data_not_triggered, [setup(hand_ib), fail]) :-
    bb_put(stage, info),
    post_shape:pre.

:- end_tests(post_shape).

:- begin_tests(orientation, [cleanup(ib_reset)]).

test(table5, Classes == [above, below, in_front, behind, right, left, other]) :-
    Shapes = [ [sphere, [0, 0, 50, 10], 1, []],
               [sphere, [0, 0, -50, 10], 1, []],
               [sphere, [-50, 0, 0, 10], 1, []],
               [sphere, [50, 0, 0, 10], 1, []],
               [sphere, [0, -50, 0, 10], 1, []],
               [sphere, [0, 50, 0, 10], 1, []],
               [sphere, [0, 0, 0, 10], 1, []] ],
    maplist(secondary_location([0, 0, 0]), Shapes, Classes).

test(simple_sphere_front_grasp, G == grasp(front, 0, x)) :-
    grasp_choice([sphere, [0, 0, 0, 30], 1, []], [], G).

%   Figure 38: a standing cylinder turns -90 degrees about x, so that what
%   lies on its left (+y) comes under it, where finger 3 meets it; a known
%   feature on the left is turned up instead (seed lines 3224-3225).

test(standing_cylinder_turned_to_y, G == grasp(front_side, -90, x)) :-
    grasp_choice([cylinder, [0, 0, 0, 30, z], 1, []], [], G).

test(turn_brings_the_left_under, P == [0.0, 0.0, -1.0]) :-
    grasp_choice([cylinder, [0, 0, 0, 30, z], 1, []], [], grasp(_, Angle, Axis)),
    rotate([0, 1, 0], [0, 0, 0], Angle, Axis, P).

test(known_left_feature_turned_up, P == [0.0, 0.0, 1.0]) :-
    grasp_choice([cylinder, [0, 0, 0, 30, z], 1, []], [left], grasp(_, Angle, Axis)),
    rotate([0, 1, 0], [0, 0, 0], Angle, Axis, P).

test(lying_cylinder_known_left_goes_behind, P == [1.0, 0.0, 0.0]) :-
    grasp_choice([cylinder, [0, 0, 0, 30, x], 1, []], [left], grasp(_, Angle, Axis)),
    rotate([0, 1, 0], [0, 0, 0], Angle, Axis, P).

test(table6_behind, G == grasp(front_side, 180, z)) :-
    grasp_choice([sphere, [0, 0, 0, 30], 1, []], [behind], G).

test(table6_above_preferred, G == grasp(top, -90, y)) :-
    grasp_choice([sphere, [0, 0, 0, 30], 1, []], [left, above], G).

test(quarter_turns) :-
    rotate([1, 0, 0], [0, 0, 0], 90, z, P1), P1 == [0.0, 1.0, 0.0],
    rotate([0, 0, 1], [0, 0, 0], 90, x, P2), P2 == [0.0, -1.0, 0.0],
    rotate_axis(z, 90, x, A), A == y,
    rotate_axis(x, 90, z, B), B == y.

test(centres_on_the_estimate_named_setting,
     [ setup((hand_ib, set_overrides([orientation_centre-estimate]))),
       cleanup(set_overrides([]))
     ]) :-
    bb_put(stage, info),
    bb_put(wrist_coord, [0, 0, 0]),
    bb_put(est_shape, [[sphere, [150, 5, -40, 30], 0.8, [[120, 5, -40]]]]),
    orientation:body,
    bb_get(env_mod, [[Dx, Dy, Dz], [150, 5, -40], 0, x]),
    close_to(Dx, 120 + 30 - 150), close_to(Dy, -5), close_to(Dz, 40),
    bb_get(est_shape, [[sphere, [X, Y, Z, 30], _, _]]),
    close_to(X, 150), close_to(Y, 0), close_to(Z, 0),
    param(wrist_push, Push),
    bb_get(wrist_target, [Wx, 0, 0]),
    close_to(Wx, 30 - Push),
    bb_get(shape_matching, true),
    bb_get(env_mod_pending, true).

%   Listing 11 (the default): the transition is computed from the true
%   sphere, [160, 8, -35] r 32, by the simulation; the agent only asks.  The
%   estimated shape moves by the same transition.

test(centres_on_the_object_listing11, [setup((hand_ib, set_overrides([])))]) :-
    bb_put(stage, info),
    bb_put(cycle, 7),
    eos:bb_put(env, [[sphere, [160, 8, -35, 32]]]),
    eos:bb_put(env_history, [0-[]]),
    bb_put(est_shape, [[sphere, [150, 5, -40, 30], 0.8, [[120, 5, -40]]]]),
    orientation:body,
    bb_get(env_mod, [centre_on(sphere, [150, 5, -40]), [0, 0, 0], 0, x]),
    sim:apply_env_mod,
    param(wrist_push, Push),                    % by the true radius (orientation_push)
    bb_get(wrist_target, [Wx, 0, 0]),
    close_to(Wx, 32 - Push),
    bb_get(env_mod, [[Dx, Dy, Dz], [160, 8, -35], 0, x]),
    close_to(Dx, 120 + 32 - 160), close_to(Dy, -8), close_to(Dz, 35),
    eos:bb_get(env, [[sphere, [Xs, Ys, Zs, 32]]]),
    close_to(Xs, 152), close_to(Ys, 0), close_to(Zs, 0),
    bb_get(est_shape, [[sphere, [X, Y, Z, 30], _, [[Px, Py, Pz]]]]),
    close_to(X, 142), close_to(Y, -3), close_to(Z, -5),
    close_to(Px, 112), close_to(Py, -3), close_to(Pz, -5),
    bb_get(env_mod_pending, false).

%   A standing cylinder is centred on the middle of its axis.

test(centres_on_the_cylinders_middle, [setup(hand_ib)]) :-
    bb_put(stage, info),
    bb_put(cycle, 3),
    eos:bb_put(env, [[sphere, [400, 0, 0, 10]], [cyl, [150, 5, 0, 30, -40, 40]]]),
    eos:bb_put(env_history, [0-[]]),
    bb_put(est_shape, [[cylinder, [149, 6, -20, 29, z], 0.9, [[120, 6, -20]]]]),
    orientation:body,
    sim:apply_env_mod,
    bb_get(env_mod, [[Dx, Dy, Dz], [150, 5, 0], -90, x]),
    close_to(Dx, 120 + 30 - 150), close_to(Dy, -5), close_to(Dz, 0).

:- end_tests(orientation).

:- begin_tests(wrist, [cleanup(ib_reset)]).

test(backward_on_wrist_contact, [setup(hand_ib), T == [-0.8, 0, 0]]) :-
    bb_put(stage, info),
    bb_put(wrist_contact, [true, [[sphere, 0]]]),
    wrist:body,
    bb_get(wrist_target, T0),
    maplist([A, B]>>(B is round(A * 100) / 100), T0, T).

test(forward_otherwise, [setup(hand_ib), D == forward]) :-
    bb_put(stage, info),
    wrist:body,
    bb_get(wrist:direction, D).

test(up_when_finger3_much_more_actuated, [setup(hand_ib), D == up]) :-
    bb_put(stage, info),
    set_actuation(3, 60, 30),
    set_actuation(1, 10, 0),
    pt([100, 0, 0], C),
    touch(3, [], C, C),
    touch(1, [], C, C),
    wrist:body,
    bb_get(wrist:direction, D).

test(grasp_backward_when_plane_beyond_centre, [setup(hand_ib), D == backward]) :-
    bb_put(stage, grasp),
    bb_put(est_shape, [[sphere, [100, 0, 0, 30], 1, []]]),
    bb_put(f1_coord, [120, -15, 20]),
    bb_put(f2_coord, [120, 15, 20]),
    bb_put(f3_coord, [120, 0, -20]),
    wrist:body,
    bb_get(wrist:direction, D).

%   Table 4 with Table 5's "behind" (x > Xo): the plane in front of the
%   centre moves the wrist forward.

test(grasp_forward_when_plane_in_front_of_centre, [setup(hand_ib), D == forward]) :-
    bb_put(stage, grasp),
    bb_put(est_shape, [[sphere, [100, 0, 0, 30], 1, []]]),
    bb_put(f1_coord, [80, -15, 20]),
    bb_put(f2_coord, [80, 15, 20]),
    bb_put(f3_coord, [80, 0, -20]),
    wrist:body,
    bb_get(wrist:direction, D).

%   No row of Table 4 holds when the hand is centred: the wrist is not
%   triggered (Listing 1), where before it won every cycle doing nothing.

test(grasp_centred_not_triggered, [setup(hand_ib), fail]) :-
    bb_put(stage, grasp),
    bb_put(est_shape, [[sphere, [100, 0, 0, 30], 1, []]]),
    bb_put(f1_coord, [100, -15, 20]),
    bb_put(f2_coord, [100, 15, 20]),
    bb_put(f3_coord, [100, 0, -20]),
    wrist:pre.

:- end_tests(wrist).

:- begin_tests(triggering, [cleanup(ib_reset)]).

%   ep1_set has nothing to slide on without a link-3 contact.

test(ep1_set_no_contact_not_triggered, [setup(hand_ib), fail]) :-
    bb_put(stage, info),
    ep1_set:pre.

%   tip, once it has written what its tasks give, has nothing to do until
%   a fingertip moves.

test(tip_after_acting_not_triggered, [setup(hand_ib)]) :-
    bb_put(stage, grasp),
    bb_put(est_shape, [[sphere, [100, 0, 0, 30], 1, []]]),
    bb_put(f1_coord, [100, -15, 20]),
    bb_put(f2_coord, [100, 15, 20]),
    bb_put(f3_coord, [100, 0, -20]),
    tip:pre,
    tip:body,
    \+ tip:pre,
    bb_put(f3_coord, [100, 0, -30]),
    tip:pre.

%   ep3 does not keep the fingers going when they are going already.

test(ep3_keep_going_once, [setup(hand_ib)]) :-
    bb_put(stage, info),
    bb_put(shape_matching, true),
    ep3:pre,
    ep3:body,
    \+ ep3:pre.

%   Listing 8 within Equation (II-3)'s bounds: a grasp-triangle angle near
%   180 degrees rates 0, not 1 - 120/60 = -1.

test(triangle_rates_stay_in_0_1, [setup(hand_ib)]) :-
    bb_put(stage, grasp),
    bb_put(est_shape, [[sphere, [100, 0, 0, 30], 1, []]]),
    bb_put(f1_coord, [100, -15, 20]),
    bb_put(f2_coord, [100, 15, 20]),
    bb_put(f3_coord, [100, 0, 19]),
    tip:body,
    bb_get(finger3:opportunistic, R3),
    R3 == 0.0,
    forall(member(F, [finger1, finger2]),
           ( bb_get(F:opportunistic, R), R >= 0, R =< 1 )).

:- end_tests(triggering).

:- begin_tests(plan, [cleanup(ib_reset)]).

test(confidence_starts_shape_matching, [setup((hand_ib, set_overrides([])))]) :-        % Listings 15, 22
    bb_put(stage, info),
    bb_put(est_shape, [[sphere, [150, 0, 0, 30], 0.8, []]]),
    controller:plan(info),
    bb_get(orientation:opportunistic, 1.0),
    bb_get(ep3:opportunistic, E),               % Listing 5's (ep3_start_rate)
    E =:= 0.20.

test(below_goal_no_intervention, [setup(hand_ib), fail]) :-
    bb_put(stage, info),
    bb_put(est_shape, [[sphere, [150, 0, 0, 30], 0.6, []]]),
    controller:plan(info).

test(verified_goes_to_grasp, [setup(hand_ib)]) :-
    bb_put(stage, info),
    bb_put(cycle, 42),
    bb_put(shape_matching, true),
    bb_put(shape_verify, true),
    bb_put(est_shape, [[sphere, [150, 0, 0, 30], 0.8, []]]),
    controller:plan(info),
    bb_get(stage, grasp),
    bb_get(info_cycles, 42).

test(too_big_ends, [setup(hand_ib)]) :-                              % Section 5.5
    bb_put(stage, info),
    bb_put(est_shape, [[sphere, [150, 0, 0, 39], 0.8, []]]),
    controller:plan(info),
    bb_get(end:opportunistic, 1.0).

:- end_tests(plan).
