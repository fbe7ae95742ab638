:- module(stansfield,
          [ grasp_set/2,                % +AspectPolyhedron, -Grasps
            grasp_set/3,                % +AspectPolyhedron, +Options, -Grasps
            grasp_set_with/4,           % +Rules, +AspectPolyhedron, +Options, -Grasps
            stansfield_rule/2,          % ?Name, ?Status
            aspect_polyhedron/1,        % +AspectPolyhedron
            grasp_dict/2                % +Grasp, -Dict
          ]).

/** <module> Stansfield's knowledge-based preshape rules (seed 001)

S. Stansfield, *Robotic Grasping of Unknown Objects: A Knowledge-Based
Approach* (seed `001_1819f15ad9b3a3d0.txt`; line numbers below are that
file's).  A rule-based system (150, "implemented in Prolog") takes the
perceived object, an *aspect polyhedron* (105) of one to five views, and
gives every valid grasp (50): a preshape (wrap, grip or pinch, 52-75), a
component, an approach, a target and two opposition planes (79-85).

The aspect polyhedron is the term

    aspect_polyhedron(Object, Components, Views, Relations)

following the frames of Figure 9 (156-186):

  * Object = `object(EnclosingVolume, Dimension, ComponentNames)`, the object
    frame ("enclosing volume: [81,122,98]", "dimension: 3",
    "components: [body part]");
  * Components = list of `component(Name, Label, EnclosingVolume)`, the
    component frames ("component: body (255)", "enclosing volume: ..."); the
    one component named `body` is the body, every other one a part (136);
  * Views = list of `view(View, Features)`, the aspects: View is one of
    `top`, `front`, `back`, `left`, `right` (109; `bottom` only with the
    setting `support(none)`), Features the frames of that view:
    `contour(Component, Type, Shape)` (a contour frame: "type is rim",
    "shape is undetermined"), `surface(Component, Shape)` (a surface frame,
    Shape `curved` or `planar`) and `part(Component, Shape)` (a part frame,
    Shape `one_extended` or `two_extended`).  A view that is absent was not
    sensed: the system "does not place fingers on unsensed parts" (188, 457);
  * Relations = list of `above(A, B)`, `below(A, B)`, `left_of(A, B)`,
    `right_of(A, B)` (144), never printed in the dumps, given in the text.

Enclosing volumes are `[FrontBack, LeftRight, UpDown]` (Figure 9: the body's
80 across left/right plus the part's 43 make the object's 122).

A grasp is `grasp(Preshape, Component, Approach, Target, Opp1-Opp2)`, e.g.
`grasp(grip, body, right, center_of(contour), from(contour, front)-from(contour, back))`
for Figure 11.  Opposition pairs are written front-back, left-right,
top-bottom.

The rules are one clause each, named as the paper names them.  The four
printed rules (Figures 10-13) are word for word; the others are the
generalisation of `stansfield-notes.md` that reproduces the six printed grasp
sets (docs/fidelity.md, "Stansfield's rules", says which case supports which).
The span of the hand and the size "large enough" for a part wrap are
`stansfield_span` and `stansfield_large_enough` of params.pl (the cases bound
them: 139 =< S < 232, 43 < T =< 77); `stansfield_support` (`table`, or `none`
to admit top/bottom oppositions) is the named setting of the table support.
*/

:- use_module(library(apply), [maplist/2]).
:- use_module(library(lists), [member/2, min_list/2, nth1/3]).
:- use_module(library(option), [option/3]).
:- autoload(library(error), [domain_error/2, must_be/2, type_error/2]).
:- use_module(eos(params), [param/2]).

%!  stansfield_rule(?Name, ?Status) is nondet.
%
%   Name is a rule of grasp_set/2, in the order they are tried; Status is
%   `printed` (Figures 10-13) or `inferred`.

