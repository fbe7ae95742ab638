"""Figures of a run: agent execution profiles, 3D snapshots, the contact-position map.

* :func:`execution_profile`: one row per agent and a mark at every cycle the
  agent executed, with the info/grasp stage boundary, like Figures 24, 26, 27
  and 29 of the thesis (captions at seed lines 2771, 2844, 2884, 2962).
* :func:`snapshots`: the hand (wrist square, the three fingers' links) and the
  objects in 3D at the cycles where the stage or the executing sub-goal changes,
  like Figures 25 and 28 (captions at seed lines 2816, 2929; the cycles shown are
  listed at lines 2826-2832).
* :func:`contact_map_figure`: the contact-position map of Figure 39 as defined in
  :mod:`eos_bridge.episode.scene` (``docs/contact-map.png``).
* :func:`plot_episode`: all of a run's figures.

matplotlib is imported inside the drawing functions, with the Agg backend, so
importing this module costs nothing; the data preparation (:func:`profile_marks`,
:func:`snapshot_cycles`) needs no matplotlib and is tested on its own.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import NamedTuple, Optional

import numpy as np

from .. import sim
from ..episode.scene import RING_POLAR_DEG, SECTOR_CENTRE_DEG, front_offset, positions
from ._pyplot import pyplot

__all__ = [
    "PROFILE_ROWS", "trace_object_term",
    "SHAPE_DESCRIPTION_AGENTS",
    "ProfileMarks",
    "profile_marks",
    "snapshot_cycles",
    "execution_profile",
    "snapshots",
    "plot_episode",
    "contact_map_figure",
]

#: Agent rows of the execution profile, bottom to top, as in Figure 24.
PROFILE_ROWS = ("ep1", "post_shape", "ep1_set", "ep3", "orientation",
                "finger1", "finger2", "finger3", "wrist", "tip", "end")

#: The agents of shape description (the ep1 -> post_shape -> ep1_set pattern of
#: Figure 27); the first other agent of the info stage starts shape matching.
SHAPE_DESCRIPTION_AGENTS = frozenset({"ep1", "post_shape", "ep1_set"})


# ---------------------------------------------------------------------------
# Data preparation
# ---------------------------------------------------------------------------


class ProfileMarks(NamedTuple):
    """What :func:`execution_profile` draws.

    Attributes
    ----------
    cycles : list of int
        The cycle of each mark, one mark per selected trace entry.
    rows : list of int
        The row (index into :data:`PROFILE_ROWS`) of each mark.
    boundary : float or None
        Where the stage changes (half-way between the last cycle of the first
        stage and the first of the next), if that happens within the selection.
    span : (int, int)
        The first and last selected cycle.
    """

    cycles: list
    rows: list
    boundary: Optional[float]
    span: tuple


def _select(trace: list, cycles) -> list:
    """The entries of ``trace`` chosen by ``cycles`` (None, a stage name or (lo, hi))."""
    if not isinstance(trace, (list, tuple)):
        raise ValueError(f"trace must be a list of cycle entries, got {type(trace).__name__}")
    for i, entry in enumerate(trace):
        if not isinstance(entry, dict) or "cycle" not in entry or "agent" not in entry:
            raise ValueError(f"trace[{i}] must be a dict with 'cycle' and 'agent', got {entry!r}")
    if cycles is None:
        return list(trace)
    if isinstance(cycles, str):
        return [e for e in trace if e.get("stage") == cycles]
    try:
        lo, hi = cycles
        lo, hi = int(lo), int(hi)
    except (TypeError, ValueError):
        raise ValueError(f"cycles must be None, a stage name or (first, last), got {cycles!r}") \
            from None
    return [e for e in trace if lo <= int(e["cycle"]) <= hi]


def profile_marks(trace, cycles=None, extra_agents=()) -> ProfileMarks:
    """The marks of an agent execution profile.

    Parameters
    ----------
    trace : list of dict
        Trace entries, each with ``cycle``, ``agent`` and ``stage``.
    cycles : None, str or (int, int), optional
        All entries (None), one stage's (``"info"``, ``"grasp"``) or the cycles
        ``first..last`` inclusive.
    extra_agents : sequence of str, optional
        Agents from outside the package (``run_episode(agents_dir=...)``): rows
        above :data:`PROFILE_ROWS`, in this order.

    Returns
    -------
    ProfileMarks
        One mark per selected entry.

    Raises
    ------
    ValueError
        If an entry's agent is not one of :data:`PROFILE_ROWS`, or the trace is
        malformed.
    """
    entries = _select(trace, cycles)
    rows = PROFILE_ROWS + tuple(a for a in extra_agents if a not in PROFILE_ROWS)
    marks_c, marks_r = [], []
    for entry in entries:
        agent = entry["agent"]
        if agent not in rows:
            raise ValueError(f"cycle {entry['cycle']}: unknown agent {agent!r}; "
                             f"expected one of {', '.join(rows)}")
        marks_c.append(int(entry["cycle"]))
        marks_r.append(rows.index(agent))
    boundary = None
    for before, after in zip(entries, entries[1:]):
        if before.get("stage") != after.get("stage"):
            boundary = (int(before["cycle"]) + int(after["cycle"])) / 2.0
            break
    span = (marks_c[0], marks_c[-1]) if marks_c else (0, 0)
    return ProfileMarks(marks_c, marks_r, boundary, span)


def snapshot_cycles(trace) -> list:
    """The cycles worth a snapshot, with why, like Figures 25 and 28.

    Returns
    -------
    list of (int, str)
        In cycle order, without repeats: the first cycle (``"start"``), the
        first cycle of shape matching (the first info-stage agent outside
        :data:`SHAPE_DESCRIPTION_AGENTS`, ``"shape matching"``), the last cycle
        of the info stage (``"end of info"``), the first of the grasp stage
        (``"grasp"``) and the last cycle (``"end"``).
    """
    entries = _select(trace, None)
    if not entries:
        return []
    chosen = [(int(entries[0]["cycle"]), "start")]
    for entry in entries:
        if entry.get("stage", "info") == "info" and entry["agent"] not in SHAPE_DESCRIPTION_AGENTS:
            chosen.append((int(entry["cycle"]), "shape matching"))
            break
    for before, after in zip(entries, entries[1:]):
        if before.get("stage") != after.get("stage"):
            chosen.append((int(before["cycle"]), f"end of {before.get('stage')}"))
            chosen.append((int(after["cycle"]), str(after.get("stage"))))
            break
    chosen.append((int(entries[-1]["cycle"]), "end"))
    seen, out = set(), []
    for cycle, why in sorted(chosen, key=lambda c: c[0]):
        if cycle not in seen:
            seen.add(cycle)
            out.append((cycle, why))
    return out


# ---------------------------------------------------------------------------
# Execution profile
# ---------------------------------------------------------------------------


def execution_profile(trace, path, title="Agent execution profile", cycles=None,
                      extra_agents=()) -> Path:
    """Draw an agent execution profile (Figures 24, 26, 27, 29) as a PNG.

    Parameters
    ----------
    trace : list of dict
        Trace entries (``cycle``, ``stage``, ``agent``).
    path : str or Path
        The PNG to write.
    title : str, optional
    cycles : None, str or (int, int), optional
        Which entries (see :func:`profile_marks`).
    extra_agents : sequence of str, optional
        Rows for agents from outside the package (see :func:`profile_marks`).

    Returns
    -------
    pathlib.Path
    """
    marks = profile_marks(trace, cycles, extra_agents)
    names = PROFILE_ROWS + tuple(a for a in extra_agents if a not in PROFILE_ROWS)
    plt = pyplot()
    path = Path(path)
    fig, ax = plt.subplots(figsize=(10, 4.2), dpi=110)
    try:
        for row in range(len(names)):
            ax.axhline(row, color="0.85", linestyle=":", linewidth=0.8, zorder=0)
        ax.scatter(marks.cycles, marks.rows, marker="|", s=60, linewidths=1.2, color="k", zorder=2)
        if marks.boundary is not None:
            ax.axvline(marks.boundary, color="tab:red", linewidth=1.0, zorder=1)
            top = len(names) - 0.55
            ax.text(marks.boundary, top, "  grasp", color="tab:red", va="bottom", fontsize=8)
            ax.text(marks.boundary, top, "info  ", color="tab:red", va="bottom", ha="right",
                    fontsize=8)
        ax.set_yticks(range(len(names)), names)
        ax.set_ylim(-0.7, len(names) + 0.1)
        lo, hi = marks.span
        ax.set_xlim(lo - 0.5 - 0.01 * max(hi - lo, 1), hi + 0.5 + 0.01 * max(hi - lo, 1))
        ax.set_xlabel("Cycle Number")
        ax.set_title(title)
        fig.tight_layout()
        fig.savefig(path)
    finally:
        plt.close(fig)
    return path


# ---------------------------------------------------------------------------
# 3D snapshots
# ---------------------------------------------------------------------------


def trace_object_term(obj):
    """An object term from a trace: a list term, or a dict {shape, params[, axis]}."""
    if isinstance(obj, dict):
        shape = obj.get("shape")
        shape = "cyl" if shape in ("cyl", "cylinder") else shape
        term = [shape, obj.get("params")]
        if obj.get("axis"):
            term.append(obj["axis"])
        return term
    return obj


def _draw_object(ax, obj) -> np.ndarray:
    """Draw one object's surface; return sample points for the axis limits."""
    s = sim._parse_object(trace_object_term(obj))  # the package's own parser of Section 3.2 terms
    u = np.linspace(0.0, 2.0 * math.pi, 36)
    if s.axis < 0:
        v = np.linspace(0.0, math.pi, 18)
        x = s.centre[0] + s.radius * np.outer(np.cos(u), np.sin(v))
        y = s.centre[1] + s.radius * np.outer(np.sin(u), np.sin(v))
        z = s.centre[2] + s.radius * np.outer(np.ones_like(u), np.cos(v))
        grid = (x, y, z)
        color = "tab:blue"
    else:
        t = np.linspace(s.lo, s.hi, 8)
        a, b = np.outer(np.cos(u), np.ones_like(t)), np.outer(np.sin(u), np.ones_like(t))
        others = [i for i in range(3) if i != s.axis]
        coords = [None, None, None]
        coords[s.axis] = np.outer(np.ones_like(u), t)
        coords[others[0]] = s.centre[others[0]] + s.radius * a
        coords[others[1]] = s.centre[others[1]] + s.radius * b
        grid = tuple(coords)
        color = "tab:orange"
    ax.plot_surface(*grid, color=color, alpha=0.25, linewidth=0.3, edgecolor=color, shade=False)
    return np.stack([g.ravel() for g in grid], axis=1)


