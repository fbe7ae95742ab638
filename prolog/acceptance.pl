:- module(acceptance,
          [ grasp_accepted/5            % +Contacts, +Centre, +Radius, +Mu, +Axis
          ]).

/** <module> A stricter acceptance of the grasp (beyond the thesis, issue 12)

The thesis ends the grasp stage when active closure (Equations 19-22) holds
on the estimated shape (Section 4.4, controller:plan(grasp)).  The constant
`closure_acceptance` of params.pl may ask more before the goal is reached:

  - `thesis` (the default): nothing more; the run is the thesis's.
  - `epsilon`: the Ferrari-Canny epsilon of the three contacts on the
    *estimated* shape (the one the thesis's test used: the controller judges
    by what the hand perceives, never by `env`) must reach
    `closure_epsilon` (foreign:grasp_epsilon/6, eos_bridge.quality.measures).
  - `physics`: the grasp must hold in the MuJoCo check of `eos verify`, on
    the true object: a trial of the grasp in the simulated world, which only
    a simulation module may read (trial:grasp_holds/2).

grasp_accepted/5 runs after the thesis's test has passed, so the stricter
tests only ever narrow what the thesis accepts.  Each verdict is kept on the
IB with the inputs it was computed from (`acceptance_check`), and a check
runs again only when those change (the contacts, the estimate): while the
fingers rest, a cycle reads the kept verdict.
*/

:- autoload(library(error), [domain_error/2]).
:- use_module(ib, [bb_get/2, bb_put/2]).
:- use_module(params, [param/2]).

%!  grasp_accepted(+Contacts, +Centre, +Radius, +Mu, +Axis) is semidet.
%
%   True if the grasp whose fingertip contacts are Contacts (on the
%   estimated shape of Centre, Radius and Axis, `none` for a sphere) passes
%   the acceptance `closure_acceptance` asks for besides the thesis's test.
%
%   @error domain_error(closure_acceptance, Mode) for an unknown mode.

grasp_accepted(Contacts, Centre, Radius, Mu, Axis) :-
    param(closure_acceptance, Mode),
    accepted(Mode, Contacts, Centre, Radius, Mu, Axis).

accepted(thesis, _, _, _, _, _) :- !.
accepted(epsilon, Contacts, Centre, Radius, Mu, Axis) :- !,
    param(closure_epsilon, Goal),
    Key = epsilon(Contacts, Centre, Radius, Mu, Axis),
    (   bb_get(acceptance_check, check(Key0, Epsilon0)),
        Key0 == Key
    ->  Epsilon = Epsilon0
    ;   foreign:grasp_epsilon(Contacts, Centre, Radius, Mu, Axis, Epsilon),
        bb_put(acceptance_check, check(Key, Epsilon))
    ),
    Epsilon >= Goal.
accepted(physics, Contacts, _, _, Mu, _) :- !,
    trial:grasp_holds(Contacts, Mu).
accepted(Mode, _, _, _, _, _) :-
    domain_error(closure_acceptance, Mode).
