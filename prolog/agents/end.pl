:- module(end_agent, []).

/** <module> The end agent

A task agent that ends the program gracefully when an agent or the
controller deems it necessary (Section 2.3.2): they set its opportunistic
sub-rating to 1.00.  Its body stops the run; the outcome is the IB's `goal`
if the goal was reached, else `ended`.
*/

:- use_module(eos(ib), [bb_put/2]).
:- use_module(eos(agents), [agent_rating/2]).

end:pre.

end:rating(Rating) :-
    agent_rating(end, Rating).

end:body :-
    bb_put(stop, true).
