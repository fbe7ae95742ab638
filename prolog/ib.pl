:- module(ib,
          [ bb_put/2,                   % +Label, +Value
            bb_get/2,                   % +Label, -Value
            bb_del/1,                   % +Label
            bb_append/2,                % +Label, +Items
            bb_length/2,                % +Label, -Length
            bb_items/3,                 % +Label, +Skip, -Items
            bb_version/2,               % +Label, -Version
            ib_reset/0,
            ib_labels/1,                % -Labels
            ib_changes/1                % -Count
          ]).

/** <module> The information board (IB)

The IB is the only state of an EOS run (thesis Section 2.3.1, Figure 5): each
status variable is one asserted clause holding a label and its value.  Labels
are atoms (`stage`, `weight`, `est_shape`, ...) or `Agent:Label` for
agent-specific data (`wrist:iterations`, `finger1:opportunistic`).  Values are
numbers, atoms, strings or lists thereof.

The predicates carry the SICStus names the thesis's listings use:
bb_put/2 replaces the one value of a label, bb_get/2 reads it.

**Actual versus perceived state.**  Section 2.3.1 separates the actual state of
the world (`env`, the true objects) from the perceived state agents reason
on.  Only the simulation modules may read or write an actual label; any other
module that tries gets a permission_error.  A module earns that right by a
clause of actual_reader/1; a label is actual by a clause of actual_label/1.
Both are multifile so that the jaw-gripper EOS can add its own.

The check uses the calling context module: bb_put/2, bb_get/2 and bb_del/1
are module-transparent shells, so a call from a clause of module `finger1` is
checked as `finger1`; their bodies are ordinary predicates of this module.
A call from the top level (module `user`) is not a simulation module either.

**One predicate per label name.**  The clause of a label is
`'ib Name'(Owner, Value)` in this module: the one clause of `stage` is
`ib:'ib stage'([], info)`, that of `finger1:opportunistic` is
`ib:'ib opportunistic'(finger1, 0.4)` (global labels have the owner `[]`,
which no agent is named; the prefix keeps a label's name from meeting a
built-in's).  A predicate of one clause, or one clause per agent indexed
on its first argument, costs about half of what one predicate of all the
IB's clauses cost to look up and to replace (SWI-Prolog 9.0.4, counted in
instructions).  label_functor/2 lists the names that have a predicate.

**Labels resolved when a clause is compiled.**  Most calls name their label
in the source (`bb_get(stage, S)`, `bb_put(ep1:opportunistic, R)`).  For
those, goal expansion does the label's parsing and the access check once,
when the clause is compiled, and the call becomes a direct lookup of the
label's clause (`( 'ib stage'([], V) -> true )` inline, and its replacement
inline likewise): the same IB, the same answers, at a fraction of the
cost per cycle.  A call whose access the check refuses is
left as it is, so that it raises its permission_error when it runs; a label
computed at run time takes the general path.  (An actual_label/1 or
actual_reader/1 clause added after a clause was compiled does not change
that clause.)
*/

:- autoload(library(apply), [foldl/4]).
:- autoload(library(error), [instantiation_error/1, must_be/2,
                              permission_error/3, type_error/2]).
:- autoload(library(lists), [append/3, member/2]).
:- autoload(library(pairs), [pairs_keys/2]).

:- dynamic label_functor/2.             % label_functor(Name, Functor)
:- dynamic item/4.                      % item(Index, Name, Owner, Item)

%!  label_functor(?Name, ?Functor) is nondet.
%
%   The clauses of the labels named Name are Functor(Owner, Value), a
%   dynamic predicate of this module (`'ib stage'/2` for `stage`).  A
%   name gets its predicate when a clause that names it is compiled or
%   when it is first put (name_functor/2); the predicate stays, empty,
%   after ib_reset/0.

%   name_functor(+Name, -Functor): Name's predicate, declared if new.

name_functor(Name, Functor) :-
    (   label_functor(Name, Functor0)
    ->  Functor = Functor0
    ;   atom_concat('ib ', Name, Functor),
        dynamic(Functor/2),
        assertz(label_functor(Name, Functor))
    ).

%   value(?Owner, ?Name, ?Value): Value is the value stored for the label
%   with key Owner, Name (a '$sequence'(Length) for a sequence label).
%   The general path's lookup; a compiled lookup calls the label's
%   predicate directly.

