:- module(sim,
          [ simulate/0,
            ep1_measure/3,              % +Point, +Index, -Reading
            probe_slide/4               % +Point, +Direction, +Step, -NewPoint
          ]).

/** <module> The simulated environment: the finger and wrist simulation modules

The simulation modules of Listings 19 and 20 run at the end of every cycle
(the IB's `simulation` list names simulate/0).  They alone read the actual
state, `env`, and write what the hand perceives of it: joint and fingertip
coordinates, the contacts of each link, the joint locks, the fingertip
status and the wrist contact.  The geometry of a finger is one foreign call,
`foreign:finger_cycle/15` (finger_state/7 on scalars, eos_bridge/bridge/_predicates.py),
made only for a finger whose inputs (wrist, angles, objects, stage) changed
since the last cycle; the wrist contact likewise (`foreign:wrist_cycle/6`).
The objects cross once, as an integer handle (`foreign:env_id/2`).  The results are pure functions of
those inputs, so the IB is as if every module ran every cycle.

Two simulated sensors serve the EP1 agents, which may not read `env`
themselves: ep1_measure/3 (the roll of Listing 21's `do_ep1`, seeded from the
run's seed and the probe's index) and probe_slide/4 (the fingertip sliding
to the next contact point, Listing 9).

The orientation agent moves the objects rather than the hand (Listing 11);
it records the move in `env_mod`, which simulate/0 applies to `env` once,
computing the Transition from the true object when the agent asks it to
centre on the object (apply_env_mod/0).

IB labels written here (N = 1, 2, 3):

  - `fN_coord`: `[TipX, TipY, TipZ]` (Listing 18)
  - `fN_joint_coord`: `[J1, J2, J3, Tip]`
  - `fN_contact`: `[Status, Link1, Link2, Link3]`, each link's contacts a
    list of `[ShapeName, [X, Y, Z]]`
  - `fN_locked`: `[Lock1, Lock2, Lock3]`, each `true` or `fail`
  - `tipN`: 0 (link contact only), 1 (fingertip contact), 2 (fingertip
    overlapping the object by more than `max_overlap`)
  - `wrist_coord`, `wrist_contact`: `[fail, []]` or `[true, Contacts]`
*/

:- autoload(library(apply), [maplist/3]).
:- autoload(library(lists), [append/3, member/2]).
:- use_module(ib, [bb_get/2, bb_put/2, bb_version/2]).
:- use_module(params, [named_setting/2, param/2]).
:- use_module(hand, []).
:- use_module(geometry, [add/3, axis_put/4, axis_value/3, move_shape/6,
                         rotate/5, rotate_axis/4]).

%!  simulate is det.
%
%   One run of the simulation modules: apply a pending `env_mod`, then the
%   wrist module (Listing 20) and the three finger modules (Listing 19).

simulate :-
    apply_env_mod,
    wrist_module(Wrist),
    env_id(EnvId),
    param(wrist_radius, WristRadius),
    param(max_overlap, MaxOverlap),
    bb_get(stage, Stage),
    lock_mode(Stage, Mode),
    (   Mode == grasp
    ->  Grasp = 1
    ;   Grasp = 0
    ),
    (   nb_current('$sim_wrist_seen', WristSeen),
        WristSeen == [Wrist, EnvId]
    ->  true
    ;   nb_setval('$sim_wrist_seen', [Wrist, EnvId]),
        Wrist = [Wx, Wy, Wz],
        foreign:wrist_cycle(Wx, Wy, Wz, WristRadius, EnvId, WristContacts),
        wrist_contact_status(WristContacts)
    ),
    finger_module(1, Wrist, EnvId, Grasp, MaxOverlap, Mode),
    finger_module(2, Wrist, EnvId, Grasp, MaxOverlap, Mode),
    finger_module(3, Wrist, EnvId, Grasp, MaxOverlap, Mode).

%   env_id(-EnvId): the numeric core's handle on the parsed environment
%   (foreign:env_id/2), asked again only when the objects changed (the
%   version of `env`, ib:bb_version/2), so that a cycle neither copies nor
%   compares the objects and the per-cycle calls pass an integer.

env_id(EnvId) :-
    bb_version(env, Version),
    (   nb_current('$sim_env_id', Version-EnvId0)
    ->  EnvId = EnvId0
    ;   bb_get(env, Objects),
        foreign:env_id(Objects, EnvId),
        nb_setval('$sim_env_id', Version-EnvId)
    ).

