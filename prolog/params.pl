:- module(params,
          [ param/2,                    % ?Name, ?Value
            param_source/2,             % ?Name, ?Source
            param_default/2,            % ?Name, ?Value
            param_defaults/1,           % -Pairs
            set_overrides/1,            % +Pairs
            overrides/1,                % -Pairs
            named_setting/2,            % ?Name, ?Value
            setting_values/2,           % ?Name, ?Values
            setting_pairs/1,            % -Pairs
            in_config/1                 % ?Name
          ]).

/** <module> Every constant of the EOS, with its source

Each constant is one constant/3 fact: its name, its value and where it comes
from, either the thesis (Listing, Table, Equation or section, with the line
of `seeds/000_d9b90850dc172b64.txt`) or "assumed: why".  Every constant
here has a row in `docs/fidelity.md` under "Constants" (a test checks it).

Lengths are in the thesis's units (the fingers' links are 20, 50 and 50
units long), angles in degrees.
*/

:- autoload(library(error), [existence_error/2, must_be/2,
                              type_error/2]).
:- autoload(library(lists), [member/2]).

%!  param(?Name, ?Value) is nondet.
%
%   Value is the value of the constant Name in this run: the override set
%   by set_overrides/1 if there is one, else the value below.

param(Name, Value) :-
    in_force(Name, Value).

%   in_force(?Name, ?Value): the value of each constant in this run, one
%   fact per constant in file order, rebuilt by set_overrides/1 (the
%   override if there is one, else the value below), so that a lookup is
%   one indexed fact.  A param/2 or named_setting/2 goal whose name is an
%   atom known when the calling clause is compiled becomes that lookup
%   (goal expansion, below).

:- dynamic in_force/2.

fix_in_force :-
    retractall(in_force(_, _)),
    forall(constant(Name, Value0, _),
           (   override(Name, Value1)
           ->  assertz(in_force(Name, Value1))
           ;   assertz(in_force(Name, Value0))
           )).

:- multifile system:goal_expansion/2.
:- dynamic system:goal_expansion/2.

system:goal_expansion(param(Name, Value), params:in_force(Name, Value)) :-
    \+ current_prolog_flag(xref, true),
    compiled_name(param, Name),
    constant(Name, _, _).
system:goal_expansion(named_setting(Name, Value), params:reading_value(Name, Value)) :-
    \+ current_prolog_flag(xref, true),
    compiled_name(named_setting, Name),
    setting_values(Name, _).

compiled_name(Predicate, Name) :-
    atom(Name),
    prolog_load_context(module, Module),
    Module \== params,
    Head =.. [Predicate, _, _],
    predicate_property(Module:Head, imported_from(params)).

%!  quiet_default(?Name, ?Value) is nondet.
%
%   Name is a constant of the stricter acceptance (issue 12, beyond the
%   thesis) at its default Value, in a run whose `closure_acceptance` is
%   `thesis`: a result's `config` leaves these out, so that a thesis run's
%   result stays as it was before they existed.

quiet_default(Name, Value) :-
    member(Name, [closure_acceptance, closure_epsilon, closure_physics_checks]),
    constant(Name, Value, _),
    param(closure_acceptance, thesis).

%!  param_default(?Name, ?Value) is nondet.
%
%   Value is the value of the constant Name as this file gives it,
%   whatever the run overrides.

param_default(Name, Value) :-
    constant(Name, Value, _).

%!  param_defaults(-Pairs) is det.
%
%   Pairs is every constant as Name-Value, as this file gives them, in
%   file order.

param_defaults(Pairs) :-
    findall(Name-Value, constant(Name, Value, _), Pairs).

%!  set_overrides(+Pairs) is det.
%
%   Replace the run's overrides by Pairs, a list of Name-Value: until the
%   next call, param(Name, Value) gives Value.  `set_overrides([])` restores
%   every constant.  The driver calls it at the start of each episode
%   (Setup key `params`), so that an override lasts one run.  Types are
%   checked by the caller (eos_bridge.episode.api), which knows what each constant
%   means; here only the names are.
%
%   @error existence_error(param, Name) if Name is not a constant; then
%          no override is left in place.

