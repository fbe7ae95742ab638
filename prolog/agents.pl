:- module(agents,
          [ agent_rating/2,             % +Agent, -Rating
            agent_pre/1,                % +Agent
            agent_body/1,               % +Agent
            agent_rate/2,               % +Agent, -[Agent, Rate]
            load_agents/1               % +Directory
          ]).

/** <module> The agent registry and the shared rating (Equations 2 and 24)

An agent (thesis Section 2.3.2, Listing 1) is a name in the IB's `agents` list
and three clauses in the module of that name:

    <agent>:pre :- <get data from IB>, if(<triggering condition>, true, fail).
    <agent>:rating(Rating) :- <calculate Rating>.
    <agent>:body :- <set of event-action commands>.

Every EOS agent calculates its rating the same way, by Equation (2): the
default sub-rating times the default weight plus the opportunistic sub-rating
times the opportunistic weight.  The sub-ratings live on the IB as
`Agent:default` and `Agent:opportunistic`; the weights as `weight`,
`[DefaultWeight, OpportunisticWeight]` (Section 2.4).  Section 7.2's third,
learned sub-rating (Equation 24) adds `Agent:learned` and a third weight,
`[Wd, Wo, Wl]` (learned.pl).  agent_rating/2 is that one shared clause, so an
agent's own rating clause is

    rating(Rating) :- agent_rating(<agent>, Rating).

The agents of the three-fingered hand live one file per agent (or agent
group) under `prolog/agents/`; load_agents/1 loads them all, so a new agent
slots in as a new file without a change here.
*/

:- autoload(library(apply), [maplist/2]).
:- autoload(library(error), [existence_error/2, must_be/2, type_error/2]).
:- autoload(library(filesex), [directory_file_path/3]).
:- use_module(ib, [bb_get/2]).
:- use_module(learned, [learned_sub_rating/2]).

%!  agent_rating(+Agent, -Rating) is det.
%
%   Rating is Agent's rating by Equation (24), the sum of each weight times
%   its sub-rating (Section 7.2):
%
%       eval(DefaultSubRating * DefaultWeight +
%            OpportunisticSubRating * OpportunisticWeight +
%            LearnedSubRating * LearnedWeight, Rating).
%
%   `weight` is `[Wd, Wo, Wl]`, or `[Wd, Wo]` meaning Wl = 0.  With Wl = 0
%   the learned term is not computed and Rating is Equation (2) exactly, the
%   same expression in the same order; otherwise the learned sub-rating is
%   the table's value for Agent in the current context (learned.pl), which
%   is also left on the IB as `Agent:learned`.
%
%   @error existence_error(ib_label, Label) if `weight`, `Agent:default`
%          or `Agent:opportunistic` has no value: an agent without
%          sub-ratings is a set-up error, not a rating of zero.
%   @error type_error(weights, Weights) if `weight` is not a list of two
%          or three weights.

agent_rating(Agent, Rating) :-
    (   atom(Agent)
    ->  true
    ;   must_be(atom, Agent)
    ),
    (   bb_get(weight, Weights),
        bb_get(Agent:default, DefaultSubRating),
        bb_get(Agent:opportunistic, OpportunisticSubRating)
    ->  (   Weights = [DefaultWeight, OpportunisticWeight]
        ->  Rating is DefaultSubRating * DefaultWeight
                    + OpportunisticSubRating * OpportunisticWeight
        ;   rating(Weights, Agent, DefaultSubRating, OpportunisticSubRating,
                   Rating)
        )
    ;   ib_value(weight, _),                    % a missing value is an error
        ib_value(Agent:default, _),
        ib_value(Agent:opportunistic, _),
        fail
    ).

%   rating(+Weights, +Agent, +Default, +Opportunistic, -Rating): Equation
%   (24) for three weights.

rating([DefaultWeight, OpportunisticWeight, LearnedWeight], Agent,
       DefaultSubRating, OpportunisticSubRating, Rating) :-
    !,
    (   LearnedWeight =:= 0
    ->  Rating is DefaultSubRating * DefaultWeight
                + OpportunisticSubRating * OpportunisticWeight
    ;   learned_sub_rating(Agent, LearnedSubRating),
        Rating is DefaultSubRating * DefaultWeight
                + OpportunisticSubRating * OpportunisticWeight
                + LearnedSubRating * LearnedWeight
    ).
rating(Weights, _, _, _, _) :-
    type_error(weights, Weights).

ib_value(Label, Value) :-
    (   bb_get(Label, Value0)
    ->  Value = Value0
    ;   existence_error(ib_label, Label)
    ).

%!  agent_pre(+Agent) is semidet.
%
%   Agent's pre-condition holds (Section 2.3.3).

agent_pre(Agent) :-
    Agent:pre.

%!  agent_body(+Agent) is det.
%
%   Run Agent's body once.  A body that fails is a bug in that agent.
%
%   @error eos_error(body_failed(Agent)) if the body fails.

agent_body(Agent) :-
    (   Agent:body
    ->  true
    ;   throw(error(eos_error(body_failed(Agent)), _))
    ).

%!  agent_rate(+Agent, -Pair) is det.
%
%   Pair is `[Agent, Rate]`, Rate from Agent's own rating/1 (the rating
%   list's item, Section 2.3.3).  A rating that fails is a bug in that
%   agent, not a reason to leave it out of the cycle; the multifile hook
%   checked_rating/2 may check Rate (extensions.pl checks the agents that
%   come from outside the package).
%
%   @error eos_error(rating_failed(Agent)) if rating/1 fails.

agent_rate(Agent, [Agent, Rate]) :-
    (   Agent:rating(Rate)
    ->  true
    ;   throw(error(eos_error(rating_failed(Agent)), _))
    ),
    (   checked_rating(Agent, Rate)
    ->  true
    ;   true
    ).

:- multifile checked_rating/2.
:- dynamic checked_rating/2.

%!  load_agents(+Directory) is det.
%
%   Load every `.pl` file in Directory, in alphabetical order; each is the
%   module of one agent or agent group.

load_agents(Directory) :-
    must_be(atom, Directory),
    directory_file_path(Directory, '*.pl', Pattern),
    expand_file_name(Pattern, Files0),
    msort(Files0, Files),
    maplist(use_module, Files).

:- multifile prolog:error_message//1.

prolog:error_message(eos_error(body_failed(Agent))) -->
    [ 'EOS: the body of agent ~q failed'-[Agent] ].
prolog:error_message(eos_error(rating_failed(Agent))) -->
    [ 'EOS: the rating/1 of agent ~q failed (an agent rates itself every cycle it passes its pre-condition)'-[Agent] ].
