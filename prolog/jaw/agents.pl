:- module(jaw_agents,
          [ jaw_agents_setup/0,
            opportunistic_sub_rating/3, % +Agent, +Shape, -Opportunistic
            face_class/2                % +Shape, -Class
          ]).

/** <module> The disc agents configA-configD of the jaw gripper (Listing 30)

Physical agents only (Section 6.2.3): each owns one rotary disc's pin
configuration, kept on its private IB as `<agent>:pins` (Listing 26), and
its body (Listing 30) determines which of its pins touch the face at the
current `rotary_angle` and asserts `edge_contacts` and `face_contacts`.
They have no pre-condition ("there is no need for the pre-condition
component", Section 6.2.3), so the jaw controller calls none.

The rating is Equation (2), the shared agent_rating/2, on the IB's
`weight` (0.4/0.6, Section 6.2.4).  The default sub-ratings are Table 13's;
the opportunistic ones are Table 14's, chosen by the face's regularity and
edge parity (`object:shape`); the shape does not change during a run, so
neither do they, and jaw_agents_setup/0 writes them once.

The pins sense the face through the simulation module (jaw_sim:pin_contacts/4)
where Listing 30 reads `object:face` itself: the true face is actual state.
Listing 30 also reads `object:shape`, which its body does not use; the
rating reads it here instead.
*/

:- autoload(library(error), [existence_error/2]).
:- autoload(library(lists), [member/2]).
:- use_module(eos(ib), [bb_get/2, bb_put/2]).
:- use_module(eos(params), [param/2]).
:- use_module(eos(agents), [agent_rating/2]).
:- use_module(sim, [pin_contacts/4]).

configA:rating(Rating) :- agent_rating(configA, Rating).
configA:body :- config_body(configA).

configB:rating(Rating) :- agent_rating(configB, Rating).
configB:body :- config_body(configB).

configC:rating(Rating) :- agent_rating(configC, Rating).
configC:body :- config_body(configC).

configD:rating(Rating) :- agent_rating(configD, Rating).
configD:body :- config_body(configD).

%   Listing 30, for any of the four agents.

config_body(Agent) :-
    bb_get(Agent:pins, PinConfiguration),
    bb_get(rotary_angle, Rangle),
    %   Determine which pins of PinConfiguration made edge or face contact.
    pin_contacts(PinConfiguration, Rangle, EdgeContacts, FaceContacts),
    %   Assert the output on the IB; either list may be empty.
    bb_put(edge_contacts, EdgeContacts),
    bb_put(face_contacts, FaceContacts).

%!  jaw_agents_setup is det.
%
%   Write each agent's pins (`jaw_pins`) and sub-ratings on its private IB:
%   Table 13's default, Table 14's opportunistic for the IB's
%   `object:shape`.
%
%   @error existence_error(ib_label, object:shape) if the shape is not set.

jaw_agents_setup :-
    (   bb_get(object:shape, Shape)
    ->  true
    ;   existence_error(ib_label, object:shape)
    ),
    param(jaw_agents, Agents),
    param(jaw_pins, Pins),
    param(jaw_default_sub_rating, Defaults),
    forall(member(Agent, Agents),
           ( memberchk(Agent-AgentPins, Pins),
             memberchk(Agent-Default, Defaults),
             opportunistic_sub_rating(Agent, Shape, Opportunistic),
             bb_put(Agent:pins, AgentPins),
             bb_put(Agent:default, Default),
             bb_put(Agent:opportunistic, Opportunistic)
           )).

%!  opportunistic_sub_rating(+Agent, +Shape, -Opportunistic) is det.
%
%   Table 14: Agent's opportunistic sub-rating for a face of Shape
%   `[Regularity, Parity]`.

opportunistic_sub_rating(Agent, Shape, Opportunistic) :-
    face_class(Shape, Class),
    Shape = [_, Parity],
    param(jaw_opportunistic_sub_rating, Table),
    memberchk(Agent-Rows, Table),
    memberchk([Class, Parity, Opportunistic], Rows).

%!  face_class(+Shape, -Class) is det.
%
%   Table 14's face shape: `semi_regular` for the "(semi-)regular" rows
%   (regularity 1 or 2, Section 6.2.1), `irregular` for regularity 0.

face_class([Regularity, _], Class) :-
    (   Regularity >= 1
    ->  Class = semi_regular
    ;   Class = irregular
    ).
