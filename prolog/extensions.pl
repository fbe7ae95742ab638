:- module(extensions,
          [ load_agent_dir/2,           % +Directory, -Agents
            setup_agents/1,             % +Setup
            check_agent/1,              % +Agent
            extension_agent/1           % ?Agent
          ]).

/** <module> Agents from outside the package

A new agent comes in as a file of its own, outside `prolog/` (design.md
section 11): the three clauses of Listing 1 in the module of its name,
`Agent:pre`, `Agent:rating(Rating)` and `Agent:body`, and one declaration
of the sub-ratings Equation (2) needs, as Table 7 gives them for the
thesis's agents:

    agents:extra_agent(Agent, DefaultSubRating, InitialOpportunistic).

The file reaches the package's modules by the file search path `eos`,
e.g. `:- use_module(eos(ib)).`.  load_agent_dir/2 loads every `.pl` file of
a directory (`eos run --agents-dir DIR`, `run_episode(agents_dir=DIR)`)
and names the agents they declare; an episode takes them by its setup key
`extra_agents` (eos:episode/2), which puts them after the thesis's agents
on the IB's `agents` list (so they lose a tie, Listing 13) and their
sub-ratings on the IB.  They are on the list for that run only.

An agent that breaks the protocol is an error that names it, never a
silent skip:

  - no pre/0, rating/1 or body/0 (checked for every agent on the list
    when a run starts): `eos_error(agent_protocol(Agent, missing(PI)))`;
  - a rating/1 that fails (any agent, every cycle):
    `eos_error(rating_failed(Agent))` (agents:agent_rate/2);
  - a rating that is not a number in [0, 1] (the agents of this module,
    every cycle): `eos_error(rating_range(Agent, Rating))`.  The thesis's
    own agents are not held to the range: Listing 8 gives a finger
    `1 - |angle - 60| / 60`, below 0 for an angle above 120 degrees, and the
    rebuild keeps the listing;
  - a body that fails: `eos_error(body_failed(Agent))` (agents:agent_body/1).
*/

:- autoload(library(apply), [foldl/4, maplist/2, maplist/3]).
:- autoload(library(error), [existence_error/2, must_be/2]).
:- autoload(library(filesex), [directory_file_path/3]).
:- autoload(library(lists), [append/3, list_to_set/2, member/2]).
:- use_module(ib, [bb_get/2, bb_put/2]).
:- use_module(agents, []).
:- use_module(params, []).

:- multifile agents:extra_agent/3.
:- dynamic agents:extra_agent/3.

:- dynamic active/1.                    % the extension agents of this run

%!  extension_agent(?Agent) is nondet.
%
%   Agent came from outside the package and is on this run's list.

extension_agent(Agent) :-
    active(Agent).

%!  load_agent_dir(+Directory, -Agents) is det.
%
%   Load every `.pl` file of Directory, in alphabetical order (again if it
%   changed since it was loaded), and Agents are the agents their
%   agents:extra_agent/3 clauses declare, in the order declared.
%
%   @error existence_error(directory, Directory) if it is not one.
%   @error eos_error(agent_dir_empty(Directory)) if it has no `.pl` file.
%   @error eos_error(agent_file(File)) if File printed errors while it
%          loaded (they are above it).
%   @error eos_error(no_agent_declared(Directory)) if no file declares an
%          agent.
%   @error eos_error(agent_protocol(Agent, missing(PI))) if a declared
%          agent lacks a clause of Listing 1 (check_agent/1).

load_agent_dir(Directory, Agents) :-
    must_be(atom, Directory),
    (   exists_directory(Directory)
    ->  true
    ;   existence_error(directory, Directory)
    ),
    directory_file_path(Directory, '*.pl', Pattern),
    expand_file_name(Pattern, Files0),
    msort(Files0, Files1),
    maplist(absolute_file, Files1, Files),
    (   Files == []
    ->  throw(error(eos_error(agent_dir_empty(Directory)), _))
    ;   true
    ),
    maplist(load_agent_file, Files),
    findall(Agent,
            ( clause(agents:extra_agent(Agent, _, _), true, Ref),
              clause_property(Ref, file(File)),
              memberchk(File, Files)
            ),
            Agents0),
    list_to_set(Agents0, Agents),
    (   Agents == []
    ->  throw(error(eos_error(no_agent_declared(Directory)), _))
    ;   true
    ),
    maplist(check_agent, Agents).

absolute_file(File, Absolute) :-
    absolute_file_name(File, Absolute).

