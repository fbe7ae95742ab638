:- module(fingers, []).

/** <module> The finger agents finger1, finger2, finger3 (Listings 2 and 3)

Physical agents (Table 2), one per finger of the hand, identical in function
(Section 2.3.2).  In the info stage each finger is the underactuated finger
of Figure 6 (Listing 2): joint 2 closes with joint 3 held until link 2
touches, then joint 3 closes until link 3 touches; a finger whose link 3
touches first starts over and wakes the wrist.  In the grasp stage only the
fingertip may touch (Listing 3): a finger touching with link 1 or 2 starts
over and wakes the wrist; one touching with link 3 but not the fingertip
backs joint 2 off; one touching nothing closes joints 2 and 3.  Every
execution lowers the finger's own opportunistic sub-rating.

A finger acts in either stage; in the shape description period its
sub-rating is too low to win (Figure 27).
*/

:- use_module('../ib').
:- use_module('../params').
:- use_module('../agents').
:- use_module('../hand').

finger1:pre :- fingers:finger_pre.
finger1:rating(Rating) :- agent_rating(finger1, Rating).
finger1:body :- fingers:finger_body(1).

finger2:pre :- fingers:finger_pre.
finger2:rating(Rating) :- agent_rating(finger2, Rating).
finger2:body :- fingers:finger_body(2).

finger3:pre :- fingers:finger_pre.
finger3:rating(Rating) :- agent_rating(finger3, Rating).
finger3:body :- fingers:finger_body(3).

finger_pre :-
    bb_get(stage, S),
    memberchk(S, [info, grasp]).

finger_body(N) :-
    bb_get(stage, Stage),
    finger_contact(N, [_Status, L1contact, L2contact, L3contact]),
    stage_body(Stage, N, L1contact, L2contact, L3contact),
    finger_agent(N, Finger),
    param(finger_decay, Decay),
    decay_opportunistic(Finger, Decay).

%   Listing 2: the info stage.

stage_body(info, N, _L1contact, L2contact, L3contact) :-
    (   L2contact \== [], L3contact == []       % only link 2 has made contact
    ->  actuation(N, [A2, A3]),
        param(joint_step, Step),
        NewA3 is A3 + Step,
        set_actuation(N, A2, NewA3)
    ;   L2contact == [], L3contact \== []       % only link 3 has made contact
    ->  start_over(N)
    ;   L2contact == [], L3contact == []        % neither has made contact
    ->  actuation(N, [A2, A3]),
        param(joint_step, Step),
        param(joint_limit, Limit),
        (   A2 + Step =< Limit
        ->  NewA2 is A2 + Step,
            set_actuation(N, NewA2, A3)
        ;   start_over(N)                       % closed on nothing
        )
    ;   true                                    % links 2 and 3: done
    ).

%   Listing 3: the grasp stage.

stage_body(grasp, N, L1contact, L2contact, L3contact) :-
    (   ( L1contact \== [] ; L2contact \== [] ) % link 1 or link 2 touches
    ->  start_over(N)
    ;   L3contact \== []                        % link 3 touches
    ->  atom_concat(tip, N, TipLabel),
        bb_get(TipLabel, TipContact),
        (   TipContact =:= 1                    % fingertip contact: done
        ->  true
        ;   actuation(N, [A2, A3]),             % back joint 2 off
            param(joint_back_step, Back),
            (   A2 - Back >= 0
            ->  NewA2 is A2 - Back,
                set_actuation(N, NewA2, A3)
            ;   start_over(N)                   % joint 2 is open already
            )
        )
    ;   actuation(N, [A2, A3]),                 % no contact: close
        param(grasp_joint_step, Step),
        param(joint_limit, Limit),
        (   A2 + Step =< Limit
        ->  NewA2 is A2 + Step,
            NewA3 is A3 + Step,
            set_actuation(N, NewA2, NewA3)
        ;   start_over(N)                       % closed on nothing
        )
    ).

%   Reset the finger and increase the wrist's opportunistic sub-rating.

start_over(N) :-
    reset_finger(N),
    param(wrist_raise, Raise),
    raise_opportunistic(wrist, Raise).
