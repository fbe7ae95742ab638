/*  Tests of the information board (prolog/ib.pl), design.md section 3.
    Run inside the embedded engine by tests/test_plunit.py, or by hand:
    eos prolog prolog/load.pl -g "load_test_files([]), run_tests"
    (every .plt beside a loaded file; `eos prolog FILE.plt -g run_tests`
    runs one file's units)
*/

:- use_module(eos(ib)).

:- begin_tests(ib, [setup(ib_reset), cleanup(ib_reset)]).

test(put_get, V == info) :-
    bb_put(stage, info),
    bb_get(stage, V).

test(one_clause_per_variable, V == grasp) :-
    bb_put(stage, info),
    bb_put(stage, grasp),
    bb_get(stage, V),
    findall(X, bb_get(stage, X), Xs),
    Xs == [grasp].

test(thesis_examples) :-                % Section 2.3.1, seed line 1015
    bb_put(pi, 3.1415926541),
    bb_put(stage, info),
    bb_put(weight, [0.30, 0.70]),
    bb_put(wrist:iterations, 5),
    bb_get(pi, Pi), Pi =:= 3.1415926541,
    bb_get(weight, [Wd, Wo]), Wd =:= 0.30, Wo =:= 0.70,
    bb_get(wrist:iterations, 5),
    ib_labels(Labels),
    Labels == [pi, stage, weight, wrist:iterations].

test(agent_labels_are_separate) :-
    bb_put(finger1:opportunistic, 0.2),
    bb_put(finger2:opportunistic, 0.9),
    bb_put(opportunistic, 0.5),
    bb_get(finger1:opportunistic, F1), F1 =:= 0.2,
    bb_get(finger2:opportunistic, F2), F2 =:= 0.9,
    bb_get(opportunistic, G), G =:= 0.5.

%   ib_changes/1 counts real changes only: a first value, a different
%   value, a deletion of a value; not the same value again, nor deleting a
%   label that has none.

test(changes_counted, D == [1, 0, 1, 0, 1, 0]) :-
    ib_reset,
    ib_changes(C0),
    bb_put(stage, info),
    ib_changes(C1),
    bb_put(stage, info),
    ib_changes(C2),
    bb_put(stage, grasp),
    ib_changes(C3),
    bb_put(weight, [0.30, 0.70]),
    ib_changes(C3a),
    bb_put(weight, [0.30, 0.70]),
    ib_changes(C4),
    bb_del(stage),
    ib_changes(C5),
    bb_del(stage),
    ib_changes(C6),
    D0 = [C1 - C0, C2 - C1, C3 - C2, C4 - C3a, C5 - C4, C6 - C5],
    maplist([E, V]>>(V is E), D0, D),
    C3a - C3 =:= 1.

test(missing_label_fails, [fail]) :-
    bb_get(no_such_label, _).

test(delete, [fail]) :-
    bb_put(stage, info),
    bb_del(stage),
    bb_get(stage, _).

test(reset_empties, Labels == []) :-
    bb_put(stage, info),
    ib_reset,
    ib_labels(Labels).

test(unbound_label, [error(instantiation_error)]) :-
    bb_put(_, 1).

test(bad_label, [error(type_error(ib_label, f(x)))]) :-
    bb_put(f(x), 1).

test(bad_agent_label, [error(type_error(ib_label, 1:x))]) :-
    bb_get(1:x, _).

% The access rule of Section 2.3.1: agents see perceived state only.

test(agent_reading_env_gets_exception,
     [ setup(assertz(spy_agent:(body :- bb_get(env, _)))),
       cleanup(abolish(spy_agent:body/0)),
       error(permission_error(access, actual_state, env))
     ]) :-
    eos:bb_put(env, [[sphere, [0, 0, 0, 30]]]),
    spy_agent:body.

test(agent_writing_env_gets_exception,
     [ setup(assertz(spy_agent:(body :- bb_put(env, [])))),
       cleanup(abolish(spy_agent:body/0)),
       error(permission_error(modify, actual_state, env))
     ]) :-
    spy_agent:body.

test(controller_reading_env_gets_exception,
     [error(permission_error(access, actual_state, env))]) :-
    eos:bb_put(env, []),
    controller:bb_get(env, _).

test(simulation_reads_env, Env == [[sphere, [0, 0, 0, 30]]]) :-
    eos:bb_put(env, [[sphere, [0, 0, 0, 30]]]),
    sim:bb_get(env, Env).

test(agent_reads_perceived_state, S == info) :-
    bb_put(stage, info),
    assertz(spy_agent:(stage(S0) :- bb_get(stage, S0))),
    spy_agent:stage(S),
    abolish(spy_agent:stage/1).

% Sequence labels (pshape): bb_append/2 is Listing 21's bb_get, append/3,
% bb_put, stored one clause per entry.

test(append_is_get_append_put, L == [a, b, c, d]) :-
    bb_put(pshape, [a]),
    bb_append(pshape, [b, c]),
    bb_append(pshape, []),
    bb_append(pshape, [d]),
    bb_get(pshape, L).

