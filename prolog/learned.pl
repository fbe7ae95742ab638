:- module(learned,
          [ learned_sub_rating/2,       % +Agent, -SubRating
            learned_context/1,          % -Context
            observe/0,
            check_table/2,              % +File, -Status
            load_table/2,               % +File, -Entries
            set_table/1,                % +Entries
            table_entries/1,            % -Entries
            context_term/1              % ?Context
          ]).

/** <module> The learned sub-rating: the third term of Equation (24)

Section 7.2 of the thesis (seed lines 4587-4597) proposes a third sub-rating,
learned from grasping experience, so that the rating of an agent becomes

    rating(Agent_j) = sum_{i=1..3} Weight_i * SubRating_ij        (24)

with the weights `[Wd, Wo, Wl]` on the IB's `weight` and the third
sub-rating on the IB as `Agent:learned`, beside `Agent:default` and
`Agent:opportunistic`.  agent_rating/2 (agents.pl) calls
learned_sub_rating/2 only when Wl is not 0, so that with Wl = 0 (or the
two weights of Equation 2) a run is the run of Equation (2).

The learned sub-rating is a function of the agent and a small discrete
*context* of perceived state, never of the true objects:

    context(Stage, Shape, [C1, C2, C3], Verified)

  - Stage: the IB's `stage` (`info` or `grasp`);
  - Shape: the class of the best estimated shape (`sphere`, `cylinder`,
    `paraboloid`, `flat`, `hyperboloid`), `none` before the first;
  - Ci: finger i's contact: `tip` (a fingertip contact, `tipI` = 1),
    `link` (a contact of a link, not that), `none`;
  - Verified: `verified` once ep3 or ep1 has set `shape_verify`, else
    `unverified`.

The values come from a table of facts `learned(Agent, Context, Value)`,
Value in [0, 1], written by `eos learn` (eos_bridge/learning/credit.py,
docs/learning.md) and read here as data (read_term/3, never consulted): a
context the table does not hold gets the constant `learned_unseen`.

**When the context is taken.**  observe/0 runs as the last goal of the IB's
`simulation` list when the driver asks for it (episode/2's `learned` or
`context` keys): after a cycle's body and simulation it writes the shape,
contacts and verification of the context to `learned:observed`, and the
value it replaces to `learned:seen`.  The rating of the next cycle reads
`learned:observed` and the stage at that moment (the controller's
intervention may have changed the stage; it changes nothing else of the
context); the trace entry of that cycle snapshots `learned:seen`, the same
term, beside the stage it ran in, so that the context a rating used and the
context the trace shows are one term by construction.
*/

:- use_module(library(lists), [member/2]).
:- autoload(library(error), [must_be/2]).
:- use_module(ib, [bb_get/2, bb_put/2]).
:- use_module(params, [param/2]).
:- use_module(hand, [best_shape/1, finger_contact/2]).

:- dynamic entry/6.                     % entry(Agent, Stage, Shape, Contacts, Verified, Value)

%!  learned_sub_rating(+Agent, -SubRating) is det.
%
%   SubRating is the table's value of Agent in the current context, or
%   `learned_unseen` if the table has none; it is also written to the IB
%   as `Agent:learned`.

learned_sub_rating(Agent, SubRating) :-
    learned_context(context(Stage, Shape, Contacts, Verified)),
    (   entry(Agent, Stage, Shape, Contacts, Verified, Value)
    ->  SubRating = Value
    ;   param(learned_unseen, SubRating)
    ),
    bb_put(Agent:learned, SubRating).

%!  learned_context(-Context) is det.
%
%   Context is the context of the cycle about to be rated: the stage now,
%   and the rest as observe/0 last saw it (as it is now if observe/0 has
%   not run).

learned_context(context(Stage, Shape, Contacts, Verified)) :-
    (   bb_get(stage, Stage0)
    ->  Stage = Stage0
    ;   Stage = none
    ),
    (   bb_get(learned:observed, [Shape, Contacts, Verified])
    ->  true
    ;   observation(Shape, Contacts, Verified)
    ).

