"""The control basis beside the EOS on the EOS's sphere and cylinder.

The EOS runs through its public API (:func:`eos_bridge.run_episode`); its final grasp
is three fingertip contacts in space.  The control basis grasps the object's planar
cross-section: for the cylinder the circle perpendicular to its axis, for the sphere
the circle cut by the plane of the EOS's three contacts (the grasp height).  Beside
each other:

* the EOS's ``final.quality`` (its Ferrari-Canny ε at the run's μ, its LP force
  closure) and μ0 of its grasp in space (the least μ with LP force closure, hard
  fingers, the quality module's friction pyramids);
* μ0 of the EOS's contacts in the cross-section (the planar model of this room);
* the control basis's grasp of that circle: Φ1 from the EOS's own contacts, and
  the median μ0 of Φ1 from random starts (3 contacts, the seed's noise).
"""

from __future__ import annotations

import math
import statistics

import numpy as np

from ..episode.api import run_episode
from ..quality import measures as quality
from . import _core as core
from ._api import grasp_trial
from ._trial import params, run_trial

__all__ = ["beside_eos", "eos_mu0"]


def eos_mu0(contacts, obj, edges: int = 8, tolerance: float = 1e-3) -> float:
    """The least μ with LP force closure of the EOS's grasp in space (``inf`` above
    the constant mu_max)."""
    pts = np.asarray(contacts, dtype=float)
    centre, rho = quality.object_frame(obj)
    normals = quality.contact_normals(pts, obj)

    def closes(mu):
        return quality.lp_closure(quality.edge_wrenches(pts, normals, centre, rho, mu, edges))

    high = params()["mu_max"]
    if not closes(high):
        return math.inf
    low = 0.0
    while high - low > tolerance:
        mid = (low + high) / 2
        if closes(mid):
            high = mid
        else:
            low = mid
    return high


def _section(obj, pts: np.ndarray):
    """The cross-section: (radius, the contacts in it (2-D), a function taking a
    section point of contact i back into space)."""
    kind, values = obj[0], obj[1]
    if kind == "sphere":
        centre, radius = np.asarray(values[:3], float), float(values[3])
        normal = np.cross(pts[1] - pts[0], pts[2] - pts[0])
        normal /= np.linalg.norm(normal)
        offset = float(np.dot(centre - pts[0], normal))
        centre = centre - offset * normal              # the section's centre
        r = math.sqrt(max(radius * radius - offset * offset, 1e-9))
        axial = [0.0] * len(pts)
    else:
        axis = {"x": 0, "y": 1, "z": 2}[obj[2]]
        normal = np.zeros(3)
        normal[axis] = 1.0
        centre = np.asarray(values[:3], float).copy()
        centre[axis] = float(np.mean(pts[:, axis]))
        r = float(values[3])
        axial = [float(p[axis] - centre[axis]) for p in pts]   # each finger keeps its height
    e1 = pts[0] - centre
    e1 -= np.dot(e1, normal) * normal
    e1 /= np.linalg.norm(e1)
    e2 = np.cross(normal, e1)
    flat = [(float(np.dot(p - centre, e1)), float(np.dot(p - centre, e2))) for p in pts]

    def lift(i, point):
        return (centre + point[0] * e1 + point[1] * e2 + axial[i] * normal).tolist()

    return r, flat, lift


def beside_eos(shapes=("sphere", "cylinder"), random_trials: int = 20) -> list:
    """One row per EOS object (see the module's docstring)."""
    p = params()
    lam = p["moment_length"]
    rows = []
    for shape in shapes:
        episode = run_episode(shape=shape)
        final = episode.final
        quality = final.get("quality") or {}
        pts = np.asarray([c["point"] for c in final["contacts"]], float)
        obj = final["objects"][quality.get("object_index", 0)]
        r, flat, lift = _section(obj, pts)
        circle = core.circle(f"circle-{r:.3f}", r)
        thetas = [math.atan2(y, x) for x, y in flat]
        eos_planar = core.mu0([(r * math.cos(t), r * math.sin(t)) for t in thetas],
                              [(math.cos(t), math.sin(t)) for t in thetas], lam)
        start = [core.contact_at_angle(circle, t, (0.0, 0.0)) for t in thetas]
        from_eos = run_trial(circle, start, 0, name=circle.name)
        final_flat = [core.geometry(circle, c)[0] for c in _final_contacts(from_eos, circle)]
        from_eos_space = eos_mu0([lift(i, q) for i, q in enumerate(final_flat)], obj)
        randoms = [grasp_trial(circle, 3, s) for s in range(random_trials)]
        space = []
        for t in randoms:
            flat_pts = [core.geometry(circle, c)[0] for c in _final_contacts(t, circle)]
            space.append(eos_mu0([lift(i, q) for i, q in enumerate(flat_pts)], obj))
        row = {
            "object": shape, "eos_outcome": episode.outcome,
            "eos_contacts": pts.tolist(), "section_radius": r,
            "eos_contact_angles_deg": [math.degrees(t) for t in thetas],
            "eos_quality": {k: quality.get(k) for k in ("epsilon", "force_closure_lp", "mu")},
            "eos_mu0_space": eos_mu0(pts, obj),
            "eos_mu0_section": eos_planar,
            "phi1_from_eos_mu0_section": from_eos.mu0_true,
            "phi1_from_eos_mu0_space": from_eos_space,
            "phi1_from_eos_probes": from_eos.probes,
            "phi1_from_eos_angles_deg": [math.degrees(math.atan2(q[1], q[0])) for q in final_flat],
            "phi1_random_median_mu0_space": statistics.median(space),
            "phi1_random_max_mu0_space": max(space),
            "phi1_random_median_mu0_section": statistics.median(t.mu0_true for t in randoms),
            "phi1_random_trials": random_trials,
        }
        cb, eos = row["phi1_from_eos_mu0_space"], row["eos_mu0_space"]
        row["less_friction"] = ("control basis" if cb < eos - 1e-3
                                else "EOS" if cb > eos + 1e-3 else "equal")
        rows.append(row)
    return rows


def _final_contacts(result, circle):
    """The trial's final contacts on ``circle`` (from their true points' angles)."""
    return [core.contact_at_angle(circle, math.atan2(p[1], p[0]), (0.0, 0.0))
            for p in result.final_points]
