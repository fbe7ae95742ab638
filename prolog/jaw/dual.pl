:- module(jaw_dual,
          [ dual_episode/2,             % +Setup, -Outcome
            dual_result_json/1,         % -Json
            dual_trace_json/2           % +Side, -Json
          ]).

/** <module> The dual EOS of Section 6.5.1 (Figure 66)

Without the y-axis symmetry of Section 6.2 the right disc does not see the
face the left disc sees (it sees the other end face from behind, the mirror
image), so the single EOS's shortcut, -phi for the right disc, no longer
holds: "each disc, the left and right one, has to undergo its own
evaluation of which rotary disc configuration is best for the face in front
of it", and the two resulting sets of contacts must be judged together.
Figure 66 does this with one EOS per disc under a high-level controller
and a high-level IB.

Here the high-level controller runs the left disc's EOS and then the right
disc's, each the single EOS of module jaw on a fresh EOS IB, and keeps each
one's result on the high-level IB (`dual:left`, `dual:right` and their
traces `dual:left_trace`, `dual:right_trace`).  It then verifies the
combined grasp (`dual:verified`): each disc meets the goal of Section 6.2
(2 edge and 1 face contacts) and together their edge contacts touch at
least two different edges of the face, the sides of the prism, so that the
grasp constrains it (Figure 59's caveat applied to both discs; edge N of
either view is the same side).  A failed verification ends the program
without a grasp.

For comparison it also records what the single EOS would have done
(`dual:shortcut`): give the right disc the left disc's agent and angle
(-phi in the common frame is phi in the right disc's own frame, Figure 53)
and read what its pins touch then.
*/

:- use_module(library(http/json), [json_write_dict/3]).
:- use_module(library(lists), [member/2]).
:- autoload(library(error), [must_be/2]).
:- use_module(eos(ib), [bb_get/2, bb_put/2]).
:- use_module(eos(params), [param/2]).
:- use_module(sim, [pin_contacts/4]).
:- use_module(controller, [jaw_run/2, jaw_trace_entries/1]).

%!  dual_episode(+Setup, -Outcome) is det.
%
%   Run the dual EOS on the face of Setup (as for jaw:jaw_setup/1; `side`
%   is set here; `max_cycles` bounds each disc's EOS, default
%   `jaw_max_cycles`).  Outcome is `grasp` if the combined grasp is
%   verified, else `no_grasp`.

dual_episode(Setup, Outcome) :-
    must_be(list, Setup),
    jaw:jaw_reset,
    param(jaw_max_cycles, DefaultMax),
    (   memberchk(max_cycles-MaxCycles, Setup)
    ->  true
    ;   MaxCycles = DefaultMax
    ),
    disc_eos(left, Setup, MaxCycles),
    disc_eos(right, Setup, MaxCycles),
    shortcut(Setup),
    verify_grasp(Outcome),
    bb_put(dual:outcome, Outcome).

%   One disc's EOS, its result kept on the high-level IB.

disc_eos(Side, Setup, MaxCycles) :-
    jaw:jaw_clear_eos,
    jaw:jaw_setup([side-Side|Setup]),
    jaw_run(MaxCycles, _Outcome),
    jaw:jaw_summary(Summary),
    jaw_trace_entries(Trace),
    bb_put(dual:Side, Summary),
    trace_label(Side, TraceLabel),
    bb_put(dual:TraceLabel, Trace).

trace_label(left, left_trace).
trace_label(right, right_trace).

%   The single EOS's shortcut: the right disc with the left disc's answer.

shortcut(Setup) :-
    bb_get(dual:left, Left),
    memberchk([success, LeftSuccess], Left),
    (   LeftSuccess == true
    ->  memberchk([disc, Agent], Left),
        memberchk([rotary_angle, Angle], Left),
        jaw:jaw_clear_eos,
        jaw:jaw_setup([side-right|Setup]),
        bb_get(Agent:pins, Pins),
        pin_contacts(Pins, Angle, Edge, Face),
        goal_met(Edge, Face, Met),
        Shortcut = [ [disc, Agent], [rotary_angle, Angle],
                     [edge_contacts, Edge], [face_contacts, Face],
                     [goal_met, Met] ]
    ;   Shortcut = []
    ),
    jaw:jaw_clear_eos,
    bb_put(dual:shortcut, Shortcut).

