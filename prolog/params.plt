/*  Tests of the named settings of params.pl (issue 8's per-change
    attribution): each of the six readings has a setting whose default is
    the thesis's reading and whose other value restores the first pass's
    behaviour.  Each test sets the override it needs, runs one pre-condition
    or body, and checks what the first pass's code did beside what the
    default does.  Run inside the embedded engine (tests/test_plunit.py).
*/

:- use_module(eos(ib)).
:- use_module(eos(params)).
:- use_module(eos(hand)).
:- use_module(eos(agents)).
:- use_module(eos(geometry)).
:- use_module(eos(agents/ep3)).
:- use_module(eos(agents/orientation)).

settings_ib :-
    ib_reset,
    bb_put(weight, [0.30, 0.70]),
    param(default_sub_rating, Defaults),
    forall(member(A-D, Defaults), bb_put(A:default, D)),
    param(initial_opportunistic, Os),
    forall(member(A-O, Os), bb_put(A:opportunistic, O)),
    bb_put(f1_angles, [0, 360, 360]),
    bb_put(f2_angles, [0, 360, 360]),
    bb_put(f3_angles, [0, 0, 0]),
    forall(member(N, [1, 2, 3]),
           ( finger_label(N, contact, L), bb_put(L, [fail, [], [], []]) )),
    bb_put(wrist_target, [0, 0, 0]),
    bb_put(wrist_coord, [0, 0, 0]),
    bb_put(wrist_contact, [fail, []]),
    bb_put(est_shape, []),
    bb_put(pshape, []),
    bb_put(foreign_pts, []).

with(Pairs) :-
    settings_ib,
    set_overrides(Pairs).

centred_grasp :-
    bb_put(stage, grasp),
    bb_put(est_shape, [[sphere, [100, 0, 0, 30], 1, []]]),
    bb_put(f1_coord, [100, -15, 20]),
    bb_put(f2_coord, [100, 15, 20]),
    bb_put(f3_coord, [100, 0, -20]).

:- begin_tests(settings, [cleanup((set_overrides([]), ib_reset))]).

