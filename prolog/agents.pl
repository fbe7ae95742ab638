:- module(agents,
          [ agent_rating/2,             % +Agent, -Rating
            agent_pre/1,                % +Agent
            agent_body/1,               % +Agent
            load_agents/1               % +Directory
          ]).

/** <module> The agent registry and the shared rating (Equation 2)

An agent (thesis Section 2.3.2, Listing 1) is a name in the IB's `agents` list
and three clauses in the module of that name:

    <agent>:pre :- <get data from IB>, if(<triggering condition>, true, fail).
    <agent>:rating(Rating) :- <calculate Rating>.
    <agent>:body :- <set of event-action commands>.

Every EOS agent calculates its rating the same way, by Equation (2): the
default sub-rating times the default weight plus the opportunistic sub-rating
times the opportunistic weight.  The sub-ratings live on the IB as
`Agent:default` and `Agent:opportunistic`; the weights as `weight`,
`[DefaultWeight, OpportunisticWeight]` (Section 2.4).  agent_rating/2 is that
one shared clause, so an agent's own rating clause is

    rating(Rating) :- agent_rating(<agent>, Rating).

The agents of the three-fingered hand live one file per agent (or agent
group) under `prolog/agents/`; load_agents/1 loads them all, so a new agent
slots in as a new file without a change here.
*/

:- use_module(ib).

%!  agent_rating(+Agent, -Rating) is det.
%
%   Rating is Agent's rating by Equation (2):
%
%       eval(DefaultSubRating * DefaultWeight +
%            OpportunisticSubRating * OpportunisticWeight, Rating).
%
%   @error existence_error(ib_label, Label) if `weight`, `Agent:default`
%          or `Agent:opportunistic` has no value: an agent without
%          sub-ratings is a set-up error, not a rating of zero.

agent_rating(Agent, Rating) :-
    (   atom(Agent)
    ->  true
    ;   must_be(atom, Agent)
    ),
    (   bb_get(weight, [DefaultWeight, OpportunisticWeight]),
        bb_get(Agent:default, DefaultSubRating),
        bb_get(Agent:opportunistic, OpportunisticSubRating)
    ->  Rating is DefaultSubRating * DefaultWeight
                + OpportunisticSubRating * OpportunisticWeight
    ;   ib_value(weight, [_, _]),               % a missing value is an error
        ib_value(Agent:default, _),
        ib_value(Agent:opportunistic, _),
        fail
    ).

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