def _angles(entry, finger: int):
    angles = entry.get("angles") or {}
    value = angles.get(str(finger), angles.get(finger)) if isinstance(angles, dict) else \
        angles[finger - 1]
    if value is None:
        raise ValueError(f"cycle {entry.get('cycle')}: no angles for finger {finger}")
    return value


def _draw_hand(ax, entry) -> np.ndarray:
    """Draw the wrist square and the three fingers; return their points."""
    w = np.asarray(entry["wrist"], dtype=float)
    r = sim.WRIST_RADIUS
    square = np.array([[w[0], w[1] + dy, w[2] + dz]
                       for dy, dz in ((-r, -r), (r, -r), (r, r), (-r, r), (-r, -r))])
    ax.plot(square[:, 0], square[:, 1], square[:, 2], color="0.3", linewidth=1.5)
    points = [square]
    for finger, color in ((1, "tab:green"), (2, "tab:purple"), (3, "tab:red")):
        joints = sim.fingertip(finger, w, _angles(entry, finger))
        ax.plot(joints[:, 0], joints[:, 1], joints[:, 2], color=color, linewidth=2.2,
                marker="o", markersize=2.5, label=f"finger {finger}")
        points.append(joints)
    return np.concatenate(points)


def _snapshot(entry, objects, path: Path, why: str) -> Path:
    plt = pyplot()
    fig = plt.figure(figsize=(6, 5.2), dpi=100)
    try:
        ax = fig.add_subplot(projection="3d")
        pts = [_draw_hand(ax, entry)]
        for obj in objects:
            pts.append(_draw_object(ax, obj))
        allp = np.concatenate(pts)
        centre = (allp.max(axis=0) + allp.min(axis=0)) / 2.0
        half = max(float((allp.max(axis=0) - allp.min(axis=0)).max()) / 2.0, 1.0)
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_zlim(centre[2] - half, centre[2] + half)
        ax.set_box_aspect((1, 1, 1))
        ax.set_xlabel("x-axis")
        ax.set_ylabel("y-axis")
        ax.set_zlabel("z-axis")
        ax.view_init(elev=20, azim=-125)
        ax.legend(loc="upper left", fontsize=7)
        ax.set_title(f"cycle {entry['cycle']} ({entry.get('stage', '?')}, {entry['agent']}): {why}",
                     fontsize=9)
        fig.savefig(path)
    finally:
        plt.close(fig)
    return path


