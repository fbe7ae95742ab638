:- module(eos_script,
          [ run_script/4,               % +File, +Goals, +Args, -Status
            set_engine_mode/1,          % +Mode
            script_halt/0,
            script_halt/1,              % +Status
            script_halt_status/1        % -Status
          ]).

/** <module> Prolog scripts as experiment runs (`eos prolog FILE.pl`)

`eos prolog FILE.pl [-g GOAL] [-- ARGS]` runs an experiment written in
Prolog with the whole EOS and the foreign predicates loaded (design.md
section 11).  run_script/4 consults FILE, runs its goals and returns the
exit status `swipl -g GOAL -t halt FILE ARGS` would give:

  - 0 if every goal succeeded;
  - 1 if a goal failed (`ERROR: -g main: false`, SWI-Prolog's message);
  - 2 if a goal raised an exception that nothing caught, printed as
    SWI-Prolog prints it (`ERROR: -g main: ...`);
  - N if the script called halt(N) (`halt` is halt(0), or 1 under the
    flag on_error=status after an error, as SWI-Prolog's halt/0).

`current_prolog_flag(argv, Argv)` gives ARGS.  Without a goal, the goal is
the one of the file's `:- initialization(G, main)` if it has one, else
`main`.

**halt/0,1 in the embedded engine.**  SWI-Prolog's halt/1 ends the whole
process: inside Python that is the Python interpreter, with its output
unflushed.  SWI-Prolog 9.0.4 has no hook that changes what halt does: an
at_halt/1 goal may only cancel it (cancel_halt/1), after which halt/1
*fails*, and the script would go on with its next clause.  So, while a
script loads and runs, goal expansion turns every `halt` and `halt(N)` in
its clauses and directives into script_halt/0,1, which records N and
unwinds with `'$aborted'`, which catch/3 cannot stop for good (SWI-Prolog
re-throws it after the recovery goal): run_script/4 then raises it, and
its caller reads N with script_halt_status/1.  A halt
that goal expansion cannot see (`G = halt(3), call(G)`) still ends the
process with status N, after the at_halt hook below has flushed the
output.  Outside scripts (the Python API, mode `api`), a halt called from a
goal is cancelled with a warning, so that it never takes the Python process
down; the call to halt then fails.  In the interactive top level (mode
`interactive`) halt is SWI-Prolog's own, as it is before any mode is set:
loading this file into a plain swipl changes nothing (load.pl does not
load it; the embedded engine does, and sets mode `api`).
*/

:- use_module(library(lists), [last/2]).
:- use_module(library(occurs), [sub_term/2]).
:- autoload(library(error), [must_be/2]).

:- dynamic
    mode/1,                             % api, script or interactive
    halt_status/1.

%!  set_engine_mode(+Mode) is det.
%
%   Mode is `api` (a halt called from a goal is cancelled; the embedded
%   engine sets it once it has loaded this file), `script` (run_script/4
%   sets it while a script runs) or `interactive` (the top level of `eos
%   prolog`: halt ends the process).  Before a mode is set, as in a plain
%   swipl that loaded this file, halt is SWI-Prolog's own.

set_engine_mode(Mode) :-
    must_be(oneof([api, script, interactive]), Mode),
    retractall(mode(_)),
    assertz(mode(Mode)).

%!  run_script(+File, +Goals, +Args, -Status) is det.
%
%   Consult File into module `user`, with the flag argv set to Args (a
%   list of atoms), and run Goals, a list of goal texts (`[]`: the file's
%   main initialization goal, else `main`) in order, each once, as
%   `swipl -g` runs them.  Status is the exit status (see the module
%   comment).  The output streams are flushed before it returns.  A
%   script that called halt/0,1 does not return: the exception
%   `'$aborted'` leaves run_script/4, and script_halt_status/1 gives the
%   status.

run_script(File, Goals, Args, Status) :-
    must_be(atom, File),
    must_be(list(text), Goals),
    must_be(list(atom), Args),
    retractall(halt_status(_)),
    set_prolog_flag(argv, Args),
    set_engine_mode(script),
    call_cleanup(script_status(File, Goals, Status),
                 ( set_engine_mode(api),
                   flush_all
                 )).

script_status(File, Goals, Status) :-
    (   catch(load_script(File, MainGoals), Error, true)
    ->  true
    ;   true
    ),
    (   halt_status(Status0)
    ->  Status = Status0
    ;   nonvar(Error)
    ->  print_message(error, Error),
        Status = 2
    ;   (   Goals == []
        ->  (   MainGoals = [_|_]
            ->  Run = MainGoals
            ;   Run = [main]
            )
        ;   Run = Goals
        ),
        run_goals(Run, Status)
    ).

%   load_script(+File, -MainGoals): consult File; MainGoals are the goal
%   texts of its `:- initialization(G, main)` (the last one, as
%   SWI-Prolog uses it), [] if it has none.

