:- module(tip_agent, []).

/** <module> The tip agent: the grasp plane and the grasp triangle (Listing 8)

The behavioural agent of the grasp stage (Section 2.3.2, Section 4.6).
Task (i): if the grasp plane, kept parallel to the y-z plane, does not pass
through the centre of the object, wake the wrist (Listing 14:
`if(GraspPlane, true, bb_put(wrist:opportunistic, 0.7))`).  Task (ii): set
each finger's opportunistic sub-rating from the offset of its grasp-triangle
angle from the optimum 60 degrees (Listing 8):

    rateK = 1 - absolute(angleK - 60) / 60,  fingerK:opportunistic = rateK,

kept at 0 for an angle above 120 degrees (Equation (II-3): 0 =< P =< 1).

The triangle's corners are the three fingertips (Figure 7).
*/

:- autoload(library(lists), [append/3, member/2]).
:- use_module(eos(ib), [bb_get/2, bb_put/2]).
:- use_module(eos(params), [named_setting/2, param/2]).
:- use_module(eos(agents), [agent_rating/2]).
:- use_module(eos(hand), [best_shape/1, decay_opportunistic/2]).

%   tip acts when one of its tasks would change something: the grasp plane
%   found to pass through the centre or not, the wrist to wake, a finger's
%   sub-rating to set (Listing 1's triggering condition).

tip:pre :-
    bb_get(stage, grasp),
    (   params:named_setting(idle_agents, noop)  % the first pass: the stage alone
    ->  true
    ;   tip_triggered
    ).

tip_triggered :-
    updates(Updates),
    member(Label-Value, Updates),
    \+ ( bb_get(Label, Old),
         Old == Value
       ),
    !.

tip:rating(Rating) :-
    agent_rating(tip, Rating).

tip:body :-
    updates(Updates),
    forall(member(Label-Value, Updates), bb_put(Label, Value)),
    param(tip_decay, Decay),
    decay_opportunistic(tip, Decay).

%   updates(-Updates): the Label-Value pairs tasks (i) and (ii) write.

updates(Updates) :-
    grasp_plane_task(Plane),
    grasp_triangle_task(Triangle),
    append(Plane, Triangle, Updates).

%   Task (i), Listing 14: if(GraspPlane, true, bb_put(wrist:opportunistic, 0.7)).

grasp_plane_task(Updates) :-
    best_shape([_Class, [Xo|_], _, _]),
    wrist_agent:grasp_plane(PlaneX),
    param(centre_tolerance, Tol),
    (   abs(PlaneX - Xo) =< Tol
    ->  Updates = [grasp_plane-true]
    ;   Updates = [grasp_plane-false, (wrist:opportunistic)-0.7]
    ).

%   Task (ii), Listing 8.

%   The angles are kept (`$tip_triangle`) while the fingertips stay where
%   they are, since the pre-condition asks every cycle: a memo of a pure
%   function of IB values, kept beside the IB in a global variable that
%   ib_reset/0 forgets (ib:memo_key/1), not an IB change.

:- multifile ib:memo_key/1.

ib:memo_key('$tip_triangle').

grasp_triangle_task(Updates) :-
    bb_get(f1_coord, P1),
    bb_get(f2_coord, P2),
    bb_get(f3_coord, P3),
    (   nb_current('$tip_triangle', [P1, P2, P3]-Updates0)
    ->  Updates = Updates0
    ;   triangle_rates(P1, P2, P3, Updates),
        nb_setval('$tip_triangle', [P1, P2, P3]-Updates)
    ).

triangle_rates(P1, P2, P3, Updates) :-
    (   catch(foreign:grasp_triangle(P1, P2, P3, [Angle1, Angle2, Angle3]),
              error(python_error(_, 'ValueError', _), _),
              fail)
    ->  rate(Angle1, Rate1),
        rate(Angle2, Rate2),
        rate(Angle3, Rate3),
        Updates = [ (finger1:opportunistic)-Rate1,
                    (finger2:opportunistic)-Rate2,
                    (finger3:opportunistic)-Rate3 ]
    ;   Updates = []                            % the tips are collinear
    ).

%   rateK = 1 - absolute(angleK - 60) / 60, kept within the bounds of
%   Equation (II-3), 0 =< P =< 1: an angle above 120 degrees rates 0, not
%   below it (a sub-rating is a probability, Section 2.4).

%   The named setting `rating_clamp` = `none` restores the first pass's
%   unbounded rate.

rate(Angle, Rate) :-
    (   named_setting(rating_clamp, none)
    ->  Rate is 1 - abs(Angle - 60) / 60
    ;   Rate is max(0.0, 1 - abs(Angle - 60) / 60)
    ).
