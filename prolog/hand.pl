:- module(hand,
          [ finger_agent/2,             % ?N, ?Agent
            finger_label/3,             % +N, +Name, -Label
            open_angles/2,              % +N, -Angles
            actuation/2,                % +N, -[A2, A3]
            set_actuation/3,            % +N, +A2, +A3
            reset_finger/1,             % +N
            finger_contact/2,           % +N, -[Status, L1, L2, L3]
            finger_angles/2,            % +N, -[Theta1, Theta2, Theta3]
            tip_status/2,               % +N, -Tip
            contact_points/1,           % -Points
            contact_point/1,            % -Point
            raise_opportunistic/2,      % +Agent, +Amount
            decay_opportunistic/2,      % +Agent, +Factor
            set_opportunistic/2,        % +Agent, +Value
            best_shape/1,               % -Shape
            best_confidence/1,          % -Confidence
            increment/1                 % +Label
          ]).

/** <module> What the hand's agents share

Perceived state only: the fingers' angles and contacts as the simulation
modules wrote them, and the agents' sub-ratings.  Joint angles are kept as
the thesis's `fN_angles` `[Theta1, Theta2, Theta3]` in degrees (Listing 17);
the agents reason in *actuation*, degrees of curl away from the open, straight
finger: for the elbow-up fingers 1 and 2 `Theta = 360 - Actuation`, for the
elbow-down finger 3 `Theta = Actuation` (Appendix I).  "Increase" a joint
(Listings 2 and 3) means actuate it more.
*/

:- autoload(library(lists), [member/2]).
:- use_module(ib, [bb_get/2, bb_put/2]).
:- use_module(params, [named_setting/2, param/2]).

%!  finger_agent(?N, ?Agent) is nondet.

finger_agent(1, finger1).
finger_agent(2, finger2).
finger_agent(3, finger3).

%!  finger_label(+N, +Name, -Label) is det.
%
%   The IB label `fN_Name` of finger N (Listings 17-19).

finger_label(N, Name, Label) :-
    label(N, Name, Label),
    !.

label(1, angles, f1_angles).
label(2, angles, f2_angles).
label(3, angles, f3_angles).
label(1, contact, f1_contact).
label(2, contact, f2_contact).
label(3, contact, f3_contact).
label(1, coord, f1_coord).
label(2, coord, f2_coord).
label(3, coord, f3_coord).
label(1, joint_coord, f1_joint_coord).
label(2, joint_coord, f2_joint_coord).
label(3, joint_coord, f3_joint_coord).
label(1, locked, f1_locked).
label(2, locked, f2_locked).
label(3, locked, f3_locked).

%!  open_angles(+N, -Angles) is det.
%
%   The open, straight finger: the reset of Listings 2 and 3.

open_angles(3, [0, 0, 0]) :- !.
open_angles(_, [0, 360, 360]).

%!  actuation(+N, -Actuation) is det.
%
%   Actuation is `[A2, A3]`, the curl of joints 2 and 3 in degrees.

actuation(N, [A2, A3]) :-
    finger_angles(N, [_, T2, T3]),
    (   N =:= 3
    ->  A2 = T2,
        A3 = T3
    ;   A2 is 360 - T2,
        A3 is 360 - T3
    ).

%!  set_actuation(+N, +A2, +A3) is det.
%
%   Write finger N's angles for the actuation [A2, A3], clamped to
%   [0, joint_limit].

set_actuation(N, A2, A3) :-
    param(joint_limit, Limit),
    B2 is max(0, min(Limit, A2)),
    B3 is max(0, min(Limit, A3)),
    finger_angles(N, [T1, _, _]),
    (   N =:= 3
    ->  put_finger_angles(N, [T1, B2, B3])
    ;   T2 is 360 - B2,
        T3 is 360 - B3,
        put_finger_angles(N, [T1, T2, T3])
    ).

%!  reset_finger(+N) is det.
%
%   Open finger N: `[Reset1, Reset2, Reset3]` of Listings 2 and 3.

reset_finger(N) :-
    open_angles(N, Angles),
    put_finger_angles(N, Angles).

%!  finger_angles(+N, -Angles) is semidet.
%!  tip_status(+N, -Tip) is semidet.
%
%   Finger N's `fN_angles` and `tipN` (sim.pl).  Each label is written out,
%   so that it is resolved when this file is compiled (ib.pl), as
%   finger_contact/2's; put_finger_angles/2 writes `fN_angles`.  Fail if
%   the label has no value or N is not 1, 2 or 3.

finger_angles(1, Angles) :-
    bb_get(f1_angles, Angles).
finger_angles(2, Angles) :-
    bb_get(f2_angles, Angles).
finger_angles(3, Angles) :-
    bb_get(f3_angles, Angles).

tip_status(1, Tip) :-
    bb_get(tip1, Tip).
