:- module(jaw,
          [ jaw_reset/0,
            jaw_clear_eos/0,
            jaw_setup/1,                % +Setup
            jaw_episode/2,              % +Setup, -Outcome
            jaw_summary/1,              % -Summary
            summary_dict/2,             % +Summary, -Dict
            jaw_result_json/1,          % -Json
            jaw_trace_json/1,           % -Json
            trace_dicts/2,              % +Entries, -Dicts
            disc_letter/2               % ?Agent, ?Letter
          ]).

/** <module> The EOS of the parallel reconfigurable jaw gripper (Chapter 6)

The thesis's second system, on the architecture of the first: the same
information board (ib), the same rating (Equation 2, agents), its own
agents (configA-configD, Listing 30), controller (Listing 29), contact
detection (Listings 27, 28) and faces (Listing 25).  This module loads them
and is the experiment driver's side: it writes the initial IB of one run
(Section 6.2: the jaws have closed and the disc touches the object), runs
the controller to its end and reads the run back as JSON.  As the hand's
driver (eos) does, it may read and write the actual state, the true face.

The dual EOS of Section 6.5.1 (Figure 66) is module jaw_dual.

IB labels of a run: `object:face` (actual), `object:shape`, `disc_side`,
`weight`, `agents`, `agent_list`, `<agent>:pins`, `<agent>:default`,
`<agent>:opportunistic`, `rotary_angle`, `rotary_max`, `edge_contacts`,
`face_contacts`, `iter`, `rating`, `goal`, `outcome`, `face_name`.
*/

:- use_module(library(http/json), [json_write_dict/3]).
:- use_module(library(apply), [maplist/3]).
:- use_module(library(lists), [list_to_set/2, member/2, reverse/2]).
:- autoload(library(error), [existence_error/2, must_be/2]).
:- use_module(eos(ib), [bb_del/1, bb_get/2, bb_put/2, ib_labels/1,
                        ib_reset/0]).
:- use_module(eos(params), [param/2]).
:- use_module(contact, []).
:- use_module(faces, [face/3]).
:- use_module(sim, []).
:- use_module(agents, [jaw_agents_setup/0]).
:- use_module(controller, [jaw_run/2, jaw_trace_entries/1,
                           jaw_trace_reset/0]).
:- use_module(dual, []).
:- use_module(eos(controller), [rate_agents/2]).

%!  jaw_reset is det.
%
%   Empty the IB and forget the jaw controller's trace.

jaw_reset :-
    ib_reset,
    jaw_trace_reset.

%!  jaw_clear_eos is det.
%
%   Forget one disc's EOS, keeping the high-level IB of the dual EOS (the
%   labels owned by `dual`): remove every other label and the trace.

jaw_clear_eos :-
    ib_labels(Labels),
    forall(( member(Label, Labels),
             Label \= dual:_
           ),
           bb_del(Label)),
    jaw_trace_reset.

%!  jaw_setup(+Setup) is det.
%
%   Write the initial IB of one disc's EOS.  Setup is a list of Key-Value
%   pairs: `face` (a name of jaw_faces:face/3) or `edges` and `shape` (a
%   face in Listing 25's form and its `[Regularity, Parity]`, with an
%   optional `name`, default `custom`); `weights`
%   (default `jaw_weight`); `side` (`left`, the default, or `right`).
%
%   @error existence_error(jaw_face, Name) for an unknown face.
%   @error existence_error(setup_key, face) if neither face nor edges is
%          given.

jaw_setup(Setup) :-
    must_be(list, Setup),
    setup_face(Setup, Name, Face, Shape),
    param(jaw_weight, DefaultWeights),
    setup_value(weights, Setup, DefaultWeights, Weights),
    setup_value(side, Setup, left, Side),
    must_be(oneof([left, right]), Side),
    bb_put(face_name, Name),
    bb_put(object:face, Face),
    bb_put(object:shape, Shape),
    bb_put(disc_side, Side),
    bb_put(weight, Weights),
    param(jaw_agents, Agents),
    bb_put(agents, Agents),                 % Section 6.5.2
    bb_put(agent_list, Agents),             % Listing 29
    jaw_agents_setup,
    param(jaw_rotary_max, RotaryMax),
    bb_put(rotary_max, RotaryMax),
    bb_put(rotary_angle, 0.0),
    bb_put(edge_contacts, []),
    bb_put(face_contacts, []),
    bb_put(iter, 0).

