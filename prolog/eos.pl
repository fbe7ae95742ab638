:- module(eos,
          [ pycall/2,                   % :Goal, -Status
            eos_reset/0
          ]).

/** <module> The experiment driver's side of the bridge

Python calls every goal through pycall/2, so that a goal's failure and its
exceptions come back as a value Python can read, with the exception's
message as SWI-Prolog prints it.  eos_reset/0 empties the IB and the trace
before a run, so that two runs in one process start from the same state.
*/

:- use_module(ib).
:- use_module(controller).

:- meta_predicate pycall(0, -).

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
%   Empty the IB and forget the trace.

eos_reset :-
    ib_reset,
    trace_reset.
