:- module(ep3_agent, [find_foreign/3]).

/** <module> The ep3 agent: wrap grasp and shape matching (Listings 4-7, 23-24)

The behavioural agent that (i) coordinates the physical agents until the
hand wraps the object, every finger touching with links 2 and 3 (EP3,
Section 4.2), and (ii) verifies the estimated shapes with the six contact
points of the wrap (Listing 6).  Active in the shape matching period of the
info stage, until the shape is verified.

The skeleton of Listing 7:

    if <all fingers have made contact with the object>
    then if <wrap grasp has been achieved>
         then <verify shape grasped>            (Listing 6)
         else <stimulate finger agents>         (Listing 5)
    else <keep finger agents going>             (Listing 4)
*/

:- autoload(library(apply), [partition/4]).
:- autoload(library(lists), [member/2, reverse/2]).
:- autoload(library(yall), [(>>)/3]).
:- use_module(eos(ib), [bb_get/2, bb_put/2]).
:- use_module(eos(params), [named_setting/2, param/2]).
:- use_module(eos(agents), [agent_rating/2]).
:- use_module(eos(hand), [contact_points/1, finger_contact/2, increment/1,
                          reset_finger/1, set_opportunistic/2]).

%   ep3 acts in shape matching until the shape is verified, unless all it
%   would do is keep the fingers going when their sub-ratings are at
%   finger_keep_going already (Listing 1's triggering condition).

ep3:pre :-
    bb_get(stage, info),
    bb_get(shape_matching, true),
    \+ bb_get(shape_verify, true),
    (   params:named_setting(idle_agents, noop)  % the first pass: no more
    ->  true
    ;   forall(member(N, [1, 2, 3]), finger_contact(N, [true|_]))
    ->  true
    ;   param(finger_keep_going, O),
        member(Finger, [finger1, finger2, finger3]),
        \+ bb_get(Finger:opportunistic, O)
    ->  true
    ).

ep3:rating(Rating) :-
    agent_rating(ep3, Rating).

ep3:body :-
    increment(ep3:iterations),
    (   forall(member(N, [1, 2, 3]), finger_contact(N, [true|_]))
    ->  (   wrap_grasp
        ->  verify_shape
        ;   stimulate
        )
    ;   keep_going
    ).

%   Every finger touches with link 2 and link 3 (Figure 19).

wrap_grasp :-
    forall(member(N, [1, 2, 3]),
           ( finger_contact(N, [_, _, L2contact, L3contact]),
             L2contact \== [],
             L3contact \== []
           )).

%   Listing 4: keeping the finger agents going.

keep_going :-
    param(finger_keep_going, O),
    set_opportunistic(finger1, O),
    set_opportunistic(finger2, O),
    set_opportunistic(finger3, O).

%   Listing 5: stimulating the finger agents.  <lock joint3 of fingers> is
%   read as: a finger without the wrap contact starts over from open with
%   joint 3 straight, the underactuated finger's start (Figure 6(a)).

stimulate :-
    (   bb_get(ep3:iterations, 1)               % ep3 just started
    ->  true
    ;   forall(( member(N, [1, 2, 3]),
                 finger_contact(N, [_, _, L2contact, _]),
                 L2contact == [] ),
               reset_finger(N)),
        param(ep3_stimulate, Settings),
        forall(member(Agent-O, Settings), set_opportunistic(Agent, O))
    ).

%   Listing 6: verifying the shape grasped.

verify_shape :-
    bb_get(est_shape, EstimatedShapes),
    contact_points(Contacts),
    find_foreign(Contacts, EstimatedShapes, ForeignPts),
    bb_put(foreign_pts, ForeignPts),
    (   named_setting(eq16_count, readings)     % the first pass: EP1 readings only
    ->  true
    ;   contact_confidence(Contacts, EstimatedShapes, Confirmed),
        bb_put(est_shape, Confirmed)
    ),
    set_opportunistic(ep1, 1.0),
    set_opportunistic(ep3, 0.0),
    set_opportunistic(finger1, 0.0),
    set_opportunistic(finger3, 0.0),
    bb_put(shape_verify, true).

%!  contact_confidence(+Contacts, +EstShapes, -Confirmed) is det.
%
%   Equation (16): n is "the number of contacts of the hand with ShapeX",
%   and the confidence "is increased whenever the robotic hand comes in
%   contact with the object again" (seed lines 2379-2381, 2419).  Each
%   contact point of the wrap that a shape claims (Listing 24, in the order
%   of find_foreign/3: a point belongs to the first shape it satisfies) adds
%   c_d x c_i to that shape's confidence, c_i that of the class the shape was
%   postulated as.  The shape's parameters and readings stay as they are.
%   The named setting `eq16_count` = `readings` restores the first pass's
%   count, matched EP1 readings only (verify_shape/0 then skips this).

contact_confidence(_, [], []).
contact_confidence(Contacts, [Shape|Shapes], [Confirmed|Rest]) :-
    partition([Point]>>belongs(Point, Shape), Contacts, Claimed, Others),
    length(Claimed, N),
    Shape = [Class, Params, C0, Points],
    param(confidence_contact, Cd),
    param(confidence_reading, Readings),
    (   memberchk(Class-Ci, Readings)
    ->  true
    ;   Ci = 0
    ),
    C is C0 + N * Cd * Ci,
    Confirmed = [Class, Params, C, Points],
    contact_confidence(Others, Shapes, Rest).

%!  find_foreign(+Contacts, +EstShapes, -Foreign) is det.
%
%   Foreign is the list of the Contacts that satisfy the equation of none
%   of the EstShapes (Listings 23 and 24).

find_foreign(Contacts, [], Foreign) :-          % case (i): no shapes
    !,
    Foreign = Contacts.
find_foreign([], _EstShapes, Foreign) :-        % case (ii): no contacts
    !,
    Foreign = [].
find_foreign(Contacts, [Shape|NewEstShapes], Foreign) :-
    find_foreign_pts(Contacts, Shape, [], TempForeign),
    find_foreign(TempForeign, NewEstShapes, Foreign).

%   Listing 24: the points of Contacts that do not belong to Shape, in order.

find_foreign_pts([], _Shape, TempVar, Foreign) :-
    reverse(TempVar, Foreign).
find_foreign_pts([ContactPt|NewContacts], Shape, TempVar, Foreign) :-
    (   belongs(ContactPt, Shape)
    ->  NewTempVar = TempVar
    ;   NewTempVar = [ContactPt|TempVar]
    ),
    find_foreign_pts(NewContacts, Shape, NewTempVar, Foreign).

%   determine(ContactPt in Shape, Belonging): the point's distance from the
%   estimated surface is within foreign_tolerance of the radius.

belongs([X, Y, Z], [sphere, [Xc, Yc, Zc, R], _, _]) :-
    !,
    param(foreign_tolerance, Tol),
    D is sqrt((X - Xc)**2 + (Y - Yc)**2 + (Z - Zc)**2),
    abs(D - R) =< Tol * R.
belongs([X, Y, Z], [cylinder, [Xc, Yc, Zc, R, Axis], _, _]) :-
    !,
    param(foreign_tolerance, Tol),
    radial_distance(Axis, [X, Y, Z], [Xc, Yc, Zc], D),
    abs(D - R) =< Tol * R.

radial_distance(x, [_, Y, Z], [_, Yc, Zc], D) :-
    D is sqrt((Y - Yc)**2 + (Z - Zc)**2).
radial_distance(y, [X, _, Z], [Xc, _, Zc], D) :-
    D is sqrt((X - Xc)**2 + (Z - Zc)**2).
radial_distance(z, [X, Y, _], [Xc, Yc, _], D) :-
    D is sqrt((X - Xc)**2 + (Y - Yc)**2).
