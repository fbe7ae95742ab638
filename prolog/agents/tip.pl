:- module(tip_agent, []).

/** <module> The tip agent: the grasp plane and the grasp triangle (Listing 8)

The behavioural agent of the grasp stage (Section 2.3.2, Section 4.6).
Task (i): if the grasp plane, kept parallel to the y-z plane, does not pass
through the centre of the object, wake the wrist (Listing 14:
`if(GraspPlane, true, bb_put(wrist:opportunistic, 0.7))`).  Task (ii): set
each finger's opportunistic sub-rating from the offset of its grasp-triangle
angle from the optimum 60 degrees (Listing 8):

    rateK = 1 - absolute(angleK - 60) / 60,  fingerK:opportunistic = rateK.

The triangle's corners are the three fingertips (Figure 7).
*/

:- use_module('../ib').
:- use_module('../params').
:- use_module('../agents').
:- use_module('../hand').

tip:pre :-
    bb_get(stage, grasp).

tip:rating(Rating) :-
    agent_rating(tip, Rating).

tip:body :-
    tip_agent:grasp_plane_task,
    tip_agent:grasp_triangle_task,
    param(tip_decay, Decay),
    decay_opportunistic(tip, Decay).

grasp_plane_task :-
    best_shape([_Class, [Xo|_], _, _]),
    wrist_agent:grasp_plane(PlaneX),
    param(centre_tolerance, Tol),
    (   abs(PlaneX - Xo) =< Tol
    ->  GraspPlane = true
    ;   GraspPlane = false
    ),
    bb_put(grasp_plane, GraspPlane),
    (   GraspPlane == true
    ->  true
    ;   bb_put(wrist:opportunistic, 0.7)
    ).

grasp_triangle_task :-
    bb_get(f1_coord, P1),
    bb_get(f2_coord, P2),
    bb_get(f3_coord, P3),
    (   catch(foreign:grasp_triangle(P1, P2, P3, [Angle1, Angle2, Angle3]),
              error(python_error(_, 'ValueError', _), _),
              fail)
    ->  Rate1 is 1 - abs(Angle1 - 60) / 60,
        Rate2 is 1 - abs(Angle2 - 60) / 60,
        Rate3 is 1 - abs(Angle3 - 60) / 60,
        bb_put(finger1:opportunistic, Rate1),
        bb_put(finger2:opportunistic, Rate2),
        bb_put(finger3:opportunistic, Rate3)
    ;   true                                    % the tips are collinear
    ).