setup_face(Setup, Name, Face, Shape) :-
    (   memberchk(face-Name, Setup)
    ->  (   face(Name, Face, Shape)
        ->  true
        ;   existence_error(jaw_face, Name)
        )
    ;   memberchk(edges-Face, Setup)
    ->  setup_value(name, Setup, custom, Name),
        (   memberchk(shape-Shape, Setup)
        ->  true
        ;   existence_error(setup_key, shape)
        )
    ;   existence_error(setup_key, face)
    ).

setup_value(Key, Setup, Default, Value) :-
    (   memberchk(Key-Value0, Setup)
    ->  Value = Value0
    ;   Value = Default
    ).

%!  jaw_episode(+Setup, -Outcome) is det.
%
%   Run one disc's EOS from a fresh IB: jaw_setup/1, then the controller
%   for at most `max_cycles` of Setup (default `jaw_max_cycles`, 631)
%   iterations.  Outcome is `grasp`, `ended` or `cycle_limit`.

jaw_episode(Setup, Outcome) :-
    jaw_reset,
    jaw_setup(Setup),
    param(jaw_max_cycles, DefaultMax),
    setup_value(max_cycles, Setup, DefaultMax, MaxCycles),
    jaw_run(MaxCycles, Outcome).

%!  jaw_summary(-Summary) is det.
%
%   The result of the run on the IB, as `[Key, Value]` pairs: `outcome`,
%   `success`, `cycles`, `discs_tried` (the agents in the order they
%   acted), `disc` (the last agent that acted, `none` if none did),
%   `rotary_angle` (of its last action), `edge_contacts`, `face_contacts`
%   (the lists of that action), `distinct_edges` (how many different edges
%   they touch: two contacts on one edge do not constrain the face, Figure
%   59), `ratings` (every agent's, `[[Agent, Rate], ...]`), `side`.

jaw_summary(Summary) :-
    bb_get(outcome, Outcome),
    (   Outcome == grasp
    ->  Success = true
    ;   Success = false
    ),
    bb_get(iter, Cycles),
    jaw_trace_entries(Entries),
    findall(Agent, member(jaw_trace(_, run, Agent, _, _, _, _), Entries), Acted),
    list_to_set(Acted, Tried),
    (   last_run(Entries, Agent, Angle, Edge, Face)
    ->  true
    ;   Agent = none, Angle = 0.0, Edge = [], Face = []
    ),
    distinct_edges(Edge, Distinct),
    bb_get(agents, Agents),
    rate_agents(Agents, Rating),
    bb_get(disc_side, Side),
    Summary = [ [outcome, Outcome], [success, Success], [cycles, Cycles],
                [discs_tried, Tried], [disc, Agent], [rotary_angle, Angle],
                [edge_contacts, Edge], [face_contacts, Face],
                [distinct_edges, Distinct], [ratings, Rating], [side, Side] ].

last_run(Entries, Agent, Angle, Edge, Face) :-
    reverse(Entries, Reversed),
    memberchk(jaw_trace(_, run, Agent, Angle, Edge, Face, _), Reversed).

distinct_edges(EdgeContacts, N) :-
    findall(E, ( member([_, _, Edges], EdgeContacts), member(E, Edges) ), Es),
    sort(Es, Set),
    length(Set, N).

%!  summary_dict(+Summary, -Dict) is det.
%
%   Summary (jaw_summary/1) as a JSON-ready dict: discs as letters ("A"),
%   contacts as `{pin, point, edges}` and `{pin, point}` objects, counts
%   beside the lists (`edge_contacts` and `face_contacts` are the counts,
%   `contacts` holds the lists), ratings by letter.

summary_dict(Summary, Dict) :-
    get(outcome, Summary, Outcome),
    get(success, Summary, Success),
    get(cycles, Summary, Cycles),
    get(discs_tried, Summary, Tried),
    maplist(disc_letter, Tried, TriedLetters),
    get(disc, Summary, Agent),
    (   Agent == none
    ->  Disc = null
    ;   disc_letter(Agent, Disc)
    ),
    get(rotary_angle, Summary, Angle),
    get(edge_contacts, Summary, Edge),
    get(face_contacts, Summary, Face),
    length(Edge, NumEs),
    length(Face, NumFs),
    get(distinct_edges, Summary, Distinct),
    get(ratings, Summary, Rating),
    rating_dict(Rating, Ratings),
    get(side, Summary, Side),
    contact_dicts(Edge, Face, Contacts),
    Dict = _{ outcome: Outcome, success: Success, cycles: Cycles,
              discs_tried: TriedLetters, disc: Disc, rotary_angle: Angle,
              edge_contacts: NumEs, face_contacts: NumFs,
              distinct_edges: Distinct, contacts: Contacts,
              ratings: Ratings, side: Side }.

get(Key, Pairs, Value) :-
    memberchk([Key, Value], Pairs).

contact_dicts(Edge, Face, _{edge: EdgeDicts, face: FaceDicts}) :-
    findall(_{pin: Pin, point: Point, edges: Edges},
            member([Pin, Point, Edges], Edge),
            EdgeDicts),
    findall(_{pin: Pin, point: Point},
            member([Pin, Point], Face),
            FaceDicts).

rating_dict(Rating, Dict) :-
    findall(Letter-Rate,
            ( member([Agent, Rate], Rating),
              disc_letter(Agent, Letter)
            ),
            Pairs),
    dict_pairs(Dict, _, Pairs).

%!  disc_letter(?Agent, ?Letter) is semidet.
%
%   Letter is the disc of agent Agent: configA has disc 'A' (Figure 49).

disc_letter(Agent, Letter) :-
    param(jaw_agents, Agents),
    member(Agent, Agents),
    sub_atom(Agent, _, 1, 0, Letter),
    !.

%!  jaw_result_json(-Json) is det.
%
%   The result of the last run (summary_dict/2) as a JSON string, with the
%   face (`face`, `shape`, `edges`) and the constants that decided it
%   (`config`).

jaw_result_json(Json) :-
    jaw_summary(Summary),
    summary_dict(Summary, Dict0),
    bb_get(face_name, Name),
    bb_get(object:face, Face),
    bb_get(object:shape, Shape),
    bb_get(weight, Weights),
    jaw_config(Weights, Config),
    Dict = Dict0.put(_{face: Name, shape: Shape, edges: Face, config: Config}),
    with_output_to(string(Json), json_write_dict(current_output, Dict, [width(0)])).

jaw_config(Weights, Config) :-
    findall(Name-Json,
            ( param(Name, Value),
              sub_atom(Name, 0, _, _, jaw_),
              json_value(Value, Json)
            ),
            Pairs),
    dict_pairs(Config, _, [weights-Weights | Pairs]).

json_value(Value, Json) :-
    (   is_list(Value), Value = [_-_|_]
    ->  dict_pairs(Json, _, Value)
    ;   Json = Value
    ).

%!  jaw_trace_json(-Json) is det.
%
%   The trace of the last run as a JSON string (trace_dicts/2).

jaw_trace_json(Json) :-
    jaw_trace_entries(Entries),
    trace_dicts(Entries, Dicts),
    with_output_to(string(Json), json_write_dict(current_output, Dicts, [width(0)])).

%!  trace_dicts(+Entries, -Dicts) is det.
%
%   One dict per trace entry: `cycle`, `action` (`run` or `drop`), `disc`
%   ("A"), `rotary_angle`, `contacts` (`edge`, `face` as in summary_dict/2)
%   and `ratings`.

trace_dicts(Entries, Dicts) :-
    maplist(trace_dict, Entries, Dicts).

trace_dict(jaw_trace(Cycle, Action, Agent, Angle, Edge, Face, Rating), Dict) :-
    disc_letter(Agent, Disc),
    contact_dicts(Edge, Face, Contacts),
    rating_dict(Rating, Ratings),
    Dict = _{ cycle: Cycle, action: Action, disc: Disc, rotary_angle: Angle,
              contacts: Contacts, ratings: Ratings }.