value(Owner, Name, Value) :-
    label_functor(Name, Functor),
    label_clause(Functor, Owner, Value, Clause),
    Clause.

label_clause(Functor, Owner, Value, Clause) :-
    functor(Clause, Functor, 2),
    arg(1, Clause, Owner),
    arg(2, Clause, Value).

%   retract_value(+Owner, +Name, ?Value): retract/1 of the label's clause.

retract_value(Owner, Name, Value) :-
    label_functor(Name, Functor),
    label_clause(Functor, Owner, Value, Clause),
    retract(Clause).

%   assert_value(+Owner, +Name, +Value): assertz/1 of the label's clause.

assert_value(Owner, Name, Value) :-
    name_functor(Name, Functor),
    label_clause(Functor, Owner, Value, Clause),
    assertz(Clause).

:- multifile
    actual_label/1,
    actual_reader/1,
    sequence_label/1,
    versioned_label/1.

%!  sequence_label(?Label) is nondet.
%
%   Label's value is a list that grows at its end: Listing 21's `pshape`,
%   to which ep1 appends its readings every time it acts.  Its value is
%   stored one indexed clause per element, so that bb_append/2 costs the
%   items appended, not the list (re-storing the whole list each time made
%   a long run quadratic); bb_get/2 and bb_put/2 see one list as for any
%   other label, and bb_length/2 and bb_items/3 read it without copying.

sequence_label(pshape).

%!  versioned_label(?Label) is nondet.
%
%   The global Label's value carries a version (bb_version/2) that changes
%   whenever the value does: `env`, so that the simulation can tell the objects moved
%   without copying and comparing them every cycle.

versioned_label(env).

versioned(Owner, Name) :-                 % indexed on the name: cheap on every put
    versioned_label(Name),
    Owner == [].

%!  actual_label(?Label) is nondet.
%
%   Label names actual state (Section 2.3.1): the simulated world itself
%   (`env`), its record over the run (`env_history`, for the plots) and the
%   simulation module's own memory of what it last computed from (`sim:_`).

actual_label(env).
actual_label(env_history).
actual_label(sim:_).

%!  actual_reader(?Module) is nondet.
%
%   Module may read and write actual state: the simulation modules of
%   Listings 19 and 20 (module `sim`) and the run set-up and report of the
%   experiment driver (module `eos`).

actual_reader(sim).
actual_reader(eos).
actual_reader(ib).

:- module_transparent
    bb_put/2,
    bb_get/2,
    bb_del/1,
    bb_append/2,
    bb_length/2,
    bb_items/3,
    bb_version/2.

%!  bb_put(+Label, +Value) is det.
%
%   Make Value the one value of Label, replacing any earlier value.
%
%   @error instantiation_error if Label is unbound.
%   @error type_error(ib_label, Label) if Label is not an atom or
%          `Agent:Name` with atoms Agent and Name.
%   @error permission_error(modify, actual_state, Label) if Label is
%          actual state and the caller is not a simulation module.

bb_put(Label, Value) :-
    (   atom(Label),                            % a plain label that is not actual
        \+ actual_label(Label),                 % and holds one value
        \+ sequence_label(Label)
    ->  put([], Label, Value)
    ;   context_module(Caller),
        put_value(Caller, Label, Value)
    ).

%!  bb_get(+Label, -Value) is semidet.
%
%   Value is the value of Label.  Fails if Label has no value, as SICStus
%   bb_get/2 does.
%
%   @error permission_error(access, actual_state, Label) if Label is actual
%          state and the caller is not a simulation module.

bb_get(Label, Value) :-
    (   atom(Label),                            % a plain label that is not actual:
        \+ actual_label(Label)                  % no access to check
    ->  (   value([], Label, Value0)
        ->  (   Value0 = '$sequence'(Length)
            ->  sequence_items([], Label, 0, Length, Value)
            ;   Value = Value0
            )
        )
    ;   context_module(Caller),
        get_value(Caller, Label, Value)
    ).

%!  bb_del(+Label) is det.
%
%   Remove Label from the IB.  Succeeds if it had no value.

bb_del(Label) :-
    context_module(Caller),
    del_value(Caller, Label).

