:- module(ep1_set_agent, []).

/** <module> The ep1_set agent: the next EP1 contact point (Listing 9)

A task agent of the info stage.  Unless the number of EP1 probes is a
multiple of 3 the next contact point is sought in the horizontal direction
(+y or -y), else in the vertical direction (+z or -z), on whichever side the
next contact can be found (Figure 8):

    remainder = remainder_of(#EP1_probes / 3),
    if remainder = 0
    then <find new point above/below - vertical move>
    else <find new point in z-plane - horizontal move>

The probing finger's fingertip slides to the new point (the simulated sensor
sim:probe_slide/4 says where it touches) and the wrist follows it, so that the
finger touches there at the end of the cycle.  The agent keeps going in the
same direction along each axis until the object ends, then turns back.
*/

:- autoload(library(lists), [member/2]).
:- use_module(eos(ib), [bb_get/2, bb_put/2]).
:- use_module(eos(params), [param/2]).
:- use_module(eos(agents), [agent_rating/2]).
:- use_module(eos(hand), [finger_contact/2]).
:- use_module(eos(sim), [probe_slide/4]).

%   ep1_set acts when there is a next point to find: a finger touches with
%   link 3 and its fingertip can slide to a new contact along one of the
%   axis's two directions (Listing 1's triggering condition; with nothing
%   to slide on its body would do nothing).  Its period (the named setting
%   `ep1_set_period`): `info`, the whole info stage; `description`, shape
%   description only (Figure 2, seed lines 836-837; "shape description is a
%   regular alternation among three agents: ep1, post-shape and ep1-set",
%   2852-2857), so that it fails once orientation has begun shape matching.

ep1_set:pre :-
    bb_get(stage, info),
    in_period,
    (   params:named_setting(idle_agents, noop)  % the first pass: the stage alone
    ->  true
    ;   plan(_)
    ).

ep1_set:rating(Rating) :-
    agent_rating(ep1_set, Rating).

ep1_set:body :-
    (   plan(slide(Axis, Sign, Contact, NewPoint))
    ->  direction_label(Axis, Label),
        bb_put(Label, Sign),
        follow(Contact, NewPoint)
    ;   params:named_setting(idle_agents, noop)  % the first pass: nothing to
    ->  turn_back                 % slide on, yet it turned back
    ;   true                                    % nothing to slide on
    ),
    bb_put(ep1_set:opportunistic, 0.0).

in_period :-
    (   params:named_setting(ep1_set_period, description)
    ->  \+ bb_get(shape_matching, true)
    ;   true
    ).

%   plan(-Slide): the move Listing 9 picks now, `slide(Axis, Sign, Contact,
%   NewPoint)`.  Fails if there is none.  The sensor's answer is kept
%   (`$ep1_set_plan`) for as long as the contact and the direction are the
%   same, since the pre-condition asks it every cycle: a memo of a pure
%   function of IB values, kept beside the IB in a global variable that
%   ib_reset/0 forgets (ib:memo_key/1), not an IB change.

:- multifile ib:memo_key/1.

ib:memo_key('$ep1_set_plan').

plan(Slide) :-
    (   bb_get(ep1:probes, Probes)
    ->  true
    ;   Probes = 0
    ),
    Remainder is Probes mod 3,
    (   Remainder =:= 0
    ->  Axis = z                                % vertical move
    ;   Axis = y                                % horizontal move
    ),
    probing_tip(Contact),
    direction_label(Axis, Label),
    (   bb_get(Label, Sign0)
    ->  true
    ;   Sign0 = 1
    ),
    Key = [Axis, Sign0, Contact],
    (   nb_current('$ep1_set_plan', Key-Slide0)
    ->  true
    ;   (   next_point(Axis, Sign0, Contact, Sign, NewPoint)
        ->  Slide0 = slide(Axis, Sign, Contact, NewPoint)
        ;   Slide0 = none
        ),
        nb_setval('$ep1_set_plan', Key-Slide0)
    ),
    Slide0 \== none,
    Slide = Slide0.

%   turn_back: what the first pass's body did with nothing to slide on
%   (named setting `idle_agents` = `noop`): if a finger touches with link 3,
%   the direction along the axis is reversed, since it had tried the last
%   direction, turned back and found nothing that way either.

turn_back :-
    (   bb_get(ep1:probes, Probes)
    ->  true
    ;   Probes = 0
    ),
    (   Probes mod 3 =:= 0
    ->  Axis = z
    ;   Axis = y
    ),
    (   probing_tip(_)
    ->  direction_label(Axis, Label),
        (   bb_get(Label, Sign0)
        ->  true
        ;   Sign0 = 1
        ),
        Sign is -Sign0,
        bb_put(Label, Sign)
    ;   true
    ).

%   The probing finger: the first finger whose link 3 touches.

probing_tip(Contact) :-
    member(N, [1, 2, 3]),
    finger_contact(N, [_, _, _, [[_, Contact]|_]]),
    !.

%   Keep going along the axis in the last direction; turn back when the
%   slide leaves the object.

next_point(Axis, Sign0, Contact, Sign, NewPoint) :-
    param(ep1_step, Step),
    (   try_slide(Axis, Sign0, Contact, Step, NewPoint)
    ->  Sign = Sign0
    ;   Sign is -Sign0,
        try_slide(Axis, Sign, Contact, Step, NewPoint)
    ).

direction_label(y, ep1_set:direction_y).
direction_label(z, ep1_set:direction_z).

try_slide(y, Sign, Contact, Step, NewPoint) :-
    probe_slide(Contact, [0, Sign, 0], Step, NewPoint).
try_slide(z, Sign, Contact, Step, NewPoint) :-
    probe_slide(Contact, [0, 0, Sign], Step, NewPoint).

%   Move the wrist with the fingertip from Contact to NewPoint.

follow([X0, Y0, Z0], [X1, Y1, Z1]) :-
    bb_get(wrist_target, [Wx, Wy, Wz]),
    Wx1 is Wx + X1 - X0,
    Wy1 is Wy + Y1 - Y0,
    Wz1 is Wz + Z1 - Z0,
    bb_put(wrist_target, [Wx1, Wy1, Wz1]).
