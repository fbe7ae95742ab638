"""The jaw gripper's EOS (thesis Chapter 6) from Python: runs, Tables 15-17, figures.

:func:`run_jaw` runs the EOS of the parallel reconfigurable jaw gripper on one
object face and returns a :class:`JawRun` (or, with ``dual=True``, the dual EOS of
Section 6.5.1 as a :class:`DualJawRun`).  As for the hand, Python decides nothing:
the whole run is the Prolog goal ``jaw:jaw_episode(Setup, Outcome)`` (or
``jaw_dual:dual_episode/2``), and Python reads the result and the trace back.

:func:`jaw_tables` runs the nine faces of Section 6.3 and puts each result beside
the thesis's row of Tables 15-17 (success, cycles, discs tried).  The thesis's
cycle counts are reported, not calibrated to (design.md section 8); the faces,
pins and Rstep are documented in ``docs/jaw.md``.

The Prolog contract
-------------------
1. ``jaw:jaw_episode(Setup, Outcome)``: ``Setup`` a list of ``Key-Value`` pairs,
   ``face`` (a name), ``weights`` ``[Wd, Wo]``, ``max_cycles``; ``Outcome`` is
   ``grasp``, ``ended`` or ``cycle_limit``.
2. ``jaw:jaw_result_json(Json)`` and ``jaw:jaw_trace_json(Json)``: JSON strings.
3. ``jaw_dual:dual_episode(Setup, Outcome)`` (``grasp`` or ``no_grasp``), then
   ``jaw_dual:dual_result_json(Json)`` and ``jaw_dual:dual_trace_json(Side, Json)``;
   the face's edges come from ``jaw_faces:face/3``.

The figures (``plot``) draw the disc, its pins and the face at the cycle each disc
stops, like Figures 57-65: the cycle of the goal for the disc that reached it, and
for a disc that was dropped (or cut off by the cycle limit) the cycle at which it
came closest to the goal.  matplotlib is imported only when drawing (Agg backend).
"""

from __future__ import annotations

import json
import math
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from ..bridge import Compound, Var, engine
from ..checks.limits import MAX_CYCLES_MAX, ArgumentError, check_int, shown
from ..checks.paths import check_writable_file, write_into
from ..episode.api import check_weights
from ..plot import pyplot
from .faces import face_from_vertices

__all__ = [
    "FACES", "DUAL_FACES", "ALL_FACES", "THESIS", "JSON_KEYS",
    "JawRun", "DualJawRun", "run_jaw", "jaw_tables", "check_face", "check_max_cycles", "mirror_edges", "disc_radius",
]

#: The nine faces of Section 6.3 (Tables 15-17), in the tables' order.
FACES = ("triangle1", "triangle2", "triangle3", "square1", "square2", "square3",
         "pentagon1", "pentagon2", "pentagon3")

#: Faces without y-axis symmetry, for the dual EOS of Section 6.5.1.
DUAL_FACES = ("quad1",)

ALL_FACES = FACES + DUAL_FACES

#: Tables 15-17 (seed lines 4164-4166, 4305-4307, 4382-4384): the thesis's row of
#: each face.  631 is the cycle cap (line 4157).
THESIS = {
    "triangle1": {"table": 15, "success": False, "cycles": 631, "discs_tried": ["A", "C", "B", "D"]},
    "triangle2": {"table": 15, "success": True, "cycles": 340, "discs_tried": ["A", "C", "B"]},
    "triangle3": {"table": 15, "success": True, "cycles": 343, "discs_tried": ["A", "C", "B"]},
    "square1": {"table": 16, "success": True, "cycles": 33, "discs_tried": ["A"]},
    "square2": {"table": 16, "success": True, "cycles": 184, "discs_tried": ["A", "C"]},
    "square3": {"table": 16, "success": False, "cycles": 631, "discs_tried": ["A", "C", "B", "D"]},
    "pentagon1": {"table": 17, "success": False, "cycles": 631, "discs_tried": ["A", "C", "B", "D"]},
    "pentagon2": {"table": 17, "success": True, "cycles": 378, "discs_tried": ["A", "C", "B"]},
    "pentagon3": {"table": 17, "success": False, "cycles": 631, "discs_tried": ["A", "C", "B", "D"]},
}

