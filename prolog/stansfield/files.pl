:- module(stansfield_files,
          [ read_polyhedron/2,          % +File, -AspectPolyhedron
            polyhedron_dict/2,          % ?AspectPolyhedron, ?Dict
            file_grasp_set_json/3,      % +File, +Options, -Json
            file_grasp_set_result/3     % +File, +Options, -Result
          ]).

/** <module> Aspect polyhedra from files, as a Prolog term or as JSON

`eos stansfield FILE` calls file_grasp_set_json/3.  A file whose name ends
in `.json` holds the JSON form of polyhedron_dict/2; any other file is read
with read_term/3, term by term, up to the first `aspect_polyhedron/4` term
(so a Prolog source file whose clauses include one can be read too, e.g.
`examples/stansfield_fig9.pl`).  Nothing is pasted into a query.
*/

:- use_module(library(apply), [maplist/3]).
:- use_module(library(http/json), [json_read_dict/3, json_write_dict/3]).
:- autoload(library(error), [existence_error/2, must_be/2, type_error/2]).
:- use_module(stansfield, [aspect_polyhedron/1, grasp_dict/2, grasp_set/3]).

%!  read_polyhedron(+File, -AspectPolyhedron) is det.
%
%   @error existence_error(source_sink, File) if there is no such file.
%   @error syntax_error(...) from read_term/3 or the JSON parser.
%   @error existence_error(aspect_polyhedron, File) if a Prolog file holds
%          no aspect_polyhedron/4 term.

read_polyhedron(File, AspectPolyhedron) :-
    must_be(atomic, File),
    (   file_name_extension(_, Ext, File),
        downcase_atom(Ext, json)
    ->  setup_call_cleanup(open(File, read, In, [encoding(utf8)]),
                           json_read_dict(In, Dict, [value_string_as(atom)]),
                           close(In)),
        polyhedron_dict(AspectPolyhedron, Dict)
    ;   setup_call_cleanup(open(File, read, In, [encoding(utf8)]),
                           first_polyhedron(In, File, AspectPolyhedron),
                           close(In))
    ),
    aspect_polyhedron(AspectPolyhedron).

first_polyhedron(In, File, AspectPolyhedron) :-
    read_term(In, Term, [syntax_errors(error)]),
    (   Term == end_of_file
    ->  existence_error(aspect_polyhedron, File)
    ;   Term = aspect_polyhedron(_, _, _, _)
    ->  AspectPolyhedron = Term
    ;   first_polyhedron(In, File, AspectPolyhedron)
    ).

%!  polyhedron_dict(?AspectPolyhedron, ?Dict) is det.
%
%   The JSON form of an aspect polyhedron:
%
%       {"object": {"enclosing_volume": [81, 122, 98], "dimension": 3,
%                   "components": ["body", "part"]},
%        "components": [{"name": "body", "label": 255,
%                        "enclosing_volume": [81, 80, 81]}, ...],
%        "views": [{"view": "top", "features": [
%                     {"frame": "contour", "component": "body",
%                      "type": "rim", "shape": "undetermined"},
%                     {"frame": "surface", "component": "body", "shape": "curved"},
%                     {"frame": "part", "component": "part",
%                      "shape": "one_extended"}]}, ...],
%        "relations": [["left_of", "part", "body"]]}
%
%   @error type_error(Expected, Culprit) naming the first bad piece.

polyhedron_dict(aspect_polyhedron(object(V, D, Names), Components, Views, Relations),
                Dict) :-
    is_dict(Dict),
    !,
    key(Dict, object, O),
    key(O, enclosing_volume, V),
    key(O, dimension, D),
    key(O, components, Names0),
    maplist(to_atom, Names0, Names),
    key(Dict, components, Cs),
    must_be(list, Cs),
    maplist(component_dict, Components, Cs),
    key(Dict, views, Vs),
    must_be(list, Vs),
    maplist(view_dict, Views, Vs),
    (   get_dict(relations, Dict, Rs)
    ->  must_be(list, Rs),
        maplist(relation_list, Relations, Rs)
    ;   Relations = []
    ).