%!  bb_append(+Label, +Items) is det.
%
%   Append the list Items to the list value of Label, as
%
%       bb_get(Label, List0), append(List0, Items, List), bb_put(Label, List)
%
%   would (Listing 21's update of `pshape`), a Label without a value
%   counting as [].  For a sequence_label/1 it costs the length of Items.
%
%   @error type_error(list, Value) if Label's value is not a list.

bb_append(Label, Items) :-
    context_module(Caller),
    append_value(Caller, Label, Items).

%!  bb_length(+Label, -Length) is semidet.
%
%   Length is the length of Label's list value (bb_get/2 and length/2,
%   without the copy for a sequence_label/1).  Fails if Label has no value.

bb_length(Label, Length) :-
    context_module(Caller),
    length_value(Caller, Label, Length).

%!  bb_items(+Label, +Skip, -Items) is semidet.
%
%   Items is Label's list value less its first Skip elements (bb_get/2
%   and append/3; for a sequence_label/1 it costs the length of Items).
%   Fails if Label has no value or fewer than Skip elements.

bb_items(Label, Skip, Items) :-
    context_module(Caller),
    items_value(Caller, Label, Skip, Items).

%   The bodies of bb_put/2, bb_get/2 and bb_del/1.  These are not
%   module-transparent, so that the IB's clauses are always this module's.

put_value(Caller, Label, Value) :-
    label_key(Label, Owner, Name),
    check_access(modify, Label, Caller),
    (   sequence_label(Label)
    ->  must_be(list, Value),
        (   retract_value(Owner, Name, _)
        ->  true
        ;   true
        ),
        retractall(item(_, Name, Owner, _)),
        assert_value(Owner, Name, '$sequence'(0)),
        add_items(Value, Owner, Name)
    ;   put(Owner, Name, Value)
    ).

put(Owner, Name, Value) :-
    (   versioned(Owner, Name)
    ->  (   ground(Value),
            value(Owner, Name, Value)
        ->  true                                % the same value: the same version
        ;   plain_put(Owner, Name, Value),
            new_version(Owner, Name)
        )
    ;   plain_put(Owner, Name, Value)
    ).

%   put/3 of a versioned label (`env`) gives it a new version when its
%   value changes; every put is plain_put/3 below (or its inline copy,
%   lookup_put/4), which asks first whether the label's one clause holds
%   Value: for a ground Value, head unification succeeds exactly when the
%   stored value is ==, and it compares in place, without copying the old
%   value out (as clause/3 did).  A non-ground Value is stored as given.

%   changed: one more IB change (ib_changes/1).  A global variable, not
%   flag/3, which takes a mutex at every call; the count is only ever
%   compared with itself within one cycle of one thread.

changed :-
    (   nb_current('$ib_changes', Count0)
    ->  Count is Count0 + 1
    ;   Count = 1
    ),
    nb_linkval('$ib_changes', Count).           % an integer: nothing to copy

new_version(Owner, Name) :-
    (   versioned(Owner, Name)
    ->  flag('$ib_version', Version, Version + 1),
        retractall(version(Owner, Name, _)),
        assertz(version(Owner, Name, Version))
    ;   true
    ).

:- dynamic version/3.                   % version(Owner, Name, Version)

%!  bb_version(+Label, -Version) is semidet.
%
%   Version identifies the value Label holds: it changes whenever bb_put/2
%   changes the value of a versioned_label/1 (versions are never reused in
%   a process).  Fails if Label has no value or is not versioned.

bb_version(Label, Version) :-
    context_module(Caller),
    label_key(Label, Owner, Name),
    check_access(access, Label, Caller),
    version(Owner, Name, Version0),             % there with the value, no copy of it
    !,
    Version = Version0.

get_value(Caller, Label, Value) :-
    label_key(Label, Owner, Name),
    check_access(access, Label, Caller),
    get(Owner, Name, Value).

get(Owner, Name, Value) :-
    value(Owner, Name, Value0),
    !,
    (   Value0 = '$sequence'(Length)
    ->  sequence_items(Owner, Name, 0, Length, Value)
    ;   Value = Value0
    ).