%   The simulation's inputs are remembered (the memo keys below, beside
%   the IB): when they are those it last computed from, what it wrote then
%   still holds (its results are a pure function of them).  They hold
%   actual state (the objects' handle), and only this module reads them.

%   Listing 19's two cases of joint locking: the grasp stage and the start
%   of info lock joint 1 only; the rest of info locks as the links touch.

lock_mode(grasp, grasp) :- !.
lock_mode(_, start) :-
    start_of_info,
    !.
lock_mode(_, info).

%   Listing 20: synchronise the wrist with its target, then its contact.

wrist_module([Wx, Wy, Wz]) :-
    bb_get(wrist_target, [Wx, Wy, Wz]),
    bb_put(wrist_coord, [Wx, Wy, Wz]).

wrist_contact_status([]) :-
    !,
    bb_put(wrist_contact, [fail, []]).
wrist_contact_status(Wcontact) :-
    bb_put(wrist_contact, [true, Wcontact]).

%   Listing 19, for finger N: coordinates, link contacts, joint locks,
%   contact status and the fingertip status.  Computed again only when the
%   finger's inputs changed (one finger moves in most cycles).

finger_module(N, Wrist, EnvId, Grasp, MaxOverlap, Mode) :-
    finger_inputs(N, Angles, Seen),
    Inputs = [Wrist, Angles, EnvId, Mode],
    (   Seen == Inputs
    ->  true
    ;   finger_seen(N, Inputs),
        Wrist = [Wx, Wy, Wz],
        Angles = [T1, T2, T3],
        foreign:finger_cycle(N, Wx, Wy, Wz, T1, T2, T3, EnvId, Grasp, MaxOverlap,
                             Joints, Link1, Link2, Link3, Tip),
        finger_status(N, [Joints, [Link1, Link2, Link3], Tip], Mode)
    ).

%   The labels of finger N, written out (so that each is resolved when
%   this file is compiled): its angles and what the module last computed
%   from (its memo key), and the five labels it writes.

finger_inputs(1, Angles, Seen) :-
    bb_get(f1_angles, Angles),
    (   nb_current('$sim_f1_seen', Seen)
    ->  true
    ;   Seen = none
    ).
finger_inputs(2, Angles, Seen) :-
    bb_get(f2_angles, Angles),
    (   nb_current('$sim_f2_seen', Seen)
    ->  true
    ;   Seen = none
    ).
finger_inputs(3, Angles, Seen) :-
    bb_get(f3_angles, Angles),
    (   nb_current('$sim_f3_seen', Seen)
    ->  true
    ;   Seen = none
    ).

finger_seen(1, Inputs) :-
    nb_setval('$sim_f1_seen', Inputs).
finger_seen(2, Inputs) :-
    nb_setval('$sim_f2_seen', Inputs).
finger_seen(3, Inputs) :-
    nb_setval('$sim_f3_seen', Inputs).

%   What the modules last computed from is a memo, not state: the IB holds
%   what they wrote, a pure function of those inputs.  It is kept in
%   global variables of this module's own, which ib_reset/0 forgets
%   (ib:memo_key/1), so that a new run computes everything afresh.

:- multifile ib:memo_key/1.

ib:memo_key('$sim_wrist_seen').
ib:memo_key('$sim_env_id').
ib:memo_key('$sim_f1_seen').
ib:memo_key('$sim_f2_seen').
ib:memo_key('$sim_f3_seen').

finger_put(1, FingerTip, Joints, Locked, Contact, Tip) :-
    bb_put(f1_coord, FingerTip),
    bb_put(f1_joint_coord, Joints),
    bb_put(f1_locked, Locked),
    bb_put(f1_contact, Contact),
    bb_put(tip1, Tip).
finger_put(2, FingerTip, Joints, Locked, Contact, Tip) :-
    bb_put(f2_coord, FingerTip),
    bb_put(f2_joint_coord, Joints),
    bb_put(f2_locked, Locked),
    bb_put(f2_contact, Contact),
    bb_put(tip2, Tip).
finger_put(3, FingerTip, Joints, Locked, Contact, Tip) :-
    bb_put(f3_coord, FingerTip),
    bb_put(f3_joint_coord, Joints),
    bb_put(f3_locked, Locked),
    bb_put(f3_contact, Contact),
    bb_put(tip3, Tip).

finger_status(N, [Joints, [Link1, Link2, Link3], Tip], Mode) :-
    Joints = [_J1, _J2, _J3, FingerTip],
    truth(Link1, Lock1),
    truth(Link2, Lock2),
    truth(Link3, Lock3),
    (   Mode \== info                          % grasp, or the start of info
    ->  LockJoint1 = Lock1,
        LockJoint2 = fail,
        LockJoint3 = fail,
        (   ( Lock1 == true ; Lock2 == true ; Lock3 == true )
        ->  Status = true
        ;   Status = fail
        )
    ;   either(Lock1, Lock2, LockJoint1),
        either(Lock2, Lock3, LockJoint2),
        LockJoint3 = Lock3,
        Status = LockJoint3
    ),
    finger_put(N, FingerTip, Joints, [LockJoint1, LockJoint2, LockJoint3],
               [Status, Link1, Link2, Link3], Tip).

%   "At the start of info": the shape description period, before the
%   orientation agent has started shape matching.

start_of_info :-
    bb_get(stage, info),
    \+ bb_get(shape_matching, true).

truth([], fail) :- !.
truth(_, true).

either(true, _, true) :- !.
either(_, true, true) :- !.
either(_, _, fail).


%   Orientation's move of the objects (Listing 11), recorded in env_mod as
%   [Transition, [Xo, Yo, Zo], RotAngle, RotationAxis] (Section 3.2): the
%   objects are displaced by Transition, then rotated by RotAngle degrees
%   about the axis RotationAxis through the displaced point [Xo, Yo, Zo].
%   Rotations are multiples of 90 degrees (Table 6), so a cylinder stays
%   aligned with a coordinate axis.  Applied once (env_mod_pending).
%
%   When orientation centres on the true object (`orientation_centre` =
%   `object`, Listing 11's `member([sphere, [Xo, Yo, Zo, Radius]],
%   Objects)`), it cannot compute Transition itself, since it may not read
%   `env`; it writes `[centre_on(Class, Estimate), [Wx, Wy, Wz], RotAngle,
%   RotAxis]`.  This module, which may read the objects, takes the true
%   object of the estimated class nearest the estimated centre (or, if none
%   has that class, the nearest object), and computes Listing 11's
%   Transition = [Wx + centre_offset + Radius, Wy, Wz] - [Xo, Yo, Zo] from it;
%   env_mod then holds the move as Listing 11 writes it.  With the named
%   setting `orientation_push` = `object` the wrist's push, Listing 11's
%   `eval(Wx + Radius - 13, NewWx)` (seed line 1451), takes the same true
%   Radius, which the agent cannot know.  The estimated
%   shapes move with the objects, as the agent moves them in the
%   `estimate` setting: the hand knows how far it moved.

apply_env_mod :-
    (   bb_get(env_mod_pending, true)
    ->  bb_get(env_mod, Mod0),
        bb_get(env, Objects),
        resolve_env_mod(Mod0, Objects, Mod),
        Mod = [Transition, Centre, RotAngle, Axis],
        maplist(move_object(Transition, Centre, RotAngle, Axis), Objects, Moved),
        bb_put(env, Moved),
        bb_put(env_mod_pending, false),
        bb_get(cycle, Cycle),
        bb_get(env_history, History),
        append(History, [Cycle-Moved], NewHistory),
        bb_put(env_history, NewHistory)
    ;   true
    ).

resolve_env_mod([centre_on(Class, Estimate), [Wx, Wy, Wz], RotAngle, Axis],
                Objects, Mod) :-
    !,
    true_object(Class, Estimate, Objects, [Xo, Yo, Zo], Radius),
    param(centre_offset, Offset),
    NewXc is Wx + Offset + Radius,
    add([NewXc, Wy, Wz], [-Xo, -Yo, -Zo], Transition),
    Mod = [Transition, [Xo, Yo, Zo], RotAngle, Axis],
    bb_put(env_mod, Mod),
    (   named_setting(orientation_push, object)  % Listing 11's Radius, 1451
    ->  param(wrist_push, Push),
        NewWx is Wx + Radius - Push,
        bb_put(wrist_target, [NewWx, Wy, Wz])
    ;   true
    ),
    bb_get(est_shape, Shapes),
    maplist(move_shape(Transition, [Xo, Yo, Zo], RotAngle, Axis), Shapes, MovedShapes),
    bb_put(est_shape, MovedShapes).
resolve_env_mod(Mod, _, Mod).

%   true_object(+Class, +Estimate, +Objects, -Centre, -Radius): the object
%   the estimated shape of Class centred at Estimate is.  A cylinder's
%   centre is the middle of its axis.

true_object(Class, Estimate, Objects, Centre, Radius) :-
    class_kind(Class, Kind),
    findall(D-[C, R],
            ( member(Object, Objects),
              Object = [Kind|_],
              object_centre(Object, C, R),
              distance(C, Estimate, D) ),
            Pairs0),
    (   Pairs0 == []
    ->  findall(D-[C, R],
                ( member(Object, Objects),
                  object_centre(Object, C, R),
                  distance(C, Estimate, D) ),
                Pairs)
    ;   Pairs = Pairs0
    ),
    keysort(Pairs, [_-[Centre, Radius]|_]).

class_kind(sphere, sphere) :- !.
class_kind(cylinder, cyl) :- !.
class_kind(_, none).

object_centre([sphere, [X, Y, Z, R]], [X, Y, Z], R).
object_centre([cyl, Params|Tag], Centre, R) :-
    Params = [X, Y, Z, R, Min, Max],
    cyl_axis(Params, Tag, Axis),
    Mid is (Min + Max) / 2,
    axis_put(Axis, [X, Y, Z], Mid, Centre).

distance([X, Y, Z], [X1, Y1, Z1], D) :-
    D is sqrt((X - X1)**2 + (Y - Y1)**2 + (Z - Z1)**2).

move_object(Transition, Centre, RotAngle, Axis, [sphere, [X, Y, Z, R]],
            [sphere, [X2, Y2, Z2, R]]) :-
    !,
    add([X, Y, Z], Transition, P1),
    add(Centre, Transition, C1),
    rotate(P1, C1, RotAngle, Axis, [X2, Y2, Z2]).
move_object(Transition, Centre, RotAngle, Axis, [cyl, Params|Tag],
            [cyl, Moved, Axis2]) :-
    Params = [X, Y, Z, R, Min, Max],
    cyl_axis(Params, Tag, CylAxis),
    Mid is (Min + Max) / 2,
    Half is (Max - Min) / 2,
    axis_put(CylAxis, [X, Y, Z], Mid, P0),
    add(P0, Transition, P1),
    add(Centre, Transition, C1),
    rotate(P1, C1, RotAngle, Axis, P2),
    rotate_axis(CylAxis, RotAngle, Axis, Axis2),
    axis_value(Axis2, P2, Mid2),
    Min2 is Mid2 - Half,
    Max2 is Mid2 + Half,
    axis_put(Axis2, P2, 0, [X2, Y2, Z2]),
    Moved = [X2, Y2, Z2, R, Min2, Max2].

%   The zero slot marks a cylinder's axis (Section 3.2) unless a tag says.

cyl_axis(_, [Axis], Axis) :- !.
cyl_axis([X, _, _|_], [], x) :-
    X =:= 0,
    !.
cyl_axis([_, Y, _|_], [], y) :-
    Y =:= 0,
    !.
cyl_axis(_, [], z).

%!  ep1_measure(+Point, +Index, -Reading) is det.
%
%   The simulated EP1 roll at Point (Section 4.1): Reading is
%   `[Ku, Kv, Normal, U, V]`.  The noise is seeded from the run's `seed`
%   and the probe's Index, so a run is reproducible from its seed
%   (design.md section 5).

ep1_measure(Point, Index, Reading) :-
    bb_get(env, Objects),
    bb_get(seed, Seed),
    ProbeSeed is Seed * 100003 + Index,
    param(ep1_roll, Roll),
    param(ep1_noise, Noise),
    foreign:ep1_reading(Point, Objects, ProbeSeed, Roll, Noise, Reading).

%!  probe_slide(+Point, +Direction, +Step, -NewPoint) is semidet.
%
%   The fingertip slides Step along Direction over the object it touches
%   at Point; NewPoint is where it touches then.  Fails if that leaves the
%   object's front face.  With the named setting `ep1_slide` =
%   `first_surface` the slide meets the first surface along its way over
%   every object (seed lines 3209-3212: in sphere case V "both shapes are
%   discovered during the period of shape description").

probe_slide(Point, Direction, Step, NewPoint) :-
    bb_get(env, Objects),
    (   named_setting(ep1_slide, first_surface)
    ->  foreign:next_contact_first(Point, Objects, Direction, Step, NewPoint)
    ;   foreign:next_contact(Point, Objects, Direction, Step, NewPoint)
    ).