#: The keys of ``eos jaw --json`` for a single EOS, in order.
JSON_KEYS = ("face", "shape", "side", "success", "outcome", "cycles", "discs_tried", "disc",
             "rotary_angle", "edge_contacts", "face_contacts", "distinct_edges", "contacts",
             "discs", "ratings", "thesis", "edges", "config", "wall_s")

_OUTCOMES = ("grasp", "ended", "cycle_limit")


def _engine():
    """The process's embedded Prolog (started on first use)."""
    return engine()


# ---------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------


def check_face(face) -> str:
    """``face`` if it names a face of :data:`ALL_FACES`; ``ArgumentError`` otherwise."""
    if not isinstance(face, str) or face not in ALL_FACES:
        raise ArgumentError("face", f"must be one of {', '.join(ALL_FACES)}, got {shown(face)}")
    return face


def check_max_cycles(value) -> int:
    """The jaw EOS's cycle limit, checked."""
    return check_int(value, "max_cycles", 1, MAX_CYCLES_MAX)


# ---------------------------------------------------------------------------
# Results
# ---------------------------------------------------------------------------


def _score(entry: dict) -> tuple:
    """How close one cycle came to the goal (2 edge and 1 face contacts)."""
    edges = len(entry["contacts"]["edge"])
    faces = len(entry["contacts"]["face"])
    return (min(edges, 2) + min(faces, 1), min(edges, 2), -entry["cycle"])


def disc_summaries(trace: list, discs_tried: list, success: bool) -> list:
    """What each disc did, in the order the discs acted.

    Each item: ``disc``, ``first_cycle`` and ``last_cycle`` (of its actions),
    ``end`` (``"grasp"``, ``"dropped"`` after its full turn, or ``"cut"`` by the
    cycle limit), and ``snapshot``: the cycle a figure shows (the goal's, else the
    cycle closest to the goal, the earliest on a tie) with its ``rotary_angle``,
    ``edge_contacts``, ``face_contacts`` and ``contacts``.
    """
    out = []
    for position, disc in enumerate(discs_tried):
        runs = [e for e in trace if e["disc"] == disc and e["action"] == "run"]
        dropped = any(e["disc"] == disc and e["action"] == "drop" for e in trace)
        last = position == len(discs_tried) - 1
        end = "grasp" if (last and success) else ("dropped" if dropped else "cut")
        snap = runs[-1] if end == "grasp" else max(runs, key=_score)
        out.append({
            "disc": disc,
            "first_cycle": runs[0]["cycle"],
            "last_cycle": runs[-1]["cycle"],
            "end": end,
            "snapshot": {
                "cycle": snap["cycle"],
                "rotary_angle": snap["rotary_angle"],
                "edge_contacts": len(snap["contacts"]["edge"]),
                "face_contacts": len(snap["contacts"]["face"]),
                "contacts": snap["contacts"],
            },
        })
    return out