del_value(Caller, Label) :-
    label_key(Label, Owner, Name),
    check_access(modify, Label, Caller),
    retractall(version(Owner, Name, _)),
    retractall(item(_, Name, Owner, _)),
    (   retract_value(Owner, Name, _)
    ->  changed
    ;   true
    ).

append_value(Caller, Label, Items) :-
    label_key(Label, Owner, Name),
    check_access(modify, Label, Caller),
    must_be(list, Items),
    (   value(Owner, Name, '$sequence'(_))
    ->  add_items(Items, Owner, Name)
    ;   sequence_label(Label)
    ->  put_value(Caller, Label, Items)
    ;   (   get(Owner, Name, List0)
        ->  must_be(list, List0)
        ;   List0 = []
        ),
        append(List0, Items, List),
        put(Owner, Name, List)
    ).

length_value(Caller, Label, Length) :-
    label_key(Label, Owner, Name),
    check_access(access, Label, Caller),
    value(Owner, Name, Value),
    !,
    (   Value = '$sequence'(Length0)
    ->  Length = Length0
    ;   length(Value, Length)
    ).

items_value(Caller, Label, Skip, Items) :-
    label_key(Label, Owner, Name),
    check_access(access, Label, Caller),
    must_be(nonneg, Skip),
    value(Owner, Name, Value),
    !,
    (   Value = '$sequence'(Length)
    ->  Skip =< Length,
        sequence_items(Owner, Name, Skip, Length, Items)
    ;   length(Skip0, Skip),
        append(Skip0, Items, Value)
    ).

%   add_items(+Items, +Owner, +Name): item/4 clauses after the last.

add_items(Items, Owner, Name) :-
    retract_value(Owner, Name, '$sequence'(Length0)),
    foldl(add_item(Owner, Name), Items, Length0, Length),
    assert_value(Owner, Name, '$sequence'(Length)),
    (   Items == []
    ->  true
    ;   changed                                 % one change, as one bb_put/2 of the list
    ).

add_item(Owner, Name, Item, Index0, Index) :-
    Index is Index0 + 1,
    assertz(item(Index, Name, Owner, Item)).

%   sequence_items(+Owner, +Name, +Skip, +Length, -Items): items Skip+1..Length.

sequence_items(Owner, Name, Skip, Length, Items) :-
    (   Skip >= Length
    ->  Items = []
    ;   Index is Skip + 1,
        item(Index, Name, Owner, Item),
        !,
        Items = [Item|Rest],
        sequence_items(Owner, Name, Index, Length, Rest)
    ).

%   Goal expansion: bb_get/2 and bb_put/2 on a label known when the clause
%   is compiled, in a module that imports them from here, become a direct
%   lookup of the label's clause (`( ib:'ib stage'([], V) -> true )`) and
%   its replacement inline (lookup_put/4; fast_put/3 for a versioned
%   label) once the label's key is found and its access allowed (see the
%   module's documentation).  Agent:Name with the agent unbound checks the
%   owner inline and looks up likewise, or takes owner_get/4's checks.
%   The cross-referencer (flag xref) sees the calls as written.

:- multifile system:goal_expansion/2.
:- dynamic system:goal_expansion/2.

system:goal_expansion(bb_get(Label, Value), ( ib:Clause -> true )) :-
    \+ current_prolog_flag(xref, true),
    compiled_label(bb_get, access, Label, Owner, Name),
    compiled_clause(Name, Owner, Value, Clause).
system:goal_expansion(bb_put(Label, Value), Put) :-
    \+ current_prolog_flag(xref, true),
    compiled_label(bb_put, modify, Label, Owner, Name),
    (   versioned(Owner, Name)
    ->  Put = ib:fast_put(Owner, Name, Value)
    ;   lookup_put(Name, Owner, Value, Put)
    ).
system:goal_expansion(bb_version(Label, Version), ib:fast_version(Owner, Name, Version)) :-
    \+ current_prolog_flag(xref, true),
    compiled_label(bb_version, access, Label, Owner, Name).
system:goal_expansion(bb_get(Owner:Name, Value),
                      (   atom(Owner),
                          NotActual
                      ->  (   ib:Clause
                          ->  true
                          )
                      ;   ib:owner_get(Owner, Name, Value, Module)
                      )) :-
    \+ current_prolog_flag(xref, true),
    compiled_owner_label(bb_get, Owner, Name, Module),
    not_actual(Owner, Name, NotActual),
    compiled_clause(Name, Owner, Value, Clause).
