:- module(foreign, []).

%   Nothing is exported: the predicates are registered into this module by
%   Python, and callers name them `foreign:Name(...)`.  (Exporting them
%   would make a plain `swipl` complain that they are undefined.)

/** <module> The foreign predicates of the numeric core

The predicates of this module are defined in Python: `eos_bridge/bridge/_predicates.py`
registers `eos_bridge/sim.py`'s functions into it, so they exist only inside
a process that started the engine from Python (`eos prolog` is one).  They
are pure and deterministic: the same arguments give the same answer.
Points are `[X, Y, Z]`, angles degrees, objects the thesis's terms
`[sphere, [Xc, Yc, Zc, R]]` and `[cyl, [...]]` (Section 3.2).

A Python exception inside one arrives here as the exception

    error(python_error(Name/Arity, ExceptionClass, Message), _)

Callers name them module-qualified, `foreign:fingertip(...)`, so that a
reader sees at the call which goals leave Prolog.

The modes, documented here for PlDoc; the definitions are Python's:

  - fingertip(+Finger, +Wrist, +Angles, -Joints) is det:
    Joints = [J1, J2, J3, Tip], the link-1 origin, joints 2 and 3 and the
    fingertip (Equations I-1 to I-7).
  - inverse_kinematics(+Finger, +Target, -Angles) is det: the joint angles
    reaching Target in the finger's frame (I-8 to I-19); a Python
    ValueError naming the violated constraint (I-20 to I-25) outside the
    workspace.
  - segment_contact(+P1, +P2, +Object, -Point) is semidet: the contact of
    the segment with Object nearest P1 (Section 3.3.1); fails if none.
  - wrist_contact(+Wrist, +Radius, +Object) is semidet: Equation (9).
  - ep1_probe(+Point, +Object, +Seed, +Roll, +Noise, -Ku, -Kv) is det: a
    simulated EP1 roll (Section 4.1), seeded.
  - classify_curvature(+Ku, +Kv, +RMax, +Ratio, -Class) is det: Equations
    (10) to (15); Class is sphere, flat, cylinder, paraboloid or hyperboloid.
  - grasp_triangle(+P1, +P2, +P3, -Angles) is det: the angles in degrees.
  - active_closure(+Contacts, +Centre, +Radius, +Mu, +Axis, -Closure) is
    det: Closure = closure(D, DMax, Angles, AnglesOk, OffsetOk, Verdict),
    Equations (18) to (22); Axis is `none` for a sphere, else x, y or z.
  - finger_state(+Finger, +Wrist, +Angles, +Env, +Grasp, +MaxOverlap,
    -State) is det: State = [Joints, [Link1, Link2, Link3], Tip], one
    finger's part of Listing 19 (its joints, each link's `[Shape, Point]`
    contacts, the tipN value); the simulation module's per-cycle call.
  - wrist_touching(+Wrist, +Radius, +Env, -Contacts) is det: the
    `[Shape, Index]` of every object the wrist touches (Equation 9).
  - ep1_reading(+Point, +Env, +Seed, +Roll, +Noise, -Reading) is det:
    Reading = [Ku, Kv, Normal, U, V] at the surface point nearest Point.
  - next_contact(+Point, +Env, +Direction, +Step, -NewPoint) is semidet:
    the fingertip slid Step along Direction over the object; fails off its
    front face.
  - next_contact_first(+Point, +Env, +Direction, +Step, -NewPoint) is
    semidet: the same slide meeting the first surface along its way over
    every object (the named setting `ep1_slide` = `first_surface`).
  - grasp_epsilon(+Contacts, +Centre, +Radius, +Mu, +Axis, -Epsilon) is det:
    the Ferrari-Canny epsilon of three contacts on an estimated shape
    (beyond the thesis, issue 12; acceptance.pl).
  - grasp_holds(+Contacts, +Env, +Mu, -Held) is det: `true` if the MuJoCo
    check holds the object of Env the contacts touch, else `false` (beyond
    the thesis, issue 12; trial.pl).
*/

:- multifile prolog:error_message//1.

prolog:error_message(python_error(Name/Arity, Class, Message)) -->
    [ 'Python ~w in foreign predicate ~w/~w: ~w'-[Class, Name, Arity, Message] ].