stansfield_rule(pinch_top_body,           printed).    % Fig 10, 200-207
stansfield_rule(grip_right_body,          printed).    % Fig 11, 212-221
stansfield_rule(wrap_left_body,           printed).    % Fig 12, 232-243
stansfield_rule(wrap_front_part_2e_left,  printed).    % Fig 13, 248-256
stansfield_rule(grip_top_body_lr,         inferred).
stansfield_rule(grip_top_body_fb,         inferred).
stansfield_rule(grip_front_body,          inferred).
stansfield_rule(grip_back_body,           inferred).
stansfield_rule(grip_left_body,           inferred).
stansfield_rule(wrap_top_body_lr,         inferred).
stansfield_rule(wrap_top_body_fb,         inferred).
stansfield_rule(wrap_front_body,          inferred).
stansfield_rule(wrap_back_body,           inferred).
stansfield_rule(wrap_right_body,          inferred).
stansfield_rule(wrap_front_part_2e_right, inferred).
stansfield_rule(wrap_back_part_2e_left,   inferred).
stansfield_rule(wrap_back_part_2e_right,  inferred).
stansfield_rule(wrap_top_part_1e,         inferred).
stansfield_rule(pinch_top_body_2d,        inferred).
stansfield_rule(pinch_front_body_2d,      inferred).
stansfield_rule(pinch_back_body_2d,       inferred).
stansfield_rule(pinch_left_body_2d,       inferred).
stansfield_rule(pinch_right_body_2d,      inferred).
stansfield_rule(grip_side_body_tb,        inferred).
stansfield_rule(wrap_side_body_tb,        inferred).

%!  grasp_set(+AspectPolyhedron, -Grasps) is det.
%
%   Grasps is the ordered set of every grasp(Preshape, Component, Approach,
%   Target, Opp1-Opp2) that some rule gives for AspectPolyhedron, with the
%   span, size and support of params.pl.
%
%   @error type_error(aspect_polyhedron, Term) if the term is malformed
%          (aspect_polyhedron/1 says how).

grasp_set(AspectPolyhedron, Grasps) :-
    grasp_set(AspectPolyhedron, [], Grasps).

%!  grasp_set(+AspectPolyhedron, +Options, -Grasps) is det.
%
%   As grasp_set/2; Options override params.pl: `span(S)`,
%   `large_enough(T)`, `support(table|none)`, `extent(component|object)`.

grasp_set(AspectPolyhedron, Options, Grasps) :-
    findall(Rule, stansfield_rule(Rule, _), Rules),
    grasp_set_with(Rules, AspectPolyhedron, Options, Grasps).

%!  grasp_set_with(+Rules, +AspectPolyhedron, +Options, -Grasps) is det.
%
%   As grasp_set/3 with only the rules Rules, each a closure called as
%   call(Rule, AspectPolyhedron, Grasp) (the mutation test drops or alters
%   them).

grasp_set_with(Rules, AspectPolyhedron, Options, Grasps) :-
    must_be(list, Rules),
    must_be(list, Options),
    aspect_polyhedron(AspectPolyhedron),
    settings(Options, Settings),
    b_setval(stansfield_settings, Settings),
    findall(Grasp,
            ( member(Rule, Rules),
              call(Rule, AspectPolyhedron, Grasp)
            ),
            Grasps0),
    b_setval(stansfield_settings, []),
    sort(Grasps0, Grasps).

settings(Options, settings(Span, Large, Support, Extent)) :-
    param(stansfield_span, Span0),
    param(stansfield_large_enough, Large0),
    param(stansfield_support, Support0),
    param(stansfield_extent, Extent0),
    option(span(Span), Options, Span0),
    option(large_enough(Large), Options, Large0),
    option(support(Support), Options, Support0),
    option(extent(Extent), Options, Extent0),
    positive(span, Span),
    positive(large_enough, Large),
    must_be(oneof([table, none]), Support),
    must_be(oneof([component, object]), Extent).

positive(Name, Value) :-
    must_be(number, Value),
    (   Value > 0
    ->  true
    ;   domain_error(positive_number, Name=Value)
    ).

setting(Name, Value) :-
    (   nb_current(stansfield_settings, Settings),
        Settings = settings(_, _, _, _)
    ->  true
    ;   settings([], Settings)
    ),
    Settings = settings(Span, Large, Support, Extent),
    setting_(Name, Span, Large, Support, Extent, Value).

