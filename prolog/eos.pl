:- module(eos,
          [ pycall/2,                   % :Goal, -Status
            eos_reset/0,
            episode/2,                  % +Setup, -Outcome
            result_json/1,              % -Json
            result_json/2,              % -Json, -ConstantsJson
            trace_json/1                % -Json
          ]).

/** <module> The experiment driver's side of the bridge

Python calls every goal through pycall/2, so that a goal's failure and its
exceptions come back as a value Python can read, with the exception's
message as SWI-Prolog prints it.  eos_reset/0 empties the IB and the trace
before a run, so that two runs in one process start from the same state.

episode/2 writes the initial IB of one run of the three-fingered hand's EOS
(Section 2.2.1: one finger touching the object) and runs the controller to
its end; result_json/1 and trace_json/1 then read the run back as JSON
(design.md section 6).  This module is the driver, not an agent: it may read
the actual state (`env`) to report it.
*/

:- use_module(library(http/json), [json_write_dict/3]).
:- use_module(library(apply), [foldl/4, maplist/3]).
:- autoload(library(error), [existence_error/2, must_be/2]).
:- autoload(library(lists), [append/3, member/2, nth1/3]).
:- use_module(ib, [bb_get/2, bb_put/2, ib_reset/0]).
:- use_module(params, [in_config/1, overrides/1, param/2, set_overrides/1]).
:- use_module(hand, [best_shape/1, finger_label/3]).
:- use_module(controller, [executed_count/2, run/2, set_progress/1,
                           set_trace_mode/1, stage_count/2,
                           start_subratings/0, trace_entries/1,
                           trace_reset/0]).
:- use_module(sim, [simulate/0]).
:- use_module(learned, [load_table/2, observe/0, set_table/1]).
:- use_module(extensions, [setup_agents/1]).

:- meta_predicate pycall(0, -).