system:goal_expansion(bb_put(Owner:Name, Value),
                      (   atom(Owner),
                          NotActual
                      ->  Put
                      ;   ib:owner_put(Owner, Name, Value, Module)
                      )) :-
    \+ current_prolog_flag(xref, true),
    compiled_owner_label(bb_put, Owner, Name, Module),
    not_actual(Owner, Name, NotActual),
    lookup_put(Name, Owner, Value, Put).    % only a global label is versioned

%   compiled_clause(+Name, ?Owner, ?Value, -Clause): the label's clause,
%   its predicate declared now, so that the compiled call finds it.

compiled_clause(Name, Owner, Value, Clause) :-
    name_functor(Name, Functor),
    label_clause(Functor, Owner, Value, Clause).

%   lookup_put(+Name, ?Owner, ?Value, -Put): the inline put of a label
%   that is not versioned: nothing when its one clause holds Value
%   already (for a ground Value, head unification succeeds exactly when
%   the stored value is ==, and it compares in place, without copying
%   the old value out), else replace/2.

lookup_put(Name, Owner, Value,
           (   ground(Value),
               ib:Clause
           ->  true
           ;   ib:replace(Pattern, Clause)
           )) :-
    compiled_clause(Name, Owner, Value, Clause),
    compiled_clause(Name, Owner, _, Pattern).

%   not_actual(+Owner, +Name, -Test): Test, run with Owner an atom,
%   succeeds if Owner:Name is not actual state.  Where every clause of
%   actual_label/1 that names an agent label Name is a fact with an atom
%   for the agent (`sim:_`), the test compares Owner with those atoms;
%   otherwise it asks actual_label/1 when it runs.

not_actual(Owner, Name, Test) :-
    findall(Agent-Body, clause(actual_label(Agent:Name), Body), Clauses),
    (   forall(member(Agent-Body, Clauses),
               ( atom(Agent),
                 Body == true
               ))
    ->  pairs_keys(Clauses, Agents0),
        sort(Agents0, Agents),
        (   Agents == []
        ->  Test = true
        ;   Agents = [OnlyAgent]
        ->  Test = (Owner \== OnlyAgent)
        ;   Test = (\+ memberchk(Owner, Agents))
        )
    ;   Test = (\+ ib:actual_label(Owner:Name))
    ).

%   Agent:Name with the agent known only at run time (agents.pl's shared
%   rating): the label's name is checked when the clause is compiled, the
%   owner and the access when it runs.

compiled_owner_label(Predicate, Owner, Name, Module) :-
    var(Owner),
    atom(Name),
    prolog_load_context(module, Module),
    Module \== ib,
    Head =.. [Predicate, _, _],
    predicate_property(Module:Head, imported_from(ib)),
    \+ sequence_label(_:Name).

compiled_label(Predicate, Action, Label, Owner, Name) :-
    ground(Label),
    prolog_load_context(module, Module),
    Module \== ib,
    Head =.. [Predicate, _, _],
    predicate_property(Module:Head, imported_from(ib)),
    catch(label_key(Label, Owner, Name), _, fail),
    \+ sequence_label(Label),
    catch(check_access(Action, Label, Module), _, fail).

%!  fast_put(+Owner, +Name, +Value) is det.
%
%   bb_put/2 of the versioned label with key Owner, Name, its access
%   checked already (by goal expansion, when the calling clause was
%   compiled).  (A compiled bb_get/2 is its clause lookup inline.)

fast_put(Owner, Name, Value) :-
    put(Owner, Name, Value).

%!  plain_put(+Owner, +Name, +Value) is det.
%
%   put/3 of a label that is not versioned (versioned_label/1): the same
%   change, without the version's bookkeeping.  A compiled bb_put/2 is
%   its inline copy (lookup_put/4).

plain_put(Owner, Name, Value) :-
    name_functor(Name, Functor),
    label_clause(Functor, Owner, Value, Clause),
    (   ground(Value),
        Clause
    ->  true                                    % the one clause holds it already
    ;   label_clause(Functor, Owner, _, Pattern),
        replace(Pattern, Clause)
    ).

