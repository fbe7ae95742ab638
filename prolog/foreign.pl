:- module(foreign, []).

/** <module> The foreign predicates of the numeric core

The predicates of this module are defined in Python
(`eos_bridge/foreign.py` registers `eos_bridge/sim.py`'s functions into
it) and exist only inside a process that has started the engine from
Python.  They are pure and deterministic: the same arguments give the same
answer.  A Python exception inside one arrives here as

    error(python_error(Name/Arity, ExceptionClass, Message), _)

Callers name them module-qualified, `foreign:fingertip(...)`, so that a
reader sees at the call which goals leave Prolog.
*/

:- multifile prolog:error_message//1.

prolog:error_message(python_error(Name/Arity, Class, Message)) -->
    [ 'Python ~w in foreign predicate ~w/~w: ~w'-[Class, Name, Arity, Message] ].