load_agent_file(File) :-
    statistics(errors, Errors0),
    load_files(user:File, [if(changed)]),
    statistics(errors, Errors),
    (   Errors =:= Errors0
    ->  true
    ;   throw(error(eos_error(agent_file(File)), _))
    ).

%!  setup_agents(+Setup) is det.
%
%   The `agents` list of an episode (eos:episode/2 calls it after writing
%   the thesis's agents and their sub-ratings): append the agents of the
%   setup key `extra_agents` (default `[]`), write their sub-ratings from
%   their agents:extra_agent/3 declarations, and check every agent on the
%   list with check_agent/1.
%
%   @error eos_error(agent_undeclared(Agent)) for an extra agent without
%          a declaration.
%   @error eos_error(agent_twice(Agent)) for one already on the list.

setup_agents(Setup) :-
    retractall(active(_)),
    (   memberchk(extra_agents-Extra, Setup)
    ->  must_be(list(atom), Extra)
    ;   Extra = []
    ),
    bb_get(agents, Agents0),
    foldl(add_agent, Extra, Agents0, Agents),
    bb_put(agents, Agents),
    maplist(check_agent, Agents).

add_agent(Agent, Agents0, Agents) :-
    (   memberchk(Agent, Agents0)
    ->  throw(error(eos_error(agent_twice(Agent)), _))
    ;   agents:extra_agent(Agent, Default, Opportunistic)
    ->  check_sub_rating(Agent, default, Default),
        check_sub_rating(Agent, opportunistic, Opportunistic),
        bb_put(Agent:default, Default),
        bb_put(Agent:opportunistic, Opportunistic),
        assertz(active(Agent)),
        append(Agents0, [Agent], Agents)
    ;   throw(error(eos_error(agent_undeclared(Agent)), _))
    ).

check_sub_rating(Agent, Which, Value) :-
    (   number(Value),
        Value >= 0,
        Value =< 1
    ->  true
    ;   throw(error(eos_error(sub_rating_range(Agent, Which, Value)), _))
    ).

%!  check_agent(+Agent) is det.
%
%   Agent has the three clauses of Listing 1: pre/0, rating/1, body/0 in
%   the module of its name.
%
%   @error eos_error(agent_protocol(Agent, missing(PI))) for the first
%          one missing.

check_agent(Agent) :-
    must_be(atom, Agent),
    forall(member(PI, [pre/0, rating/1, body/0]),
           (   current_predicate(Agent:PI)
           ->  true
           ;   throw(error(eos_error(agent_protocol(Agent, missing(PI))), _))
           )).

%   The range check of agents:agent_rate/2.

:- multifile agents:checked_rating/2.

agents:checked_rating(Agent, Rating) :-
    active(Agent),
    !,
    (   number(Rating),
        Rating >= -1.0e-9,
        Rating =< 1 + 1.0e-9
    ->  true
    ;   throw(error(eos_error(rating_range(Agent, Rating)), _))
    ).

:- multifile prolog:error_message//1.

prolog:error_message(eos_error(agent_protocol(Agent, missing(PI)))) -->
    [ 'EOS: agent ~q breaks the agent protocol (Listing 1): it has no ~q '-[Agent, Agent:PI],
      '(an agent is pre/0, rating/1 and body/0 in the module of its name)'
    ].
prolog:error_message(eos_error(rating_range(Agent, Rating))) -->
    [ 'EOS: agent ~q rated itself ~q, not a number in [0, 1]'-[Agent, Rating] ].
prolog:error_message(eos_error(sub_rating_range(Agent, Which, Value))) -->
    [ 'EOS: agent ~q declares the ~w sub-rating ~q, not a number in [0, 1]'-[Agent, Which, Value] ].
prolog:error_message(eos_error(agent_undeclared(Agent))) -->
    [ 'EOS: agent ~q has no declaration agents:extra_agent(~q, Default, Opportunistic)'-[Agent, Agent] ].
prolog:error_message(eos_error(agent_twice(Agent))) -->
    [ 'EOS: agent ~q is already on the agents list'-[Agent] ].
prolog:error_message(eos_error(agent_dir_empty(Dir))) -->
    [ 'EOS: the agents directory ~w has no .pl file'-[Dir] ].
prolog:error_message(eos_error(no_agent_declared(Dir))) -->
    [ 'EOS: no file of ~w declares an agent (agents:extra_agent/3)'-[Dir] ].
prolog:error_message(eos_error(agent_file(File))) -->
    [ 'EOS: the agent file ~w did not load cleanly (see the errors above)'-[File] ].
