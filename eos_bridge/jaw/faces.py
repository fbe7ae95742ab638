"""Jaw-gripper faces of the user's own: vertices in, Listing 25's edge list out.

The jaw gripper's EOS (Chapter 6) grasps the end face of a prism.  The thesis's faces
are in ``prolog/jaw/faces.pl``; :func:`face_from_vertices` turns any simple polygon,
given by its vertices counter-clockwise round the disc's centre (the origin, inside
the face, Section 6.2.2), into the two things ``jaw:jaw_setup/1`` takes for a face of
its own: the edge list of Listing 25 and ``object:shape``, ``[Regularity, Parity]``
(Section 6.2.1, seed lines 3796-3806).  :func:`eos_bridge.jaw.gripper.run_jaw` takes
``vertices=`` and runs it.

Regularity as Section 6.2.1 defines it: 2 (regular) if all sides have the same
length; 1 (semi-regular) if the face is mirror-symmetric, as a kite is, though its
sides differ; 0 (irregular) otherwise.  Parity is ``odd`` or ``even`` by the number
of sides.
"""

from __future__ import annotations

import math
import numbers

from ..episode.scene import ArgumentError

__all__ = ["face_from_vertices", "face_shape"]

_TOL = 1e-6


def _points(vertices) -> list:
    message = f"must be at least 3 points [x, y], got {vertices!r}"
    if isinstance(vertices, (str, bytes)):
        raise ArgumentError("vertices", message)
    try:
        points = [list(p) for p in vertices]
    except TypeError:
        raise ArgumentError("vertices", message) from None
    if len(points) < 3 or any(len(p) != 2 for p in points):
        raise ArgumentError("vertices", message)
    for p in points:
        if any(isinstance(v, bool) or not isinstance(v, numbers.Real) or not math.isfinite(v)
               for v in p):
            raise ArgumentError("vertices", f"must be finite numbers, got {p!r}")
    return [[float(x), float(y)] for x, y in points]


def _cross(o, a, b) -> float:
    return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])


def _segments_cross(p, q, r, s) -> bool:
    d1, d2 = _cross(p, q, r), _cross(p, q, s)
    d3, d4 = _cross(r, s, p), _cross(r, s, q)
    return d1 * d2 < 0 and d3 * d4 < 0


def _check_polygon(points: list) -> None:
    n = len(points)
    area2 = sum(points[i][0] * points[(i + 1) % n][1] - points[(i + 1) % n][0] * points[i][1]
                for i in range(n))
    for i in range(n):
        for j in range(i + 1, n):
            if j in (i, (i + 1) % n) or i == (j + 1) % n:
                continue
            if _segments_cross(points[i], points[(i + 1) % n], points[j], points[(j + 1) % n]):
                raise ArgumentError("vertices", f"must make a simple polygon: side {i + 1} "
                                                f"crosses side {j + 1}")
    if abs(area2) < _TOL:
        raise ArgumentError("vertices", "must enclose an area (they lie on one line)")
    if area2 < 0:
        raise ArgumentError("vertices", "must go round the face counter-clockwise "
                                        "(Listing 25), they go clockwise")
    if not _inside([0.0, 0.0], points):
        raise ArgumentError("vertices", "must surround the disc's centre, the origin "
                                        "(Section 6.2.2)")


def _inside(point, points) -> bool:
    """Strictly inside the polygon (ray casting; not on a side)."""
    x, y = point
    n = len(points)
    for i in range(n):
        a, b = points[i], points[(i + 1) % n]
        if abs(_cross(a, b, point)) < _TOL and min(a[0], b[0]) - _TOL <= x <= max(a[0], b[0]) \
                + _TOL and min(a[1], b[1]) - _TOL <= y <= max(a[1], b[1]) + _TOL:
            return False
    inside = False
    for i in range(n):
        (x1, y1), (x2, y2) = points[i], points[(i + 1) % n]
        if (y1 > y) != (y2 > y) and x < x1 + (y - y1) * (x2 - x1) / (y2 - y1):
            inside = not inside
    return inside


def _cyclic_equal(a: list, b: list) -> bool:
    n = len(a)
    return any(all(abs(a[(i + k) % n] - b[i]) < 1e-3 * max(1.0, abs(b[i])) for i in range(n))
               for k in range(n))


def face_shape(vertices) -> list:
    """``[Regularity, Parity]`` of a polygon (Section 6.2.1); see the module docstring."""
    points = _points(vertices)
    n = len(points)
    sides = [math.dist(points[i], points[(i + 1) % n]) for i in range(n)]
    parity = "odd" if n % 2 else "even"
    if max(sides) - min(sides) < 1e-3 * max(sides):
        return [2, parity]
    # Mirror symmetry: the cyclic sequence (side, angle, side, angle, ...) read
    # backwards is a rotation of itself.
    angles = []
    for i in range(n):
        a, b, c = points[i - 1], points[i], points[(i + 1) % n]
        angles.append(math.atan2(_cross(b, a, c) * -1, (a[0] - b[0]) * (c[0] - b[0])
                                 + (a[1] - b[1]) * (c[1] - b[1])))
    sequence = []
    for i in range(n):
        sequence += [angles[i], sides[i]]
    backwards = sequence[::-1]
    return [1 if _cyclic_equal(sequence, backwards) else 0, parity]


def face_from_vertices(vertices, shape=None) -> tuple:
    """Listing 25's edge list and ``object:shape`` of the polygon ``vertices``.

    Parameters
    ----------
    vertices : sequence of [x, y]
        At least three corners, counter-clockwise, round the origin (the disc's
        centre), making a simple polygon; in the units of Figures 57-65 (the pins
        lie within 2.4 of the centre).
    shape : [int, str], optional
        ``[Regularity, Parity]`` to use instead of :func:`face_shape`'s.

    Returns
    -------
    (list, list)
        ``[[[xa, ya], [xb, yb]], ...]`` one edge per side, and the shape.

    Raises
    ------
    eos_bridge.episode.scene.ArgumentError
        Naming ``vertices`` (or ``shape``) and what is wrong.
    """
    points = _points(vertices)
    _check_polygon(points)
    if shape is None:
        shape = face_shape(points)
    elif (not isinstance(shape, (list, tuple)) or len(shape) != 2 or shape[0] not in (0, 1, 2)
          or isinstance(shape[0], bool) or shape[1] not in ("odd", "even")):
        raise ArgumentError("shape", f"must be [0|1|2, 'odd'|'even'], got {shape!r}")
    n = len(points)
    edges = [[points[i], points[(i + 1) % n]] for i in range(n)]
    return edges, [int(shape[0]), str(shape[1])]