set_overrides(Pairs) :-
    must_be(list, Pairs),
    retractall(override(_, _)),
    catch(check_overrides(Pairs), Error,
          ( fix_in_force,
            fix_readings,
            throw(Error)
          )),
    forall(member(Name-Value, Pairs),
           assertz(override(Name, Value))),
    fix_in_force,
    fix_readings.

check_overrides(Pairs) :-
    forall(member(Pair, Pairs),
           (   Pair = Name-_,
               atom(Name),
               constant(Name, _, _)
           ->  true
           ;   Pair = Name-_
           ->  existence_error(param, Name)
           ;   type_error(pair, Pair)
           )).

%!  named_setting(?Name, ?Value) is nondet.
%
%   Value is the value in force of the named setting Name (setting_values/2),
%   fixed by set_overrides/1 at the start of each episode, so that an
%   agent's pre-condition asks it by one fact lookup per cycle rather than
%   through param/2.

named_setting(Name, Value) :-
    reading_value(Name, Value).

:- dynamic reading_value/2.

fix_readings :-
    retractall(reading_value(_, _)),
    forall(setting_values(Name, _),
           (   param(Name, Value)
           ->  assertz(reading_value(Name, Value))
           ;   true
           )).

%!  setting_values(?Name, ?Values) is nondet.
%
%   Name is a named setting: a constant below that chooses between readings
%   of the thesis, Values its allowed values, the first the default (the
%   thesis's reading, issues 8 and 26).  The other value of each restores the
%   reading before (the first pass's, or the second's for ep1_set_period,
%   orientation_push, ep3_start_rate, decrease_rule and ep1_slide), so that
%   each change can be measured alone
%   (`eos reproduce --ablations readings`; docs/fidelity.md, "Named
%   settings").

setting_values(orientation_centre, [object, estimate]).
setting_values(table6_turn, [figure38, plus90]).
setting_values(idle_agents, [never, noop]).
setting_values(rating_clamp, [clamp, none]).
setting_values(eq16_count, [contacts, readings]).
setting_values(table4_behind, [table5, printed]).
setting_values(ep1_set_period, [description, info]).
setting_values(orientation_push, [object, estimate]).
setting_values(ep3_start_rate, [listing5, assumed]).
setting_values(decrease_rule, [step, factor]).
setting_values(ep1_slide, [first_surface, touched]).

%!  setting_pairs(-Pairs) is det.
%
%   Pairs is every named setting as Name-Values (setting_values/2).

setting_pairs(Pairs) :-
    findall(Name-Values, setting_values(Name, Values), Pairs).

%!  in_config(?Name) is nondet.
%
%   Name is a constant that the result's `config` records (eos:config/1).
%   Every constant is, except the named settings added for issue 8's
%   attribution (all but orientation_centre, which config held before) while
%   they hold their default: a run at the thesis's readings keeps the config,
%   and the pinned results, it had before these settings were named, and a
%   run that departs from a reading records it (in `config` and in its
%   `overrides`).

in_config(Name) :-
    constant(Name, Default, _),
    (   setting_values(Name, _),
        Name \== orientation_centre,
        param(Name, Default)
    ->  fail
    ;   true
    ).

%!  overrides(-Pairs) is det.
%
%   Pairs is the list of Name-Value overrides now in force, in the order set.

overrides(Pairs) :-
    findall(Name-Value, override(Name, Value), Pairs).

:- dynamic override/2.

%!  param_source(?Name, ?Source) is nondet.
%
%   Source is the string that says where the constant Name comes from.

param_source(Name, Source) :-
    constant(Name, _, Source).

%   constant(Name, Value, Source).  Dynamic only so that a calibration
%   script can try values (design.md section 8); runs never change it.

:- dynamic constant/3.

:- initialization((fix_in_force, fix_readings)).

% --- The simulated hand (Chapter 3) ---------------------------------------
constant(wrist_radius, 40,
         "Section 3.1, seed line 1777: wrist_radius R = 40").
constant(org_f1, [0, -15, 40],
         "Listing 16, seed line 1798").
constant(org_f2, [0, 15, 40],
         "Listing 16, seed line 1799").
constant(org_f3, [0, 0, -40],
         "Listing 16, seed line 1800").
constant(f1_links, [20, 50, 50],
         "Listing 17, seed line 1825").
constant(f2_links, [20, 50, 50],
         "Listing 17, seed line 1825").
constant(f3_links, [20, 50, 50],
         "Listing 17, seed line 1825").

% --- The rating system (Section 2.4) ---------------------------------------
constant(weight, [0.30, 0.70],
         "Chapter 5 (Section 5.1): the weights of every experiment unless varied").
constant(learned_unseen, 0.5,
         "assumed: the learned sub-rating (Equation 24, Section 7.2) of an agent in a context its table does not hold; 0.5 is the middle of [0, 1], where eos learn's squashing puts an agent that does neither better nor worse than the others in its context (docs/learning.md)").

% --- EP1 (Section 4.1) ------------------------------------------------------
constant(probe_radius, 1.0,
         "Section 4.1.1, seed line 2235: hard hemispherical fingertip of radius 1").
constant(ep1_roll, 0.5,
         "assumed: arc length of each EP1 roll; a short local roll (the fingertip turns about 30 degrees), the thesis gives none").
constant(ep1_noise, 0.001,
         "assumed: sigma of the measured arc length and rolling angle, 'constant, low' (Section 4.1.1); about 0.003 curvature error, so R=30 reads sphere 99.9% of probes, R=100 62%").
constant(r_max, 150.0,
         "assumed: the 'max' of Equations (11)-(15); about 4x the largest graspable radius (Section 5.5), 1/150 about 2.3 sigma of the EP1 error").
constant(sphere_ratio, 1.5,
         "assumed: the 'approximately equal' of Equation (11), larger/smaller radius at most 1.5").

% --- The agents (Chapter 2) --------------------------------------------------
constant(agents,
         [end, finger1, finger2, finger3, wrist, ep3, tip, ep1_set, ep1,
          post_shape, orientation],
         "assumed: the eleven agents of Table 2; the order (which breaks ties, Listing 13) extends the grasp-stage agents_pre of seed line 1565, [end, finger1, finger2, finger3, wrist, tip], with the info-stage agents in the order of Table 2").
constant(default_sub_rating,
         [end-0.10, finger1-0.60, finger2-0.60, finger3-0.60, wrist-0.70,
          ep3-0.50, tip-0.50, ep1_set-0.50, ep1-0.70, post_shape-0.60,
          orientation-0.60],
         "assumed: Table 7's cells are lost except finger1's 0.60 (seed line 1642); calibrated on the baseline episode (design.md section 8)").
constant(initial_opportunistic,
         [end-0.0, finger1-0.0, finger2-0.0, finger3-0.0, wrist-0.0,
          ep3-0.0, tip-0.0, ep1_set-0.0, ep1-1.0, post_shape-0.0,
          orientation-0.0],
         "assumed: the run starts with EP1 at the initial contact (Section 2.2.1, Figure 27: shape description begins with ep1)").
constant(finger_keep_going, 0.85,
         "Listing 4, seed lines 1234-1236: ep3 resets the finger agents' opportunistic sub-ratings to 0.85").
constant(finger_decay, 0.90,
         "assumed: decrease(FingerO) of Listings 2-3 is a factor, as ep1's Listing 21 decay of 0.90; with decrease_rule=step (the default) the decrease subtracts 1 - 0.90, floored at 0").
constant(wrist_raise, 0.30,
         "assumed: increase(WristO) of Listings 2-3, added and capped at 1.0").
constant(wrist_decay, 0.50,
         "assumed: the wrist lowers its own opportunistic sub-rating by this factor after a move (with decrease_rule=step, the default, by 1 - this, floored at 0)").
constant(ep1_decay, 0.90,
         "Listing 21, seed line 2340: eval(Ep1RateO * 0.90, NewEp1RateO)").
constant(ep3_stimulate, [wrist-1.0, ep3-0.20, ep1_set-0.0],
         "Listing 5, seed lines 1250-1254").
constant(ep3_start, 0.50,
         "assumed: NewEP3OppRate of Listing 22 (seed line 2375), the sub-rating the controller gives ep3 when shape matching starts, with ep3_start_rate=assumed (the behaviour before the third pass; the default takes Listing 5's 0.20)").
constant(orientation_start, 1.0,
         "Listing 15, seed line 1707: the orientation sub-rating is set to maximum, 1.0").
constant(end_trigger, 1.0,
         "Section 2.3.2 end agent, seed line 1542: the opportunistic sub-rating of end is set to 1.00").

% --- The hand's motions -----------------------------------------------------
constant(joint_step, 5.0,
         "assumed: degrees per increase/decrease of a joint angle (Listings 2-3); calibrated on the baseline").
constant(grasp_joint_step, 2.0,
         "assumed: degrees per increase of joints 2 and 3 in the grasp stage (Listing 3), finer than the info stage's so that a fingertip contact can be found; calibrated on the baseline").
constant(joint_back_step, 1.0,
         "assumed: degrees per decrease of joint 2 when link 3 touches without the fingertip (Listing 3); smaller than joint_step so that the finger settles").
constant(joint_limit, 110.0,
         "assumed: largest actuation of joints 2 and 3 from straight, degrees").
constant(wrist_step, 0.80,
         "assumed: wrist move per execution in the info stage (Table 3); calibrated on the baseline").
constant(grasp_wrist_step, 2.5,
         "assumed: wrist move per execution in the grasp stage (Table 4); calibrated on the baseline").
constant(much_more, 20.0,
         "assumed: 'much more actuated' of Table 3, a difference of summed joint actuation in degrees").
constant(centre_tolerance, 2.0,
         "assumed: how far off-centre (Table 4) or off the object's centre (the grasp plane, task (i) of tip) the hand may be, in units").
constant(ep1_step, 5.0,
         "assumed: arc length from one EP1 contact point to the next (Listing 9, Figure 8)").
constant(max_overlap, 10.0,
         "assumed: MaxDOverlap of Listing 19, how deep a fingertip contact may reach").
constant(centre_offset, 120,
         "assumed: [Xc, Yc, Zc] of Listing 11 is the wrist centre moved to the open fingertips, 120 units ahead (links 20 + 50 + 50)").
constant(orientation_centre, object,
         "Listing 11, seed lines 1433-1444: the hand is centred on the true object, member([sphere,[Xo,Yo,Zo,Radius]],Objects), and the transition applied to the Objects in the environment (the simulation computes it, the agent may not read env); 'estimate' centres on the estimated shape instead (Section 2.3.1, seed lines 985-987), a named setting for the ablation").
constant(table6_turn, figure38,
         "Table 6 and Section 5.2.2, seed lines 3201-3202, 3224-3225, 3258-3264, 3286: a standing cylinder turns -90 degrees about x, bringing a feature on its left under it to finger 3 (Figure 38: 'Sphere Contact (Finger 3)'), +90 if a secondary feature is known on its left (alternate rotation schemes); a cylinder along x turns +90 about z, -90 with a feature on its left; 'plus90' is the first pass's reading, always +90 about x (axis z) and +90 about z (axis x), a named setting for the ablation").
constant(wrist_push, 13,
         "Listing 11, seed line 1451: eval(Wx + Radius - 13, NewWx)").

% --- Readings of the controller and the agents (issue 8) ------------------
constant(idle_agents, never,
         "Listing 1, seed lines 1043-1052: an agent's pre-condition is if(<triggering condition>, true, fail), so no agent passes it when its body would change nothing ('never'); 'noop' is the first pass's reading, in which the fingers, wrist, ep3, tip, ep1_set and post_shape passed their pre-conditions whenever their stage held and then ran a no-op, a named setting for the ablation").
constant(rating_clamp, clamp,
         "Equation (II-3), seed lines 4888-4890, 1612-1614: 0 =< P =< 1, so Listing 8's rate 1 - |angle - 60|/60 is kept at 0 above 120 degrees ('clamp'); 'none' is the first pass's reading, the listing's expression unbounded (negative above 120 degrees), a named setting for the ablation").
constant(eq16_count, contacts,
         "Equation (16), seed lines 2379-2381, 2419: n counts the contacts of the hand with ShapeX, so each wrap contact ep3 finds on an estimated shape when verifying adds c_d x c_i ('contacts'); 'readings' is the first pass's reading, only matched EP1 readings count, a named setting for the ablation").
constant(table4_behind, table5,
         "Table 4 with Table 5's 'behind: Xmin > Xo' (seed lines 1201-1202, 1495): forward when the grasp plane is in front of the centre (x < Xo), backward when behind it; this is also the first pass's motion (issue 8 changed only its reading); 'printed' moves forward when the plane is behind (x > Xo) as Table 4 prints it with Table 5's convention, which pushes the plane further past the centre (the baseline then never grasps), a named setting to show it").

% --- Readings of the third pass: the thesis's first, the behaviour before second
constant(ep1_set_period, description,
         "Figure 2 (seed lines 836-837) and Section 5.1 (2852-2857: 'shape description is a regular alternation among three agents: ep1, post-shape and ep1-set') put ep1_set in shape description: 'description' (the default) fails its pre-condition once orientation has begun shape matching; 'info' (the behaviour before the third pass) lets it act in the whole info stage, where post_shape's 1.00 after every reading lets it slide at the first link-3 contact of shape matching, a named setting").
constant(orientation_push, object,
         "Listing 11, seed lines 1433-1451: member([sphere,[Xo,Yo,Zo,Radius]],Objects) binds the Radius of both the Transition and the push eval(Wx + Radius - 13, NewWx), so with 'object' (the default) the push takes the true radius (the simulation writes it, as it computes the Transition; only with orientation_centre=object); 'estimate' (the behaviour before the third pass) pushes by the estimated radius, a named setting").
constant(ep3_start_rate, listing5,
         "Listing 22, seed line 2375, leaves NewEP3OppRate, ep3's sub-rating when shape matching starts, without a value: 'listing5' (the default) takes the only value the thesis prints for ep3 coordinating the fingers, Listing 5's 0.20 (seed line 1253, ep3_stimulate); 'assumed' (the behaviour before the third pass) takes ep3_start, a named setting").
constant(decrease_rule, step,
         "Listings 2-3, seed lines 1124, 1160, print decrease(FingerO, NewFingerO) without a rule, and the wrist's and tip's own decreases are not printed: 'step' (the default) subtracts what the factor (finger_decay, wrist_decay, tip_decay) takes from a full sub-rating, 1 - factor, floored at 0 (Equation II-3 bounds a sub-rating at 0), the mirror of increase's capped addition, so an opportunistic sub-rating can reach 0; 'factor' (the behaviour before the third pass) multiplies, a named setting").
constant(ep1_slide, first_surface,
         "Section 5.2.2, seed lines 3209-3212: in sphere case V 'both shapes are discovered during the period of shape description', so with 'first_surface' (the default) an EP1 slide (Listing 9) meets the first surface along its way (from the hand, along +x) over all objects; 'touched' (the behaviour before the third pass) projects it onto the touched object only, a named setting").

% --- Shape estimation (Section 4.1.3, 4.2) ---------------------------------
constant(confidence_contact, 0.25,
         "assumed: c_d of Equation (16), the constant confidence of having touched a shape").
constant(confidence_reading,
         [sphere-0.80, cylinder-0.60, paraboloid-0.40, flat-0.20,
          hyperboloid-0.20],
         "assumed: c_i of Equation (16) by the class EP1 predicts; a sphere above a cylinder or paraboloid (Section 4.1.3, seed lines 2395-2400)").
constant(confidence_goal, 0.75,
         "Section 2.2.1, seed line 859, and Listing 22: the minimum confidence, 0.75").
constant(radius_match, 0.40,
         "assumed: translate matches an EP1 reading to an estimated shape of the same class whose radius differs by at most this fraction (Section 2.3.2 post_shape); one reading's radius has a spread of about 14% at R = 30 with ep1_noise, so this is about 3 sigma").
constant(foreign_tolerance, 0.15,
         "assumed: a contact point satisfies an estimated shape's equation (Listing 24) when its distance from the surface is at most this fraction of the radius").

% --- Grasp quality and graspability (Sections 4.4, 5.5) -----------------------
constant(mu, 0.5,
         "assumed: the coefficient of friction of a hard fingertip with a thin rubber skin (Section 1, seed line 461); the thesis gives no value").
constant(max_opening, 80,
         "Section 5.5: the hand can grasp objects under 80 units tall").
constant(graspable_margin, 0.05,
         "Section 5.5: within 5% of the opening the object is deemed not graspable").
% --- Beyond the thesis: a stricter acceptance of the grasp (issue 12) --------
%   Left out of a result's `config` while at their defaults (quiet_default/2),
%   so that a thesis run's result is what it was before they existed.
constant(closure_acceptance, thesis,
         "beyond the thesis (issue 12): the test that ends the grasp stage besides active closure (19)(22) on the estimate (Section 4.4); thesis: none; epsilon: the Ferrari-Canny epsilon of the contacts on the estimated shape reaches closure_epsilon; physics: the MuJoCo check of eos verify holds the true object (a simulated trial)").
constant(closure_epsilon, 0.05,
         "assumed (issue 12): the epsilon goal of closure_acceptance = epsilon; eos run --closure epsilon:E sets it; 0.05 is about a third of the baseline's 0.13").
constant(closure_physics_checks, 25,
         "assumed (issue 12): the most physics trials in one episode with closure_acceptance = physics (one trial costs about 1 s); beyond it no grasp is accepted").
constant(tip_decay, 0.90,
         "assumed: tip lowers its own opportunistic sub-rating by this factor each time it acts, as ep1 does (Listing 21; with decrease_rule=step, the default, by 1 - this, floored at 0); without it a finger whose grasp-triangle angle is far from 60 degrees never acts (its rate of Listing 8 stays below tip's)").
constant(tip_start, 0.50,
         "assumed: the opportunistic sub-rating the controller gives tip when the grasp stage begins (Listing 22's stage change), so that tip takes part in Pattern B (Figure 29)").

% --- The jaw gripper (Chapter 6) ----------------------------------------------
%   Angles in degrees, lengths in the units of Figures 49 and 57-65 (axes of
%   about +-3).  Pins are [Phi, D], polar on their disc (Listing 26).
constant(jaw_agents, [configA, configB, configC, configD],
         "Section 6.2.3, seed line 4040: the four agents configA, configB, configC, configD; the list order breaks rating ties (Listing 13)").
constant(jaw_pins,
         [ configA-[[90, 2], [210, 2], [330, 2]],
           configB-[[0, 0], [60, 2], [180, 2], [240, 2]],
           configC-[[0, 0.5], [60, 2.2], [150, 2.2], [250, 1.4]],
           configD-[[30, 0.8], [100, 1.6], [170, 2.4], [240, 1.2], [310, 2.0]] ],
         "configB: Listing 26, seed line 3831.  configA, configC, configD assumed from Section 6.2 and Table 13 (3 pins (semi-)regular; 4 pins varied; 5 pins varied) at disc B's scale: A an equilateral triangle of pins at B's radius 2; C a pin near the centre, two at radius 2.2 a quarter turn apart and one at 1.4; D five pins at five different radii 0.8-2.4, 70 degrees apart (docs/jaw.md)").
constant(jaw_default_sub_rating,
         [configA-0.8, configB-0.6, configC-0.7, configD-0.5],
         "Table 13, seed lines 4101-4112").
constant(jaw_weight, [0.4, 0.6],
         "Section 6.2.4, seed line 4120: 0.4 for the default weight and 0.6 for the opportunistic weight").
constant(jaw_opportunistic_sub_rating,
         [ configA-[[semi_regular, odd, 0.60], [semi_regular, even, 0.55],
                    [irregular, odd, 0.55], [irregular, even, 0.50]],
           configB-[[semi_regular, odd, 0.55], [semi_regular, even, 0.60],
                    [irregular, odd, 0.50], [irregular, even, 0.55]],
           configC-[[semi_regular, odd, 0.50], [semi_regular, even, 0.55],
                    [irregular, odd, 0.55], [irregular, even, 0.60]],
           configD-[[semi_regular, odd, 0.55], [semi_regular, even, 0.50],
                    [irregular, odd, 0.60], [irregular, even, 0.55]] ],
         "assumed: Table 14 (seed line 4124) keeps its rows but not its values; 0.50 plus 0.05 when the disc's pin count has the face's edge parity and 0.05 when its arrangement ((semi-)regular A, B; varied C, D) matches the face's regularity; 0.05 is below 1/15, the largest step for which the (semi-)regular rows still try the discs in the order A, C, B, D of Tables 15-17 (docs/jaw.md)").
constant(jaw_rstep, 2.3,
         "assumed: Rstep of Listing 29 (seed line 4034), 'rotate rotary by a small amount' (Section 6.2.3, seed line 4049); a full turn is then 157 steps and, with the cycle that drops the disc, 158 cycles, the spacing of the four discs' snapshots in Figure 62 (cycles 1, 158, 316, 474; seed lines 4353-4368)").
constant(jaw_rotary_max, 360.0,
         "Section 6.2.3, seed line 3974: a disc that has rotated through 360 degrees without the goal is dropped (rotary_max of Listing 29)").
constant(jaw_max_cycles, 631,
         "Tables 15-17, seed line 4157: 631 is the maximum number of cycles of one program execution").
constant(jaw_goal, [2, 1],
         "Section 6.2, seed line 3711: a minimum of 2 edge contacts and 1 face contact for each disc (Listing 29)").
constant(jaw_edge_band, 0.10,
         "Listing 28, seed line 3911: abs(Diff) < 0.10 for an edge contact").
constant(jaw_vertical, 0.01,
         "Listing 28, seed line 3875: DeltaX < 0.01 is a vertical edge (read as abs(DeltaX) < 0.01, see docs/fidelity.md)").

% --- Stansfield's rules (seed 001, prolog/stansfield/) ----------------------
%   Seed 001 line numbers.  Lengths in Stansfield's units (never stated) for
%   her cases; the EOS-fed polyhedra use the EOS hand's span (stansfield_eos).
constant(stansfield_span, 185,
         "assumed: the span S of the hand (192: 'the span of the hand be known'; never given); the six printed cases bound it to 139 =< S < 232 (Fig 16/17: 139 fits front/back, 232 does not fit left/right); 185, the middle of that interval").
constant(stansfield_large_enough, 60,
         "assumed: the size T a one-extended part must reach in the top view for a wrap from the top (265: 'not large enough in that aspect'); the cases bound it to 43 < T =< 77 (Fig 9's 43 is not, Fig 28's 77 is); 60, about the middle").
constant(stansfield_support, table,
         "Seed 001 line 467: the objects stand on a table (or a base), so no opposition is top/bottom and no view is the bottom (109); named setting: none admits top/bottom oppositions, as the EOS hand's fingers 1-2 against finger 3").
constant(stansfield_views, sensed,
         "Seed 001 lines 188, 457: no fingers on unsensed parts, so a view of an EOS shape counts only where some contact's outward normal is within stansfield_sense_angle of it; named setting: all treats every view as sensed (the object as modelled)").
constant(stansfield_sense_angle, 45,
         "assumed: degrees between a contact's outward normal and a view's direction for the view to count as sensed (issue 15); half the 90 degrees between neighbouring views, so every normal senses at least one view").
constant(stansfield_part_elongation, 2.0,
         "assumed: an EOS part is one-extended in a view when its longer extent there is at least this many times its shorter, else two-extended (136: 'dimension in only one direction' / 'in two'); Stansfield's vision labels are not rebuilt (Fig 9's 37 x 43 top view is labelled one-extended)").
constant(stansfield_extent, component,
         "Seed 001 lines 216, 238, read: 'object fits into span of hand' measures the component grasped across the opposition pair; Fig 28 forces it (the object's 247 across would refuse the printed grip opposed left/right, the body's 98 fits); named setting: object, the literal reading").
