/*  Tests of Stansfield's preshape rules (prolog/stansfield/), seed 001.
    Run inside the embedded engine by tests/test_plunit.py, or by hand:
    eos prolog prolog/load.pl -g "load_test_files([]), run_tests"
    (every .plt beside a loaded file; `eos prolog FILE.plt -g run_tests`
    runs one file's units)
*/

:- use_module(library(apply)).
:- use_module(library(lists)).
:- use_module(eos(params)).
:- use_module(eos(stansfield/stansfield)).
:- use_module(eos(stansfield/cases)).

%   helper_module(-Module): the module of this file's helpers, the mutated
%   rules below: `user` when the file is consulted, `plunit` when
%   load_test_files/1 loads it.

helper_module(Module) :-
    context_module(Module).

%   The six printed cases: the grasp set equals the printed one as a set
%   (the printed order varies).

:- begin_tests(stansfield_printed).

test(fig9_fig14, Grasps == Printed) :-
    printed_case(fig9, AP, Printed0),
    msort(Printed0, Printed),
    grasp_set(AP, Grasps).

test(fig16_fig17, Grasps == Printed) :-
    printed_case(fig16, AP, Printed0),
    msort(Printed0, Printed),
    grasp_set(AP, Grasps).

test(fig23_fig24, Grasps == Printed) :-
    printed_case(fig23, AP, Printed0),
    msort(Printed0, Printed),
    grasp_set(AP, Grasps).

test(fig28_fig29, Grasps == Printed) :-
    printed_case(fig28, AP, Printed0),
    msort(Printed0, Printed),
    grasp_set(AP, Grasps).

test(fig32_fig33, Grasps == Printed) :-
    printed_case(fig32, AP, Printed0),
    msort(Printed0, Printed),
    grasp_set(AP, Grasps).

test(fig35_fig36, Grasps == Printed) :-
    printed_case(fig35, AP, Printed0),
    msort(Printed0, Printed),
    grasp_set(AP, Grasps).

test(six_cases, N == 6) :-
    aggregate_all(count, printed_case(_, _, _), N).

test(printed_sets_have_no_duplicates) :-
    forall(printed_case(_, _, P),
           ( msort(P, S),
             sort(P, S)
           )).

:- end_tests(stansfield_printed).

%   The two cases described without a dump, and the symmetries.

:- begin_tests(stansfield_properties).

test(ellipsoid_only_wraps, Preshapes == [wrap]) :-          % 381
    ellipsoid(AP),
    grasp_set(AP, Grasps),
    findall(P, member(grasp(P, _, _, _, _), Grasps), Ps),
    sort(Ps, Preshapes).

test(ellipsoid_wrap_from_above) :-                          % Fig 27, 459
    ellipsoid(AP),
    grasp_set(AP, Grasps),
    memberchk(grasp(wrap, body, top, _, _), Grasps).

test(gear_lying_flat_grip_from_above) :-                    % 467, Fig 38
    gear_lying_flat(AP),
    grasp_set(AP, Grasps),
    memberchk(grasp(grip, body, top, _, _), Grasps).

test(gear_lying_flat_no_pinch_on_the_table, Pinches == []) :-
    gear_lying_flat(AP),
    grasp_set(AP, Grasps),
    include([G]>>(G = grasp(pinch, _, _, _, _)), Grasps, Pinches).

test(mirror_of_every_case) :-
    forall(symmetry_case(Name, AP),
           assertion(mirror_holds(Name, AP))).

test(rotations_of_every_case) :-
    forall(symmetry_case(Name, AP),
           assertion(rotations_hold(Name, AP))).

test(no_top_bottom_on_a_table, TB == []) :-                 % 467
    eos_sphere_modelled(AP),
    grasp_set(AP, [support(table)], Grasps),
    include(top_bottom, Grasps, TB).

test(support_none_admits_the_eos_opposition) :-
    eos_sphere_modelled(AP),
    grasp_set(AP, [support(none)], Grasps),
    memberchk(grasp(wrap, body, front, center_of(curved_surface),
                    from(curved_surface, top)-from(curved_surface, bottom)),
              Grasps),
    \+ memberchk(grasp(grip, _, _, _, _), Grasps).