%   roomy_stack: keep at least 1 MB free on this thread's global stack
%   after each garbage collection (SWI-Prolog's default is far less), so
%   that a run's cycles collect less often: 2 % fewer instructions per
%   cycle by callgrind, and the same episode (the collector changes no
%   term).  The value was tried at 0.25, 0.5, 1, 2, 4 and 8 MB; above 1 MB
%   it gains nothing.

roomy_stack :-
    (   prolog_stack_property(global, min_free(Free)),
        Free >= 1000000
    ->  true
    ;   set_prolog_stack(global, min_free(1000000))
    ).

%!  pycall(:Goal, -Status) is det.
%
%   Call Goal once.  Status is `true` if it succeeded, `false` if it
%   failed, and `error(Message, Error)` if it raised Error, Message being
%   the string SWI-Prolog would print for it.

pycall(Goal, Status) :-
    catch(( call(Goal)
          ->  Status = true
          ;   Status = false
          ),
          Error,
          error_status(Error, Status)).

error_status(Error, error(Message, Error)) :-
    message_text(Error, Message).

message_text(Error, Message) :-
    (   catch('$messages':translate_message(Error, Lines, []), _, fail)
    ->  with_output_to(string(Message0),
                       print_message_lines(current_output, '', Lines)),
        split_string(Message0, "", "\n ", [Message])
    ;   term_string(Error, Message)
    ).

%!  eos_reset is det.
%
%   Empty the IB, forget the trace and drop every override of params.pl.

eos_reset :-
    ib_reset,
    trace_reset,
    set_overrides([]).

%!  episode(+Setup, -Outcome) is det.
%
%   Run one episode.  Setup is a list of Key-Value pairs: `env` (the
%   objects, Section 3.2), `wrist` ([Wx, Wy, Wz]), `angles` (the three
%   fingers' [Theta1, Theta2, Theta3]), `finger` (the finger in contact),
%   `contact` (its contact point), `weights` ([Wd, Wo]), `seed`,
%   `max_cycles`, and optionally `params` (Name-Value overrides of
%   params.pl for this run, default []), `learned` (the file of a table of
%   learned sub-ratings, Equation 24, read by learned:load_table/2; no
%   key: an empty table), `context` (`true`: the trace records each
%   cycle's learned context, see trace_json/1), `detail` (`true`: the
%   trace also records each cycle's sub-ratings and estimated shapes, for
%   the episode viewer, see trace_json/1), `extra_agents` (agents
%   from outside the package, declared by agents:extra_agent/3, put after
%   the others on the `agents` list for this run; extensions.pl) and
%   `trace`: `memory` (the default: every entry kept, for trace_json/1),
%   `none` (no per-cycle snapshot at all; the result needs none) or
%   `file(Path)` (each entry written to Path as one JSON line when its
%   cycle ends, as trace_json/1 would give it, nothing kept).  `weights`
%   may be `[Wd, Wo, Wl]` (Equation 24).  Outcome is `tip_grasp`, `ended`
%   or `cycle_limit`.
%
%   @error existence_error(setup_key, Key) for a missing key.
%   @error domain_error(trace_mode, Trace) for another `trace`.

episode(Setup, Outcome) :-
    must_be(list, Setup),
    (   memberchk(trace-Trace, Setup)
    ->  true
    ;   Trace = memory
    ),
    (   Trace = file(Path)
    ->  setup_call_cleanup(open(Path, write, Stream, [encoding(utf8)]),
                           run_episode(Setup, call(eos:trace_line(Stream)), Outcome),
                           ( set_trace_mode(none),
                             close(Stream)
                           ))
    ;   run_episode(Setup, Trace, Outcome)
    ).

run_episode(Setup, TraceMode, Outcome) :-
    eos_reset,
    roomy_stack,
    setup_value(env, Setup, Env),
    setup_value(wrist, Setup, Wrist),
    setup_value(angles, Setup, [A1, A2, A3]),
    setup_value(finger, Setup, Finger),
    setup_value(contact, Setup, Contact),
    setup_value(weights, Setup, Weights),
    setup_value(seed, Setup, Seed),
    setup_value(max_cycles, Setup, MaxCycles),
    (   memberchk(params-Overrides, Setup)
    ->  true
    ;   Overrides = []
    ),
    set_overrides(Overrides),
    set_trace_mode(TraceMode),
    (   memberchk(progress-true, Setup)
    ->  get_time(Start),
        nb_setval(eos_progress, Start-false),
        set_progress(eos:progress_line)
    ;   true
    ),
    (   memberchk(learned-TableFile, Setup)
    ->  load_table(TableFile, Table)
    ;   Table = []
    ),
    set_table(Table),
    bb_put(env, Env),
    bb_put(env_history, [0-Env]),
    bb_put(wrist_target, Wrist),
    bb_put(wrist_coord, Wrist),
    bb_put(f1_angles, A1),
    bb_put(f2_angles, A2),
    bb_put(f3_angles, A3),
    bb_put(initial_contact, [Finger, Contact]),
    bb_put(weight, Weights),
    bb_put(seed, Seed),
    param(agents, Agents),
    bb_put(agents, Agents),
    param(default_sub_rating, Defaults),
    forall(member(Agent-D, Defaults), bb_put(Agent:default, D)),
    param(initial_opportunistic, Opportunistic),
    forall(member(Agent-O, Opportunistic), bb_put(Agent:opportunistic, O)),
    setup_agents(Setup),                        % extra_agents; Listing 1 checked
    bb_put(stage, info),
    bb_put(est_shape, []),
    bb_put(pshape, []),
    bb_put(foreign_pts, []),
    TraceLabels0 = [ wrist_coord, f1_angles, f2_angles, f3_angles,
                    f1_contact, f2_contact, f3_contact, tip1, tip2, tip3
                  ],
    (   memberchk(detail-true, Setup)           % the viewer's detail
    ->  append(TraceLabels0, [est_shape], TraceLabels)
    ;   TraceLabels = TraceLabels0
    ),
    (   observing(Setup, Weights)                % Equation (24): learned.pl
    ->  bb_put(simulation, [sim:simulate, learned:observe]),
        append(TraceLabels, [learned:seen], AllLabels),
        bb_put(trace_labels, AllLabels)
    ;   bb_put(simulation, [sim:simulate]),
        bb_put(trace_labels, TraceLabels)
    ),
    bb_put(cycle, 0),
    simulate,                                   % what the hand feels at the start
    (   observing(Setup, Weights)
    ->  observe                                 % the context of cycle 1
    ;   true
    ),
    (   memberchk(detail-true, Setup)
    ->  start_subratings                        % what cycle 1 rates with
    ;   true
    ),
    run(MaxCycles, Outcome),
    end_progress,
    bb_put(outcome, Outcome).

%   progress_line(+Cycle, +MaxCycles): the `progress-true` run's line on
%   standard error, once the run has taken 5 seconds, kept
%   on one line by a carriage return; end_progress/0 ends it.

progress_line(Cycle, MaxCycles) :-
    nb_getval(eos_progress, Start-_),
    get_time(Now),
    Elapsed is Now - Start,
    (   Elapsed >= 5
    ->  Percent is 100 * Cycle / MaxCycles,
        format(user_error, "\reos: cycle ~D of ~D (~1f%), ~0f s", [Cycle, MaxCycles, Percent, Elapsed]),
        flush_output(user_error),
        nb_setval(eos_progress, Start-true)
    ;   true
    ).

end_progress :-
    (   nb_current(eos_progress, _-true)
    ->  format(user_error, "~n", []),
        nb_setval(eos_progress, 0-false)
    ;   true
    ).

%   observing(+Setup, +Weights): the run needs the learned context each
%   cycle, for its ratings (Wl not 0) or for its trace (`context-true`).

observing(Setup, Weights) :-
    (   memberchk(context-true, Setup)
    ->  true
    ;   Weights = [_, _, LearnedWeight],
        LearnedWeight =\= 0
    ).

setup_value(Key, Setup, Value) :-
    (   memberchk(Key-Value0, Setup)
    ->  Value = Value0
    ;   existence_error(setup_key, Key)
    ).

%!  result_json(-Json) is det.
%
%   The result of the last episode as a JSON string: outcome, cycles per
%   stage, executions per agent, the final contacts and grasp quality
%   (with `objects`, the true objects at the end of the run, read from
%   `env` as the driver may, and `estimated`, the best estimated shape:
%   the one the last active-closure test used), the estimated shapes and every constant that decided the run (`config`;
%   a named setting only when it departs from its default, params:in_config/1).

result_json(Json) :-
    config(Config),
    result_dict(Config, Dict),
    with_output_to(string(Json), json_write_dict(current_output, Dict, [width(0)])).

%!  result_json(-Json, -ConstantsJson) is det.
%
%   As result_json/1, but the result's `config` holds only `weights` and
%   `seed`, and ConstantsJson, a JSON object, the rest of it: the constants,
%   which are the same for every run under the same overrides.  Their text
%   is written once per overrides (and version of params:constant/3) and
%   kept, for writing it is most of result_json/1's cost.  Python merges the two
%   (eos_bridge.episode.api: the keys in standard order, as json_write_dict/3 writes
%   a dict's); a test checks that this gives result_json/1's object, its key
%   order included.

result_json(Json, ConstantsJson) :-
    run_config(Pairs),
    dict_pairs(Config, _, Pairs),
    result_dict(Config, Dict),
    with_output_to(string(Json), json_write_dict(current_output, Dict, [width(0)])),
    constants_json(ConstantsJson).

result_dict(Config, Dict) :-
    bb_get(outcome, Outcome),
    stage_count(info, Info),
    stage_count(grasp, Grasp),
    Total is Info + Grasp,
    executions(Executions),
    final_state(Final),
    bb_get(est_shape, Shapes),
    maplist(shape_json, Shapes, ShapesJson),
    Dict = _{ outcome: Outcome,
              cycles: _{info: Info, grasp: Grasp, total: Total},
              executions: Executions,
              final: Final,
              estimated_shapes: ShapesJson,
              config: Config }.

constants_json(Text) :-
    predicate_property(params:constant(_, _, _), last_modified_generation(Generation)),
    overrides(Overrides),
    Key = Generation-Overrides,
    (   nb_current('$eos_constants_json', Key0-Text0),
        Key0 == Key
    ->  Text = Text0
    ;   constants(Pairs),
        dict_pairs(Constants, _, Pairs),
        with_output_to(string(Text),
                       json_write_dict(current_output, Constants, [width(0)])),
        nb_setval('$eos_constants_json', Key-Text)
    ).

executions(Dict) :-
    bb_get(agents, Agents),
    findall(Agent-N,
            ( member(Agent, Agents),
              executed_count(Agent, N)
            ),
            Pairs),
    dict_pairs(Dict, _, Pairs).

final_state(_{ contacts: Contacts,
               grasp_triangle_deg: Angles,
               plane_offset: D,
               plane_offset_max: DMax,
               active_closure: Verdict,
               objects: Objects,
               estimated: Estimated }) :-
    bb_get(env, Objects),
    (   best_shape(Best)
    ->  shape_json(Best, Estimated)
    ;   Estimated = null
    ),
    findall(_{finger: N, link: Link, point: Point, tip: Tip},
            ( member(N, [1, 2, 3]),
              finger_label(N, contact, Label),
              bb_get(Label, [_ | Links]),
              nth1(Link, Links, LinkContacts),
              member([_, Point], LinkContacts),
              atom_concat(tip, N, TipLabel),
              (   Link =:= 3, bb_get(TipLabel, 1)
              ->  Tip = true
              ;   Tip = false
              )
            ),
            Contacts),
    (   bb_get(closure, closure(D0, DMax0, Angles0, _, _, Verdict0))
    ->  D = D0, DMax = DMax0, Angles = Angles0, Verdict = Verdict0
    ;   D = null, DMax = null, Angles = null, Verdict = false
    ).


shape_json([Class, Params, Confidence, _], _{shape: Class, params: Params, confidence: Confidence}).

config(Config) :-
    run_config(Pairs0),
    constants(Constants),
    append(Pairs0, Constants, Pairs),
    dict_pairs(Config, _, Pairs).

%   run_config(-Pairs): what a run's config holds besides the constants.

run_config([weights-Weights, seed-Seed]) :-
    bb_get(weight, Weights),
    bb_get(seed, Seed).

constants(Pairs) :-
    findall(Name-Json,
            ( param(Name, Value),
              \+ params:quiet_default(Name, Value),
              in_config(Name),                  % a named setting at its default is not listed
              json_value(Value, Json)
            ),
            Pairs).

%   Constants as JSON: a list of Key-Value pairs becomes an object.

json_value(Value, Json) :-
    (   is_list(Value), Value = [_-_|_]
    ->  dict_pairs(Json, _, Value)
    ;   Json = Value
    ).

%!  trace_json(-Json) is det.
%
%   The trace of the last episode as a JSON string: a list with one object
%   per cycle, `cycle`, `stage`, `agent` (the agent executed), `ratings`
%   (of every agent that passed its pre-condition), `wrist`, `angles`,
%   `contacts`, `tips`, `changes` (how many IB values the executed agent's
%   body changed, besides its own opportunistic sub-rating) and `objects`
%   (the environment as the orientation agent had moved it by the end of
%   that cycle).  A run that observes the
%   learned context (setup key `context-true`, or a learned weight Wl not
%   0) adds `context`, the learned context (learned.pl) in
%   which the cycle's agent was chosen: `stage`, `shape`, `contacts` (each
%   finger's `none`, `link` or `tip`) and `verified` (true or false).
%   A run with `detail-true` adds `subratings` and `estimated`
%   (with_detail/3).

trace_json(Json) :-
    trace_entries(Entries),
    bb_get(env_history, History),
    maplist(entry_json(History), Entries, Dicts),
    with_output_to(string(Json), json_write_dict(current_output, Dicts, [width(0)])).

%   with_context(+Stage, +Snapshot, +Dict0, -Dict): a cycle's context is its
%   stage and `learned:seen`, what observe/0 saw at the end of the cycle
%   before (before cycle 1: after the first simulation), as the learned
%   sub-rating reads it (learned:learned_context/1).  No `learned:seen` in
%   the snapshot: Dict is Dict0.

with_context(Stage, Snapshot, Dict0, Dict) :-
    (   memberchk([learned:seen, [Shape, Contacts, Verified]], Snapshot)
    ->  (   Verified == verified
        ->  Flag = true
        ;   Flag = false
        ),
        put_dict(context, Dict0,
                 _{stage: Stage, shape: Shape, contacts: Contacts, verified: Flag},
                 Dict)
    ;   Dict = Dict0
    ).

entry_json(History, trace(Cycle, Stage, Agent, Rating, Snapshot), Dict) :-
    findall(A-R, member([A, R], Rating), RatingPairs),
    dict_pairs(Ratings, _, RatingPairs),
    snap(wrist_coord, Snapshot, Wrist),
    snap(f1_angles, Snapshot, A1),
    snap(f2_angles, Snapshot, A2),
    snap(f3_angles, Snapshot, A3),
    snap(f1_contact, Snapshot, C1),
    snap(f2_contact, Snapshot, C2),
    snap(f3_contact, Snapshot, C3),
    snap(tip1, Snapshot, T1),
    snap(tip2, Snapshot, T2),
    snap(tip3, Snapshot, T3),
    snap(changes, Snapshot, Changes),
    objects_at(History, Cycle, Objects),
    Dict0 = _{ cycle: Cycle, stage: Stage, agent: Agent, ratings: Ratings,
               wrist: Wrist,
               angles: _{'1': A1, '2': A2, '3': A3},
               contacts: _{'1': C1, '2': C2, '3': C3},
               tips: _{'1': T1, '2': T2, '3': T3},
               changes: Changes,
               objects: Objects },
    with_context(Stage, Snapshot, Dict0, Dict1),
    with_detail(Snapshot, Dict1, Dict).

%   with_detail(+Snapshot, +Dict0, -Dict): a run with the setup key
%   `detail-true` adds `subratings` (each agent's `[Default,
%   Opportunistic]` as its cycle rated it, null for one with no value) and
%   `estimated` (the estimated shapes at the end of the cycle, as the
%   result's `estimated_shapes`).  Otherwise Dict is Dict0.

with_detail(Snapshot, Dict0, Dict) :-
    (   memberchk([subratings, Subs], Snapshot)
    ->  findall(Agent-[D, O],
                ( member([Agent, D0, O0], Subs),
                  none_null(D0, D),
                  none_null(O0, O)
                ),
                Pairs),
        dict_pairs(SubDict, _, Pairs),
        put_dict(subratings, Dict0, SubDict, Dict1)
    ;   Dict1 = Dict0
    ),
    (   memberchk([est_shape, Shapes], Snapshot),
        is_list(Shapes)
    ->  maplist(shape_json, Shapes, ShapesJson),
        put_dict(estimated, Dict1, ShapesJson, Dict)
    ;   Dict = Dict1
    ).

none_null(none, Value) => Value = null.
none_null(Value0, Value) => Value = Value0.

snap(Label, Snapshot, Value) :-
    (   memberchk([Label, Value0], Snapshot)
    ->  Value = Value0
    ;   Value = null
    ).

%   trace_line(+Stream, +Entry): the `file(Path)` trace, one entry as one
%   JSON line; its `objects` are the environment as it is at the end of the
%   entry's cycle, as objects_at/3 finds it in the history afterwards.

trace_line(Stream, Entry) :-
    bb_get(env, Objects),
    entry_json([0-Objects], Entry, Dict),
    json_write_dict(Stream, Dict, [width(0)]),
    nl(Stream).

objects_at(History, Cycle, Objects) :-
    foldl(latest(Cycle), History, [], Objects).

latest(Cycle, C-Env, Objects0, Objects) :-
    (   C =< Cycle
    ->  Objects = Env
    ;   Objects = Objects0
    ).
