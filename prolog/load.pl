/** <module> The whole EOS

Load the whole EOS: the information board, the constants, the agent
registry and the agents of the three-fingered hand, the simulation
modules, the controller, the foreign predicates' module and the
experiment driver, the jaw's EOS and Stansfield's rules.  The engine loads
this file once per process (and then the script runner, script.pl);
`eos prolog` loads both into an interactive top level.

Loading this file changes nothing else: the `eos` file search path below
is a clause of this file (gone when the file is unloaded, one clause
however often it is reloaded), and the flag `optimise` is scoped to the
files loaded from here, as SWI-Prolog scopes it to the file that sets it.
*/

%   eos(ib), eos(agents/tip) etc.: the files under this folder, for the
%   files in its sub-folders, the tests and the user's own agents.  To load
%   one of those files without this one, give the path on the command
%   line: `swipl -p eos=prolog prolog/jaw/jaw.pl`.

:- multifile user:file_search_path/2.
:- dynamic user:file_search_path/2.

:- prolog_load_context(directory, Dir),
   compile_aux_clauses([user:file_search_path(eos, Dir)]).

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
:- use_module(extensions).

:- prolog_load_context(directory, Dir),
   directory_file_path(Dir, agents, AgentDir),
   load_agents(AgentDir).
:- use_module(jaw/jaw).
:- use_module(stansfield/stansfield).
:- use_module(stansfield/cases, []).
:- use_module(stansfield/eos_aspects).
:- use_module(stansfield/files, []).
