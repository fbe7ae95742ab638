:- module(geometry,
          [ add/3,                      % +P, +D, -P1
            rotate/5,                   % +P, +Centre, +Degrees, +Axis, -P1
            rotate_axis/4,              % +CylAxis, +Degrees, +RotAxis, -CylAxis1
            axis_value/3,               % +Axis, +P, -V
            axis_put/4,                 % +Axis, +P, +V, -P1
            move_shape/6                % +Transition, +Centre, +Angle, +Axis, +Shape, -Moved
          ]).

/** <module> Small vector arithmetic shared by the simulation and the agents

Points are `[X, Y, Z]`; axes are the atoms `x`, `y`, `z`.  Used by the
simulation module to move the objects (Listing 11's env_mod) and to move
the estimated shapes the same way (move_shape/6).
*/

:- autoload(library(apply), [maplist/3]).
:- autoload(library(error), [domain_error/2]).

%!  add(+P, +D, -P1) is det.
%
%   P1 = P + D.

add([X, Y, Z], [Dx, Dy, Dz], [X1, Y1, Z1]) :-
    X1 is X + Dx,
    Y1 is Y + Dy,
    Z1 is Z + Dz.

%!  axis_value(+Axis, +P, -V) is det.
%
%   V is P's coordinate along Axis.

axis_value(x, [V, _, _], V).
axis_value(y, [_, V, _], V).
axis_value(z, [_, _, V], V).

%!  axis_put(+Axis, +P, +V, -P1) is det.
%
%   P1 is P with its coordinate along Axis replaced by V.

axis_put(x, [_, Y, Z], V, [V, Y, Z]).
axis_put(y, [X, _, Z], V, [X, V, Z]).
axis_put(z, [X, Y, _], V, [X, Y, V]).

%!  rotate(+P, +Centre, +Degrees, +Axis, -P1) is det.
%
%   P turned by Degrees about the line through Centre parallel to Axis,
%   right-handed, rounded to 1e-9 so that quarter turns are exact.

rotate(P, _, Degrees, _, P) :-
    Degrees =:= 0,
    !.
rotate([X, Y, Z], [Cx, Cy, Cz], Degrees, Axis, [X1, Y1, Z1]) :-
    A is Degrees * pi / 180,
    C is cos(A),
    S is sin(A),
    U is X - Cx,
    V is Y - Cy,
    W is Z - Cz,
    turn(Axis, C, S, [U, V, W], [U1, V1, W1]),
    X1 is Cx + round(U1 * 1.0e9) / 1.0e9,
    Y1 is Cy + round(V1 * 1.0e9) / 1.0e9,
    Z1 is Cz + round(W1 * 1.0e9) / 1.0e9.

turn(x, C, S, [U, V, W], [U, V1, W1]) :-
    V1 is C * V - S * W,
    W1 is S * V + C * W.
turn(y, C, S, [U, V, W], [U1, V, W1]) :-
    U1 is C * U + S * W,
    W1 is -S * U + C * W.
turn(z, C, S, [U, V, W], [U1, V1, W]) :-
    U1 is C * U - S * V,
    V1 is S * U + C * V.

%!  rotate_axis(+CylAxis, +Degrees, +RotAxis, -CylAxis1) is det.
%
%   The coordinate axis a cylinder's axis lies along after the rotation.
%
%   @error domain_error(quarter_turn, Degrees) if it lies along none.

rotate_axis(CylAxis, Degrees, RotAxis, CylAxis1) :-
    axis_vector(CylAxis, Vector),
    rotate(Vector, [0, 0, 0], Degrees, RotAxis, [A, B, C]),
    (   abs(A) > 0.5
    ->  CylAxis1 = x
    ;   abs(B) > 0.5
    ->  CylAxis1 = y
    ;   abs(C) > 0.5
    ->  CylAxis1 = z
    ;   domain_error(quarter_turn, Degrees)
    ).

axis_vector(x, [1, 0, 0]).
axis_vector(y, [0, 1, 0]).
axis_vector(z, [0, 0, 1]).


%!  move_shape(+Transition, +Centre, +RotAngle, +RotAxis, +Shape, -Moved) is det.
%
%   Moved is the estimated shape Shape, `[Class, Params, Confidence,
%   OldContactPoints]`, displaced by Transition and turned by RotAngle
%   degrees about RotAxis through Centre + Transition: the move env_mod
%   makes of the objects (Listing 11), applied to what the hand knows of
%   them.

move_shape(Transition, Centre, RotAngle, RotAxis, [Class, Params, C, Points],
           [Class, Moved, C, MovedPoints]) :-
    Params = [X, Y, Z, R|Rest],
    add([X, Y, Z], Transition, P1),
    add(Centre, Transition, C1),
    rotate(P1, C1, RotAngle, RotAxis, [X2, Y2, Z2]),
    (   Rest = [Axis]
    ->  rotate_axis(Axis, RotAngle, RotAxis, Axis2),
        Moved = [X2, Y2, Z2, R, Axis2]
    ;   Moved = [X2, Y2, Z2, R|Rest]
    ),
    maplist(move_point(Transition, C1, RotAngle, RotAxis), Points, MovedPoints).

move_point(Transition, C1, RotAngle, RotAxis, P, P2) :-
    add(P, Transition, P1),
    rotate(P1, C1, RotAngle, RotAxis, P2).
