/*  Tests of the learned sub-rating (prolog/learned.pl) and Equation (24)
    in agent_rating/2 (prolog/agents.pl), Section 7.2 of the thesis.

    The IB is set by hand: the sub-ratings of two agents, the perceived
    state the context reads (stage, est_shape, fN_contact, tipN,
    shape_verify), and a table.  Tables written to temporary files check
    the reader's errors, which name the line.
*/

:- use_module(eos(ib)).
:- use_module(eos(agents)).
:- use_module(eos(learned)).

l_close(X, Y) :-
    abs(X - Y) < 1.0e-12.

%   l_ib: finger1 0.60/0.20 and wrist 0.70/0.60 (Table 7), in the info
%   stage, a sphere (0.8) above a cylinder (0.6), finger 1 touching with
%   its tip, finger 3 with a link, finger 2 not at all, not verified.

l_ib :-
    ib_reset,
    set_table([]),
    bb_put(finger1:default, 0.60),
    bb_put(finger1:opportunistic, 0.20),
    bb_put(wrist:default, 0.70),
    bb_put(wrist:opportunistic, 0.60),
    bb_put(stage, info),
    bb_put(est_shape, [ [cylinder, [0, 0, 0, 20, y], 0.6, []],
                        [sphere, [150, 0, -40, 30], 0.8, []] ]),
    bb_put(f1_contact, [true, [], [], [[sphere, [1, 2, 3]]]]),
    bb_put(f2_contact, [fail, [], [], []]),
    bb_put(f3_contact, [true, [], [[sphere, [4, 5, 6]]], []]),
    bb_put(tip1, 1),
    bb_put(tip2, 0),
    bb_put(tip3, 0).

l_context(context(info, sphere, [tip, none, link], unverified)).

l_table :-
    l_context(C),
    set_table([ learned(finger1, C, 0.90),
                learned(wrist, C, 0.10),
                learned(wrist, context(grasp, sphere, [tip, none, link], unverified), 1.0)
              ]).

l_write(Lines, File) :-
    tmp_file_stream(text, File, Stream),
    forall(member(Line, Lines), format(Stream, "~w~n", [Line])),
    close(Stream).

l_check(Lines, Status) :-
    l_write(Lines, File),
    check_table(File, Status),
    delete_file(File).

:- begin_tests(learned_rating, [cleanup((ib_reset, set_table([])))]).

test(two_weights_is_equation_2, [setup(l_ib), true(R =:= 0.60*0.30 + 0.20*0.70)]) :-
    bb_put(weight, [0.30, 0.70]),
    agent_rating(finger1, R).

test(wl_zero_is_equation_2_bit_for_bit, [setup((l_ib, l_table)), R3 == R2]) :-
    bb_put(weight, [0.30, 0.70]),
    agent_rating(finger1, R2),
    bb_put(weight, [0.30, 0.70, 0]),
    agent_rating(finger1, R3).

test(wl_zero_skips_the_lookup, [setup((l_ib, l_table)), fail]) :-
    bb_put(weight, [0.30, 0.70, 0.0]),
    agent_rating(finger1, _),
    bb_get(finger1:learned, _).

test(equation_24_with_the_table, [setup((l_ib, l_table))]) :-
    bb_put(weight, [0.20, 0.50, 0.30]),
    agent_rating(finger1, R1),
    l_close(R1, 0.60*0.20 + 0.20*0.50 + 0.90*0.30),
    agent_rating(wrist, R2),
    l_close(R2, 0.70*0.20 + 0.60*0.50 + 0.10*0.30),
    bb_get(finger1:learned, L1),
    bb_get(wrist:learned, L2),
    L1 =:= 0.90,
    L2 =:= 0.10.

test(the_learned_term_turns_the_choice, [setup((l_ib, l_table))]) :-
    % Equation (2) at 0.5/0.5 prefers the wrist (0.65 > 0.40, Table 7);
    % a learned weight of 0.5 on 0.90 against 0.10 turns it to finger1.
    bb_put(weight, [0.25, 0.25, 0.50]),
    agent_rating(finger1, R1),
    agent_rating(wrist, R2),
    l_close(R1, 0.15 + 0.05 + 0.45),
    l_close(R2, 0.175 + 0.15 + 0.05),
    R1 > R2.

test(unseen_context_gets_learned_unseen, [setup((l_ib, l_table)), L =:= 0.5]) :-
    bb_put(weight, [0.20, 0.50, 0.30]),
    bb_put(tip1, 0),                        % finger 1 now touches with a link only
    agent_rating(finger1, _),
    bb_get(finger1:learned, L).

test(the_stage_is_read_at_rating_time, [setup((l_ib, l_table)), L =:= 1.0]) :-
    bb_put(weight, [0.20, 0.50, 0.30]),
    observe,
    bb_put(stage, grasp),                   % the controller's change after observe
    agent_rating(wrist, _),
    bb_get(wrist:learned, L).

