:- module(ep1_agent, []).

/** <module> The ep1 agent: EP1 shape description (Listing 21)

A task agent of the info stage: the rolling-fingertip exploratory procedure
(Section 4.1) at every current contact point, or, once ep3 has found
foreign points, at each of those:

    ep1:body :- bb_get(foreign_pts, Foreign),
        if(Foreign = [], contact_pts(Contacts),
           (Contacts = Foreign, bb_put(shape_verify, true),
            bb_put(foreign_pts, []))),
        ep1:do_ep1(Contacts, [], Pshape_list),
        bb_get(pshape, Plist), append(Plist, Pshape_list, New_plist),
        bb_put(pshape, New_plist),
        bb_put(post_shape:opportunistic, 1.0),
        bb_get(ep1:opportunistic, Ep1RateO),
        eval(Ep1RateO * 0.90, NewEp1RateO),
        bb_put(ep1:opportunistic, NewEp1RateO).

`pshape` is `[[Shape, ContactPoint, OutputData], ...]`: Shape the first
letter of the class the reading suggests (a check for the reader only; the
shape is deduced by post_shape), OutputData the reading
`[Ku, Kv, Normal, U, V]` of the simulated sensor sim:ep1_measure/3.

The listing's `bb_get(pshape, Plist), append(Plist, Pshape_list, New_plist),
bb_put(pshape, New_plist)` is bb_append/2 here, the same update stored one
clause per entry (ib:sequence_label/1), so that an append costs the new
entries, not the whole list (with weights 1,0 ep1 acts every cycle).

ep1 acts in the shape description period and, after ep3 has verified the
shape, on the foreign points.
*/

:- autoload(library(lists), [reverse/2]).
:- use_module(eos(ib), [bb_append/2, bb_get/2, bb_put/2]).
:- use_module(eos(params), [param/2]).
:- use_module(eos(agents), [agent_rating/2]).
:- use_module(eos(hand), [contact_point/1, contact_points/1, increment/1]).
:- use_module(eos(sim), [ep1_measure/3]).

ep1:pre :-
    bb_get(stage, info),
    (   bb_get(shape_matching, true)
    ->  bb_get(shape_verify, true),
        bb_get(foreign_pts, Foreign),
        Foreign \== []
    ;   \+ \+ contact_point(_)                  % contact_points([_|_]), uncollected
    ).

ep1:rating(Rating) :-
    agent_rating(ep1, Rating).

ep1:body :-
    bb_get(foreign_pts, Foreign),
    (   Foreign = []
    ->  contact_points(Contacts)
    ;   Contacts = Foreign,
        bb_put(shape_verify, true),
        bb_put(foreign_pts, [])
    ),
    do_ep1(Contacts, [], PshapeList),
    bb_append(pshape, PshapeList),      % bb_get, append/3, bb_put in O(1)
    bb_put(post_shape:opportunistic, 1.0),
    bb_get(ep1:opportunistic, Ep1RateO),
    param(ep1_decay, Decay),
    NewEp1RateO is Ep1RateO * Decay,
    bb_put(ep1:opportunistic, NewEp1RateO).

do_ep1([], Pshape, PshapeList) :-
    reverse(Pshape, PshapeList).
do_ep1([Point|Points], Pshape, PshapeList) :-
    increment(ep1:probes),
    bb_get(ep1:probes, Index),
    ep1_measure(Point, Index, Reading),
    Reading = [Ku, Kv|_],
    param(r_max, RMax),
    param(sphere_ratio, Ratio),
    foreign:classify_curvature(Ku, Kv, RMax, Ratio, Class),
    sub_atom(Class, 0, 1, _, Letter),
    do_ep1(Points, [[Letter, Point, Reading]|Pshape], PshapeList).