setting_(span, Span, _, _, _, Span).
setting_(large_enough, _, Large, _, _, Large).
setting_(support, _, _, Support, _, Support).
setting_(extent, _, _, _, Extent, Extent).

%!  aspect_polyhedron(+Term) is det.
%
%   Check that Term is an aspect polyhedron (see the module's doc): one
%   body, every feature's component a component, views among the six names,
%   enclosing volumes three non-negative numbers, dimension 2 or 3.
%
%   @error type_error(aspect_polyhedron, Term) naming the first bad part
%          as `type_error(Expected, Culprit)` inside a context.

aspect_polyhedron(Term) :-
    (   Term = aspect_polyhedron(Object, Components, Views, Relations)
    ->  true
    ;   type_error(aspect_polyhedron, Term)
    ),
    (   Object = object(Volume, Dimension, Names)
    ->  true
    ;   type_error(object_frame, Object)
    ),
    check_volume(Volume),
    must_be(oneof([2, 3]), Dimension),
    must_be(list(atom), Names),
    must_be(list, Components),
    maplist(check_component, Components),
    findall(N, member(component(N, _, _), Components), ComponentNames),
    (   memberchk(body, ComponentNames)
    ->  true
    ;   domain_error(component_list_with_body, ComponentNames)
    ),
    must_be(list, Views),
    maplist(check_view(ComponentNames), Views),
    must_be(list, Relations),
    maplist(check_relation(ComponentNames), Relations).

check_volume(Volume) :-
    (   is_list(Volume),
        length(Volume, 3),
        forall(member(V, Volume), (number(V), V >= 0))
    ->  true
    ;   type_error(enclosing_volume, Volume)
    ).

check_component(Component) :-
    (   Component = component(Name, _Label, Volume),
        atom(Name)
    ->  check_volume(Volume)
    ;   type_error(component_frame, Component)
    ).

check_view(Names, View) :-
    (   View = view(Name, Features),
        memberchk(Name, [top, front, back, left, right, bottom]),
        is_list(Features)
    ->  maplist(check_feature(Names), Features)
    ;   type_error(view, View)
    ).

check_feature(Names, Feature) :-
    (   feature_component(Feature, Component),
        memberchk(Component, Names)
    ->  true
    ;   type_error(feature_frame, Feature)
    ).

feature_component(contour(C, Type, _Shape), C) :-
    memberchk(Type, [rim, border]).
feature_component(surface(C, Shape), C) :-
    memberchk(Shape, [curved, planar]).
feature_component(part(C, Shape), C) :-
    memberchk(Shape, [one_extended, two_extended]).

check_relation(Names, Relation) :-
    (   Relation =.. [R, A, B],
        memberchk(R, [above, below, left_of, right_of]),
        memberchk(A, Names),
        memberchk(B, Names)
    ->  true
    ;   type_error(relation, Relation)
    ).

% --- The features of an aspect ------------------------------------------------

%   aspect(+Object, ?View, -Features): the aspect labelled View was sensed.

aspect(aspect_polyhedron(_, _, Views, _), View, Features) :-
    member(view(View, Features), Views).

has_rim_contour(Object, View) :-
    aspect(Object, View, Features),
    memberchk(contour(body, rim, _), Features).

has_planar_surface(Object, View) :-
    aspect(Object, View, Features),
    memberchk(surface(body, planar), Features).

has_curved_surface(Object, View) :-
    aspect(Object, View, Features),
    memberchk(surface(body, curved), Features).

%   The aspect labelled View contains nothing but the body's curved surface.

no_other_features(Object, View) :-
    aspect(Object, View, Features),
    forall(member(Feature, Features),
           Feature == surface(body, curved)).

has_part(Object, View, Shape, Part) :-
    aspect(Object, View, Features),
    member(part(Part, Shape), Features).

relation(aspect_polyhedron(_, _, _, Relations), Relation) :-
    memberchk(Relation, Relations).

%   "Object fits into span of hand" (216, 238): the component grasped fits
%   across the opposition pair, its extent along the pair's axis at most the
%   span.  Figure 28 forces the component's extent, not the object's (its
%   247 across would refuse the printed grip opposed left/right); the
%   setting extent(object) keeps the other reading.

fits_span(Object, Component, Pair) :-
    extent(Object, Component, Pair, Extent),
    setting(span, Span),
    Extent =< Span.

extent(aspect_polyhedron(object(ObjectVolume, _, _), Components, _, _),
       Component, Pair, Extent) :-
    memberchk(component(Component, _, ComponentVolume), Components),
    (   setting(extent, object)
    ->  Volume = ObjectVolume
    ;   Volume = ComponentVolume
    ),
    pair_axis(Pair, Axis),
    nth1(Axis, Volume, Extent).

pair_axis(front-back, 1).
pair_axis(left-right, 2).
pair_axis(top-bottom, 3).

%   A part is large enough in the top view: its larger extent there (front/
%   back or left/right) is at least stansfield_large_enough.

large_enough(aspect_polyhedron(_, Components, _, _), Part) :-
    memberchk(component(Part, _, [FB, LR, _]), Components),
    setting(large_enough, Large),
    max(FB, LR) >= Large.

%   The wrap of a one-extended part from the top is opposed across the part:
%   front/back when it is longer left to right (Figures 29, 33), else left/
%   right.

across_part(aspect_polyhedron(_, Components, _, _), Part, Pair) :-
    memberchk(component(Part, _, [FB, LR, _]), Components),
    (   LR >= FB
    ->  Pair = front-back
    ;   Pair = left-right
    ).

%   A thin object (dimension 2, 144) is thin along the axis of its smallest
%   extent.

thin_pair(aspect_polyhedron(object(Volume, 2, _), _, _, _), Pair) :-
    min_list(Volume, Min),
    nth1(Axis, Volume, Min),
    !,
    pair_axis(Pair, Axis).

%   The oppositions an approach admits: never top/bottom while the object
%   stands on a table (467), unless the setting is support(none).

admits(top, front-back).
admits(top, left-right).
admits(front, left-right).
admits(back, left-right).
admits(left, front-back).
admits(right, front-back).
admits(View, top-bottom) :-
    setting(support, none),
    side(View).

side(front).
side(back).
side(left).
side(right).

pair_views(front-back, front, back).
pair_views(left-right, left, right).
pair_views(top-bottom, top, bottom).

% --- The printed rules (Figures 10-13), word for word ---------------------

%   Figure 10 (200-207).
%
%   Pinch_Top_Body(Object):-
%     If aspect labeled Top has Rim_Contour
%     THEN valid preshape is Pinch for component Body
%       approach Body from Above
%       target is Point on Rim_Contour
%       oppositions are Point Inside Rim_Contour
%         and Point Outside Rim_Contour.

pinch_top_body(Object,
               grasp(pinch, body, top, point_on(rim_contour),
                     point_inside(rim_contour)-point_outside(rim_contour))) :-
    has_rim_contour(Object, top).

%   Figure 11 (212-221), read as (rim OR planar) AND fits (226; Figure 16's
%   object, too wide left to right, gets no grip opposed left/right although
%   its top is a rim, 326).
%
%   Grip_Right_Body(Object):-
%     If aspect labeled Right has Rim_Contour OR
%     aspect labeled Right has Planar_Surface AND
%     object fits into span of hand
%     THEN valid preshape is Grip for component Body
%       approach Body from the Right
%       target is center of Contour
%       oppositions are Contour from Front
%         and Contour from Back.

grip_right_body(Object,
                grasp(grip, body, right, center_of(contour),
                      from(contour, front)-from(contour, back))) :-
    (   has_rim_contour(Object, right)
    ->  true
    ;   has_planar_surface(Object, right)
    ),
    fits_span(Object, body, front-back).

%   Figure 12 (232-243).
%
%   Wrap_Left_Body(Object):-
%     If aspect labeled Left has Curved_surface AND
%     aspect labeled Left contains no other features AND
%     aspect labeled Front has Curved_Surface AND
%     aspect labeled Back has Curved_Surface AND
%     object fits into span of hand
%     THEN valid preshape is Wrap for component Body
%       approach Body from the Left
%       target is center of Curved_Surface
%       oppositions are Curved_Surface from Front
%         and Curved_surface from Back.

wrap_left_body(Object,
               grasp(wrap, body, left, center_of(curved_surface),
                     from(curved_surface, front)-from(curved_surface, back))) :-
    has_curved_surface(Object, left),
    no_other_features(Object, left),
    has_curved_surface(Object, front),
    has_curved_surface(Object, back),
    fits_span(Object, body, front-back).

%   Figure 13 (248-256).
%
%   Wrap_Front_Part_2E_Left(Object,Part):-
%     If aspect labeled Front has Two_Extended Part AND
%     Part is Left_Of Body
%     THEN valid preshape is Wrap for component Part
%       approach Part from the Left
%       target is center of Part
%       oppositions are Part from Front
%         and Part from Back.

wrap_front_part_2e_left(Object,
                        grasp(wrap, Part, left, center_of(Part),
                              from(Part, front)-from(Part, back))) :-
    has_part(Object, front, two_extended, Part),
    relation(Object, left_of(Part, body)).

% --- The inferred generalisation ------------------------------------------
%
%   Grips: from every view with a rim or planar feature, when the body fits
%   across the pair (Figures 14, 17, 24, 29, 33, 36).

grip_top_body_lr(Object,
                 grasp(grip, body, top, center_of(contour),
                       from(contour, left)-from(contour, right))) :-
    (   has_rim_contour(Object, top)
    ->  true
    ;   has_planar_surface(Object, top)
    ),
    fits_span(Object, body, left-right).

grip_top_body_fb(Object,
                 grasp(grip, body, top, center_of(contour),
                       from(contour, front)-from(contour, back))) :-
    (   has_rim_contour(Object, top)
    ->  true
    ;   has_planar_surface(Object, top)
    ),
    fits_span(Object, body, front-back).

grip_front_body(Object,
                grasp(grip, body, front, center_of(contour),
                      from(contour, left)-from(contour, right))) :-
    (   has_rim_contour(Object, front)
    ->  true
    ;   has_planar_surface(Object, front)
    ),
    fits_span(Object, body, left-right).

grip_back_body(Object,
               grasp(grip, body, back, center_of(contour),
                     from(contour, left)-from(contour, right))) :-
    (   has_rim_contour(Object, back)
    ->  true
    ;   has_planar_surface(Object, back)
    ),
    fits_span(Object, body, left-right).

grip_left_body(Object,
               grasp(grip, body, left, center_of(contour),
                     from(contour, front)-from(contour, back))) :-
    (   has_rim_contour(Object, left)
    ->  true
    ;   has_planar_surface(Object, left)
    ),
    fits_span(Object, body, front-back).

%   Body wraps: from a curved view that holds nothing else, when both views
%   of the pair are curved and the body fits (Figures 12, 14, 24).

wrap_top_body_lr(Object,
                 grasp(wrap, body, top, center_of(curved_surface),
                       from(curved_surface, left)-from(curved_surface, right))) :-
    has_curved_surface(Object, top),
    no_other_features(Object, top),
    has_curved_surface(Object, left),
    has_curved_surface(Object, right),
    fits_span(Object, body, left-right).

wrap_top_body_fb(Object,
                 grasp(wrap, body, top, center_of(curved_surface),
                       from(curved_surface, front)-from(curved_surface, back))) :-
    has_curved_surface(Object, top),
    no_other_features(Object, top),
    has_curved_surface(Object, front),
    has_curved_surface(Object, back),
    fits_span(Object, body, front-back).

wrap_front_body(Object,
                grasp(wrap, body, front, center_of(curved_surface),
                      from(curved_surface, left)-from(curved_surface, right))) :-
    has_curved_surface(Object, front),
    no_other_features(Object, front),
    has_curved_surface(Object, left),
    has_curved_surface(Object, right),
    fits_span(Object, body, left-right).

wrap_back_body(Object,
               grasp(wrap, body, back, center_of(curved_surface),
                     from(curved_surface, left)-from(curved_surface, right))) :-
    has_curved_surface(Object, back),
    no_other_features(Object, back),
    has_curved_surface(Object, left),
    has_curved_surface(Object, right),
    fits_span(Object, body, left-right).

wrap_right_body(Object,
                grasp(wrap, body, right, center_of(curved_surface),
                      from(curved_surface, front)-from(curved_surface, back))) :-
    has_curved_surface(Object, right),
    no_other_features(Object, right),
    has_curved_surface(Object, front),
    has_curved_surface(Object, back),
    fits_span(Object, body, front-back).

%   Part wraps from the side: a two-extended part seen from the front or the
%   back that lies left or right of the body (Figures 13, 14, 33).

wrap_front_part_2e_right(Object,
                         grasp(wrap, Part, right, center_of(Part),
                               from(Part, front)-from(Part, back))) :-
    has_part(Object, front, two_extended, Part),
    relation(Object, right_of(Part, body)).

wrap_back_part_2e_left(Object,
                       grasp(wrap, Part, left, center_of(Part),
                             from(Part, front)-from(Part, back))) :-
    has_part(Object, back, two_extended, Part),
    relation(Object, left_of(Part, body)).

wrap_back_part_2e_right(Object,
                        grasp(wrap, Part, right, center_of(Part),
                              from(Part, front)-from(Part, back))) :-
    has_part(Object, back, two_extended, Part),
    relation(Object, right_of(Part, body)).

%   Part wrap from the top: a one-extended part in the top view that is
%   large enough (265; Figures 29, 33), opposed across the part.

wrap_top_part_1e(Object,
                 grasp(wrap, Part, top, center_of(Part),
                       from(Part, V1)-from(Part, V2))) :-
    has_part(Object, top, one_extended, Part),
    large_enough(Object, Part),
    across_part(Object, Part, Pair),
    pair_views(Pair, V1, V2).

%   Pinches of a thin object (dimension 2): from every approach across whose
%   axis the object is thin (192; Figure 36: from the top, the left and the
%   right, opposed front/back).

pinch_top_body_2d(Object, Grasp) :-
    pinch_2d(Object, top, Grasp).

pinch_front_body_2d(Object, Grasp) :-
    pinch_2d(Object, front, Grasp).

pinch_back_body_2d(Object, Grasp) :-
    pinch_2d(Object, back, Grasp).

pinch_left_body_2d(Object, Grasp) :-
    pinch_2d(Object, left, Grasp).

pinch_right_body_2d(Object, Grasp) :-
    pinch_2d(Object, right, Grasp).

pinch_2d(Object, Approach,
         grasp(pinch, body, Approach, body, from(body, V1)-from(body, V2))) :-
    thin_pair(Object, Pair),
    admits(Approach, Pair),
    pair_views(Pair, V1, V2).

%   With support(none) only: a side approach opposed top/bottom, the EOS
%   hand's fingers 1-2 against finger 3 (Stansfield excludes it: 467).

grip_side_body_tb(Object,
                  grasp(grip, body, View, center_of(contour),
                        from(contour, top)-from(contour, bottom))) :-
    setting(support, none),
    side(View),
    (   has_rim_contour(Object, View)
    ->  true
    ;   has_planar_surface(Object, View)
    ),
    fits_span(Object, body, top-bottom).

wrap_side_body_tb(Object,
                  grasp(wrap, body, View, center_of(curved_surface),
                        from(curved_surface, top)-from(curved_surface, bottom))) :-
    setting(support, none),
    side(View),
    has_curved_surface(Object, View),
    no_other_features(Object, View),
    has_curved_surface(Object, top),
    has_curved_surface(Object, bottom),
    fits_span(Object, body, top-bottom).

%!  grasp_dict(+Grasp, -Dict) is det.
%
%   Grasp as a dict for JSON: `preshape`, `component`, `approach`,
%   `target` and `oppositions` (two strings).

grasp_dict(grasp(Preshape, Component, Approach, Target, O1-O2),
           _{preshape: Preshape, component: C, approach: Approach,
             target: T, oppositions: [S1, S2]}) :-
    term_string(Component, C),
    term_string(Target, T),
    term_string(O1, S1),
    term_string(O2, S2).