test(bad_weights, [setup(l_ib), error(type_error(weights, [0.2, 0.3, 0.4, 0.1]))]) :-
    bb_put(weight, [0.2, 0.3, 0.4, 0.1]),
    agent_rating(finger1, _).

:- end_tests(learned_rating).

:- begin_tests(learned_context, [cleanup((ib_reset, set_table([])))]).

test(context_of_the_ib, [setup(l_ib), true(C == Expected)]) :-
    l_context(Expected),
    learned_context(C).

test(nothing_estimated_nothing_touched,
     [ setup(ib_reset),
       true(C == context(info, none, [none, none, none], unverified)) ]) :-
    bb_put(stage, info),
    bb_put(est_shape, []),
    learned_context(C).

test(verified_and_a_second_tip,
     [ setup(l_ib),
       true(C == context(info, sphere, [tip, none, tip], verified)) ]) :-
    bb_put(shape_verify, true),
    bb_put(tip3, 1),
    learned_context(C).

test(observe_fixes_all_but_the_stage, [setup(l_ib)]) :-
    observe,
    bb_put(tip1, 0),                        % after observe: not seen until the next
    learned_context(C),
    l_context(C).

test(every_context_is_a_context_term, [true(N =:= 2*6*27*2)]) :-
    aggregate_all(count, context_term(_), N).

test(learned_is_no_reader_of_actual_state, [fail]) :-
    ib:actual_reader(learned).

:- end_tests(learned_context).

:- begin_tests(learned_table).

test(reads_a_table, [Status == ok([learned(finger1, C, 0.9), learned(tip, C, 1.0)])]) :-
    l_context(C),
    l_check([ '% a comment',
              'learned(finger1, context(info, sphere, [tip, none, link], unverified), 0.9).',
              '',
              'learned(tip, context(info, sphere, [tip, none, link], unverified), 1).  % n=3'
            ],
            Status).

test(an_empty_file_is_an_empty_table, [Status == ok([])]) :-
    l_check(['% nothing learned yet'], Status).

test(unknown_agent_names_its_line, [Line == 3]) :-
    l_check([ 'learned(finger1, context(info, sphere, [tip, none, link], unverified), 0.9).',
              '',
              'learned(finger4, context(info, sphere, [tip, none, link], unverified), 0.9).'
            ],
            error(Line, Reason)),
    sub_string(Reason, _, _, _, "the agent must be one of").

test(value_out_of_range, [Line == 1]) :-
    l_check(['learned(wrist, context(grasp, none, [none, none, none], verified), 1.5).'],
            error(Line, Reason)),
    sub_string(Reason, _, _, _, "[0, 1]").

test(bad_context, [Line == 2]) :-
    l_check([ '% the stage is misspelt below',
              'learned(wrist, context(grsp, none, [none, none, none], verified), 0.5).'
            ],
            error(Line, Reason)),
    sub_string(Reason, _, _, _, "the context must be").

test(not_a_fact_of_the_table, [Line == 1]) :-
    l_check(['weight(0.5).'], error(Line, Reason)),
    sub_string(Reason, _, _, _, "not learned(Agent, Context, Value)").

test(a_pair_twice, [Line == 3]) :-
    l_check([ 'learned(wrist, context(grasp, none, [none, none, none], verified), 0.5).',
              'learned(tip, context(grasp, none, [none, none, none], verified), 0.5).',
              'learned(wrist, context(grasp, none, [none, none, none], verified), 0.7).'
            ],
            error(Line, Reason)),
    sub_string(Reason, _, _, _, "first at line 1").

test(syntax_error_names_its_line, [Line == 2]) :-
    l_check([ 'learned(wrist, context(grasp, none, [none, none, none], verified), 0.5).',
              'learned(tip, context(grasp none, [none, none, none], verified), 0.5).'
            ],
            error(Line, Reason)),
    sub_string(Reason, _, _, _, "syntax error").

test(the_table_is_data_not_code, [Status = error(1, _)]) :-
    l_check([':- halt.'], Status).

test(no_such_file, [Status == error(0, "no such file")]) :-
    check_table('/nonexistent/table.pl', Status).

test(load_table_throws_with_file_and_line,
     [error(eos_error(learned_table(_, 1, _)))]) :-
    l_write(['learned(x, y, z).'], File),
    call_cleanup(load_table(File, _), delete_file(File)).

test(set_and_read_back, [cleanup(set_table([])), Entries == [learned(wrist, C, 0.25)]]) :-
    C = context(grasp, cylinder, [tip, tip, link], verified),
    set_table([learned(wrist, C, 0.25)]),
    table_entries(Entries).

:- end_tests(learned_table).