load_script(File, MainGoals) :-
    absolute_file_name(File, Path, [access(read), file_type(prolog)]),
    load_files(user:Path, []),
    findall(Goal,
            ( system:'$init_goal'(when(main), Goal0, _Path:_Line),
              strip_user(Goal0, Goal)
            ),
            Mains),
    (   last(Mains, Main)
    ->  MainGoals = [Main]
    ;   MainGoals = []
    ).

strip_user(user:Goal, Goal) :- !.
strip_user(Goal, Goal).

run_goals([], 0).
run_goals([Goal|Goals], Status) :-
    run_goal(Goal, Status0),
    (   Status0 =:= 0
    ->  run_goals(Goals, Status)
    ;   Status = Status0
    ).

%   run_goal(+Goal, -Status): Goal a text (parsed in module user, as
%   swipl -g does) or a term (the file's main goal).

run_goal(Goal, Status) :-
    (   goal_term(Goal, Term, Text)
    ->  call_goal(Term, Text, Status)
    ;   Status = 2                              % as swipl: a -g that does not parse
    ).

call_goal(Term, Text, Status) :-
    (   catch(user:Term, Error, true)
    ->  (   halt_status(Status0)
        ->  Status = Status0
        ;   var(Error)
        ->  Status = 0
        ;   print_message(error, init_goal_failed(Error, Text)),
            Status = 2
        )
    ;   halt_status(Status0)
    ->  Status = Status0
    ;   print_message(error, init_goal_failed(failed, Text)),
        Status = 1
    ).

goal_term(Goal, Term, Text) :-
    (   text(Goal)
    ->  atom_string(Text, Goal),
        catch(term_string(Term0, Goal, [module(user)]), Error,
              ( print_message(error, init_goal_syntax(Error, Text)),
                fail
              )),
        expand_goal(Term0, Term)
    ;   Term = Goal,
        format(atom(Text), '~q', [Goal])
    ).

text(Goal) :-
    (   atom(Goal)
    ;   string(Goal)
    ),
    !.

%!  script_halt_status(-Status) is semidet.
%
%   Status is the N of the halt(N) that ended the last script; fails if
%   it ended without halt.

script_halt_status(Status) :-
    halt_status(Status).

%!  script_halt is det.
%!  script_halt(+Status) is det.
%
%   What halt/0 and halt/1 mean inside a script: record Status, flush the
%   output and unwind to run_script/4 (see the module comment).  Called
%   after the script (a clause it loaded, run later from Python), it is
%   SWI-Prolog's halt/1, which the at_halt hook then handles.  halt/0 is
%   halt(0), or halt(1) under on_error=status after an error, as
%   SWI-Prolog's halt/0.

script_halt :-
    (   catch(system:'$exit_code'(Status), _, fail)
    ->  true
    ;   Status = 0
    ),
    script_halt(Status).

script_halt(Status) :-
    must_be(integer, Status),
    (   mode(script)
    ->  retractall(halt_status(_)),
        assertz(halt_status(Status)),
        flush_all,
        throw('$aborted')
    ;   system:halt(Status)             % code a script loaded, called after it
    ).

flush_all :-
    catch(flush_output(user_output), _, true),
    catch(flush_output(user_error), _, true).

%   While a script runs, halt/0,1 in the code it loads are script_halt/0,1.

:- multifile user:goal_expansion/2.
:- dynamic user:goal_expansion/2.

user:goal_expansion(halt, eos_script:script_halt) :-
    \+ current_prolog_flag(xref, true),
    mode(script).
user:goal_expansion(halt(Status), eos_script:script_halt(Status)) :-
    \+ current_prolog_flag(xref, true),
    mode(script).

%   The unwinding of a script's halt is not an error: say nothing of it.

:- multifile user:message_hook/3.

user:message_hook(Term, _Kind, _Lines) :-
    halt_status(_),
    mode(script),
    sub_term(Aborted, Term),
    Aborted == '$aborted',
    !.

%   A halt that goal expansion did not see.  From a goal under the Python
%   API it is cancelled (halt then fails); in a script, the output is
%   flushed and SWI-Prolog ends the process with the status; at the
%   process's own end (no goal running) and in the top level, nothing.

:- at_halt(eos_script:at_halt_hook).

at_halt_hook :-
    (   mode(api),
        halt_called(Status)
    ->  print_message(warning, eos_halt_cancelled(Status)),
        cancel_halt(eos_api)
    ;   flush_all
    ).

halt_called(Status) :-
    prolog_current_frame(Frame),
    halt_frame(Frame, Status).

halt_frame(Frame, Status) :-
    prolog_frame_attribute(Frame, parent, Parent),
    (   prolog_frame_attribute(Parent, predicate_indicator, system:halt/1),
        prolog_frame_attribute(Parent, goal, Goal),
        (   Goal = _:halt(Status0)
        ;   Goal = halt(Status0)
        )
    ->  Status = Status0
    ;   halt_frame(Parent, Status)
    ).

:- multifile prolog:message//1.

prolog:message(eos_halt_cancelled(Status)) -->
    [ 'EOS: halt(~q) called inside the embedded engine was cancelled '-[Status],
      '(it would end the Python process); the call fails'
    ].
