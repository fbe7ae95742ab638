:- module(wrist_agent, []).

/** <module> The wrist agent (Tables 3 and 4)

The physical agent that moves the wrist up/down, forward/backward and
left/right (Section 2.3.2).  It writes `wrist_target`; the wrist simulation
module (Listing 20) moves the wrist there at the end of the cycle.

Directions, in the hand's frame: forward is +x (toward the object, the
approach vector (x, 0, 0) of Figure 9), up is +z, right is -y (the side of
finger 1): seen from the hand looking along +x with z up, -y is on the right,
as in Table 5 ("right: Ymax < Yo") and Figure 39's "-Y axis".

Info stage (Table 3), the first rule that holds:
  backward if the wrist touches the object;
  up if finger 3 is much more actuated than finger 1 or finger 2;
  down if finger 1 or finger 2 is much more actuated than finger 3;
  right if finger 2 is much more actuated than finger 1;
  left if finger 1 is much more actuated than finger 2;
  forward otherwise: the wrist propels the hand toward the object so that
  the fingers can wrap around it (Section 4.5; see docs/fidelity.md,
  Table 3, for the reading of the forward row).
Actuation is compared only between fingers whose contact status is true.
The left/right rows are swapped against Table 3 as printed: a finger curls
further before it touches when the object lies farther from its plane, so
finger 2 (+y) much more actuated means the object lies toward finger 1 (-y,
right), and the printed "left" would move the hand away from it (see
docs/fidelity.md, Table 3).

Grasp stage (Table 4), about the estimated centre of the grasped object:
  backward if the wrist touches the object (as in the info stage);
  up/down if the wrist is off-centre to the bottom/top;
  forward if the grasp plane (the y-z plane through the mean fingertip x)
  is in front of the object's centre (x < Xo), backward if it is behind
  it (x > Xo);
  left/right if the wrist is off-centre to the right/left.
"Behind" is read as Table 5 reads it ("behind: Xmin > Xo", farther from the
hand), so the forward and backward rows are swapped against Table 4 as
printed ("forward if the grasp plane is behind the center"), as Table 3's
left and right rows are: as printed the wrist would push the plane further
past the centre (the baseline then never grasps; docs/fidelity.md, Table 4).

After a move the wrist lowers its own opportunistic sub-rating.
*/

:- use_module(eos(ib), [bb_get/2, bb_put/2]).
:- use_module(eos(params), [named_setting/2, param/2]).
:- use_module(eos(agents), [agent_rating/2]).
:- use_module(eos(hand), [actuation/2, best_shape/1, decay_opportunistic/2,
                          finger_contact/2]).

%   The wrist acts in the shape matching period of the info stage and in
%   the grasp stage (Section 2.3.2: "in either stage"; Listing 12 prints
%   only the form of a pre-condition, see docs/fidelity.md).

%   It acts only when Table 3 or 4 gives it a move (Listing 1's
%   triggering condition): in the grasp stage, not when the hand is centred
%   on the object within centre_tolerance (no row of Table 4 holds).

wrist:pre :-
    bb_get(stage, S),
    (   S == grasp
    ->  true
    ;   S == info,
        bb_get(shape_matching, true)
    ),
    (   params:named_setting(idle_agents, noop)  % the first pass: a no-op move
    ->  true
    ;   direction(S, Direction),
        Direction \== none
    ).

wrist:rating(Rating) :-
    agent_rating(wrist, Rating).

wrist:body :-
    bb_get(stage, Stage),
    direction(Stage, Direction),
    move(Stage, Direction),
    param(wrist_decay, Decay),
    decay_opportunistic(wrist, Decay).

direction(_, backward) :-
    bb_get(wrist_contact, [true, _]),
    !.
direction(info, Direction) :-
    !,
    info_direction(Direction).
direction(grasp, Direction) :-
    grasp_direction(Direction).

%   Table 3.  Each finger's curl (A2 + A3) is read once, `none` for a
%   finger whose contact status is not true, and the rows are tried in
%   order on those three values.

