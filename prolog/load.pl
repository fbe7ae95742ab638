/*  Load the whole EOS: the information board, the constants, the agent
    registry and agents, the controller, the foreign predicates' module
    and the experiment driver.  The engine loads this file once per
    process; `eos prolog` loads it into an interactive top level.
*/

:- use_module(ib).
:- use_module(params).
:- use_module(agents).
:- use_module(controller).
:- use_module(foreign).
:- use_module(eos).