tip_status(2, Tip) :-
    bb_get(tip2, Tip).
tip_status(3, Tip) :-
    bb_get(tip3, Tip).

put_finger_angles(1, Angles) :-
    bb_put(f1_angles, Angles).
put_finger_angles(2, Angles) :-
    bb_put(f2_angles, Angles).
put_finger_angles(3, Angles) :-
    bb_put(f3_angles, Angles).

%!  finger_contact(+N, -Contact) is det.
%
%   Contact is `fN_contact`: `[Status, Link1, Link2, Link3]` (Listing 19),
%   `[fail, [], [], []]` before the first simulation.

finger_contact(1, Contact) :-                  % each label written out: resolved
    !,                                          % when this file is compiled (ib.pl)
    (   bb_get(f1_contact, Contact0)
    ->  Contact = Contact0
    ;   Contact = [fail, [], [], []]
    ).
finger_contact(2, Contact) :-
    !,
    (   bb_get(f2_contact, Contact0)
    ->  Contact = Contact0
    ;   Contact = [fail, [], [], []]
    ).
finger_contact(3, Contact) :-
    !,
    (   bb_get(f3_contact, Contact0)
    ->  Contact = Contact0
    ;   Contact = [fail, [], [], []]
    ).
finger_contact(N, Contact) :-
    finger_label(N, contact, Label),
    (   bb_get(Label, Contact0)
    ->  Contact = Contact0
    ;   Contact = [fail, [], [], []]
    ).

%!  contact_points(-Points) is det.
%
%   Every point where a link of a finger touches an object, fingers 1 to 3
%   and links 1 to 3 in order (contact_pts of Listing 21).

contact_points(Points) :-
    findall(Point,
            contact_point(Point),
            Points).

%!  contact_point(-Point) is nondet.
%
%   Point is a point where a link of a finger touches an object, in the
%   order of contact_points/1, which holds them all; `\+ \+
%   contact_point(_)` asks whether there is one without collecting them.

contact_point(Point) :-
    member(N, [1, 2, 3]),
    finger_contact(N, [_ | Links]),
    member(Link, Links),
    member([_Shape, Point], Link).

%!  raise_opportunistic(+Agent, +Amount) is det.
%
%   increase(...) of Listings 2 and 3: add Amount, at most 1.0.

raise_opportunistic(Agent, Amount) :-
    bb_get(Agent:opportunistic, O0),
    O is min(1.0, O0 + Amount),
    bb_put(Agent:opportunistic, O).

%!  decay_opportunistic(+Agent, +Factor) is det.
%
%   decrease(...) of Listings 2 and 3, printed without a rule (seed lines
%   1124, 1160).  The named setting `decrease_rule`: `factor` multiplies by
%   Factor; `step` subtracts what Factor takes from a full sub-rating,
%   1 - Factor, floored at 0 ((II-3) bounds a sub-rating at 0), the mirror
%   of increase/2's capped addition.

decay_opportunistic(Agent, Factor) :-
    bb_get(Agent:opportunistic, O0),
    (   named_setting(decrease_rule, step)
    ->  O is max(0.0, O0 - (1 - Factor))
    ;   O is O0 * Factor
    ),
    bb_put(Agent:opportunistic, O).

%!  set_opportunistic(+Agent, +Value) is det.

set_opportunistic(Agent, Value) :-
    bb_put(Agent:opportunistic, Value).

%!  best_shape(-Shape) is semidet.
%
%   Shape is the estimated shape of highest confidence,
%   `[Class, Params, Confidence, OldContactPoints]`; the first on a tie.
%   Fails if there is none.

best_shape(Shape) :-
    bb_get(est_shape, Shapes),
    Shapes \== [],
    best_of(Shapes, Shape).

best_of([Shape|Shapes], Best) :-
    best_of(Shapes, Shape, Best).

best_of([], Best, Best).
best_of([Shape|Shapes], Best0, Best) :-         % foldl/4 of better/3, without
    better(Shape, Best0, Best1),                % its meta-call per shape
    best_of(Shapes, Best1, Best).

better(Shape, Best0, Best) :-
    Shape = [_, _, C, _],
    Best0 = [_, _, C0, _],
    (   C > C0
    ->  Best = Shape
    ;   Best = Best0
    ).

%!  best_confidence(-Confidence) is det.
%
%   The highest confidence of the estimated shapes, 0 if there are none.

best_confidence(Confidence) :-
    (   best_shape([_, _, Confidence0, _])
    ->  Confidence = Confidence0
    ;   Confidence = 0
    ).

%!  increment(+Label) is det.
%
%   Add one to the counter Label (0 if it has no value).

increment(Label) :-
    (   bb_get(Label, N0)
    ->  true
    ;   N0 = 0
    ),
    N is N0 + 1,
    bb_put(Label, N).