%!  observe is det.
%
%   Write the shape, contacts and verification of the context as the IB
%   shows them now to `learned:observed`, and move what it held before to
%   `learned:seen` (see the module's header): at the end of cycle N,
%   `learned:seen` is what the ratings of cycle N read, `learned:observed`
%   what those of cycle N + 1 will.

observe :-
    (   bb_get(learned:observed, Seen)
    ->  bb_put(learned:seen, Seen)
    ;   true
    ),
    observation(Shape, Contacts, Verified),
    bb_put(learned:observed, [Shape, Contacts, Verified]).

observation(Shape, [C1, C2, C3], Verified) :-
    (   best_shape([Class|_])
    ->  Shape = Class
    ;   Shape = none
    ),
    finger_touch(1, C1),
    finger_touch(2, C2),
    finger_touch(3, C3),
    (   bb_get(shape_verify, true)
    ->  Verified = verified
    ;   Verified = unverified
    ).

finger_touch(N, Touch) :-
    finger_contact(N, [_|Links]),
    (   member(Link, Links),
        Link \== []
    ->  finger_tip(N, Tip),
        (   Tip == 1
        ->  Touch = tip
        ;   Touch = link
        )
    ;   Touch = none
    ).

finger_tip(1, Tip) :- tip_value(tip1, Tip).
finger_tip(2, Tip) :- tip_value(tip2, Tip).
finger_tip(3, Tip) :- tip_value(tip3, Tip).

tip_value(Label, Tip) :-
    (   bb_get(Label, Tip0)
    ->  Tip = Tip0
    ;   Tip = 0
    ).

%!  context_term(?Context) is nondet.
%
%   Context is a well-formed context; enumerates them all when unbound.

context_term(context(Stage, Shape, [C1, C2, C3], Verified)) :-
    stage(Stage),
    shape_class(Shape),
    touch(C1),
    touch(C2),
    touch(C3),
    verification(Verified).

stage(info).
stage(grasp).

shape_class(none).
shape_class(Class) :-
    param(confidence_reading, Pairs),
    member(Class-_, Pairs).

touch(none).
touch(link).
touch(tip).

verification(unverified).
verification(verified).

%!  set_table(+Entries) is det.
%
%   Replace the table by Entries, a list of `learned(Agent, Context,
%   Value)` (as load_table/2 gives them); `set_table([])` empties it.

set_table(Entries) :-
    must_be(list, Entries),
    retractall(entry(_, _, _, _, _, _)),
    forall(member(learned(Agent, context(S, Sh, Cs, V), Value), Entries),
           assertz(entry(Agent, S, Sh, Cs, V, Value))).

%!  table_entries(-Entries) is det.
%
%   Entries is the table in force, as `learned(Agent, Context, Value)`.

table_entries(Entries) :-
    findall(learned(Agent, context(S, Sh, Cs, V), Value),
            entry(Agent, S, Sh, Cs, V, Value),
            Entries).

%!  load_table(+File, -Entries) is det.
%
%   Read the table File as data, term by term, and check every term.
%
%   @error eos_error(learned_table(File, Line, Reason)) for the first bad
%          term (Line its line, Reason a string), a file that cannot be
%          read (Line 0) or a syntax error.

load_table(File, Entries) :-
    check_table(File, Status),
    (   Status = ok(Entries)
    ->  true
    ;   Status = error(Line, Reason),
        throw(error(eos_error(learned_table(File, Line, Reason)), _))
    ).

%!  check_table(+File, -Status) is det.
%
%   Status is `ok(Entries)` if File is a valid table, else `error(Line,
%   Reason)` for its first fault, Reason a string: what is wrong and, for
%   a bad term, the term.  A valid table holds only terms
%   `learned(Agent, Context, Value)`: Agent one of the IB's agents (the
%   constant `agents`), Context a context_term/1, Value a number in
%   [0, 1], and no Agent-Context pair twice.  Comments are free.