def snapshots(trace, directory, objects=None) -> list:
    """3D views of hand and objects at the cycles of :func:`snapshot_cycles`.

    Parameters
    ----------
    trace : list of dict
        Trace entries with ``cycle``, ``stage``, ``agent``, ``wrist``, ``angles``
        (``{"1": [...], "2": [...], "3": [...]}``) and ``objects`` (the
        environment as the orientation agent has moved it).
    directory : str or Path
        Where to write ``snapshot_cycleNNNN.png`` (created if missing).
    objects : list, optional
        Object terms to draw for an entry that has no ``objects``.

    Returns
    -------
    list of pathlib.Path
    """
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    by_cycle = {int(e["cycle"]): e for e in _select(trace, None)}
    paths = []
    for cycle, why in snapshot_cycles(trace):
        entry = by_cycle[cycle]
        objs = entry.get("objects")
        if objs is None:
            objs = objects or []
        paths.append(_snapshot(entry, objs, directory / f"snapshot_cycle{cycle:04d}.png", why))
    return paths


def plot_episode(episode, directory) -> list:
    """All figures of a run: the profile of the whole run and of each stage, the snapshots.

    Parameters
    ----------
    episode : eos_bridge.episode.api.Episode
        (anything with ``trace`` and ``objects``).
    directory : str or Path
        Created if missing.

    Returns
    -------
    list of pathlib.Path
        ``profile.png``, ``profile_info.png``, ``profile_grasp.png`` (each stage
        only if the run reached it), then the snapshots.
    """
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    trace = episode.trace
    extra = tuple((getattr(episode, "config", None) or {}).get("extra_agents") or ())
    paths = [execution_profile(trace, directory / "profile.png",
                               title="Agent Execution Profile", extra_agents=extra)]
    stages = {e.get("stage") for e in trace}
    for stage in ("info", "grasp"):
        if stage in stages:
            paths.append(execution_profile(trace, directory / f"profile_{stage}.png",
                                           title=f"Agent Execution Profile - {stage} Stage",
                                           cycles=stage, extra_agents=extra))
    paths.extend(snapshots(trace, directory, objects=episode.objects))
    return paths