polyhedron_dict(aspect_polyhedron(object(V, D, Names), Components, Views, Relations),
                _{object: _{enclosing_volume: V, dimension: D, components: Names},
                  components: Cs, views: Vs, relations: Rs}) :-
    !,
    maplist(component_dict, Components, Cs),
    maplist(view_dict, Views, Vs),
    maplist(relation_list, Relations, Rs).
polyhedron_dict(_, Dict) :-
    type_error(aspect_polyhedron_json_object, Dict).

key(Dict, Key, Value) :-
    (   is_dict(Dict),
        get_dict(Key, Dict, Value)
    ->  true
    ;   existence_error(json_key, Key)
    ).

to_atom(X, A) :-
    (   atom(X)
    ->  A = X
    ;   string(X)
    ->  atom_string(A, X)
    ;   type_error(name, X)
    ).

component_dict(component(N, L, V), D) :-
    is_dict(D),
    !,
    key(D, name, N0),
    to_atom(N0, N),
    (   get_dict(label, D, L)
    ->  true
    ;   L = none
    ),
    key(D, enclosing_volume, V).
component_dict(component(N, L, V), _{name: N, label: L, enclosing_volume: V}).

view_dict(view(V, Fs), D) :-
    is_dict(D),
    !,
    key(D, view, V0),
    to_atom(V0, V),
    key(D, features, FDs),
    must_be(list, FDs),
    maplist(feature_dict, Fs, FDs).
view_dict(view(V, Fs), _{view: V, features: FDs}) :-
    maplist(feature_dict, Fs, FDs).

feature_dict(F, D) :-
    is_dict(D),
    !,
    key(D, frame, Frame0),
    to_atom(Frame0, Frame),
    key(D, component, C0),
    to_atom(C0, C),
    key(D, shape, S0),
    to_atom(S0, S),
    (   Frame == contour
    ->  key(D, type, T0),
        to_atom(T0, T),
        F = contour(C, T, S)
    ;   Frame == surface
    ->  F = surface(C, S)
    ;   Frame == part
    ->  F = part(C, S)
    ;   type_error(frame, Frame)
    ).
feature_dict(contour(C, T, S), _{frame: contour, component: C, type: T, shape: S}).
feature_dict(surface(C, S), _{frame: surface, component: C, shape: S}).
feature_dict(part(C, S), _{frame: part, component: C, shape: S}).

relation_list(R, L) :-
    is_list(L),
    !,
    (   L = [R0, A0, B0]
    ->  maplist(to_atom, [R0, A0, B0], [Rn, A, B]),
        R =.. [Rn, A, B]
    ;   type_error(relation, L)
    ).
relation_list(R, [Rn, A, B]) :-
    R =.. [Rn, A, B].

%!  file_grasp_set_json(+File, +Options, -Json) is det.
%
%   Json is a JSON string: the file's aspect polyhedron (its JSON form) and
%   its grasp set, `grasp_set/3` with Options.

file_grasp_set_json(File, Options, Json) :-
    read_polyhedron(File, AP),
    grasp_set(AP, Options, Grasps),
    maplist(grasp_dict, Grasps, GraspDicts),
    polyhedron_dict(AP, APDict),
    with_output_to(string(Json),
                   json_write_dict(current_output,
                                   _{aspect_polyhedron: APDict, grasps: GraspDicts},
                                   [width(0)])).

%!  file_grasp_set_result(+File, +Options, -Result) is det.
%
%   Result is `ok(Json)` (file_grasp_set_json/3) or `error(Message)`, the
%   string SWI-Prolog prints for the error, so that the caller gets plain
%   text whatever the error term holds (a stream, a position).

file_grasp_set_result(File, Options, Result) :-
    catch(( file_grasp_set_json(File, Options, Json),
            Result = ok(Json)
          ),
          Error,
          ( error_message(Error, Message),
            Result = error(Message)
          )).

error_message(Error, Message) :-
    (   catch('$messages':translate_message(Error, Lines, []), _, fail)
    ->  with_output_to(string(Message0),
                       print_message_lines(current_output, '', Lines)),
        split_string(Message0, "", "\n ", [Message1]),
        split_string(Message1, "\n", " ", Parts),
        atomic_list_concat(Parts, ' ', Message)
    ;   term_string(Error, Message)
    ).
