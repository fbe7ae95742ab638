:- module(ib,
          [ bb_put/2,                   % +Label, +Value
            bb_get/2,                   % +Label, -Value
            bb_del/1,                   % +Label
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
*/

:- dynamic value/3.                     % value(Owner, Name, Value)

:- multifile
    actual_label/1,
    actual_reader/1.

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
    bb_del/1.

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
    context_module(Caller),
    put_value(Caller, Label, Value).

%!  bb_get(+Label, -Value) is semidet.
%
%   Value is the value of Label.  Fails if Label has no value, as SICStus
%   bb_get/2 does.
%
%   @error permission_error(access, actual_state, Label) if Label is actual
%          state and the caller is not a simulation module.

bb_get(Label, Value) :-
    context_module(Caller),
    get_value(Caller, Label, Value).

%!  bb_del(+Label) is det.
%
%   Remove Label from the IB.  Succeeds if it had no value.

bb_del(Label) :-
    context_module(Caller),
    del_value(Caller, Label).

%   The bodies of bb_put/2, bb_get/2 and bb_del/1.  These are not
%   module-transparent, so that value/3 is always this module's.

put_value(Caller, Label, Value) :-
    label_key(Label, Owner, Name),
    check_access(modify, Label, Caller),
    (   value(Owner, Name, Old),
        Old == Value
    ->  true                                    % the one clause holds it already
    ;   retractall(value(Owner, Name, _)),
        assertz(value(Owner, Name, Value)),
        flag(ib_changes, Count, Count + 1)
    ).

get_value(Caller, Label, Value) :-
    label_key(Label, Owner, Name),
    check_access(access, Label, Caller),
    value(Owner, Name, Value0),
    !,
    Value = Value0.

del_value(Caller, Label) :-
    label_key(Label, Owner, Name),
    check_access(modify, Label, Caller),
    (   retract(value(Owner, Name, _))
    ->  flag(ib_changes, Count, Count + 1)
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
    flag(ib_changes, Count, Count).

%!  ib_reset is det.
%
%   Empty the IB: the start of a new run.

ib_reset :-
    retractall(value(_, _, _)).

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
