:- module(trial,
          [ grasp_holds/2               % +Contacts, +Mu
          ]).

/** <module> The simulated trial of a grasp (beyond the thesis, issue 12)

With `closure_acceptance` = `physics` (acceptance:grasp_accepted/5), a grasp
that the thesis's test accepts is tried in the simulated world before the
goal is reached: the MuJoCo check of `eos verify` (eos_bridge.quality.physics, 5 N
per finger, the object's weight in water in 14 directions) on the *true*
object, which only a simulation module may read (Section 2.3.1): this module
is one, as `sim` is, and reads `env` for the trial alone.

A trial runs only when its inputs change (the contacts, `env`, mu): the last
verdict is kept on the IB as `physics_trial`, with its inputs.  At most
`closure_physics_checks` trials run in one episode (`physics_trials` counts
them); beyond that no grasp is accepted, so the run goes on to its cycle
limit and says so by its outcome.
*/

:- use_module(ib, [bb_get/2, bb_put/2]).
:- use_module(params, [param/2]).

:- multifile ib:actual_reader/1.

ib:actual_reader(trial).

%!  grasp_holds(+Contacts, +Mu) is semidet.
%
%   True if the three fingertip contacts Contacts hold the true object in
%   the physics check (foreign:grasp_holds/4), within the episode's bound
%   on trials.

grasp_holds(Contacts, Mu) :-
    bb_get(env, Objects),
    Key = trial(Contacts, Objects, Mu),
    (   bb_get(physics_trial, check(Key0, Held0)),
        Key0 == Key
    ->  Held = Held0
    ;   (   bb_get(physics_trials, Trials0)
        ->  true
        ;   Trials0 = 0
        ),
        param(closure_physics_checks, Max),
        Trials0 < Max
    ->  foreign:grasp_holds(Contacts, Objects, Mu, Held),
        Trials is Trials0 + 1,
        bb_put(physics_trials, Trials),
        bb_put(physics_trial, check(Key, Held))
    ;   Held = false
    ),
    Held == true.