%   Every named setting is a constant whose value is the first of its
%   values (the thesis's reading).

test(defaults_are_the_first_values,
     Names == [orientation_centre, table6_turn, idle_agents, rating_clamp,
               eq16_count, table4_behind, ep1_set_period,
               orientation_push, ep3_start_rate, decrease_rule,
               ep1_slide]) :-
    set_overrides([]),
    findall(Name, ( setting_values(Name, [Default, _]),
                    param_default(Name, Default),
                    named_setting(Name, Default) ),
            Names).

%   set_overrides/1 fixes the value in force; [] restores every default.

test(override_fixed_and_restored) :-
    set_overrides([idle_agents-noop]),
    named_setting(idle_agents, noop),
    set_overrides([]),
    named_setting(idle_agents, never).

%   The result's config lists a named setting added for the attribution only
%   when it departs from its default; orientation_centre always.

test(config_lists_departures_only) :-
    set_overrides([]),
    \+ in_config(idle_agents),
    \+ in_config(rating_clamp),
    in_config(orientation_centre),
    in_config(wrist_step),
    set_overrides([rating_clamp-none]),
    in_config(rating_clamp),
    \+ in_config(eq16_count),
    set_overrides([]).

%   2. Table 6: the first pass turned a standing cylinder +90 degrees about x
%   whatever its features; the default turns it -90 unless one is on its left.

test(table6_default_minus90, A == -90) :-
    set_overrides([]),
    grasp_choice([cylinder, [0, 0, 0, 30, z], 1, []], [], grasp(_, A, x)).

test(table6_plus90_always, [A-B == 90-90, cleanup(set_overrides([]))]) :-
    set_overrides([table6_turn-plus90]),
    grasp_choice([cylinder, [0, 0, 0, 30, z], 1, []], [], grasp(_, A, x)),
    grasp_choice([cylinder, [0, 0, 0, 30, x], 1, []], [left], grasp(_, B, z)).

%   3. Listing 1: a centred hand in the grasp stage gives the wrist no row
%   of Table 4; the first pass passed its pre-condition anyway.

test(idle_wrist_default_not_triggered, [setup(with([])), fail]) :-
    centred_grasp,
    wrist:pre.

test(idle_wrist_noop_triggered, [setup(with([idle_agents-noop])),
                                 cleanup(set_overrides([]))]) :-
    centred_grasp,
    wrist:pre.

%   ... and every other audited agent passes on its stage alone.

test(idle_agents_noop_stage_alone, [setup(with([idle_agents-noop])),
                                    cleanup(set_overrides([]))]) :-
    bb_put(stage, info),
    ep1_set:pre,                                % nothing to slide on
    post_shape:pre,                             % no EP1 data
    bb_put(shape_matching, true),
    bb_put(finger1:opportunistic, 0.85),
    bb_put(finger2:opportunistic, 0.85),
    bb_put(finger3:opportunistic, 0.85),
    ep3:pre.                                    % keeping them going already

test(idle_agents_default_not, [setup(with([])), fail]) :-
    bb_put(stage, info),
    (   ep1_set:pre
    ;   post_shape:pre
    ).

%   The first pass's ep1_set body, with a link-3 contact and nothing to
%   slide on either way (a contact on the silhouette of a small sphere),
%   had turned the direction back; the default's is not triggered and
%   does nothing.

test(ep1_set_noop_turns_back, [setup(with([idle_agents-noop])),
                               cleanup(set_overrides([])),
                               S == -1]) :-
    bb_put(stage, info),
    eos:bb_put(env, [[sphere, [0, 0, 0, 1]]]),  % too small to slide on
    eos:bb_put(env_history, [0-[]]),
    finger_label(1, contact, L),
    bb_put(L, [true, [], [], [[sphere, [0, 0, -1]]]]),
    ep1_set:body,
    bb_get(ep1_set:direction_z, S).

%   4. Listing 8's rate at 150 degrees: -0.5 as printed, 0 within (II-3).

test(rating_clamp_default, R =:= 0.0) :-
    set_overrides([]),
    tip_agent:rate(150, R).

test(rating_clamp_none, [R =:= -0.5, cleanup(set_overrides([]))]) :-
    set_overrides([rating_clamp-none]),
    tip_agent:rate(150, R).

%   5. Equation (16): five wrap contacts on the sphere raise its confidence
%   by 5 x c_d x c_i by default; the first pass left it at 0.8.

verify :-
    bb_put(est_shape, [[sphere, [100, 0, 0, 30], 0.8, []]]),
    On = [[sphere, [100, 0, 30]]],
    Off = [[sphere, [100, 0, 80]]],
    forall(member(N-L3, [1-On, 2-On, 3-Off]),
           ( finger_label(N, contact, L),
             bb_put(L, [true, [], On, L3]) )),
    ep3:body.

test(eq16_contacts, [setup(with([])), nondet, true(abs(C - (0.8 + 5 * 0.25 * 0.80)) < 1.0e-9)]) :-
    verify,
    bb_get(est_shape, [[sphere, _, C, _]]).

test(eq16_readings, [setup(with([eq16_count-readings])),
                     cleanup(set_overrides([])),
                     C == 0.8]) :-
    verify,
    bb_get(est_shape, [[sphere, _, C, _]]).

%   6. Table 4: the grasp plane in front of the centre (x < Xo) moves the
%   wrist forward (the first pass's motion and the default's); as printed
%   with Table 5's convention it would move backward.

plane_in_front :-
    bb_put(stage, grasp),
    bb_put(est_shape, [[sphere, [100, 0, 0, 30], 1, []]]),
    bb_put(f1_coord, [80, -15, 20]),
    bb_put(f2_coord, [80, 15, 20]),
    bb_put(f3_coord, [80, 0, -20]).

test(table4_default_forward, [setup(with([])), D == forward]) :-
    plane_in_front,
    wrist_agent:direction(grasp, D).

test(table4_printed_backward, [setup(with([table4_behind-printed])),
                               cleanup(set_overrides([])),
                               D == backward]) :-
    plane_in_front,
    wrist_agent:direction(grasp, D).

%   M1. ep1_set in shape description only: with a link-3 contact it can
%   slide from, it acts in shape matching with `info` and not at the
%   default, `description`, which still lets it act before shape matching.

slidable :-
    bb_put(stage, info),
    eos:bb_put(env, [[sphere, [130, 0, 0, 30]]]),
    eos:bb_put(env_history, [0-[]]),
    finger_label(3, contact, L),
    bb_put(L, [true, [], [], [[sphere, [100, 0, 0]]]]).

test(ep1_set_period_info, [setup(with([ep1_set_period-info])),
                           cleanup(set_overrides([]))]) :-
    slidable,
    bb_put(shape_matching, true),
    ep1_set:pre.

test(ep1_set_period_description, [setup(with([])), fail]) :-
    slidable,
    bb_put(shape_matching, true),
    ep1_set:pre.

test(ep1_set_period_description_before, [setup(with([]))]) :-
    slidable,
    ep1_set:pre.

%   M2. Listing 11's push: the true sphere is r 32, the estimate r 30.  The
%   default, `object`, pushes the wrist by the true radius the simulation
%   centres on (32 - 13); `estimate` by the estimate (30 - 13).

centre_listing11(Wx) :-
    bb_put(stage, info),
    bb_put(cycle, 7),
    eos:bb_put(env, [[sphere, [160, 8, -35, 32]]]),
    eos:bb_put(env_history, [0-[]]),
    bb_put(est_shape, [[sphere, [150, 5, -40, 30], 0.8, [[120, 5, -40]]]]),
    orientation:body,
    sim:apply_env_mod,
    bb_get(wrist_target, [Wx, 0, 0]).

test(orientation_push_estimate, [setup(with([orientation_push-estimate])),
                                 cleanup(set_overrides([])), true(Wx =:= 30 - 13)]) :-
    centre_listing11(Wx).

test(orientation_push_object, [setup(with([])), true(Wx =:= 32 - 13)]) :-
    centre_listing11(Wx).

%   R1. When the confidence starts shape matching (Listing 22) the
%   controller gives ep3 Listing 5's 0.20 by default (`listing5`),
%   `ep3_start` (0.5) with `assumed`.

start_matching(E) :-
    bb_put(stage, info),
    bb_put(est_shape, [[sphere, [150, 0, 0, 30], 0.8, []]]),
    bb_put(ep3:opportunistic, 0.0),
    controller:plan(info),
    bb_get(orientation:opportunistic, 1.0),
    bb_get(ep3:opportunistic, E).

test(ep3_start_assumed, [setup(with([ep3_start_rate-assumed])),
                         cleanup(set_overrides([])), true(E =:= 0.5)]) :-
    start_matching(E).

test(ep3_start_listing5, [setup(with([])), true(E =:= 0.20)]) :-
    start_matching(E).

%   R2. decrease(...): the wrist at 0.7 with its factor 0.5 falls by the
%   step 1 - 0.5 to 0.2, then to 0, never below, by default (`step`); to
%   0.35 with `factor`.

test(decrease_factor, [setup(with([decrease_rule-factor])),
                       cleanup(set_overrides([])), true(O =:= 0.7 * 0.5)]) :-
    bb_put(wrist:opportunistic, 0.7),
    decay_opportunistic(wrist, 0.5),
    bb_get(wrist:opportunistic, O).

test(decrease_step, [setup(with([])),
                     true((abs(O1 - 0.2) < 1.0e-12, O2 =:= 0.0))]) :-
    bb_put(wrist:opportunistic, 0.7),
    decay_opportunistic(wrist, 0.5),
    bb_get(wrist:opportunistic, O1),
    decay_opportunistic(wrist, 0.5),
    bb_get(wrist:opportunistic, O2).

:- end_tests(settings).