# ---------------------------------------------------------------------------
# The contact-position map
# ---------------------------------------------------------------------------


def contact_map_figure(path) -> Path:
    """Draw the contact-position map (Figure 39 as read here) on a sphere's front view.

    The view is the hand's, looking along +x: screen-right is -y, up is +z.
    Rings 2-5 are the circles ``R sin(alpha)`` for alpha = 15, 30, 45, 60 degrees;
    sectors a-h are 45-degree wedges clockwise from 12 o'clock, each position at
    its wedge's centre.

    Returns
    -------
    pathlib.Path
    """
    plt = pyplot()
    path = Path(path)
    fig, ax = plt.subplots(figsize=(6.4, 6.4), dpi=120)
    try:
        ax.add_patch(plt.Circle((0, 0), 1.0, fill=False, color="k", linewidth=1.5))
        for ring, alpha in RING_POLAR_DEG.items():
            ax.add_patch(plt.Circle((0, 0), math.sin(math.radians(alpha)), fill=False,
                                    color="0.6", linestyle="--", linewidth=0.8))
            ax.text(math.sin(math.radians(alpha)) + 0.01, 0.012, f"{ring}: {alpha:g}°",
                    fontsize=6, color="0.4", ha="left", va="bottom")
        for k in range(8):  # wedge borders at 0, 45, ... degrees clockwise from 12 o'clock
            phi = math.radians(45.0 * k)
            ax.plot([0, math.sin(phi)], [0, math.cos(phi)], color="0.8", linewidth=0.6)
        for name in positions():
            dy, dz = front_offset(name, 1.0)
            sx = -dy  # screen-right is -y
            ax.plot(sx, dz, "o", color="tab:red" if name == "1" else "tab:blue", markersize=4)
            ax.annotate(name, (sx, dz), textcoords="offset points", xytext=(4, 3), fontsize=8)
        for s, phi in SECTOR_CENTRE_DEG.items():
            p = math.radians(phi)
            ax.text(1.1 * math.sin(p), 1.1 * math.cos(p), s, fontsize=11, ha="center",
                    va="center", weight="bold")
        ax.annotate("", xy=(1.32, -1.25), xytext=(1.0, -1.25),
                    arrowprops=dict(arrowstyle="->", color="k"))
        ax.text(1.16, -1.32, "-Y axis", ha="center", va="top", fontsize=9)
        ax.annotate("", xy=(-1.25, 1.32), xytext=(-1.25, 1.0),
                    arrowprops=dict(arrowstyle="->", color="k"))
        ax.text(-1.2, 1.16, "+Z", ha="left", va="center", fontsize=9)
        ax.set_xlim(-1.4, 1.4)
        ax.set_ylim(-1.4, 1.4)
        ax.set_aspect("equal")
        ax.axis("off")
        ax.set_title("SPHERE: Front View (seen from the hand, looking +x)\n"
                     "contact positions 1, 2a-5h (reading of Figure 39); "
                     "ring k at polar angle 15°(k-1)", fontsize=10)
        fig.tight_layout()
        fig.savefig(path)
    finally:
        plt.close(fig)
    return path
