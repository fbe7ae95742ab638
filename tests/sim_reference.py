"""The rare calls' kernels of eos_bridge/sim.py as they were on main 0110f4e, verbatim
(their helpers taken from sim: the exact roundings _norm_exact and _fma_exact, the
plain helpers unchanged): tests/test_kernels.py checks that the rewritten kernels give
the same results, bit for bit, and the same errors.

The changes: _norm and _fma are the exact forms (sim._norm_exact, sim._fma_exact),
which tests/test_rare.py shows equal to the fast ones, and the draws are numpy's
default_rng itself, so that the reference does not lean on the code under test.
"""

import math
from typing import Optional

import numpy as np
from eos_bridge.sim import (PROBE_RADIUS, ActiveClosure, _collinearity_exact, _cross,
                            _distance_at, _DECIDED, _DEGREES, _dot_gemv, _normal_curvature,
                            _norm_rows, _PLAIN_RANGE, _radial3, _scale, _sub,
                            _touched_shape_plain)
from eos_bridge.sim import _fma_exact as _fma
from eos_bridge.sim import _norm_exact as _norm

_arctan2 = np.arctan2


def seeded_normals(seed: int) -> list:
    return np.random.default_rng(seed).standard_normal(4).tolist()


def _tangent_frame(normal) -> tuple:
    """EP1 roll directions: u = z x n (horizontal), or y if n is vertical; v = n x u."""
    u = _cross((0.0, 0.0, 1.0), normal)
    norm = _norm(u)
    u = _scale(u, norm) if norm > 1e-9 else (0.0, 1.0, 0.0)
    return u, _cross(normal, u)


def _ep1_probe_plain(s, p, seed: int, length: float, sig_s: float, sig_t: float, rf: float,
                     tol: float, noise) -> tuple:
    radial = _radial3(s.axis, (p[0] - s.cx, p[1] - s.cy, p[2] - s.cz))
    rho = _norm(radial)  # for the gap and the normal (:func:`_surface_normal_plain`)
    gap = _distance_at(s, rho, p)
    if abs(gap) > tol:
        raise ValueError(f"point {list(p)} is not on the surface of obj "
                         f"(distance {gap:.3g} > tol {tol:g})")
    if rho <= 1e-12 * max(1.0, s.radius):
        raise ValueError(f"point {list(p)} is at the centre/axis of obj: no normal")
    if s.axis < 0:  # a sphere's normal curvature is the same in every direction
        ku = kv = 1.0 / s.radius
    else:
        u, v = _tangent_frame(_scale(radial, rho))
        ku, kv = _normal_curvature(s, u), _normal_curvature(s, v)
    draws = seeded_normals(seed)  # default_rng(seed).standard_normal(4), bit for bit
    s_u, s_v = length + sig_s * draws[0], length + sig_s * draws[2]
    theta_u = length * (ku + 1.0 / rf) + sig_t * draws[1]
    theta_v = length * (kv + 1.0 / rf) + sig_t * draws[3]
    if s_u <= 0.0 or s_v <= 0.0:
        raise ValueError(f"noise {noise!r} is too large for rolls {length:g}: "
                         f"a measured arc length came out <= 0")
    return theta_u / s_u - 1.0 / rf, theta_v / s_v - 1.0 / rf


def _ep1_reading_plain(p, shapes, seed: int, length: float, sig_s: float, sig_t: float,
                       tol: float, noise) -> list:
    """:func:`ep1_reading` on validated plain floats and parsed objects."""
    if len(shapes) == 1:  # the one object: its distance from the norm of the radial below
        shape = shapes[0]
        radial = _radial3(shape.axis, (p[0] - shape.cx, p[1] - shape.cy, p[2] - shape.cz))
        norm = _norm(radial)
        distance = abs(_distance_at(shape, norm, p))
    else:
        _, shape, distance = _touched_shape_plain(p, shapes)
        radial = _radial3(shape.axis, (p[0] - shape.cx, p[1] - shape.cy, p[2] - shape.cz))
        norm = _norm(radial)
    if distance > tol:
        raise ValueError(f"point {list(p)} is {distance:.3g} from the nearest object's surface")
    normal = _scale(radial, norm)
    on_surface = [shape.cx + normal[0] * shape.radius, shape.cy + normal[1] * shape.radius,
                  shape.cz + normal[2] * shape.radius]
    if shape.axis >= 0:
        on_surface[shape.axis] = p[shape.axis]
    ku, kv = _ep1_probe_plain(shape, on_surface, seed, length, sig_s, sig_t,
                              PROBE_RADIUS, 1e-6, noise)
    u, v = _tangent_frame(normal)
    return [ku, kv, list(normal), list(u), list(v)]


