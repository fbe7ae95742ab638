:- module(jaw_faces,
          [ face/3,                     % ?Name, ?Face, ?Shape
            face_names/1                % -Names
          ]).

/** <module> The object faces of Section 6.3 (and one for the dual EOS)

Each face is written as Listing 25 writes the kite of Figure 54: a list of
edges, each a pair of end points `[[Xa, Ya], [Xb, Yb]]`, going round the
face counter-clockwise; the origin, the centre of the disc, lies inside the
face at its centroid (Section 6.2.2).  Shape is the `object:shape` of Section
6.2.1: `[Regularity, Parity]`, Regularity 0 irregular, 1 semi-regular, 2
regular; Parity `odd` or `even`.

The thesis gives no coordinates.  The nine faces of Tables 15-17 are
regular polygons, except triangle 3, symmetric about the y-axis, sized to
match the words of Section 6.3 with the pins of `jaw_pins` fixed first
(docs/jaw.md gives the reasons and the range each size was taken from):

  - triangle 1 is the largest, "too large for" disc C (seed line 4205);
    triangles 2 and 3 share its shape's height of 5.1; triangle 2 is
    equilateral; triangle 3 is narrower, so that its horizontal base takes
    two of disc B's pins and "does not constrain the object in the
    x-direction" (line 4254);
  - square 2 is "slightly smaller" than square 1 (line 4322), square 3 "the
    smallest" (line 4347);
  - the three pentagons are "slightly different" (line 4375): one larger
    and one smaller than pentagon 2.

`quad1` is an irregular quadrilateral without y-axis symmetry for the dual
EOS of Section 6.5.1.
*/

%!  face(?Name, ?Face, ?Shape) is nondet.
%
%   Face is the edge list of face Name (Listing 25), Shape its
%   `[Regularity, Parity]`.

%   Triangle 1: equilateral, circumradius 4.05 (vertex up).
face(triangle1,
     [ [[-3.507, -2.025], [3.507, -2.025]],
       [[3.507, -2.025], [0.0, 4.05]],
       [[0.0, 4.05], [-3.507, -2.025]] ],
     [2, odd]).
%   Triangle 2: equilateral, circumradius 3.4.
face(triangle2,
     [ [[-2.944, -1.7], [2.944, -1.7]],
       [[2.944, -1.7], [0.0, 3.4]],
       [[0.0, 3.4], [-2.944, -1.7]] ],
     [2, odd]).
%   Triangle 3: isosceles, triangle 2's height, base 4.8 instead of 5.888.
face(triangle3,
     [ [[-2.4, -1.7], [2.4, -1.7]],
       [[2.4, -1.7], [0.0, 3.4]],
       [[0.0, 3.4], [-2.4, -1.7]] ],
     [1, odd]).
%   Square 1: side 3.75.
face(square1,
     [ [[-1.875, -1.875], [1.875, -1.875]],
       [[1.875, -1.875], [1.875, 1.875]],
       [[1.875, 1.875], [-1.875, 1.875]],
       [[-1.875, 1.875], [-1.875, -1.875]] ],
     [2, even]).
%   Square 2: side 3.35, slightly smaller than square 1.
face(square2,
     [ [[-1.675, -1.675], [1.675, -1.675]],
       [[1.675, -1.675], [1.675, 1.675]],
       [[1.675, 1.675], [-1.675, 1.675]],
       [[-1.675, 1.675], [-1.675, -1.675]] ],
     [2, even]).
%   Square 3: side 2.55, the smallest.
face(square3,
     [ [[-1.275, -1.275], [1.275, -1.275]],
       [[1.275, -1.275], [1.275, 1.275]],
       [[1.275, 1.275], [-1.275, 1.275]],
       [[-1.275, 1.275], [-1.275, -1.275]] ],
     [2, even]).
%   Pentagon 1: regular, circumradius 2.85 (vertex up).
face(pentagon1,
     [ [[-1.675, -2.306], [1.675, -2.306]],
       [[1.675, -2.306], [2.711, 0.881]],
       [[2.711, 0.881], [0.0, 2.85]],
       [[0.0, 2.85], [-2.711, 0.881]],
       [[-2.711, 0.881], [-1.675, -2.306]] ],
     [2, odd]).
%   Pentagon 2: regular, circumradius 2.25.
face(pentagon2,
     [ [[-1.323, -1.82], [1.323, -1.82]],
       [[1.323, -1.82], [2.14, 0.695]],
       [[2.14, 0.695], [0.0, 2.25]],
       [[0.0, 2.25], [-2.14, 0.695]],
       [[-2.14, 0.695], [-1.323, -1.82]] ],
     [2, odd]).
%   Pentagon 3: regular, circumradius 1.8.
face(pentagon3,
     [ [[-1.058, -1.456], [1.058, -1.456]],
       [[1.058, -1.456], [1.712, 0.556]],
       [[1.712, 0.556], [0.0, 1.8]],
       [[0.0, 1.8], [-1.712, 0.556]],
       [[-1.712, 0.556], [-1.058, -1.456]] ],
     [2, odd]).
%   quad1: irregular, no y-axis symmetry (Section 6.5.1).
face(quad1,
     [ [[-1.6, -1.6], [2.0, -1.6]],
       [[2.0, -1.6], [1.2, 1.8]],
       [[1.2, 1.8], [-1.6, 1.2]],
       [[-1.6, 1.2], [-1.6, -1.6]] ],
     [0, even]).

%!  face_names(-Names) is det.
%
%   The names of the faces, in the order above.

face_names(Names) :-
    findall(Name, face(Name, _, _), Names).