test(support_none_adds_only_top_bottom, Added == Expected) :-
    printed_case(fig32, AP, _),
    grasp_set(AP, [support(table)], Table),
    grasp_set(AP, [support(none)], None),
    subtract(None, Table, Added),
    Expected = [ grasp(grip, body, back, center_of(contour),
                       from(contour, top)-from(contour, bottom)),
                 grasp(grip, body, right, center_of(contour),
                       from(contour, top)-from(contour, bottom)) ].

test(fig9_part_in_the_left_aspect_blocks_the_left_wrap) :-
    all_rules(Rules),
    check_holds(fig9_left_blocked, Rules).

test(fig16_on_its_side_too_large) :-
    all_rules(Rules),
    check_holds(fig16_on_its_side, Rules).

test(fig13_needs_only_the_front) :-
    all_rules(Rules),
    check_holds(fig13_front_only, Rules).

test(fewer_aspects_fewer_grasps) :-                          % 192
    forall(( symmetry_case(_, AP),
             AP = aspect_polyhedron(O, C, Views, R),
             select(_, Views, Fewer)
           ),
           ( grasp_set(AP, All),
             grasp_set(aspect_polyhedron(O, C, Fewer, R), Some),
             subset(Some, All)
           )).

test(empty_polyhedron_no_grasps, Grasps == []) :-           % 192: fewer aspects, fewer grasps
    grasp_set(aspect_polyhedron(object([50, 50, 50], 3, [body]),
                                [component(body, 1, [50, 50, 50])], [], []),
              Grasps).

:- end_tests(stansfield_properties).

%   What the cases force: the bounds of the span and of "large enough",
%   and the readings of the scan.

:- begin_tests(stansfield_readings).

test(span_interval, Holds-Fails == [139, 231]-[138, 232]) :-
    include([S]>>printed_all([span(S)]), [138, 139, 231, 232], Holds),
    exclude([S]>>printed_all([span(S)]), [138, 139, 231, 232], Fails).

test(large_enough_interval, Holds-Fails == [43.5, 77]-[43, 77.5]) :-
    include([T]>>printed_all([large_enough(T)]), [43, 43.5, 77, 77.5], Holds),
    exclude([T]>>printed_all([large_enough(T)]), [43, 43.5, 77, 77.5], Fails).

test(chosen_values_inside, [S, T] == [185, 60]) :-
    param(stansfield_span, S),
    param(stansfield_large_enough, T),
    S >= 139,
    S < 232,
    T > 43,
    T =< 77.

%   Fig 11 read as Rim OR (Planar AND fits): Fig 16's rim would get a grip
%   from the top opposed left/right, which Fig 17 does not print.
test(fig11_other_precedence_breaks_fig16, Extra == [Lr]) :-
    helper_module(M),
    printed_case(fig16, AP, Printed0),
    msort(Printed0, Printed),
    findall(R, stansfield_rule(R, _), Rules0),
    once(select(grip_top_body_lr, Rules0, M:and_binds_first_grip_top_lr, Rules)),
    grasp_set_with(Rules, AP, [], Grasps),
    subtract(Grasps, Printed, Extra),
    Lr = grasp(grip, body, top, center_of(contour),
               from(contour, left)-from(contour, right)).

%   The object's extent instead of the component's: Fig 28's 247 across
%   refuses the printed grip opposed left/right.
test(object_extent_breaks_fig28, Missing == [Lr]) :-
    printed_case(fig28, AP, Printed0),
    msort(Printed0, Printed),
    grasp_set(AP, [extent(object)], Grasps),
    subtract(Printed, Grasps, Missing),
    Lr = grasp(grip, body, top, center_of(contour),
               from(contour, left)-from(contour, right)).

test(fig28_extents_do_not_add_up) :-
    printed_case(fig28, aspect_polyhedron(object([_, LR, _], _, _), Cs, _, _), _),
    memberchk(component(body, _, [_, B, _]), Cs),
    memberchk(component(part, _, [_, P, _]), Cs),
    LR =\= B + P.