%!  replace(+Pattern, +Clause) is det.
%
%   Clause replaces the label's clause that matches Pattern, if any (a
%   change of the IB): the body of bb_put/2 once it is known that the
%   value changes.  (retract/1 counts fewer instructions here than
%   retractall/1, or clause/3 and erase/1.)

replace(Pattern, Clause) :-
    (   retract(Pattern)
    ->  true
    ;   true
    ),
    assertz(Clause),
    changed.

fast_version(Owner, Name, Version) :-
    version(Owner, Name, Version0),
    !,
    Version = Version0.

%!  owner_get(+Owner, +Name, -Value, +Caller) is semidet.
%!  owner_put(+Owner, +Name, +Value, +Caller) is det.
%
%   bb_get/2 and bb_put/2 of the label Owner:Name called from module
%   Caller, Name checked already (by goal expansion).

owner_get(Owner, Name, Value, Caller) :-
    (   atom(Owner),                            % the common case: nothing actual
        \+ actual_label(Owner:Name)
    ->  value(Owner, Name, Value0),
        !,
        Value = Value0
    ;   owner_key(Owner, Name, access, Caller),
        value(Owner, Name, Value0),
        !,
        Value = Value0
    ).

owner_put(Owner, Name, Value, Caller) :-
    (   atom(Owner),
        \+ actual_label(Owner:Name)
    ->  plain_put(Owner, Name, Value)           % only a global label is versioned
    ;   owner_key(Owner, Name, modify, Caller),
        put(Owner, Name, Value)
    ).

owner_key(Owner, Name, Action, Caller) :-
    (   atom(Owner)
    ->  true
    ;   var(Owner)
    ->  instantiation_error(Owner)
    ;   type_error(ib_label, Owner:Name)
    ),
    (   actual_label(Owner:Name)
    ->  check_access(Action, Owner:Name, Caller)
    ;   true
    ).

%!  ib_changes(-Count) is det.
%
%   Count is the number of changes made to the IB so far in this process:
%   one for each bb_put/2 that replaced a value by a different one (or gave
%   a label its first value) and each bb_del/1 that removed one.  A bb_put/2
%   of the value a label already holds is no change.  The controller takes
%   the difference over an agent's body to tell whether the body did
%   anything (Listing 1: an agent acts only when triggered).

ib_changes(Count) :-
    (   nb_current('$ib_changes', Count0)
    ->  Count = Count0
    ;   Count = 0
    ).

%!  ib_reset is det.
%
%   Empty the IB: the start of a new run.

ib_reset :-
    forall(label_functor(_, Functor),
           (   functor(Clause, Functor, 2),
               retractall(Clause)
           )),
    retractall(version(_, _, _)),
    retractall(item(_, _, _, _)),
    forall(memo_key(Key),
           nb_delete(Key)).

%!  memo_key(?Key) is nondet.
%
%   Key is a global variable in which a module keeps a memo of what it
%   computed from IB values (multifile; sim.pl's finger inputs): not IB
%   state, but forgotten with it by ib_reset/0.

:- multifile memo_key/1.
:- dynamic memo_key/1.

%!  ib_labels(-Labels) is det.
%
%   Labels is the sorted list of labels that have a value, actual labels
%   included (their values are not shown).

ib_labels(Labels) :-
    findall(Label,
            ( value(Owner, Name, _),
              key_label(Owner, Name, Label)
            ),
            Labels0),
    sort(Labels0, Labels).

%   label_key(+Label, -Owner, -Name): the storage key of a label.  Global
%   labels are stored under the owner `[]`, which no agent is named.

label_key(Label, _, _) :-
    var(Label),
    !,
    instantiation_error(Label).
label_key(Owner:Name, Owner, Name) :-
    atom(Owner),
    atom(Name),
    !.
label_key(Name, [], Name) :-
    atom(Name),
    !.
label_key(Label, _, _) :-
    type_error(ib_label, Label).

key_label([], Name, Name) :- !.
key_label(Owner, Name, Owner:Name).

check_access(Action, Label, Caller) :-
    (   actual_label(Label)
    ->  (   actual_reader(Caller)
        ->  true
        ;   permission_error(Action, actual_state, Label)
        )
    ;   true
    ).
