:- module(jaw_sim,
          [ pin_contacts/4,             % +Pins, +RotaryAngle, -EdgeContacts, -FaceContacts
            side_view/3                 % +Side, +Face, -View
          ]).

/** <module> The jaw gripper's simulated world: the true face and the pins' sense

The actual state of the jaw gripper's world (Section 2.3.1) is the object's
end face, `object:face` (Listing 25).  Listing 30 lets each disc agent read
it and work out its contacts; here, as for the hand, an agent may not read
actual state: the spring-loaded pins (Figure 48) are this module's
simulated sensor.  pin_contacts/4 reads the true face and sorts a disc's
pins into edge and face contacts by Listings 27 and 28 (jaw_contact), and
the agent asserts the result as Listing 30 does.

Two discs hold the object (Figure 53).  The IB's `disc_side` says which one
the running EOS drives: `left` faces the end face as the frontal view draws
it; `right` sees the other end face from behind, the mirror image in x
(side_view/3).  With the y-axis symmetry of Section 6.2 the two views are
the same face, which is what lets the single EOS give the right disc the
left disc's solution (-phi in the common frame, Section 6.2); without it
they differ (Section 6.5.1).  The edges keep their numbers in the mirror:
edge N of either view is the same side of the prism.

This module and the driver (`jaw`) are the jaw's readers of actual state
(ib:actual_reader/1); `object:face` is actual (ib:actual_label/1).
*/

:- autoload(library(apply), [maplist/3]).
:- use_module(eos(ib), [bb_get/2]).
:- use_module(contact, [contact/6, global_pins/3]).

:- multifile
    ib:actual_label/1,
    ib:actual_reader/1.

ib:actual_label(object:face).
ib:actual_reader(jaw_sim).
ib:actual_reader(jaw).

%!  pin_contacts(+Pins, +RotaryAngle, -EdgeContacts, -FaceContacts) is det.
%
%   What the pins of a disc with pin configuration Pins (Listing 26), turned
%   by RotaryAngle degrees, touch on the true face as the disc of the IB's
%   `disc_side` (default `left`) sees it: the edge and face contacts of
%   contact/6.

pin_contacts(Pins, RotaryAngle, EdgeContacts, FaceContacts) :-
    bb_get(object:face, Face),
    (   bb_get(disc_side, Side)
    ->  true
    ;   Side = left
    ),
    side_view(Side, Face, View),
    global_pins(Pins, RotaryAngle, GlobalPins),
    contact(GlobalPins, View, [], EdgeContacts, [], FaceContacts).

%!  side_view(+Side, +Face, -View) is det.
%
%   View is Face as the disc on Side sees it: the face itself for `left`,
%   its mirror image in x for `right`, edge for edge.

side_view(left, Face, Face).
side_view(right, Face, View) :-
    maplist(mirror_edge, Face, View).

mirror_edge([[Xa, Ya], [Xb, Yb]], [[MXa, Ya], [MXb, Yb]]) :-
    MXa is 0 - Xa,
    MXb is 0 - Xb.
