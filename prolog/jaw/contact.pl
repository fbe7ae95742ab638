:- module(jaw_contact,
          [ on_line/3,                  % +Edge, +Pin, -Status
            pin_contact/2,              % +StatusList, -Contact
            global_pins/3,              % +Pins, +RotaryAngle, -GlobalPins
            contact/6                   % +Pins, +Face, +Edge0, -Edge, +Face0, -FaceC
          ]).

/** <module> Pin contact detection of the jaw gripper (Listings 27, 28, 30)

Section 6.2.2.  A face is a list of edges, each edge a pair of end points
`[[Xa, Ya], [Xb, Yb]]` (Listing 25); the origin of the disc lies inside the
face.  A pin is `[Phi, D]`, polar on its disc (Listing 26); on the jaw its
angle is `Phi + rotary_angle` (global_pins/3).

on_line/3 classifies a pin against one edge (Listing 28): 0 possible face
contact (the pin is on the origin's side of the edge), 1 edge contact (the
pin lies within 0.10 outside the edge and between its end points), 2 no
contact (outside).  pin_contact/2 reasons a pin's contact from the list of
its statuses over all edges (Listing 27), and contact/6 sorts a disc's pins
into edge and face contacts (the call of Listing 30).

This is geometry only: it reads nothing from the IB.  The simulation module
(`jaw_sim`) calls it with the true face.

Two readings differ from the print (docs/fidelity.md, Listings 27, 28):

  - Listing 28 tests `DeltaX < 0.01` for a vertical edge; read here as
    `abs(DeltaX) < 0.01`, since an edge drawn right to left (two of Listing
    25's four) has a negative DeltaX and is not vertical.
  - Listing 27 prints `elseif member(0, List) then <no contact> else <face
    contact>`; read here as `elseif member(2, List) then <no contact> else
    <face contact>`: Section 6.2.2 defines 0 as possible face contact and 2
    as no contact, so a face contact is a pin on the origin's side of every
    edge.
*/

:- autoload(library(apply), [maplist/3]).
:- autoload(library(lists), [append/3, member/2, nth1/3]).
:- use_module(eos(params), [param/2]).

%!  on_line(+Edge, +Pin, -Status) is det.
%
%   Listing 28.  Edge is `[[Xa, Ya], [Xb, Yb]]`, Pin the pin's location
%   `[X, Y]`; Status is 0 (possible face contact), 1 (edge contact) or 2
%   (no contact).

on_line([[Xa, Ya], [Xb, Yb]], [X, Y], Status) :-
    DeltaX is Xb - Xa,
    param(jaw_vertical, Vertical),
    (   abs(DeltaX) < Vertical              % cannot divide by zero
    ->  Diff is Xb - X,
        Orig is Xb
    ;   Yest is (Yb - Ya) / DeltaX * (X - Xb) + Yb,
        Diff is Yest - Y,
        Orig is (Yb - Ya) / DeltaX * (-Xb) + Yb
    ),
    %   The origin lies within the object, so the pin and the origin must
    %   lie on the same side of the edge for face contact consideration.
    (   Diff > 0
    ->  Above1 = true
    ;   Above1 = fail
    ),
    (   Orig > 0
    ->  Above2 = fail
    ;   Above2 = true
    ),
    %   The pin must lie between the end points of the edge to touch it:
    %   then the largest of the three distances is the edge's length.
    dist([Xa, Ya], [Xb, Yb], MaxDist),
    dist([Xa, Ya], [X, Y], DistA),
    dist([Xb, Yb], [X, Y], DistB),
    Dist is max(DistA, DistB),
    Biggest is max(MaxDist, Dist),
    (   Biggest =:= MaxDist
    ->  Boundary = true
    ;   Boundary = fail
    ),
    param(jaw_edge_band, Band),
    (   abs(Diff) < Band,
        Above1 == Above2,
        Boundary == true
    ->  Status = 1                          % the pin is on the edge
    ;   Above1 == Above2
    ->  Status = 2                          % pin and origin on opposite sides
    ;   Status = 0                          % possible face contact
    ).

dist([X1, Y1], [X2, Y2], D) :-
    D is sqrt((X2 - X1)**2 + (Y2 - Y1)**2).

%!  pin_contact(+StatusList, -Contact) is det.
%
%   Listing 27 (branches as Section 6.2.2 defines the values): Contact is
%   `edge` if some edge reports 1, else `none` if some edge reports 2, else
%   `face`.

pin_contact(List, Contact) :-
    (   memberchk(1, List)
    ->  Contact = edge
    ;   memberchk(2, List)
    ->  Contact = none
    ;   Contact = face
    ).

%!  global_pins(+Pins, +RotaryAngle, -GlobalPins) is det.
%
%   Section 6.2.2: the global polar coordinates of a pin `[Phi, D]` are
%   `[Phi + RotaryAngle, D]`.  GlobalPins keeps each pin with its location:
%   `[Pin, [X, Y]]`.

global_pins(Pins, RotaryAngle, GlobalPins) :-
    maplist(global_pin(RotaryAngle), Pins, GlobalPins).

global_pin(RotaryAngle, [Phi, D], [[Phi, D], [X, Y]]) :-
    Angle is (Phi + RotaryAngle) * pi / 180,
    X is D * cos(Angle),
    Y is D * sin(Angle).

%!  contact(+GlobalPins, +Face, +Edge0, -EdgeContacts, +Face0, -FaceContacts) is det.
%
%   The contact/6 of Listing 30: sort the pins of GlobalPins (from
%   global_pins/3) into EdgeContacts and FaceContacts, appended to the
%   accumulators Edge0 and Face0 in pin order.  An edge contact is
%   `[Pin, [X, Y], Edges]`, Edges the numbers (from 1, in Face's order) of
%   the edges the pin touches; a face contact is `[Pin, [X, Y]]`.  Either
%   list may be empty.

contact([], _Face, Edge, Edge, FaceC, FaceC).
contact([[Pin, Point]|Pins], Face, Edge0, Edge, Face0, FaceC) :-
    findall(Status, ( member(E, Face), on_line(E, Point, Status) ), List),
    pin_contact(List, Contact),
    (   Contact == edge
    ->  findall(N, nth1(N, List, 1), Edges),
        append(Edge0, [[Pin, Point, Edges]], Edge1),
        Face1 = Face0
    ;   Contact == face
    ->  Edge1 = Edge0,
        append(Face0, [[Pin, Point]], Face1)
    ;   Edge1 = Edge0,
        Face1 = Face0
    ),
    contact(Pins, Face, Edge1, Edge, Face1, FaceC).
