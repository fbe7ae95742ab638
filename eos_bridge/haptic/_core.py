"""The numeric core of the control basis (seed 002): planar objects, ε_w, Φ1, μ0.

Plain formulas on plain floats (a grasp has two or three contacts: numpy would cost
more than it saves).  Lengths are millimetres, forces newtons, angles radians.

Objects
    A closed boundary traversed counter-clockwise, made of *pieces*: straight
    :class:`Line` segments and circular :class:`Arc` s (convex, or concave when
    the arc's centre lies outside the object).  A junction whose two normals differ
    is a *vertex*: a point contact sliding along a face stops there (it cannot turn
    a sharp corner); a tangent-continuous junction is crossed.  Polygons are lines
    only, a circle one arc, a rounded polygon lines and arcs, the two-lobed shapes
    (peanut, bulb) convex and concave arcs, the leaf two arcs meeting at two vertices.

Contacts
    A contact is ``(piece, u)``: its piece's index and the arc length from the
    piece's start (0 ≤ u ≤ the piece's length).  Its geometry is the point ``p``,
    the outward unit normal ``n``, the tangent ``t`` (the direction of travel) and
    the signed curvature ``κ`` (dn/du = κ t).

The wrench residual (unit normal forces)
    Contact i pushes with force ``f_i = -m_i n_i`` (m_i = 1 N, as sensed).  The
    residual wrench is ``w = (F, τ/λ)`` with ``F = Σ f_i`` and ``τ = Σ (p_i - c) × f_i``
    the moment about the contacts' centroid ``c``; λ is the length that makes a moment
    comparable with a force.  ``ε_w = |F|² + (τ/λ)²``.

Φ1, the contact-configuration controller
    One probe is one step of gradient descent of ε_w on each contact's arc length:
    ``Δu_i = clip(-η ∂ε_w/∂u_i, ±Δmax)``, the gradient taken in the controller's local
    model of the surface at each contact (its sensed normal, the tangent, and the
    boundary's local curvature held constant over the step).  On a polygon's face the
    model is exact; where the curvature changes under a step (a rounded corner, the
    waist of a concave shape) it is not, and ε_w can rise: the upper half plane of
    the seed's Figure 11.

μ0
    The smallest friction coefficient for which the contacts have force closure
    (frictional point contacts, the friction cone of half-angle atan μ about -n).
    Two contacts: closed form (the segment between them inside both cones).  Three:
    bisection on μ of the planar force-closure test (the six cone-edge wrenches
    positively span R³).
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field
from typing import Optional, Sequence

__all__ = [
    "Line", "Arc", "Shape", "Contact", "Sensed",
    "polygon", "regular_polygon", "rounded_polygon", "circle", "two_lobes", "leaf",
    "contact_at_angle", "random_contacts", "geometry", "move", "sense",
    "wrench_residual", "gradient", "phi1_step", "mu0", "force_closure",
]

# ----------------------------------------------------------------------------------
# shapes


@dataclass(frozen=True)
class Line:
    """A straight piece from ``a`` to ``b`` (the object's interior on the left)."""

    a: tuple
    b: tuple

    @property
    def length(self) -> float:
        return math.hypot(self.b[0] - self.a[0], self.b[1] - self.a[1])

    def at(self, u: float):
        """(p, n, t, κ) at arc length ``u``."""
        length = self.length
        tx, ty = (self.b[0] - self.a[0]) / length, (self.b[1] - self.a[1]) / length
        p = (self.a[0] + u * tx, self.a[1] + u * ty)
        return p, (ty, -tx), (tx, ty), 0.0


@dataclass(frozen=True)
class Arc:
    """A circular piece: centre ``c``, radius ``r``, from polar angle ``phi0`` through
    ``sweep`` radians (> 0).  Convex: the angle grows along the boundary and the
    outward normal points away from ``c``; concave: it falls and the normal points
    towards ``c``."""

    c: tuple
    r: float
    phi0: float
    sweep: float
    convex: bool = True

    @property
    def length(self) -> float:
        return self.r * self.sweep

    def at(self, u: float):
        s = 1.0 if self.convex else -1.0
        phi = self.phi0 + s * u / self.r
        radial = (math.cos(phi), math.sin(phi))
        p = (self.c[0] + self.r * radial[0], self.c[1] + self.r * radial[1])
        n = (s * radial[0], s * radial[1])
        t = (-n[1], n[0])                  # n = (t_y, -t_x)
        return p, n, t, s / self.r


@dataclass(frozen=True)
class Shape:
    """A closed planar boundary: ``pieces`` in counter-clockwise order."""

    name: str
    pieces: tuple
    #: ``vertex[j]``: the junction at the end of piece j (start of j+1) is sharp.
    vertex: tuple = field(default=())

    def __post_init__(self):
        if not self.vertex:
            flags = []
            for j, piece in enumerate(self.pieces):
                nxt = self.pieces[(j + 1) % len(self.pieces)]
                _, n_end, _, _ = piece.at(piece.length)
                _, n_start, _, _ = nxt.at(0.0)
                flags.append(abs(n_end[0] * n_start[1] - n_end[1] * n_start[0]) > 1e-9
                             or n_end[0] * n_start[0] + n_end[1] * n_start[1] < 0)
            object.__setattr__(self, "vertex", tuple(flags))

    @property
    def perimeter(self) -> float:
        return sum(piece.length for piece in self.pieces)

    def centroid(self) -> tuple:
        """The mean of 720 boundary points equally spaced in arc length (the point
        the contact angles θ of :func:`contact_at_angle` are measured about)."""
        xs = ys = 0.0
        count = 720
        for i in range(count):
            p = geometry(self, _at_length(self, (i + 0.5) * self.perimeter / count))[0]
            xs += p[0]
            ys += p[1]
        return xs / count, ys / count


def polygon(name: str, vertices: Sequence) -> Shape:
    """A polygon from its vertices in counter-clockwise order."""
    pts = [tuple(map(float, v)) for v in vertices]
    return Shape(name, tuple(Line(pts[i], pts[(i + 1) % len(pts)]) for i in range(len(pts))))


def regular_polygon(name: str, sides: int, side: float) -> Shape:
    """A regular polygon of ``sides`` sides of length ``side``, centred at the origin,
    one side at the bottom (horizontal)."""
    radius = side / (2 * math.sin(math.pi / sides))
    start = -math.pi / 2 - math.pi / sides
    return polygon(name, [(radius * math.cos(start + 2 * math.pi * i / sides),
                           radius * math.sin(start + 2 * math.pi * i / sides))
                          for i in range(sides)])


def rounded_polygon(name: str, vertices: Sequence, radius: float) -> Shape:
    """The convex polygon of ``vertices`` (counter-clockwise) with every corner rounded
    to ``radius``: its faces moved inwards by ``radius``, then grown by a disc of
    ``radius`` (tangent-continuous: no vertex)."""
    pts = [tuple(map(float, v)) for v in vertices]
    k = len(pts)
    normals = []
    for i in range(k):
        a, b = pts[i], pts[(i + 1) % k]
        length = math.hypot(b[0] - a[0], b[1] - a[1])
        normals.append(((b[1] - a[1]) / length, -(b[0] - a[0]) / length))
    # corner i between face i-1 and face i: its arc centre is the inner polygon's vertex
    centres = []
    for i in range(k):
        n1, n2 = normals[i - 1], normals[i]
        # the point at distance radius inside both faces through pts[i]
        bis = (n1[0] + n2[0], n1[1] + n2[1])
        cos_half = math.sqrt((1 + n1[0] * n2[0] + n1[1] * n2[1]) / 2)
        scale = radius / cos_half / math.hypot(*bis)
        centres.append((pts[i][0] - bis[0] * scale, pts[i][1] - bis[1] * scale))
    pieces = []
    for i in range(k):
        n1, n2 = normals[i - 1], normals[i]
        phi0 = math.atan2(n1[1], n1[0])
        sweep = (math.atan2(n2[1], n2[0]) - phi0) % (2 * math.pi)
        pieces.append(Arc(centres[i], radius, phi0, sweep))
        c1, c2 = centres[i], centres[(i + 1) % k]
        pieces.append(Line((c1[0] + radius * n2[0], c1[1] + radius * n2[1]),
                           (c2[0] + radius * n2[0], c2[1] + radius * n2[1])))
    return Shape(name, tuple(pieces))


def circle(name: str, radius: float) -> Shape:
    """A circle of ``radius`` about the origin (one arc; no vertex)."""
    return Shape(name, (Arc((0.0, 0.0), float(radius), -math.pi / 2, 2 * math.pi),))


def two_lobes(name: str, r1: float, x1: float, r2: float, x2: float, waist: float) -> Shape:
    """A smooth concave shape: lobes (discs of radius ``r1`` at (x1, 0) and ``r2`` at
    (x2, 0), x1 < x2) joined above and below by concave arcs of radius ``waist``
    tangent to both (the peanut when the lobes are equal, the bulb when not)."""
    # the waist arc's centre (xh, ±h): |(xh, h) - (x_i, 0)| = r_i + waist
    d1, d2 = r1 + waist, r2 + waist
    span = x2 - x1
    xh = x1 + (d1 * d1 - d2 * d2 + span * span) / (2 * span)
    h2 = d1 * d1 - (xh - x1) ** 2
    if h2 <= 0:
        raise ValueError(f"{name}: the lobes overlap too much for a waist of radius {waist}")
    h = math.sqrt(h2)
    if h <= waist:
        raise ValueError(f"{name}: a waist arc of radius {waist} cuts the shape in two")
    top, bottom = (xh, h), (xh, -h)
    a_top1 = math.atan2(h, xh - x1)            # direction lobe 1 -> top centre
    a_top2 = math.atan2(h, xh - x2)            # lobe 2 -> top centre
    a_bot1, a_bot2 = -a_top1, -a_top2
    pieces = (
        # lobe 2 (right), from its lower tangent point round to its upper one
        Arc((x2, 0.0), r2, a_bot2, (a_top2 - a_bot2) % (2 * math.pi)),
        # the upper waist: concave, about the top centre, from lobe 2 to lobe 1
        Arc(top, waist, a_top2 + math.pi, a_top2 - a_top1, convex=False),
        # lobe 1 (left), from its upper tangent point round to its lower one
        Arc((x1, 0.0), r1, a_top1, (a_bot1 - a_top1) % (2 * math.pi)),
        # the lower waist, from lobe 1 to lobe 2
        Arc(bottom, waist, a_bot1 + math.pi, a_top2 - a_top1, convex=False),
    )
    return Shape(name, pieces)


def leaf(name: str, width: float, length: float) -> Shape:
    """A lens: two convex arcs through (±length/2, 0), ``width`` across, meeting at two
    vertices (the leaf's tips)."""
    half, sag = length / 2, width / 2
    radius = (half * half + sag * sag) / (2 * sag)
    offset = radius - sag                       # centres at (0, ∓offset)
    angle = math.atan2(offset, half)
    return Shape(name, (
        Arc((0.0, -offset), radius, angle, math.pi - 2 * angle),       # upper arc
        Arc((0.0, offset), radius, math.pi + angle, math.pi - 2 * angle),  # lower arc
    ))


# ----------------------------------------------------------------------------------
# contacts


@dataclass(frozen=True)
class Contact:
    """A contact on a shape: its piece and the arc length from the piece's start."""

    piece: int
    u: float


def _at_length(shape: Shape, s: float) -> Contact:
    s %= shape.perimeter
    for j, piece in enumerate(shape.pieces):
        if s <= piece.length:
            return Contact(j, s)
        s -= piece.length
    return Contact(len(shape.pieces) - 1, shape.pieces[-1].length)


def geometry(shape: Shape, contact: Contact):
    """(p, n, t, κ) of ``contact``."""
    return shape.pieces[contact.piece].at(contact.u)


def contact_at_angle(shape: Shape, theta: float, centre: Optional[tuple] = None) -> Contact:
    """The contact where the ray from ``centre`` (default the boundary's centroid) at
    angle ``theta`` leaves the object (the seed's θ of Figure 20)."""
    cx, cy = centre if centre is not None else shape.centroid()
    count = 3600
    best, best_err = None, None
    for i in range(count):
        c = _at_length(shape, (i + 0.5) * shape.perimeter / count)
        p = geometry(shape, c)[0]
        err = abs(math.remainder(math.atan2(p[1] - cy, p[0] - cx) - theta, 2 * math.pi))
        if best_err is None or err < best_err:
            best, best_err = c, err
    return best


def random_contacts(shape: Shape, count: int, rng: random.Random) -> list:
    """``count`` contacts uniform in arc length, at least 5% of the perimeter apart."""
    while True:
        s = sorted(rng.uniform(0.0, shape.perimeter) for _ in range(count))
        gaps = [s[i + 1] - s[i] for i in range(count - 1)] + [shape.perimeter - s[-1] + s[0]]
        if min(gaps) >= 0.05 * shape.perimeter:
            order = list(range(count))
            rng.shuffle(order)
            return [_at_length(shape, s[i]) for i in order]


def move(shape: Shape, contact: Contact, du: float, across_vertices: bool = False) -> Contact:
    """Slide ``contact`` by ``du`` along the boundary: across smooth junctions, stopping
    at a vertex (or, ``across_vertices``, past it: a finger placed anew, not slid)."""
    j, u = contact.piece, contact.u + du
    pieces, count = shape.pieces, len(shape.pieces)
    for _ in range(4 * count):
        length = pieces[j].length
        if u > length:
            if shape.vertex[j] and not across_vertices:
                return Contact(j, length)
            u -= length
            j = (j + 1) % count
        elif u < 0.0:
            before = (j - 1) % count
            if shape.vertex[before] and not across_vertices:
                return Contact(j, 0.0)
            j = before
            u += pieces[j].length
        else:
            return Contact(j, u)
    return Contact(j, min(max(u, 0.0), pieces[j].length))


# ----------------------------------------------------------------------------------
# sensing


@dataclass(frozen=True)
class Sensed:
    """What the fingertip sensors give at one probe: per contact the point, the sensed
    outward normal and force magnitude, and the local model (tangent, curvature)."""

    points: tuple
    normals: tuple
    forces: tuple
    curvatures: tuple


def _rotate(v, angle):
    c, s = math.cos(angle), math.sin(angle)
    return (c * v[0] - s * v[1], s * v[0] + c * v[1])


def sense(shape: Shape, contacts: Sequence, rng: Optional[random.Random],
          direction_sd: float = 0.0, magnitude_sd: float = 0.0,
          background_sd: float = 0.0) -> Sensed:
    """One probe of every contact: the true geometry, the normal turned by a normal
    error of ``direction_sd`` radians, the unit force's magnitude off by
    ``magnitude_sd`` N plus ``background_sd`` N per component (Tables 1, 3)."""
    points, normals, forces, curvatures = [], [], [], []
    for contact in contacts:
        p, n, _, kappa = geometry(shape, contact)
        m = 1.0
        if rng is not None and (direction_sd or magnitude_sd or background_sd):
            n = _rotate(n, rng.gauss(0.0, direction_sd))
            fx = (1.0 + rng.gauss(0.0, magnitude_sd)) * n[0] + rng.gauss(0.0, background_sd)
            fy = (1.0 + rng.gauss(0.0, magnitude_sd)) * n[1] + rng.gauss(0.0, background_sd)
            m = math.hypot(fx, fy)
            n = (fx / m, fy / m)
        points.append(p)
        normals.append(n)
        forces.append(m)
        curvatures.append(kappa)
    return Sensed(tuple(points), tuple(normals), tuple(forces), tuple(curvatures))


def _cross(a, b) -> float:
    return a[0] * b[1] - a[1] * b[0]


def wrench_residual(sensed: Sensed, moment_length: float) -> float:
    """ε_w = |F|² + (τ/λ)² of the sensed contacts."""
    return _residual(sensed, moment_length)[0]


def _residual(sensed: Sensed, lam: float):
    k = len(sensed.points)
    cx = sum(p[0] for p in sensed.points) / k
    cy = sum(p[1] for p in sensed.points) / k
    fs = [(-m * n[0], -m * n[1]) for m, n in zip(sensed.forces, sensed.normals)]
    fx = sum(f[0] for f in fs)
    fy = sum(f[1] for f in fs)
    tau = sum(_cross((p[0] - cx, p[1] - cy), f) for p, f in zip(sensed.points, fs))
    return fx * fx + fy * fy + (tau / lam) ** 2, (fx, fy), tau, (cx, cy), fs


def gradient(sensed: Sensed, moment_length: float) -> list:
    """∂ε_w/∂u_i for every contact, in the controller's local model: the contact slides
    along its sensed tangent and its normal turns at the local curvature."""
    lam = moment_length
    _, (fx, fy), tau, (cx, cy), fs = _residual(sensed, lam)
    k = len(sensed.points)
    grads = []
    for p, n, m, kappa, f in zip(sensed.points, sensed.normals, sensed.forces,
                                 sensed.curvatures, fs):
        t = (-n[1], n[0])
        df = (-m * kappa * t[0], -m * kappa * t[1])           # d f_i / du_i
        dtau = (_cross(t, f) + _cross((p[0] - cx, p[1] - cy), df)
                - _cross((t[0] / k, t[1] / k), (fx, fy)))
        grads.append(2 * (fx * df[0] + fy * df[1]) + 2 * tau * dtau / (lam * lam))
    return grads


def phi1_step(shape: Shape, contacts: Sequence, sensed: Sensed, gain: float,
              max_step: float, moment_length: float):
    """One step of Φ1: (new contacts, the steps Δu, the gradient)."""
    grads = gradient(sensed, moment_length)
    steps = [max(-max_step, min(max_step, -gain * g)) for g in grads]
    return [move(shape, c, du) for c, du in zip(contacts, steps)], steps, grads


# ----------------------------------------------------------------------------------
# μ0


def _primitive_wrenches(points, normals, mu, lam):
    k = len(points)
    cx = sum(p[0] for p in points) / k
    cy = sum(p[1] for p in points) / k
    half = math.atan(mu)
    out = []
    for p, n in zip(points, normals):
        for side in (-1.0, 1.0):
            f = _rotate((-n[0], -n[1]), side * half)
            out.append((f[0], f[1], _cross((p[0] - cx, p[1] - cy), f) / lam))
    return out


def force_closure(points, normals, mu: float, moment_length: float = 1.0) -> bool:
    """Whether frictional point contacts with coefficient ``mu`` have force closure:
    their cone-edge wrenches positively span R³ (no plane through the origin has them
    all on one closed side; the candidate planes are those through two of them and
    the origin, plus a rank test)."""
    ws = _primitive_wrenches(points, normals, mu, moment_length)
    tol = 1e-12
    # rank 3: some triple is independent
    independent = False
    for i in range(len(ws)):
        for j in range(i + 1, len(ws)):
            nrm = _cross3(ws[i], ws[j])
            if sum(x * x for x in nrm) < tol:
                continue
            dots = [_dot3(nrm, w) for w in ws]
            scale = math.sqrt(sum(x * x for x in nrm))
            above = any(d > 1e-9 * scale for d in dots)
            below = any(d < -1e-9 * scale for d in dots)
            if above or below:
                independent = True
            if not (above and below):
                return False
    return independent


def _cross3(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def _dot3(a, b):
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


#: μ0 beyond this is reported as infinite (no closure at any reasonable friction).
MU_MAX = 10.0


def mu0(points, normals, moment_length: float = 1.0, tolerance: float = 1e-4) -> float:
    """The smallest friction coefficient giving force closure (``math.inf`` above
    :data:`MU_MAX`).  Two contacts: the larger angle between a contact's inward
    normal and the segment to the other contact, as a tangent.  More: bisection."""
    if len(points) == 2:
        worst = 0.0
        for i, j in ((0, 1), (1, 0)):
            dx, dy = points[j][0] - points[i][0], points[j][1] - points[i][1]
            d = math.hypot(dx, dy)
            if d == 0:
                return math.inf
            cos_a = -(normals[i][0] * dx + normals[i][1] * dy) / d
            worst = max(worst, math.acos(max(-1.0, min(1.0, cos_a))))
        if worst >= math.atan(MU_MAX):
            return math.inf
        return math.tan(worst)
    if not force_closure(points, normals, MU_MAX, moment_length):
        return math.inf
    low, high = 0.0, MU_MAX
    while high - low > tolerance:
        mid = (low + high) / 2
        if force_closure(points, normals, mid, moment_length):
            high = mid
        else:
            low = mid
    return high
