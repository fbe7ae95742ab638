"""A picture of a verified grasp: the true object, the contacts, their forces.

matplotlib is imported on first use, with the Agg backend (no display needed).
"""

from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from ..quality import measures as quality
from .. import sim
from ._pyplot import pyplot

__all__ = ["plot_grasp"]


def _surface(obj):
    s = sim._parse_object(obj)
    u = np.linspace(0, 2 * math.pi, 40)
    if s.axis < 0:
        v = np.linspace(0, math.pi, 20)
        x = s.centre[0] + s.radius * np.outer(np.cos(u), np.sin(v))
        y = s.centre[1] + s.radius * np.outer(np.sin(u), np.sin(v))
        z = s.centre[2] + s.radius * np.outer(np.ones_like(u), np.cos(v))
        return x, y, z
    t = np.linspace(s.lo, s.hi, 10)
    a, b = [k for k in range(3) if k != s.axis]
    out = [None, None, None]
    out[a] = s.centre[a] + s.radius * np.outer(np.cos(u), np.ones_like(t))
    out[b] = s.centre[b] + s.radius * np.outer(np.sin(u), np.ones_like(t))
    out[s.axis] = np.outer(np.ones_like(u), t)
    return tuple(out)


def plot_grasp(final: dict, verify: dict | None, path, *, mu: float | None = None,
               title: str | None = None) -> Path:
    """Write a PNG of the final grasp: the true object, contacts and contact forces.

    Parameters
    ----------
    final : dict
        A run's ``final`` block (``contacts``, ``objects``, ``quality``).
    verify : dict or None
        Its ``verify`` block: the arrows are ``contact_forces_n`` (N, drawn at
        4 mm per N); without it, unit inward normals.
    path : str or Path
        The PNG to write.
    mu : float, optional
        Draw each friction cone's edges (8) at this mu.
    """
    plt = pyplot()

    pts = np.array([c["point"] for c in sorted(final["contacts"], key=lambda c: c["finger"])
                    if c.get("tip")], dtype=float)
    _, obj, _ = quality.grasped_object(pts, final["objects"])
    normals = quality.contact_normals(pts, obj)
    scale = 4.0
    if verify is not None and verify.get("contact_forces_n") is not None:
        forces = np.array(verify["contact_forces_n"], dtype=float)
    else:
        forces = normals * 5.0
    fig = plt.figure(figsize=(6.4, 5.6))
    ax = fig.add_subplot(projection="3d")
    ax.plot_wireframe(*_surface(obj), color="0.75", linewidth=0.4)
    colours = ("tab:red", "tab:green", "tab:blue")
    for i in range(3):
        p, f = pts[i], forces[i]
        ax.scatter(*p, color=colours[i], s=30)
        ax.quiver(*(p - scale * f), *(scale * f), color=colours[i], linewidth=2,
                  arrow_length_ratio=0.2)
        ax.text(*(p - scale * f), f"f{i + 1} {np.linalg.norm(f):.2f} N", color=colours[i])
        if mu is not None:
            t1, t2 = quality._tangents(normals[i])
            for a in np.linspace(0, 2 * math.pi, 8, endpoint=False):
                e = normals[i] + mu * (math.cos(a) * t1 + math.sin(a) * t2)
                e = e / np.linalg.norm(e) * 15.0
                ax.plot(*np.stack([p, p + e]).T, color=colours[i], linewidth=0.5, alpha=0.6)
    tri = np.vstack([pts, pts[:1]])
    ax.plot(*tri.T, color="k", linewidth=0.8, linestyle="--")
    q = final.get("quality") or {}
    heading = title or "final grasp on the true object"
    if q:
        heading += f"\nepsilon {q['epsilon']:.3f}, sigma_min {q['sigma_min']:.3f}"
    if verify is not None:
        heading += (f", physics {'held' if verify['held'] else 'dropped'} "
                    f"{verify['directions_held']}/14 at {verify['grip_n']:g} N")
    ax.set_title(heading, fontsize=9)
    ax.set_xlabel("x (mm)")
    ax.set_ylabel("y (mm)")
    ax.set_zlabel("z (mm)")
    lo = np.minimum(pts.min(axis=0), np.array([a.min() for a in _surface(obj)]))
    hi = np.maximum(pts.max(axis=0), np.array([a.max() for a in _surface(obj)]))
    mid, half = (lo + hi) / 2, (hi - lo).max() / 2 + 10
    for setter, m in zip((ax.set_xlim, ax.set_ylim, ax.set_zlim), mid):
        setter(m - half, m + half)
    path = Path(path)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return path