check_table(File, Status) :-
    must_be(atom, File),
    catch(setup_call_cleanup(open(File, read, Stream),
                             read_entries(Stream, [], Entries0),
                             close(Stream)),
          Error,
          true),
    (   var(Error)
    ->  (   Entries0 = error(_, _)
        ->  Status = Entries0
        ;   Status = ok(Entries0)
        )
    ;   error_status(Error, Status)
    ).

error_status(error(syntax_error(What), Context), error(Line, Reason)) :-
    !,
    (   Context = stream(_, Line0, _, _)
    ->  Line = Line0
    ;   Context = file(_, Line0, _, _)
    ->  Line = Line0
    ;   Line = 0
    ),
    format(string(Reason), "syntax error: ~w", [What]).
error_status(error(existence_error(source_sink, _), _), error(0, "no such file")) :- !.
error_status(error(permission_error(_, _, _), _), error(0, "cannot be read")) :- !.
error_status(Error, error(0, Reason)) :-
    message_to_codes(Error, Reason).

message_to_codes(Error, Reason) :-
    (   catch(message_to_codes_(Error, Codes), _, fail)
    ->  string_codes(Reason, Codes)
    ;   term_string(Error, Reason)
    ).

message_to_codes_(Error, Codes) :-
    '$messages':translate_message(Error, Lines, []),
    with_output_to(codes(Codes), print_message_lines(current_output, '', Lines)).

%   read_entries(+Stream, +Seen, -Entries): the entries, or error(Line,
%   Reason) at the first bad one.  Seen holds Key-Line of the pairs read.

read_entries(Stream, Seen, Entries) :-
    read_term(Stream, Term, [term_position(Pos), syntax_errors(error)]),
    (   Term == end_of_file
    ->  Entries = []
    ;   stream_position_data(line_count, Pos, Line),
        (   entry_fault(Term, Fault)
        ->  format(string(Reason), "~w: ~q", [Fault, Term]),
            Entries = error(Line, Reason)
        ;   Term = learned(Agent, Context, _),
            memberchk((Agent-Context)-Line0, Seen)
        ->  format(string(Reason), "learned(~q, ~q, _) again (first at line ~w)",
                   [Agent, Context, Line0]),
            Entries = error(Line, Reason)
        ;   Term = learned(Agent, Context, Value0),
            Value is float(Value0),
            read_entries(Stream, [(Agent-Context)-Line|Seen], Rest),
            (   Rest = error(_, _)
            ->  Entries = Rest
            ;   Entries = [learned(Agent, Context, Value)|Rest]
            )
        )
    ).

%   entry_fault(+Term, -Fault): Term is not a valid entry, for the reason
%   Fault.

entry_fault(Term, "not learned(Agent, Context, Value)") :-
    \+ ( compound(Term),
         compound_name_arity(Term, learned, 3)
       ),
    !.
entry_fault(learned(Agent, _, _), Fault) :-
    \+ ( atom(Agent),
         param(agents, Agents),
         memberchk(Agent, Agents)
       ),
    !,
    param(agents, Agents),
    atomic_list_concat(Agents, ', ', Names),
    format(string(Fault), "the agent must be one of ~w", [Names]).
entry_fault(learned(_, Context, _), Fault) :-
    \+ ( ground(Context),
         context_term(Context)
       ),
    !,
    findall(C, shape_class(C), Classes),
    atomic_list_concat(Classes, '|', ClassText),
    format(string(Fault),
           "the context must be context(info|grasp, ~w, [C1, C2, C3] each none|link|tip, unverified|verified)",
           [ClassText]).
entry_fault(learned(_, _, Value), "the value must be a number in [0, 1]") :-
    \+ ( number(Value),
         Value >= 0,
         Value =< 1
       ).

:- multifile prolog:error_message//1.

prolog:error_message(eos_error(learned_table(File, Line, Reason))) -->
    [ '~w:~w: ~w'-[File, Line, Reason] ].