@dataclass
class JawRun:
    """One run of the jaw gripper's EOS for one disc: the ``--json`` fields and the trace.

    Attributes
    ----------
    face : str
        The face's name (``"triangle1"`` ...).
    shape : list
        Its ``object:shape``, ``[regularity, parity]`` (Section 6.2.1).
    side : str
        ``"left"`` (the frontal view) or ``"right"`` (the mirror view, dual EOS only).
    outcome : str
        ``"grasp"`` (2 edge and 1 face contacts), ``"ended"`` (every disc dropped)
        or ``"cycle_limit"`` (631 by default, the thesis's cap).
    cycles : int
        Iterations of the controller (Listing 29), drop cycles included.
    discs_tried : list of str
        The discs in the order they acted (``["A", "C", "B"]``), which the ratings
        decide.
    disc : str or None
        The disc that acted last (the one that reached the goal, on success).
    rotary_angle : float
        Its angle (degrees) at its last action.
    edge_contacts, face_contacts : int
        How many pins touched an edge / the face at that action.
    distinct_edges : int
        How many different edges those edge contacts touch (Figure 59's caveat: two
        contacts on one edge do not constrain the face).
    contacts : dict
        ``{"edge": [{"pin", "point", "edges"}], "face": [{"pin", "point"}]}``.
    discs : list of dict
        Per disc: cycles, how it ended, and the snapshot a figure shows
        (:func:`disc_summaries`).
    ratings : dict
        Every agent's rating by Equation (2), by disc letter.
    thesis : dict or None
        The face's row of Tables 15-17 (``table``, ``success``, ``cycles``,
        ``discs_tried``); None for a face the thesis did not test.
    edges : list
        The face in Listing 25's form (as the left disc sees it).
    config : dict
        The jaw constants of ``prolog/params.pl`` and the run's weights.
    wall_s : float
        Wall-clock seconds of the Prolog run.
    trace : list of dict
        One entry per cycle: ``cycle``, ``action`` (``"run"``/``"drop"``), ``disc``,
        ``rotary_angle``, ``contacts``, ``ratings``.
    """

    face: str
    shape: list
    side: str
    outcome: str
    cycles: int
    discs_tried: list
    disc: Optional[str]
    rotary_angle: float
    edge_contacts: int
    face_contacts: int
    distinct_edges: int
    contacts: dict
    discs: list
    ratings: dict
    thesis: Optional[dict]
    edges: list
    config: dict
    wall_s: float
    trace: list = field(default_factory=list, repr=False)

    @property
    def success(self) -> bool:
        """True if the goal was reached (a cycle limit is never a success)."""
        return self.outcome == "grasp"

    def to_json(self) -> dict:
        """The ``eos jaw --json`` object (keys as :data:`JSON_KEYS`)."""
        out = {key: getattr(self, key) for key in JSON_KEYS}
        out["success"] = self.success
        return out

    def pins(self, disc: str) -> list:
        """The pin configuration ``[[phi, d], ...]`` of ``disc`` (``"A"`` ...)."""
        return self.config["jaw_pins"]["config" + disc]

    def plot(self, directory) -> list:
        """Draw each disc tried at its snapshot cycle, like Figures 57-65.

        Returns the list of PNG files written (one, ``jaw-<face>.png``).
        """
        return write_into(directory, lambda stage: plot_run(self, stage))

    def view(self, path) -> Path:
        """Write the run's viewer page (the disc, its pins and the face in 2D at each
        cycle, the disc execution profile, the discs' ratings), atomically."""
        from ..view import write_jaw_view

        check_writable_file("path", path)
        return write_jaw_view(self, path)["path"]


def _run_from_json(result: dict, trace: list, thesis: Optional[dict], wall_s: float,
                   face: str, edges: list, config: dict, shape: list) -> JawRun:
    if result.get("outcome") not in _OUTCOMES:
        raise RuntimeError(f"jaw: unknown outcome {result.get('outcome')!r}")
    return JawRun(
        face=face, shape=shape, side=result["side"], outcome=result["outcome"],
        cycles=result["cycles"], discs_tried=result["discs_tried"], disc=result["disc"],
        rotary_angle=result["rotary_angle"], edge_contacts=result["edge_contacts"],
        face_contacts=result["face_contacts"], distinct_edges=result["distinct_edges"],
        contacts=result["contacts"],
        discs=disc_summaries(trace, result["discs_tried"], result["outcome"] == "grasp"),
        ratings=result["ratings"], thesis=thesis, edges=edges, config=config,
        wall_s=wall_s, trace=trace)


@dataclass
class DualJawRun:
    """One run of the dual EOS (Section 6.5.1, Figure 66) on one face.

    Attributes
    ----------
    face : str
    outcome : str
        ``"grasp"`` if the high-level controller verified the combined grasp, else
        ``"no_grasp"``.
    verified : bool
        Both discs met the goal and together touch at least two different edges.
    combined_edges : list of int
        The edges (sides of the prism) the two discs touch together.
    left, right : JawRun
        Each disc's own EOS; the right disc's contacts are in its own (mirror) view.
    shortcut : dict or None
        What the single EOS would give the right disc, the left disc's agent and
        angle (-phi in the common frame, Section 6.2): ``disc``, ``rotary_angle``,
        ``edge_contacts``, ``face_contacts``, ``distinct_edges``, ``goal_met``,
        ``contacts``.  None if the left disc found nothing.
    wall_s : float
    """

    face: str
    outcome: str
    verified: bool
    combined_edges: list
    left: JawRun
    right: JawRun
    shortcut: Optional[dict]
    wall_s: float

    @property
    def success(self) -> bool:
        return self.verified

    @property
    def shortcut_holds(self) -> bool:
        """True if the single EOS's -phi for the right disc also meets the goal."""
        return bool(self.shortcut and self.shortcut["goal_met"])

    def to_json(self) -> dict:
        return {
            "face": self.face, "dual": True, "success": self.success, "outcome": self.outcome,
            "verified": self.verified, "combined_edges": self.combined_edges,
            "shortcut_holds": self.shortcut_holds, "shortcut": self.shortcut,
            "left": self.left.to_json(), "right": self.right.to_json(), "wall_s": self.wall_s,
        }

    def plot(self, directory) -> list:
        """Draw the two discs at their goals and the right disc under the shortcut."""
        return write_into(directory, lambda stage: plot_dual(self, stage))


