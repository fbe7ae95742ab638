/*  Tests of the jaw gripper's EOS (prolog/jaw/), held beside Listings
    25-30 and Tables 13-14 (Chapter 6).  The on_line cases are worked by
    hand in the comments.  Run inside the embedded engine by
    tests/test_plunit.py.
*/

:- use_module(eos(ib)).
:- use_module(eos(params)).
:- use_module(eos(jaw/jaw)).
:- use_module(eos(jaw/contact)).
:- use_module(eos(jaw/faces)).
:- use_module(eos(jaw/agents)).
:- use_module(eos(jaw/controller)).
:- use_module(eos(jaw/dual)).

jaw_close(X, Y) :- abs(X - Y) < 1.0e-9.

%   A small triangle, apex up, the origin inside: the base y = -1 from
%   (-2, -1) to (2, -1), the right edge to the apex (0, 2), the left edge
%   back (Listing 25's order, counter-clockwise).

jaw_test_triangle([ [[-2, -1], [2, -1]],
                    [[2, -1], [0, 2]],
                    [[0, 2], [-2, -1]] ]).

:- begin_tests(jaw_on_line).

%   Top edge y = 1, drawn left to right: DeltaX = 2, Orig = 1 > 0, so
%   Above2 = fail (the origin is below the line).

test(on_the_edge, S == 1) :-           % Yest = 1, Diff = -0.05: Above1 = fail = Above2,
    on_line([[-1, 1], [1, 1]], [0, 1.05], S).   % |Diff| < 0.10, |AP| = |BP| = 1.001 < |AB| = 2

test(inside_the_face, S == 0) :-       % Diff = 0.5 > 0: Above1 = true, Above2 = fail
    on_line([[-1, 1], [1, 1]], [0, 0.5], S).

test(outside_the_face, S == 2) :-      % Diff = -1: Above1 = Above2 = fail, |Diff| >= 0.10
    on_line([[-1, 1], [1, 1]], [0, 2], S).

test(at_an_end_point, S == 1) :-       % Diff = 0: Above1 = fail = Above2; |AP| = 2 = |AB|, |BP| = 0
    on_line([[-1, 1], [1, 1]], [1, 1], S).

test(beyond_an_end_point, S == 2) :-   % Diff = -0.05 but |AP| = 2.5005 > |AB|: not Boundary
    on_line([[-1, 1], [1, 1]], [1.5, 1.05], S).

test(edge_drawn_right_to_left, S == 1) :-   % DeltaX = -2 is not vertical (abs reading):
    on_line([[1, 1], [-1, 1]], [0, 1.05], S).  % as the left-to-right edge

test(vertical_edge_contact, S == 1) :-  % DeltaX = 0 < 0.01: Diff = Xb - X = -0.05,
    on_line([[1, -1], [1, 1]], [1.05, 0], S). % Orig = Xb = 1 > 0: Above1 = Above2 = fail

test(vertical_edge_inside, S == 0) :-   % Diff = 0.5: Above1 = true, Above2 = fail
    on_line([[1, -1], [1, 1]], [0.5, 0], S).

test(vertical_edge_outside, S == 2) :-  % Diff = -1: Above1 = Above2 = fail, |Diff| >= 0.10
    on_line([[1, -1], [1, 1]], [2, 0], S).

test(vertical_edge_left_of_origin, S == 1) :-  % Diff = -1 + 1.05 = 0.05 > 0: Above1 = true;
    on_line([[-1, 1], [-1, -1]], [-1.05, 0], S). % Orig = -1: Above2 = true

test(vertical_edge_left_inside, S == 0) :-     % Diff = -1: Above1 = fail, Above2 = true
    on_line([[-1, 1], [-1, -1]], [0, 0], S).

test(slanted_edge_contact, S == 1) :-   % right edge of the test triangle, slope -1.5: at
    jaw_test_triangle([_, Edge, _]),    % X = 1, Yest = 0.5, Diff = -0.05; Orig = 2 > 0
    on_line(Edge, [1, 0.55], S).

test(figure_55a, List == [1, 0, 0]) :-  % Section 6.2.2: a pin on one edge of a triangle
    jaw_test_triangle(Face),            % is possible face contact for the other two
    findall(S, ( member(E, Face), on_line(E, [0, -1.05], S) ), List).

:- end_tests(jaw_on_line).

:- begin_tests(jaw_pin_contact).

test(edge) :- pin_contact([1, 0, 0], edge).
test(edge_first) :- pin_contact([2, 1], edge).
test(face) :- pin_contact([0, 0, 0], face).
test(none) :- pin_contact([0, 2, 0], none).
test(none_all_outside) :- pin_contact([2, 2, 2], none).

test(global_pins_add_the_rotary_angle) :-   % Section 6.2.2: [Phi + rotary_angle, D]
    global_pins([[60, 2]], 30, [[[60, 2], [X, Y]]]),
    jaw_close(X, 0),
    jaw_close(Y, 2).

test(contact_sorts_pins) :-             % the centre pin touches the face, the pin at
    jaw_test_triangle(Face),            % (0, -1.05) the base, the one at (0, 3) nothing
    contact([ [[0, 0], [0, 0]], [[270, 1.05], [0, -1.05]], [[90, 3], [0, 3]] ],
            Face, [], Edge, [], FaceC),
    Edge == [[[270, 1.05], [0, -1.05], [1]]],
    FaceC == [[[0, 0], [0, 0]]].

test(at_a_vertex, List == [0, 1, 0]) :-   % (2, -1): the base's B, the right edge's A. Base:
    jaw_test_triangle(Face),              % Diff = 0, Above1 = fail, Above2 = true; right edge:
    findall(S, ( member(E, Face), on_line(E, [2, -1], S) ), List).  % Above1 = fail = Above2

test(just_outside_a_vertex, List == [2, 0, 0]) :-  % below the base's end: |AP| > |AB|
    jaw_test_triangle(Face),
    findall(S, ( member(E, Face), on_line(E, [2, -1.05], S) ), List).

:- end_tests(jaw_pin_contact).

:- begin_tests(jaw_faces, [setup(jaw_reset), cleanup(jaw_reset)]).

test(nine_faces_and_quad1,
     Names == [triangle1, triangle2, triangle3, square1, square2, square3,
               pentagon1, pentagon2, pentagon3, quad1]) :-
    face_names(Names).

test(closed_polygons) :-                % each edge starts where the one before ends
    forall(face(_, Face, _),
           ( last(Face, [_, End]),
             Face = [[Start, _]|_],
             Start == End,
             forall(nextto([_, B], [A, _], Face), A == B) )).

test(origin_inside) :-                  % a pin at the centre is a face contact
    forall(face(_, Face, _),
           ( findall(S, ( member(E, Face), on_line(E, [0, 0], S) ), List),
             pin_contact(List, face) )).

test(parity_matches_edges) :-
    forall(face(_, Face, [_, Parity]),
           ( length(Face, N),
             (   N mod 2 =:= 0 -> Parity == even ; Parity == odd ) )).

test(y_axis_symmetry) :-                % the mirror has the same edges (Section 6.2)
    forall(( face(Name, Face, _), Name \== quad1 ),
           ( jaw_sim:side_view(right, Face, Mirror),
             edge_set(Face, S1),
             edge_set(Mirror, S2),
             S1 == S2 )).

test(quad1_is_not_symmetric, fail) :-
    face(quad1, Face, _),
    jaw_sim:side_view(right, Face, Mirror),
    edge_set(Face, S),
    edge_set(Mirror, S).

edge_set(Face, Set) :-
    findall(E, ( member([A, B], Face), msort([A, B], E0), maplist(norm_point, E0, E) ), Es),
    msort(Es, Set).

norm_point([X, Y], [X1, Y1]) :-
    X1 is round(X * 1000),
    Y1 is round(Y * 1000).

:- end_tests(jaw_faces).

:- begin_tests(jaw_ratings, [setup(jaw_reset), cleanup(jaw_reset)]).

rates(Shape, Rates) :-
    jaw_reset,
    jaw_setup([edges-[], shape-Shape]),
    param(jaw_agents, Agents),
    findall(A-R, ( member(A, Agents), A:rating(R) ), Rates).

order(Shape, Order) :-
    rates(Shape, Rates),
    param(jaw_agents, Agents),
    order_of(Agents, Rates, Order).

%   The order in which the controller would take them: the highest rated
%   first (the first in list order on a tie), then the next of the rest.
order_of([], _, []) :- !.
order_of(Agents, Rates, [Best|Order]) :-
    findall([A, R], ( member(A, Agents), memberchk(A-R, Rates) ), Rating),
    controller:choose_agent(Rating, Best),
    selectchk(Best, Agents, Rest),
    order_of(Rest, Rates, Order).

test(table_13_and_weights) :-
    rates([2, odd], Rates),
    memberchk(configA-A, Rates), jaw_close(A, 0.4 * 0.8 + 0.6 * 0.60),
    memberchk(configB-B, Rates), jaw_close(B, 0.4 * 0.6 + 0.6 * 0.55),
    memberchk(configC-C, Rates), jaw_close(C, 0.4 * 0.7 + 0.6 * 0.50),
    memberchk(configD-D, Rates), jaw_close(D, 0.4 * 0.5 + 0.6 * 0.55).

test(regular_odd_order, O == [configA, configC, configB, configD]) :-   % Tables 15, 17
    order([2, odd], O).
test(semi_regular_odd_order, O == [configA, configC, configB, configD]) :-
    order([1, odd], O).
test(regular_even_order, O == [configA, configC, configB, configD]) :-  % Table 16
    order([2, even], O).
test(irregular_odd_order, O == [configA, configC, configD, configB]) :-
    order([0, odd], O).
test(irregular_even_order, O == [configC, configA, configB, configD]) :-
    order([0, even], O).

test(table_14_step_below_the_bound) :-  % 0.05 < 1/15: the order survives
    forall(( opportunistic_sub_rating(configB, [2, P], OB),
             opportunistic_sub_rating(configC, [2, P], OC) ),
           OB - OC < 1/15).

:- end_tests(jaw_ratings).

:- begin_tests(jaw_agents, [setup(jaw_reset), cleanup(jaw_reset)]).

test(listing_26_pins, Pins == [[0, 0], [60, 2], [180, 2], [240, 2]]) :-
    jaw_setup([face-square1]),
    bb_get(configB:pins, Pins).

test(agent_may_not_read_the_true_face,
     [error(permission_error(access, actual_state, object:face))]) :-
    jaw_setup([face-square1]),
    configA:bb_get(object:face, _).

test(body_asserts_contacts) :-          % Listing 30: square 1, disc A at 11.5 degrees
    jaw_setup([face-square1]),          % (cycle 6): pins at 101.5 and 341.5 on the top and
    bb_put(rotary_angle, 11.5),         % right edges, the one at 221.5 inside
    agent_body(configA),
    bb_get(edge_contacts, Edge),
    bb_get(face_contacts, Face),
    findall(E, member([_, _, [E]], Edge), Es),
    Es == [3, 2],
    Face = [[[210, 2], _]].

test(right_disc_sees_the_mirror) :-     % quad1's left edge x = -1.6 is x = 1.6 for it
    jaw_setup([face-quad1, side-right]),
    jaw_sim:pin_contacts([[0, 1.65]], 0, [[_, _, [4]]], []).

:- end_tests(jaw_agents).

:- begin_tests(jaw_controller, [setup(jaw_reset), cleanup(jaw_reset)]).

test(square1_disc_a, [Outcome, N, Tried] == [grasp, 6, [configA]]) :-
    jaw_episode([face-square1], Outcome),
    bb_get(iter, N),
    jaw_summary(S),
    memberchk([discs_tried, Tried], S).

test(rotates_by_rstep) :-               % cycle k runs at (k - 1) * Rstep
    jaw_episode([face-square1], _),
    param(jaw_rstep, Rstep),
    jaw_trace_entries(Entries),
    forall(member(jaw_trace(K, run, configA, Angle, _, _, _), Entries),
           jaw_close(Angle, (K - 1) * Rstep)).

test(full_turns_and_the_cap) :-         % square 3: every disc turns fully (157 runs and the
    jaw_episode([face-square3], Outcome),   % drop: 158 cycles), A, C, B, D by rating
    Outcome == cycle_limit,
    bb_get(iter, 631),
    jaw_trace_entries(Entries),
    findall(K-A, member(jaw_trace(K, drop, A, _, _, _, _), Entries), Drops),
    Drops == [158-configA, 316-configC, 474-configB],
    memberchk(jaw_trace(475, run, configD, Start, _, _, _), Entries),
    Start =:= 0.0.

test(ends_when_no_agent_is_left, [Outcome, N] == [ended, 632]) :-
    jaw_episode([face-square3, max_cycles-1000], Outcome),
    bb_get(iter, N).

test(order_follows_the_ratings, Tried == [configC, configA, configB, configD]) :-
    face(square3, Edges, _),            % square 3 called irregular: Table 14 puts C first
    jaw_episode([edges-Edges, shape-[0, even]], _),
    jaw_summary(S),
    memberchk([discs_tried, Tried], S).

test(tie_goes_to_the_first_in_the_list, A == configA) :-
    jaw_setup([face-square1]),
    forall(member(X, [configA, configB, configC, configD]),
           ( bb_put(X:default, 0.5), bb_put(X:opportunistic, 0.5) )),
    jaw_choose([configA, configB, configC, configD], A, _).

test(triangle3_one_edge, [Outcome, D] == [grasp, 1]) :-   % Figure 59's caveat
    jaw_episode([face-triangle3], Outcome),
    jaw_summary(S),
    memberchk([distinct_edges, D], S).

:- end_tests(jaw_controller).

:- begin_tests(jaw_dual, [setup(jaw_reset), cleanup(jaw_reset)]).

test(quad1_needs_two_eos) :-            % Section 6.5.1: the shortcut fails, the dual grasps
    dual_episode([face-quad1], Outcome),
    Outcome == grasp,
    bb_get(dual:shortcut, Shortcut),
    memberchk([goal_met, false], Shortcut),
    bb_get(dual:verified, true).

test(symmetric_face_shortcut_holds) :-  % y-axis symmetry: -phi works for the right disc
    dual_episode([face-square2], grasp),
    bb_get(dual:shortcut, Shortcut),
    memberchk([goal_met, true], Shortcut),
    bb_get(dual:left, Left),
    bb_get(dual:right, Right),
    memberchk([rotary_angle, A], Left),
    memberchk([rotary_angle, A], Right).

:- end_tests(jaw_dual).