test(fig32_extents_do_not_add_up) :-
    printed_case(fig32, aspect_polyhedron(object([_, LR, _], _, _), Cs, _, _), _),
    memberchk(component(body, _, [_, 99, _]), Cs),
    memberchk(component(part, _, [_, 97, _]), Cs),
    LR =:= 230.

%   The reading of the axes as [front/back, left/right, up/down]: Fig 9's
%   body (80) and part (43) side by side make the object's 122 within one.
test(fig9_extents_nearly_add_up, B + P - LR =:= 1) :-
    printed_case(fig9, aspect_polyhedron(object([_, LR, _], _, _), Cs, _, _), _),
    memberchk(component(body, _, [_, B, _]), Cs),
    memberchk(component(part, _, [_, P, _]), Cs).

:- end_tests(stansfield_readings).

%   Changing any rule breaks at least one case: drop each rule in turn, or
%   alter its conclusion (another preshape, another approach), and some
%   printed case or property fails.

:- begin_tests(stansfield_mutation).

test(all_checks_pass_unmutated, Failed == []) :-
    all_rules(Rules),
    failed_checks(Rules, Failed).

test(dropping_any_rule_breaks_a_case, Survivors == []) :-
    all_rules(Rules),
    findall(R,
            ( member(R, Rules),
              selectchk(R, Rules, Mutant),
              failed_checks(Mutant, [])
            ),
            Survivors).

test(altering_any_preshape_breaks_a_case, Survivors == []) :-
    helper_module(M),
    all_rules(Rules),
    findall(R,
            ( member(R, Rules),
              select(R, Rules, M:altered(preshape, R), Mutant),
              failed_checks(Mutant, [])
            ),
            Survivors).

test(altering_any_approach_breaks_a_case, Survivors == []) :-
    helper_module(M),
    all_rules(Rules),
    findall(R,
            ( member(R, Rules),
              select(R, Rules, M:altered(approach, R), Mutant),
              failed_checks(Mutant, [])
            ),
            Survivors).