def _face_data(eng, face: str):
    (_, edges, shape) = eng.once("jaw_faces", "face", face, Var(), Var())
    return edges, shape


def run_jaw(face: str = "square1", dual: bool = False, weights=(0.4, 0.6),
            max_cycles: int = 631, *, vertices=None, shape=None):
    """Run the jaw gripper's EOS on one face in the embedded Prolog.

    Parameters
    ----------
    face : str
        One of :data:`ALL_FACES`: ``"triangle1"`` ... ``"pentagon3"`` (Section 6.3)
        or ``"quad1"`` (no y-axis symmetry, for the dual EOS).
    dual : bool
        Run the dual EOS of Section 6.5.1 (one EOS per disc under a high-level
        controller) instead of the single EOS of Section 6.2.
    weights : (float, float)
        The rating weights ``(wd, wo)`` (default 0.4/0.6, Section 6.2.4).
    max_cycles : int
        The cycle cap, 1 to 10**7 (default 631, Tables 15-17); for the dual EOS,
        per disc.
    vertices : sequence of [x, y], optional
        A face of the user's own instead of a named one: its corners
        counter-clockwise round the disc's centre (see
        :func:`eos_bridge.jaw.faces.face_from_vertices`); ``face`` is then its name,
        which must not be one of :data:`ALL_FACES`.
    shape : [int, str], optional
        With ``vertices``: its ``[Regularity, Parity]`` (default: computed,
        :func:`eos_bridge.jaw.faces.face_shape`).

    Returns
    -------
    JawRun or DualJawRun

    Raises
    ------
    ValueError
        (an :class:`eos_bridge.episode.scene.ArgumentError`) naming the bad argument.
    eos_bridge.bridge.PrologError
        If the Prolog side raised an exception.
    """
    if vertices is None:
        face = check_face(face)
    elif not isinstance(face, str) or not face or face in ALL_FACES:
        raise ArgumentError("face", f"must name the face of the vertices, not one of the "
                                    f"thesis's faces, got {shown(face)}")
    w = check_weights(weights)
    n = check_max_cycles(max_cycles)

    if vertices is None:
        face_keys = [Compound("-", ("face", face))]
    else:
        own_edges, own_shape = face_from_vertices(vertices, shape)
        face_keys = [Compound("-", ("name", face)), Compound("-", ("edges", own_edges)),
                     Compound("-", ("shape", own_shape))]
    setup = face_keys + [Compound("-", ("weights", w)), Compound("-", ("max_cycles", n))]
    eng = _engine()
    edges, shape = _face_data(eng, face) if vertices is None else (own_edges, own_shape)
    thesis = THESIS.get(face)
    start = time.perf_counter()
    if not dual:
        (_, outcome) = eng.once("jaw", "jaw_episode", setup, Var())
        wall_s = time.perf_counter() - start
        (result_text,) = eng.once("jaw", "jaw_result_json", Var())
        (trace_text,) = eng.once("jaw", "jaw_trace_json", Var())
        result = json.loads(result_text)
        if result["outcome"] != outcome:
            raise RuntimeError(f"jaw: outcome {outcome!r} but result says {result['outcome']!r}")
        return _run_from_json(result, json.loads(trace_text), thesis, wall_s, face, edges,
                              result["config"], shape)
    (_, outcome) = eng.once("jaw_dual", "dual_episode", setup, Var())
    wall_s = time.perf_counter() - start
    (result_text,) = eng.once("jaw_dual", "dual_result_json", Var())
    result = json.loads(result_text)
    config = _config(eng, w)
    sides = {}
    for side in ("left", "right"):
        (_, trace_text) = eng.once("jaw_dual", "dual_trace_json", side, Var())
        sides[side] = _run_from_json(result[side], json.loads(trace_text), thesis, wall_s,
                                     face, edges, config, shape)
    return DualJawRun(face=face, outcome=outcome, verified=result["verified"],
                      combined_edges=result["combined_edges"], left=sides["left"],
                      right=sides["right"], shortcut=result["shortcut"], wall_s=wall_s)


