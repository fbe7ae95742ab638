:- module(post_shape_agent, [translate/3]).

/** <module> The post_shape agent: shapes from EP1 data (Listing 10, Equation 16)

A task agent of the info stage: it postulates shapes from ep1's output and
keeps the estimated shapes, `est_shape`, with their confidences:

    get_from_IB(pshape, EP1data)
    if <there is no EP1 data> then <do nothing>
    else get_from_IB(est_shape, EstimatedShapes),
         translate(EP1data to NewShapes),
         append(NewShapes to EstimatedShapes = NewEstimatedShapes),
         assert_on_IB(est_shape, NewEstimatedShapes),
         assert_on_IB(ep1_set:opportunistic, 1.00),
         assert_on_IB(post_shape:opportunistic, 0.00)

`est_shape` is a list of `[Class, Params, Confidence, OldContactPoints]`
(the structure of Section 2.3.2, whose display is lost): Class `sphere`
(Params `[Xc, Yc, Zc, R]`), `cylinder` (Params `[Xc, Yc, Zc, R, Axis]`, the
axis the coordinate axis along the flatter rolling direction, Figure 18) or
another class of Equations (11)-(15) (Params `[X, Y, Z, R]` at the contact).
translate/3 first looks for a shape of the same class, then for one of a
matching radius (no two shapes share a radius); a match gains the reading's
confidence, Equation (16), `C(ShapeX) = sum c_d * c_i(ShapeX)`, and its
centre and radius become the mean over its readings.

post_shape reads each ep1 reading once: `post_shape:read` counts the
entries of `pshape` already translated.
*/

:- autoload(library(apply), [foldl/4]).
:- autoload(library(lists), [append/3, nth0/3, nth0/4]).
:- use_module(eos(ib), [bb_get/2, bb_items/3, bb_length/2, bb_put/2]).
:- use_module(eos(params), [param/2]).
:- use_module(eos(agents), [agent_rating/2]).

%   post_shape acts when there is EP1 data it has not translated (Listing
%   10's "there is no EP1 data" is its do-nothing branch, so it is not
%   triggered then, Listing 1).

post_shape:pre :-
    bb_get(stage, info),
    (   params:named_setting(idle_agents, noop)  % the first pass: the stage alone
    ->  true
    ;   new_data
    ).

new_data :-
    bb_length(pshape, Length),                  % EP1data's length, without reading
    (   bb_get(post_shape:read, Read)           % it whole every cycle (which made
    ->  true                                    % a long run quadratic)
    ;   Read = 0
    ),
    Length > Read.

post_shape:rating(Rating) :-
    agent_rating(post_shape, Rating).

post_shape:body :-
    bb_length(pshape, Length),                  % EP1data: its length and
    (   bb_get(post_shape:read, Read)
    ->  true
    ;   Read = 0
    ),
    (   Length =< Read                          % no new EP1 data
    ->  true
    ;   bb_items(pshape, Read, New),            % the entries after the Read first
        bb_get(est_shape, EstimatedShapes),
        foldl(translate, New, EstimatedShapes, NewEstimated),
        bb_put(est_shape, NewEstimated),
        bb_put(post_shape:read, Length),
        bb_put(ep1_set:opportunistic, 1.00)
    ),
    bb_put(post_shape:opportunistic, 0.00).

%!  translate(+Entry, +EstShapes0, -EstShapes) is det.
%
%   Fold one pshape entry `[Letter, Point, [Ku, Kv, Normal, U, V]]` into the
%   estimated shapes.

translate([_Letter, Point, [Ku, Kv, Normal, U, V]], Shapes0, Shapes) :-
    param(r_max, RMax),
    param(sphere_ratio, Ratio),
    foreign:classify_curvature(Ku, Kv, RMax, Ratio, Class),
    estimate(Class, Point, Ku, Kv, Normal, U, V, Params),
    param(confidence_contact, Cd),
    param(confidence_reading, Readings),
    memberchk(Class-Ci, Readings),
    Confidence is Cd * Ci,
    (   select_match(Class, Params, Shapes0, Match, Index)
    ->  merge(Match, Params, Confidence, Point, Merged),
        nth0(Index, Shapes0, _, Rest),
        nth0(Index, Shapes, Merged, Rest)
    ;   append(Shapes0, [[Class, Params, Confidence, [Point]]], Shapes)
    ).

%   The shape a reading postulates: centre = point - R * normal.

estimate(sphere, Point, Ku, Kv, Normal, _, _, [Xc, Yc, Zc, R]) :-
    !,
    R is 2 / (Ku + Kv),
    centre(Point, Normal, R, [Xc, Yc, Zc]).
estimate(cylinder, Point, Ku, Kv, Normal, U, V, [Xc, Yc, Zc, R, Axis]) :-
    !,
    (   abs(Ku) >= abs(Kv)
    ->  R is 1 / abs(Ku),
        AxisVector = V                          % the flat roll is the axis
    ;   R is 1 / abs(Kv),
        AxisVector = U
    ),
    nearest_axis(AxisVector, Axis),
    centre(Point, Normal, R, [Xc, Yc, Zc]).
estimate(_, Point, Ku, Kv, _, _, _, Params) :-
    K is max(abs(Ku), abs(Kv)),
    (   K > 0
    ->  R is 1 / K
    ;   R = 1.0e9
    ),
    append(Point, [R], Params).

centre([X, Y, Z], [Nx, Ny, Nz], R, [Xc, Yc, Zc]) :-
    Xc is X - R * Nx,
    Yc is Y - R * Ny,
    Zc is Z - R * Nz.

nearest_axis([A, B, C], Axis) :-
    (   abs(A) >= abs(B), abs(A) >= abs(C)
    ->  Axis = x
    ;   abs(B) >= abs(C)
    ->  Axis = y
    ;   Axis = z
    ).

%   The first shape of the same class whose radius matches.

select_match(Class, Params, Shapes, Match, Index) :-
    radius_of(Params, R),
    param(radius_match, Tol),
    nth0(Index, Shapes, Match),
    Match = [Class, MatchParams, _, _],
    radius_of(MatchParams, R0),
    abs(R - R0) =< Tol * R0,
    !.

radius_of([_, _, _, R|_], R).

%   The running mean of centre and radius over the shape's readings.

merge([Class, Params0, C0, Points0], Params, Confidence, Point,
      [Class, Params1, C1, Points1]) :-
    length(Points0, N),
    mean_params(Params0, Params, N, Params1),
    C1 is C0 + Confidence,
    append(Points0, [Point], Points1).

mean_params([], [], _, []).
mean_params([A|As], [B|Bs], N, [M|Ms]) :-
    (   number(A)
    ->  M is (A * N + B) / (N + 1)
    ;   M = A                                   % the axis stays
    ),
    mean_params(As, Bs, N, Ms).