test(append_to_no_value, [setup(ib_reset), L-N == [x]-1]) :-
    bb_append(pshape, [x]),
    bb_get(pshape, L),
    bb_length(pshape, N).

test(sequence_length_and_items, [setup(ib_reset), N-Items-Labels == 5-[d, e]-[pshape]]) :-
    bb_put(pshape, [a, b, c]),
    bb_append(pshape, [d, e]),
    bb_length(pshape, N),
    bb_items(pshape, 3, Items),
    ib_labels(Labels).

test(sequence_put_replaces, L-N == [z]-1) :-
    bb_put(pshape, [a, b, c]),
    bb_put(pshape, [z]),
    bb_get(pshape, L),
    bb_length(pshape, N).

test(too_few_items, [fail]) :-
    bb_put(pshape, [a]),
    bb_items(pshape, 2, _).

test(append_to_an_ordinary_label, L-N-Rest == [1, 2, 3]-3-[3]) :-
    bb_put(readings, [1]),
    bb_append(readings, [2, 3]),
    bb_get(readings, L),
    bb_length(readings, N),
    bb_items(readings, 2, Rest).

test(sequence_del, [fail]) :-
    bb_put(pshape, [a, b]),
    bb_del(pshape),
    bb_get(pshape, _).

test(sequence_not_a_list, [error(type_error(list, nope))]) :-
    bb_put(pshape, nope).

test(sequence_append_cost_is_flat) :-
    bb_put(pshape, []),
    numlist(1, 2000, Ns),
    forall(member(N, Ns), bb_append(pshape, [[s, N]])),
    statistics(inferences, I0),
    bb_append(pshape, [[s, last]]),
    statistics(inferences, I1),
    I1 - I0 < 60,                       % the same few inferences as the first append
    bb_length(pshape, 2001).

test(env_version_changes_with_the_value, [setup(ib_reset)]) :-
    eos:bb_put(env, [[sphere, [0, 0, 0, 30]]]),
    sim:bb_version(env, V1),
    eos:bb_put(env, [[sphere, [0, 0, 0, 30]]]),   % the same value: the same version
    sim:bb_version(env, V1),
    eos:bb_put(env, [[sphere, [1, 0, 0, 30]]]),
    sim:bb_version(env, V2),
    V2 \== V1.

test(no_version_without_a_value, [setup(ib_reset), fail]) :-
    sim:bb_version(env, _).

test(agent_reading_env_version_gets_exception,
     [setup(ib_reset), error(permission_error(access, actual_state, env))]) :-
    eos:bb_put(env, []),
    controller:bb_version(env, _).

%   A module's memo beside the IB (memo_key/1, sim.pl's last inputs) is
%   forgotten with the IB, so that a new run computes everything afresh.

test(memo_keys_forgotten_by_reset, Left == []) :-
    findall(Key, ib:memo_key(Key), Keys),
    Keys \== [],
    forall(member(Key, Keys), nb_setval(Key, stale)),
    ib_reset,
    include([Key]>>nb_current(Key, _), Keys, Left).

%   A label computed at run time takes the general path and gives what a
%   label written in the source gives (goal expansion resolves the latter).

test(computed_label_as_compiled, [V, W] == [grasp, grasp]) :-
    bb_put(stage, grasp),
    atom_concat(sta, ge, Label),
    bb_get(Label, V),
    Owner = wrist,
    bb_put(Owner:iterations, 7),
    bb_get(wrist:iterations, 7),
    bb_get(Label, W).

test(computed_actual_label_refused, [error(permission_error(access, actual_state, env))]) :-
    atom_concat(en, v, Label),
    bb_get(Label, _).

%   The storage: one dynamic predicate per label name in module ib, one
%   clause per label (owner [] for a global label).

test(one_predicate_per_label_name, Clauses == [[]-info, wrist-5, finger1-7]) :-
    bb_put(stage, info),
    bb_put(wrist:iterations, 5),
    bb_put(finger1:iterations, 7),
    ib:label_functor(stage, Stage),
    ib:label_functor(iterations, Iterations),
    findall(Owner-Value,
            (   member(Functor, [Stage, Iterations]),
                functor(Clause, Functor, 2),
                clause(ib:Clause, true),
                Clause =.. [_, Owner, Value]
            ),
            Clauses).

%   An agent label whose agent is known only at run time, compiled with
%   the actual-state test decided from actual_label/1's facts
%   (`sim:_`): the simulation's own labels are still refused.

test(computed_owner_actual_refused, [error(permission_error(access, actual_state, sim:memo))]) :-
    atom_concat(si, m, Owner),
    bb_get(Owner:memo, _).

test(computed_owner_as_compiled, V == 3) :-
    atom_concat(wri, st, Owner),
    bb_put(Owner:probes, 3),
    bb_get(wrist:probes, V).

:- end_tests(ib).