goal_met(Edge, Face, Met) :-
    length(Edge, NumEs),
    length(Face, NumFs),
    param(jaw_goal, [MinEs, MinFs]),
    (   NumEs >= MinEs,
        NumFs >= MinFs
    ->  Met = true
    ;   Met = false
    ).

%   The high-level controller's verification (Figure 66: "verify grasp").

verify_grasp(Outcome) :-
    bb_get(dual:left, Left),
    bb_get(dual:right, Right),
    memberchk([success, LeftSuccess], Left),
    memberchk([success, RightSuccess], Right),
    combined_edges(Left, Right, Edges),
    length(Edges, NumEdges),
    bb_put(dual:combined_edges, Edges),
    (   LeftSuccess == true,
        RightSuccess == true,
        NumEdges >= 2
    ->  Verified = true,
        Outcome = grasp
    ;   Verified = false,
        Outcome = no_grasp
    ),
    bb_put(dual:verified, Verified).

combined_edges(Left, Right, Edges) :-
    findall(E,
            ( member(Summary, [Left, Right]),
              memberchk([edge_contacts, Contacts], Summary),
              member([_, _, ContactEdges], Contacts),
              member(E, ContactEdges)
            ),
            Es),
    sort(Es, Edges).

%!  dual_result_json(-Json) is det.
%
%   The result of the last dual run as a JSON string: `outcome`,
%   `verified`, `combined_edges` (the edge numbers both discs touch),
%   `left` and `right` (each disc's result, as jaw:summary_dict/2), and
%   `shortcut` (the single EOS's answer for the right disc, or null).

dual_result_json(Json) :-
    bb_get(dual:outcome, Outcome),
    bb_get(dual:verified, Verified),
    bb_get(dual:combined_edges, Edges),
    bb_get(dual:left, Left),
    bb_get(dual:right, Right),
    jaw:summary_dict(Left, LeftDict),
    jaw:summary_dict(Right, RightDict),
    bb_get(dual:shortcut, Shortcut),
    shortcut_dict(Shortcut, ShortcutDict),
    Dict = _{ outcome: Outcome, verified: Verified, combined_edges: Edges,
              left: LeftDict, right: RightDict, shortcut: ShortcutDict },
    with_output_to(string(Json), json_write_dict(current_output, Dict, [width(0)])).

shortcut_dict([], null) :- !.
shortcut_dict(Shortcut, Dict) :-
    memberchk([disc, Agent], Shortcut),
    memberchk([rotary_angle, Angle], Shortcut),
    memberchk([edge_contacts, Edge], Shortcut),
    memberchk([face_contacts, Face], Shortcut),
    memberchk([goal_met, Met], Shortcut),
    jaw:disc_letter(Agent, Disc),
    length(Edge, NumEs),
    length(Face, NumFs),
    findall(E, ( member([_, _, Es], Edge), member(E, Es) ), Es0),
    sort(Es0, Distinct),
    length(Distinct, NumDistinct),
    findall(_{pin: Pin, point: Point, edges: PinEdges},
            member([Pin, Point, PinEdges], Edge), EdgeDicts),
    findall(_{pin: Pin, point: Point}, member([Pin, Point], Face), FaceDicts),
    Dict = _{ disc: Disc, rotary_angle: Angle, edge_contacts: NumEs,
              face_contacts: NumFs, distinct_edges: NumDistinct,
              goal_met: Met,
              contacts: _{edge: EdgeDicts, face: FaceDicts} }.

%!  dual_trace_json(+Side, -Json) is det.
%
%   The trace of Side's EOS in the last dual run, as jaw:jaw_trace_json/1.

dual_trace_json(Side, Json) :-
    trace_label(Side, Label),
    bb_get(dual:Label, Entries),
    jaw:trace_dicts(Entries, Dicts),
    with_output_to(string(Json), json_write_dict(current_output, Dicts, [width(0)])).