def _config(eng, weights) -> dict:
    name, value = Var(), Var()
    (_, _, pairs) = eng.once("user", "findall", Compound("-", (name, value)),
                             Compound(":", ("params", Compound("param", (name, value)))), Var())
    config = {"weights": weights}
    for pair in pairs:
        key, val = pair.args
        if key.startswith("jaw_"):
            if isinstance(val, list) and val and isinstance(val[0], Compound) and val[0].name == "-":
                val = {item.args[0]: item.args[1] for item in val}
            config[key] = val
    return config


def jaw_tables(max_cycles: int = 631) -> list:
    """Tables 15-17: for each of the nine faces, our result beside the thesis's.

    Returns
    -------
    list of dict
        In the tables' order, one row per face: ``table`` (15, 16 or 17),
        ``face``, ``ours`` and ``thesis`` (each ``{"success", "cycles",
        "discs_tried"}``), ``ours`` also with ``distinct_edges``, ``edge_contacts``
        and ``face_contacts`` of the goal, and ``agrees`` (``{"success",
        "discs_tried", "cycles"}``, booleans).
    """
    rows = []
    for face in FACES:
        run = run_jaw(face, max_cycles=max_cycles)
        thesis = THESIS[face]
        ours = {"success": run.success, "cycles": run.cycles, "discs_tried": run.discs_tried,
                "edge_contacts": run.edge_contacts, "face_contacts": run.face_contacts,
                "distinct_edges": run.distinct_edges}
        rows.append({
            "table": thesis["table"], "face": face, "ours": ours,
            "thesis": {k: thesis[k] for k in ("success", "cycles", "discs_tried")},
            "agrees": {"success": run.success == thesis["success"],
                       "discs_tried": run.discs_tried == thesis["discs_tried"],
                       "cycles": run.cycles == thesis["cycles"]},
        })
    return rows


def tables_markdown(rows: list) -> str:
    """Tables 15-17 as a Markdown table, ours beside the thesis's."""
    def yn(value):
        return "yes" if value else "no"

    lines = ["| Table | Face | Success (ours / thesis) | Cycles (ours / thesis) "
             "| Discs tried (ours / thesis) | Distinct edges (ours) |",
             "|---|---|---|---|---|---|"]
    for row in rows:
        o, t = row["ours"], row["thesis"]
        lines.append(f"| {row['table']} | {row['face']} | {yn(o['success'])} / {yn(t['success'])} "
                     f"| {o['cycles']} / {t['cycles']} | {', '.join(o['discs_tried'])} / "
                     f"{', '.join(t['discs_tried'])} | "
                     f"{o['distinct_edges'] if o['success'] else '-'} |")
    return "\n".join(lines)


# ---------------------------------------------------------------------------
# Figures
# ---------------------------------------------------------------------------


def mirror_edges(edges: list) -> list:
    """The right disc's edges: the left's mirrored in the jaw's plane of symmetry."""
    return [[[-a[0], a[1]], [-b[0], b[1]]] for a, b in edges]


def _pin_points(pins: list, angle: float) -> list:
    out = []
    for phi, d in pins:
        a = math.radians(phi + angle)
        out.append((d * math.cos(a), d * math.sin(a)))
    return out


