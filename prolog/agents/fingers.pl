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

:- use_module(eos(ib), [bb_get/2]).
:- use_module(eos(params), [named_setting/2, param/2]).
:- use_module(eos(agents), [agent_rating/2]).
:- use_module(eos(hand), [actuation/2, decay_opportunistic/2,
                          finger_agent/2, finger_angles/2, finger_contact/2,
                          open_angles/2, raise_opportunistic/2,
                          reset_finger/1, set_actuation/3, tip_status/2]).

finger1:pre :- finger_pre(1).
finger1:rating(Rating) :- agent_rating(finger1, Rating).
finger1:body :- finger_body(1).

finger2:pre :- finger_pre(2).
finger2:rating(Rating) :- agent_rating(finger2, Rating).
finger2:body :- finger_body(2).

finger3:pre :- finger_pre(3).
finger3:rating(Rating) :- agent_rating(finger3, Rating).
finger3:body :- finger_body(3).

%   A finger acts in either stage (Section 2.3.2) when Listing 2 or 3 gives
%   it something to do (Listing 1's triggering condition): not when its
%   links 2 and 3 touch in the info stage, nor when its fingertip touches in
%   the grasp stage, nor when the move would leave everything as it is (a
%   joint at its limit; a start over of an open finger with the wrist's
%   sub-rating at 1.0).

finger_pre(N) :-
    bb_get(stage, Stage),
    memberchk(Stage, [info, grasp]),
    (   named_setting(idle_agents, noop)        % the first pass: the stage alone
    ->  true
    ;   finger_action(Stage, N, Action),
        effective(N, Action)
    ).

finger_body(N) :-
    bb_get(stage, Stage),
    finger_action(Stage, N, Action),
    act(Action, N),
    finger_agent(N, Finger),
    param(finger_decay, Decay),
    decay_opportunistic(Finger, Decay).

finger_action(Stage, N, Action) :-
    finger_contact(N, [_Status, L1contact, L2contact, L3contact]),
    stage_action(Stage, N, L1contact, L2contact, L3contact, Action).

%   Listing 2: the info stage.

stage_action(info, N, _L1contact, L2contact, L3contact, Action) :-
    (   L2contact \== [], L3contact == []      % only link 2 has made contact
    ->  actuation(N, [A2, A3]),
        param(joint_step, Step),
        NewA3 is A3 + Step,
        Action = actuate(A2, NewA3)
    ;   L2contact == [], L3contact \== []      % only link 3 has made contact
    ->  Action = start_over
    ;   L2contact == [], L3contact == []        % neither has made contact
    ->  actuation(N, [A2, A3]),
        param(joint_step, Step),
        param(joint_limit, Limit),
        (   A2 + Step =< Limit
        ->  NewA2 is A2 + Step,
            Action = actuate(NewA2, A3)
        ;   Action = start_over                 % closed on nothing
        )
    ;   Action = none                           % links 2 and 3: done
    ).

%   Listing 3: the grasp stage.

stage_action(grasp, N, L1contact, L2contact, L3contact, Action) :-
    (   ( L1contact \== [] ; L2contact \== [] ) % link 1 or link 2 touches
    ->  Action = start_over
    ;   L3contact \== []                       % link 3 touches
    ->  tip_status(N, TipContact),             % tipN
        (   TipContact =:= 1                    % fingertip contact: done
        ->  Action = none
        ;   actuation(N, [A2, A3]),             % back joint 2 off
            param(joint_back_step, Back),
            (   A2 - Back >= 0
            ->  NewA2 is A2 - Back,
                Action = actuate(NewA2, A3)
            ;   Action = start_over             % joint 2 is open already
            )
        )
    ;   actuation(N, [A2, A3]),                 % no contact: close
        param(grasp_joint_step, Step),
        param(joint_limit, Limit),
        (   A2 + Step =< Limit
        ->  NewA2 is A2 + Step,
            NewA3 is A3 + Step,
            Action = actuate(NewA2, NewA3)
        ;   Action = start_over                 % closed on nothing
        )
    ).

act(actuate(A2, A3), N) :-
    set_actuation(N, A2, A3).
act(start_over, N) :-
    start_over(N).
act(none, _).

%   effective(+N, +Action): Action changes the IB.

effective(N, actuate(A2, A3)) :-
    param(joint_limit, Limit),
    actuation(N, [B2, B3]),
    (   B2 =\= max(0, min(Limit, A2))
    ;   B3 =\= max(0, min(Limit, A3))
    ),
    !.
effective(N, start_over) :-
    (   open_angles(N, Open),
        finger_angles(N, Angles),               % fN_angles
        Angles \== Open
    ->  true
    ;   bb_get(wrist:opportunistic, WristO),
        WristO < 1.0
    ).

%   Reset the finger and increase the wrist's opportunistic sub-rating.

start_over(N) :-
    reset_finger(N),
    param(wrist_raise, Raise),
    raise_opportunistic(wrist, Raise).