%   Deleting one condition (a conjunct of a rule's body) is not always
%   caught: the measure docs/fidelity.md reports (36 of 71 survive).
test(condition_deletions, [Conditions, Survivors] == [71, 36]) :-
    helper_module(M),
    all_rules(Rules),
    findall(R-I,
            ( member(R, Rules),
              rule_conditions(R, Cs),
              nth1(I, Cs, _)
            ),
            All),
    length(All, Conditions),
    findall(R-I,
            ( member(R-I, All),
              select(R, Rules, M:condition_deleted(R, I), Mutant),
              catch(failed_checks(Mutant, []), _, fail)
            ),
            Found),
    length(Found, Survivors).

test(rules_are_one_clause_each) :-
    forall(stansfield_rule(R, _),
           ( functor(Head, R, 2),
             aggregate_all(count, clause(stansfield:Head, _), 1)
           )).

test(four_printed_rules, Printed == [pinch_top_body, grip_right_body,
                                     wrap_left_body, wrap_front_part_2e_left]) :-
    findall(R, stansfield_rule(R, printed), Printed).

:- end_tests(stansfield_mutation).

:- begin_tests(stansfield_errors).

test(not_a_polyhedron, [error(type_error(aspect_polyhedron, foo))]) :-
    grasp_set(foo, _).

test(no_body, [error(domain_error(component_list_with_body, [part]))]) :-
    grasp_set(aspect_polyhedron(object([1, 1, 1], 3, [part]),
                                [component(part, 1, [1, 1, 1])], [], []), _).

test(unknown_view, [error(type_error(view, view(under, [])))]) :-
    grasp_set(aspect_polyhedron(object([1, 1, 1], 3, [body]),
                                [component(body, 1, [1, 1, 1])],
                                [view(under, [])], []), _).

test(feature_of_no_component,
     [error(type_error(feature_frame, surface(lid, curved)))]) :-
    grasp_set(aspect_polyhedron(object([1, 1, 1], 3, [body]),
                                [component(body, 1, [1, 1, 1])],
                                [view(top, [surface(lid, curved)])], []), _).

test(bad_support, [error(type_error(oneof([table, none]), floor))]) :-
    printed_case(fig16, AP, _),
    grasp_set(AP, [support(floor)], _).

test(bad_span, [error(domain_error(positive_number, span=0))]) :-
    printed_case(fig16, AP, _),
    grasp_set(AP, [span(0)], _).

:- end_tests(stansfield_errors).

% --- Helpers ------------------------------------------------------------------

all_rules(Rules) :-
    findall(R, stansfield_rule(R, _), Rules).

printed_all(Options) :-
    all_rules(Rules),
    forall(printed_case(_, AP, P),
           ( msort(P, S),
             grasp_set_with(Rules, AP, Options, S)
           )).

%   Every check that fails with the rule list Rules: the six printed cases,
%   the ellipsoid, the gear lying flat, the mirror and the rotations of
%   every case, and the support(none) opposition.

failed_checks(Rules, Failed) :-
    findall(Check,
            ( check(Check),
              \+ check_holds(Check, Rules)
            ),
            Failed).

check(printed(Name)) :-
    printed_case(Name, _, _).
check(ellipsoid).
check(gear_lying_flat).
check(mirror(Name)) :-
    symmetry_case(Name, _).
check(rotate(Name, T)) :-
    symmetry_case(Name, _),
    member(T, [1, 2, 3]).
check(support_none).
check(fig13_front_only).
check(fig9_left_blocked).
check(fig16_on_its_side).

check_holds(printed(Name), Rules) :-
    printed_case(Name, AP, P),
    msort(P, S),
    grasp_set_with(Rules, AP, [], S).
check_holds(ellipsoid, Rules) :-
    ellipsoid(AP),
    grasp_set_with(Rules, AP, [], Grasps),
    memberchk(grasp(wrap, body, top, _, _), Grasps),
    forall(member(G, Grasps), G = grasp(wrap, _, _, _, _)).
check_holds(gear_lying_flat, Rules) :-
    gear_lying_flat(AP),
    grasp_set_with(Rules, AP, [], Grasps),
    memberchk(grasp(grip, body, top, _, _), Grasps).
check_holds(mirror(Name), Rules) :-
    symmetry_case(Name, AP),
    mirror_holds_with(Rules, AP).
check_holds(rotate(Name, T), Rules) :-
    symmetry_case(Name, AP),
    rotation_holds_with(Rules, T, AP).
check_holds(support_none, Rules) :-
    eos_sphere_modelled(Sphere),
    grasp_set_with(Rules, Sphere, [support(none)], SphereGrasps),
    forall(member(V, [front, back, left, right]),
           memberchk(grasp(wrap, body, V, center_of(curved_surface),
                           from(curved_surface, top)-from(curved_surface, bottom)),
                     SphereGrasps)),
    printed_case(fig32, Box, _),
    grasp_set_with(Rules, Box, [support(none)], BoxGrasps),
    memberchk(grasp(grip, body, right, center_of(contour),
                    from(contour, top)-from(contour, bottom)),
              BoxGrasps).

%   Figure 13 needs only the front aspect (250-251): Figure 9 without its
%   back aspect still gets the wrap of the part from the left.
check_holds(fig13_front_only, Rules) :-
    fig9_without_back(AP),
    grasp_set_with(Rules, AP, [], Grasps),
    memberchk(grasp(wrap, part, left, center_of(part),
                    from(part, front)-from(part, back)),
              Grasps).

%   The part in the left aspect is "in the way of the desired grasp" (228,
%   259, 265): Figure 9 with a left aspect that shows the part beside the
%   body's curved surface gets no wrap of the body from the left, and keeps
%   the one from the right.
check_holds(fig9_left_blocked, Rules) :-
    fig9_left_blocked(AP),
    grasp_set_with(Rules, AP, [], Grasps),
    \+ memberchk(grasp(wrap, body, left, _, _), Grasps),
    memberchk(grasp(wrap, body, right, _, _), Grasps).
%   Figure 16's object "too large to fit into the hand in any other
%   orientation" (326): turned so that its rim faces right, 232 across
%   front/back, it gets no grip (and, its rim not on top, no pinch).
check_holds(fig16_on_its_side, Rules) :-
    fig16_on_its_side(AP),
    grasp_set_with(Rules, AP, [], []).

fig9_left_blocked(aspect_polyhedron(O, C, [Left|Views], R)) :-
    printed_case(fig9, aspect_polyhedron(O, C, Views, R), _),
    Left = view(left, [surface(body, curved), part(part, two_extended)]).

fig16_on_its_side(aspect_polyhedron(
                      object([232, 79, 139], 3, [body]),
                      [component(body, 255, [232, 79, 139])],
                      [view(right, [contour(body, rim, undetermined)])],
                      [])).

fig9_without_back(aspect_polyhedron(O, C, Views, R)) :-
    printed_case(fig9, aspect_polyhedron(O, C, Views0, R), _),
    exclude([view(V, _)]>>(V == back), Views0, Views).

symmetry_case(Name, AP) :-
    printed_case(Name, AP, _).
symmetry_case(fig9_without_back, AP) :-
    fig9_without_back(AP).
symmetry_case(fig9_left_blocked, AP) :-
    fig9_left_blocked(AP).
symmetry_case(fig16_on_its_side, AP) :-
    fig16_on_its_side(AP).
symmetry_case(ellipsoid, AP) :-
    ellipsoid(AP).
symmetry_case(gear_lying_flat, AP) :-
    gear_lying_flat(AP).

mirror_holds(_Name, AP) :-
    all_rules(Rules),
    mirror_holds_with(Rules, AP).

mirror_holds_with(Rules, AP) :-
    grasp_set_with(Rules, AP, [], Grasps),
    mirror(Grasps, Expected),
    mirror(AP, Mirrored),
    grasp_set_with(Rules, Mirrored, [], Expected).

rotations_hold(_Name, AP) :-
    all_rules(Rules),
    forall(member(T, [1, 2, 3]),
           rotation_holds_with(Rules, T, AP)).

%   Half a turn keeps the left/right relations (swapped); a quarter turn
%   has no name for them, so they are dropped first.

rotation_holds_with(Rules, T, AP0) :-
    (   T =:= 2
    ->  AP = AP0
    ;   drop_side_relations(AP0, AP)
    ),
    grasp_set_with(Rules, AP, [], Grasps),
    rotate(T, Grasps, Expected),
    rotate(T, AP, Rotated),
    grasp_set_with(Rules, Rotated, [], Expected).

top_bottom(grasp(_, _, _, _, from(_, top)-from(_, bottom))).

%   The EOS's sphere as modelled (every view sensed), with the bottom view
%   that support(none) lets the hand see.

eos_sphere_modelled(aspect_polyhedron(
                        object([60, 60, 60], 3, [body]),
                        [component(body, 1, [60, 60, 60])],
                        Views,
                        [])) :-
    findall(view(V, [surface(body, curved)]),
            member(V, [top, front, back, left, right, bottom]),
            Views).

%   Fig 11 with AND binding first: Rim OR (Planar AND fits).

and_binds_first_grip_top_lr(Object,
                            grasp(grip, body, top, center_of(contour),
                                  from(contour, left)-from(contour, right))) :-
    Object = aspect_polyhedron(object(_, _, _), Components, Views, _),
    memberchk(view(top, Features), Views),
    (   memberchk(contour(body, rim, _), Features)
    ->  true
    ;   memberchk(surface(body, planar), Features),
        memberchk(component(body, _, [_, LR, _]), Components),
        param(stansfield_span, S),
        LR =< S
    ).

%   A rule whose conclusion is altered: the next preshape, or the next
%   approach.

altered(What, Rule, AP, Grasp) :-
    call(stansfield:Rule, AP, Grasp0),
    alter(What, Grasp0, Grasp).

alter(preshape, grasp(P, C, A, T, O), grasp(P1, C, A, T, O)) :-
    next(P, P1, [wrap, grip, pinch]).
alter(approach, grasp(P, C, A, T, O), grasp(P, C, A1, T, O)) :-
    next(A, A1, [top, front, right, back, left]).

%   A rule with its I-th condition deleted.

rule_conditions(Rule, Conditions) :-
    functor(Head, Rule, 2),
    clause(stansfield:Head, Body),
    conjuncts(Body, Conditions).

condition_deleted(Rule, I, AP, Grasp) :-
    functor(Head, Rule, 2),
    clause(stansfield:Head, Body),
    conjuncts(Body, Conditions),
    nth1(I, Conditions, _, Rest),
    foldl([C, B0, (B0, C)]>>true, Rest, true, Mutant),
    Head =.. [_, AP, Grasp],
    call(stansfield:Mutant).

conjuncts((A, B), Cs) :-
    !,
    conjuncts(A, As),
    conjuncts(B, Bs),
    append(As, Bs, Cs).
conjuncts(A, [A]).

next(X, Y, Cycle) :-
    nth0(I, Cycle, X),
    length(Cycle, N),
    J is (I + 1) mod N,
    nth0(J, Cycle, Y).

%   The aspect polyhedron from what the EOS perceived (eos_aspects.pl).

:- use_module(eos(stansfield/eos_aspects)).

:- begin_tests(stansfield_eos).

eos_sphere([sphere, [100, 0, 0, 30], 1.0, [[70, 0, 0]]]).

views_of(aspect_polyhedron(_, _, Views, _), Names) :-
    findall(V, member(view(V, _), Views), Names).

features_of(aspect_polyhedron(_, _, Views, _), View, Features) :-
    memberchk(view(View, Features), Views).

test(sphere_curved_in_every_view, Views == [top, front, back, left, right]) :-
    eos_sphere(S),
    aspects_from_eos([S], [], [views(all)], AP),
    views_of(AP, Views),
    forall(member(V, Views),
           features_of(AP, V, [surface(body, curved)])).

test(sphere_volume, Volume == [60, 60, 60]) :-
    eos_sphere(S),
    aspects_from_eos([S], [], [views(all)], aspect_polyhedron(object(Volume, 3, [body]), _, _, _)).

test(cylinder_across_y, [Left, Right, Top, Front] ==
                        [[surface(body, planar)], [surface(body, planar)],
                         [surface(body, curved)], [surface(body, curved)]]) :-
    aspects_from_eos([[cylinder, [100, 0, 0, 30, y], 1.0, [[70, -10, 0], [70, 10, 0]]]],
                     [], [views(all)], AP),
    features_of(AP, left, Left),
    features_of(AP, right, Right),
    features_of(AP, top, Top),
    features_of(AP, front, Front).

test(standing_cylinder_cap_on_top, [Top, Front, Volume] ==
                                   [[surface(body, planar)], [surface(body, curved)], [60, 60, 20]]) :-
    aspects_from_eos([[cylinder, [100, 0, 0, 30, z], 1.0, [[70, 0, -10], [70, 0, 10]]]],
                     [], [views(all)], AP),
    features_of(AP, top, Top),
    features_of(AP, front, Front),
    AP = aspect_polyhedron(_, [component(body, _, Volume)], _, _).

test(front_contact_senses_the_front, Views == [front]) :-
    eos_sphere(S),
    aspects_from_eos([S], [], [views(sensed)], AP),
    views_of(AP, Views).

test(contact_at_45_degrees_senses_two_views, Views == [top, front]) :-
    X is 100 - 30 * cos(pi / 4),
    Z is 30 * sin(pi / 4),
    aspects_from_eos([[sphere, [100, 0, 0, 30], 1.0, []]], [[X, 0, Z]],
                     [views(sensed)], AP),
    views_of(AP, Views).

test(contact_at_50_degrees_senses_one_view, Views == [top]) :-
    X is 100 - 30 * cos(50 * pi / 180),
    Z is 30 * sin(50 * pi / 180),
    aspects_from_eos([[sphere, [100, 0, 0, 30], 1.0, []]], [[X, 0, Z]],
                     [views(sensed)], AP),
    views_of(AP, Views).

test(setting_views_all_is_the_default_override, Views == [top, front, back, left, right]) :-
    eos_sphere(S),
    setup_call_cleanup(set_overrides([stansfield_views-all]),
                       aspects_from_eos([S], [], AP),
                       set_overrides([])),
    views_of(AP, Views).

test(part_left_is_left_of_and_hidden_from_the_right,
     [Relations, Right] == [[left_of(part, body)], [surface(body, curved)]]) :-
    aspects_from_eos([[sphere, [0, 0, 0, 30], 1.0, []],
                      [sphere, [0, 45, 0, 10], 0.5, []]],
                     [], [views(all)], AP),
    AP = aspect_polyhedron(_, _, _, Relations),
    features_of(AP, right, Right).

test(best_shape_is_the_body, Names == [body, part]) :-
    aspects_from_eos([[sphere, [0, 0, 40, 10], 0.5, []],
                      [sphere, [0, 0, 0, 30], 1.0, []]],
                     [], [views(all)],
                     aspect_polyhedron(object(_, _, Names), [component(body, _, [60, 60, 60]) | _], _, _)).

test(part_above_is_above, Relations == [above(part, body)]) :-
    aspects_from_eos([[sphere, [0, 0, 0, 30], 1.0, []],
                      [cylinder, [0, 0, 35, 10, y], 0.6, [[0, -20, 45], [0, 20, 45]]]],
                     [], [views(all)], aspect_polyhedron(_, _, _, Relations)).

test(part_extension_by_view, [Top, Left] == [one_extended, two_extended]) :-
    aspects_from_eos([[sphere, [0, 0, 0, 30], 1.0, []],
                      [cylinder, [0, 0, 35, 5, y], 0.6, [[0, -20, 40], [0, 20, 40]]]],
                     [], [views(all)], AP),
    features_of(AP, top, TopF),
    memberchk(part(part, Top), TopF),
    features_of(AP, left, LeftF),
    memberchk(part(part, Left), LeftF).

test(support_none_adds_the_bottom, Views == [top, front, back, left, right, bottom]) :-
    eos_sphere(S),
    aspects_from_eos([S], [], [views(all), support(none)], AP),
    views_of(AP, Views).

test(contacts_go_to_the_nearest_shape, Views == [front, back]) :-
    aspects_from_eos([[sphere, [0, 0, 0, 30], 1.0, []],
                      [sphere, [0, 0, 60, 10], 0.5, []]],
                     [[-30, 0, 0], [0, 0, 70], [30, 0, 0]],
                     [views(sensed)], AP),
    findall(V, ( member(V, [top, front, back, left, right]),
                 features_of(AP, V, F),
                 memberchk(surface(body, curved), F) ),
            Views).

test(eos_sphere_modelled_only_wraps, Preshapes == [wrap]) :-
    eos_sphere(S),
    aspects_from_eos([S], [], [views(all)], AP),
    eos_hand_span(Span),
    grasp_set(AP, [span(Span)], Grasps),
    findall(P, member(grasp(P, _, _, _, _), Grasps), Ps),
    sort(Ps, Preshapes).

test(eos_sphere_sensed_front_only_no_grasp, Grasps == []) :-
    eos_sphere(S),
    aspects_from_eos([S], [], [views(sensed)], AP),
    grasp_set(AP, Grasps).

test(eos_hand_span, Span =:= 76) :-
    eos_hand_span(Span).

test(no_solid_shape, [error(domain_error(est_shape_with_sphere_or_cylinder, _))]) :-
    aspects_from_eos([[flat, [0, 0, 0, 1.0e9], 0.2, []]], [], _).

test(not_an_actual_reader) :-                   % Section 2.3.1: perceived state only
    \+ ib:actual_reader(stansfield_eos),
    \+ ib:actual_reader(stansfield).

:- end_tests(stansfield_eos).