def _triangle(pts, check: bool = True) -> tuple:
    """``(problem, angles, g)`` of the triangle of three 3-tuples, in one pass.

    ``problem`` is :func:`_collinearity`'s verdict (``check=False``: not made);
    without one, ``angles`` are the interior angles in degrees and ``g`` is (p1 -
    p0) x (p2 - p0).  At vertex i, with a = p[i+1] - p[i] and b = p[i+2] - p[i],
    the angle is atan2(|a x b|, a . b), the norm and the dot rounded as numpy's
    row-wise ones (:func:`_norm_rows`, :func:`_dot_rows`), written out on plain
    floats; the arctangents are numpy's (its SIMD arctan2 rounds differently from
    ``math.atan2`` in about 2 % of arguments), one call for the three.  The
    doubled area of the collinearity test, |(p1 - p0) x -(p0 - p2)|, is the first
    of those norms: the two cross products differ at most in the signs of zeros.
    """
    (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) = pts
    # vertex 0: a = p1 - p0 (the edge p0 p1), b = p2 - p0
    ax, ay, az = x1 - x0, y1 - y0, z1 - z0
    bx, by, bz = x2 - x0, y2 - y0, z2 - z0
    gx, gy, gz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    n0 = math.sqrt((gx * gx + gy * gy) + gz * gz)
    d0 = (ax * bx + az * bz) + ay * by
    la = math.sqrt(ax * ax + ay * ay + az * az)
    # vertex 1: a = p2 - p1 (the edge p1 p2), b = p0 - p1
    ax, ay, az = x2 - x1, y2 - y1, z2 - z1
    bx, by, bz = x0 - x1, y0 - y1, z0 - z1
    cx, cy, cz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    n1 = math.sqrt((cx * cx + cy * cy) + cz * cz)
    d1 = (ax * bx + az * bz) + ay * by
    lb = math.sqrt(ax * ax + ay * ay + az * az)
    # vertex 2: a = p0 - p2 (the edge p2 p0), b = p1 - p2
    ax, ay, az = x0 - x2, y0 - y2, z0 - z2
    bx, by, bz = x1 - x2, y1 - y2, z1 - z2
    cx, cy, cz = ay * bz - az * by, az * bx - ax * bz, ax * by - ay * bx
    n2 = math.sqrt((cx * cx + cy * cy) + cz * cz)
    d2 = (ax * bx + az * bz) + ay * by
    if check:
        lc = math.sqrt(ax * ax + ay * ay + az * az)
        problem = _decide_collinearity(pts, la, lb, lc, n0)
        if problem is not None:
            return problem, None, None
    t0, t1, t2 = _arctan2((n0, n1, n2), (d0, d1, d2)).tolist()
    return None, [t0 * _DEGREES, t1 * _DEGREES, t2 * _DEGREES], (gx, gy, gz)


def _decide_collinearity(pts, la: float, lb: float, lc: float, area2: float) -> Optional[str]:
    """:func:`_collinearity`'s verdict from the plain lengths of the edges p0 p1, p1 p2
    and p2 p0 and the plain doubled area."""
    (x0, y0, z0), (x1, y1, z1), (x2, y2, z2) = pts
    scale = max(1.0, abs(x0), abs(y0), abs(z0), abs(x1), abs(y1), abs(z1),
                abs(x2), abs(y2), abs(z2))
    if not scale < _PLAIN_RANGE:  # also a NaN
        return _collinearity_exact(pts)
    tiny = 1e-12 * scale
    shortest = min(la, lb, lc)
    if shortest <= tiny * (1.0 - _DECIDED):
        return "two of the points coincide"
    if not shortest > tiny * (1.0 + _DECIDED):
        return _collinearity_exact(pts)
    bound = 1e-9 * la * lc
    if area2 <= bound * (1.0 - _DECIDED):
        return "the points lie on one straight line"
    if not area2 > bound * (1.0 + _DECIDED):
        return _collinearity_exact(pts)
    return None


def _active_closure_plain(pts, c, r: float, mu: float, axis: int) -> "ActiveClosure":
    """:func:`active_closure` on validated plain floats (``angles`` a list)."""
    limit = r * math.sin(math.atan(mu))
    problem, angles, g = _triangle(pts)
    if problem is not None:
        return ActiveClosure([math.nan] * 3, False, math.nan, limit, False, False, False)
    a0, a1, a2 = angles
    angles_ok = a0 <= 90.0 + 1e-9 and a1 <= 90.0 + 1e-9 and a2 <= 90.0 + 1e-9
    g = _scale(g, _norm(g))
    if axis < 0:
        p0 = pts[0]
        d = abs(_fma(g[2], c[2] - p0[2], _fma(g[1], c[1] - p0[1], g[0] * (c[0] - p0[0]))))
    else:
        radial = [_radial3(axis, _sub(p, c)) for p in pts]
        norms = [_norm_rows(v) for v in radial]
        if any(n <= 1e-12 * r for n in norms):
            raise ValueError("contacts: a contact lies on the cylinder's axis: no normal")
        d = r * max(abs(_dot_gemv(v, g)) / n for v, n in zip(radial, norms))
    offset_ok = d < limit
    return ActiveClosure(angles, angles_ok, d, limit, offset_ok, True,
                         bool(angles_ok and offset_ok))


def _next_contact_plain(p, shapes, d, s_: float, depth: float) -> Optional[list]:
    """:func:`next_contact` on validated plain floats and parsed objects (main 5757c3e)."""
    shape = shapes[0] if len(shapes) == 1 else _touched_shape_plain(p, shapes)[1]
    target = (p[0] + s_ * d[0], p[1] + s_ * d[1], p[2] + s_ * d[2])
    radial = _radial3(shape.axis, (target[0] - shape.cx, target[1] - shape.cy,
                                   target[2] - shape.cz))
    norm = _norm(radial)
    if norm == 0.0:
        return None
    normal = _scale(radial, norm)
    if normal[0] >= -1e-9:  # the hand approaches along +x: only the front face is reachable
        return None
    reach = shape.radius - depth
    new = [shape.cx + normal[0] * reach, shape.cy + normal[1] * reach, shape.cz + normal[2] * reach]
    if shape.axis >= 0:
        new[shape.axis] = target[shape.axis]
        if not shape.lo <= new[shape.axis] <= shape.hi:
            return None
    return new
