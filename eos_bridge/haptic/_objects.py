"""The named planar objects of the control basis: the seed's prisms, Figure 11's
shapes and Figure 20's nine candidates (the dimensions the seed leaves open are
recorded in docs/fidelity.md, seed 002)."""

from __future__ import annotations

import math

from . import _core as core

__all__ = ["OBJECTS", "PRISMS", "FIGURE11", "CANDIDATES", "shape", "describe"]


def _centred(name, vertices):
    cx = sum(v[0] for v in vertices) / len(vertices)
    cy = sum(v[1] for v in vertices) / len(vertices)
    return core.polygon(name, [(x - cx, y - cy) for x, y in vertices])


def _regular_vertices(sides, side):
    radius = side / (2 * math.sin(math.pi / sides))
    start = -math.pi / 2 - math.pi / sides
    return [(radius * math.cos(start + 2 * math.pi * i / sides),
             radius * math.sin(start + 2 * math.pi * i / sides)) for i in range(sides)]


def _build(params: dict) -> dict:
    d = params.get("cylinder_diameter", 70.0)
    tri = params.get("triangle_base", 60.0)
    sq = params.get("square_base", 62.0)
    corner = params.get("corner_radius", 8.0)
    return {
        # Section 3.1.3's prisms, as their cross-sections
        "circle": core.circle("circle", d / 2),
        "triangle": core.regular_polygon("triangle", 3, tri),
        "square": core.regular_polygon("square", 4, sq),
        # Figure 11
        "irregular-triangle": _centred("irregular-triangle", [(0, 0), (72, 0), (22, 48)]),
        "peanut": core.two_lobes("peanut", 24.0, -22.0, 24.0, 22.0, 24.0),
        "rounded-triangle": core.rounded_polygon("rounded-triangle",
                                                 _regular_vertices(3, tri), corner),
        # Figure 20's other candidates
        "trapezoid": _centred("trapezoid", [(0, 0), (70, 0), (55, 45), (15, 45)]),
        "pentagon": core.regular_polygon("pentagon", 5, 40.0),
        "hexagon": core.regular_polygon("hexagon", 6, 35.0),
        "leaf": core.leaf("leaf", 40.0, 80.0),
        "bulb": core.two_lobes("bulb", 30.0, -12.0, 16.0, 34.0, 14.0),
    }


OBJECTS = _build({})
#: Section 3.1.3's three prisms (Tables 5-7).
PRISMS = ("triangle", "square", "circle")
#: Figure 11's shapes, in its order (a)-(d).
FIGURE11 = ("irregular-triangle", "peanut", "rounded-triangle", "triangle")
#: Figure 20's nine candidates (the circle is the ninth: assumed).
CANDIDATES = ("square", "trapezoid", "triangle", "irregular-triangle", "pentagon", "hexagon",
              "leaf", "bulb", "circle")


def shape(name: str) -> core.Shape:
    """The named object; ``circle-R`` is a circle of radius R (mm)."""
    if name in OBJECTS:
        return OBJECTS[name]
    if name.startswith("circle-"):
        try:
            radius = float(name[len("circle-"):])
        except ValueError:
            radius = math.nan
        if math.isfinite(radius) and 1.0 <= radius <= 500.0:
            return core.circle(name, radius)
    raise ValueError(f"unknown object {name!r}: one of {', '.join(sorted(OBJECTS))} "
                     f"or circle-R (R from 1 to 500 mm)")


def describe(name: str) -> str:
    s = shape(name)
    vertices = sum(s.vertex)
    return (f"{name}: perimeter {s.perimeter:.1f} mm, {len(s.pieces)} pieces, "
            f"{vertices} vertices")
