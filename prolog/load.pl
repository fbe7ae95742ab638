/*  Load the whole EOS: the information board, the constants, the agent
    registry and the agents of the three-fingered hand, the simulation
    modules, the controller, the foreign predicates' module and the
    experiment driver.  The engine loads this file once per process;
    `eos prolog` loads it into an interactive top level.
*/

:- prolog_load_context(directory, Dir),
   asserta(user:file_search_path(eos, Dir)).   % eos(ib) etc. for files outside

%   Compiled with optimise: arithmetic becomes virtual-machine code instead of
%   calls of is/2 and the comparisons (bit for bit the same results; the
%   pinned trace hashes hold).  Debugging an agent in `eos prolog` sees is/2
%   as one step.  The project has no assertion/1 or debug/3 that this would
%   compile away.
:- set_prolog_flag(optimise, true).
:- use_module(ib).
:- use_module(params).
:- use_module(geometry).
:- use_module(agents).
:- use_module(hand).
:- use_module(sim).
:- use_module(controller).
:- use_module(acceptance).
:- use_module(trial).
:- use_module(foreign).
:- use_module(eos).
:- use_module(script).
:- use_module(extensions).

:- prolog_load_context(directory, Dir),
   directory_file_path(Dir, agents, AgentDir),
   load_agents(AgentDir).
:- use_module(jaw/jaw).
:- use_module(stansfield/stansfield).
:- use_module(stansfield/cases, []).
:- use_module(stansfield/eos_aspects).
:- use_module(stansfield/files, []).