info_direction(Direction) :-
    param(much_more, Much),
    curl(1, C1),
    curl(2, C2),
    curl(3, C3),
    info_row(C1, C2, C3, Much, Direction).

info_row(C1, C2, C3, Much, up) :-
    (   much_more(C3, C1, Much)
    ;   much_more(C3, C2, Much)
    ),
    !.
info_row(C1, C2, C3, Much, down) :-
    (   much_more(C1, C3, Much)
    ;   much_more(C2, C3, Much)
    ),
    !.
info_row(C1, C2, _, Much, right) :-
    much_more(C2, C1, Much),
    !.
info_row(C1, C2, _, Much, left) :-
    much_more(C1, C2, Much),
    !.
info_row(_, _, _, _, forward).

%   much_more(+CurlM, +CurlN, +Much): finger M is much more actuated than
%   finger N, both in contact.

much_more(CurlM, CurlN, Much) :-
    number(CurlM),
    number(CurlN),
    CurlM - CurlN > Much.

curl(N, Curl) :-
    (   finger_contact(N, [true|_]),
        actuation(N, [A2, A3])
    ->  Curl is A2 + A3
    ;   Curl = none
    ).

%   Table 4.

grasp_direction(Direction) :-
    best_shape([_Class, [Xo, Yo, Zo|_], _, _]),
    bb_get(wrist_coord, [_Wx, Wy, Wz]),
    param(centre_tolerance, Tol),
    grasp_plane(PlaneX),
    (   Wz < Zo - Tol
    ->  Direction = up
    ;   Wz > Zo + Tol
    ->  Direction = down
    ;   PlaneX < Xo - Tol                       % the plane in front of the centre
    ->  plane_direction(front, Direction)
    ;   PlaneX > Xo + Tol                       % the plane behind the centre
    ->  plane_direction(behind, Direction)
    ;   Wy > Yo + Tol                           % off-centre to the left
    ->  Direction = right
    ;   Wy < Yo - Tol                           % off-centre to the right
    ->  Direction = left
    ;   Direction = none
    ),
    !.
grasp_direction(none).

%!  grasp_plane(-X) is det.
%
%   The grasp plane is kept parallel to the y-z plane (Section 2.3.2, tip
%   agent); it lies at the mean x of the three fingertips.

:- public grasp_plane/1.

%   plane_direction(+Where, -Direction): Table 4's forward/backward rows with
%   Table 5's "behind" (x > Xo), or as printed (named setting
%   `table4_behind` = `printed`: forward if the plane is behind the centre).

plane_direction(front, Direction) :-
    (   named_setting(table4_behind, printed)
    ->  Direction = backward
    ;   Direction = forward
    ).
plane_direction(behind, Direction) :-
    (   named_setting(table4_behind, printed)
    ->  Direction = forward
    ;   Direction = backward
    ).

grasp_plane(X) :-
    bb_get(f1_coord, [X1|_]),
    bb_get(f2_coord, [X2|_]),
    bb_get(f3_coord, [X3|_]),
    X is (X1 + X2 + X3) / 3.

move(Stage, Direction) :-
    (   Stage == grasp
    ->  param(grasp_wrist_step, Step)
    ;   param(wrist_step, Step)
    ),
    step_vector(Direction, Step, Delta),
    bb_get(wrist_target, [Wx, Wy, Wz]),
    Delta = [Dx, Dy, Dz],
    Wx1 is Wx + Dx,
    Wy1 is Wy + Dy,
    Wz1 is Wz + Dz,
    bb_put(wrist_target, [Wx1, Wy1, Wz1]),
    bb_put(wrist:direction, Direction).

step_vector(forward, S, [S, 0, 0]).
step_vector(backward, S, [M, 0, 0]) :- M is -S.
step_vector(up, S, [0, 0, S]).
step_vector(down, S, [0, 0, M]) :- M is -S.
step_vector(left, S, [0, S, 0]).
step_vector(right, S, [0, M, 0]) :- M is -S.
step_vector(none, _, [0, 0, 0]).