def _draw_disc(ax, edges: list, pins: list, angle: float, contacts: dict, title: str,
               note: str, radius: float) -> None:
    """One panel: the face, the disc's rim, its pins (edge, face or no contact)."""
    plt = pyplot()
    xs = [e[0][0] for e in edges] + [edges[0][0][0]]
    ys = [e[0][1] for e in edges] + [edges[0][0][1]]
    ax.fill(xs, ys, color="0.85", zorder=1)
    ax.plot(xs, ys, color="k", lw=1.5, zorder=2)
    ax.add_patch(plt.Circle((0, 0), radius, fill=False, ls="--", color="0.5", zorder=2))
    edge_pins = {tuple(c["pin"]) for c in contacts["edge"]}
    face_pins = {tuple(c["pin"]) for c in contacts["face"]}
    for pin, (x, y) in zip(pins, _pin_points(pins, angle)):
        key = tuple(pin)
        if key in edge_pins:
            ax.plot(x, y, "o", ms=9, mfc="tab:red", mec="k", zorder=4)
        elif key in face_pins:
            ax.plot(x, y, "o", ms=9, mfc="tab:green", mec="k", zorder=4)
        else:
            ax.plot(x, y, "o", ms=9, mfc="white", mec="k", zorder=4)
    lim = max(3.0, max(abs(v) for e in edges for p in e for v in p) + 0.3)
    ax.set_xlim(-lim, lim)
    ax.set_ylim(-lim, lim)
    ax.set_aspect("equal")
    ax.set_xlabel("x-axis")
    ax.set_ylabel("y-axis")
    ax.set_title(title)
    ax.text(0.03, 0.03, note, transform=ax.transAxes, fontsize=9)


def disc_radius(config: dict) -> float:
    """The disc's drawn radius: its farthest pin, and a margin."""
    return max(d for pins in config["jaw_pins"].values() for _, d in pins) + 0.2


def plot_run(run: JawRun, directory) -> Path:
    """``jaw-<face>.png``: each disc tried at its snapshot cycle (Figures 57-65)."""
    plt = pyplot()
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    n = len(run.discs)
    cols = 1 if n == 1 else 2
    rows = (n + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(4.2 * cols, 4.2 * rows), squeeze=False)
    radius = disc_radius(run.config)
    edges = run.edges if run.side == "left" else mirror_edges(run.edges)
    for ax, disc in zip(axes.flat, run.discs):
        snap = disc["snapshot"]
        note = (f"Cycle #{snap['cycle']}  {snap['rotary_angle']:.1f}°  "
                f"{snap['edge_contacts']} edge, {snap['face_contacts']} face ({disc['end']})")
        _draw_disc(ax, edges, run.pins(disc["disc"]), snap["rotary_angle"], snap["contacts"],
                   f"Disc {disc['disc']}", note, radius)
    for ax in list(axes.flat)[n:]:
        ax.axis("off")
    verdict = f"yes, {run.cycles} cycles" if run.success else f"no, {run.cycles} cycles"
    fig.suptitle(f"{run.face}: {verdict} (discs {', '.join(run.discs_tried)})")
    fig.tight_layout()
    path = directory / f"jaw-{run.face}.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path


def plot_dual(run: DualJawRun, directory) -> Path:
    """``jaw-dual-<face>.png``: the left disc, the right disc, the shortcut (Figure 66)."""
    plt = pyplot()
    directory = Path(directory)
    directory.mkdir(parents=True, exist_ok=True)
    fig, axes = plt.subplots(1, 3, figsize=(12.6, 4.4), squeeze=False)
    radius = disc_radius(run.left.config)
    for ax, side in zip(axes.flat, (run.left, run.right)):
        edges = side.edges if side.side == "left" else mirror_edges(side.edges)
        if side.discs:
            snap = side.discs[-1]["snapshot"]
            disc = side.discs[-1]["disc"]
            note = (f"Cycle #{snap['cycle']}  {snap['rotary_angle']:.1f}°  "
                    f"{snap['edge_contacts']} edge, {snap['face_contacts']} face")
            _draw_disc(ax, edges, side.pins(disc), snap["rotary_angle"], snap["contacts"],
                       f"{side.side} disc EOS: disc {disc}", note, radius)
    ax = axes.flat[2]
    if run.shortcut:
        s = run.shortcut
        note = (f"{s['rotary_angle']:.1f}°  {s['edge_contacts']} edge, {s['face_contacts']} "
                f"face: goal {'met' if s['goal_met'] else 'not met'}")
        _draw_disc(ax, mirror_edges(run.left.edges), run.left.pins(s["disc"]), s["rotary_angle"],
                   s["contacts"], f"right disc, single EOS's -phi: disc {s['disc']}", note, radius)
    else:
        ax.axis("off")
    fig.suptitle(f"dual EOS on {run.face}: "
                 f"{'verified' if run.verified else 'not verified'}, edges "
                 f"{run.combined_edges}")
    fig.tight_layout()
    path = directory / f"jaw-dual-{run.face}.png"
    fig.savefig(path, dpi=90)
    plt.close(fig)
    return path
