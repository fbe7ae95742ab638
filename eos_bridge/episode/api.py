"""The Python API: run one EOS episode and read back its result and trace.

:func:`run_episode` validates its arguments, builds the initial condition
(:func:`eos_bridge.episode.scene.initial_scene`), hands it to the Prolog side and returns an
:class:`Episode`.  Python never decides which agent runs: the whole cycle loop is
the Prolog goal ``eos:episode(Setup, Outcome)`` (design.md §1).

The Prolog contract
-------------------
1. ``eos:eos_reset`` (through :meth:`Engine.reset`), then
   ``eos:episode(Setup, Outcome)``.  ``Setup`` is a list of ``Key-Value`` pairs:
   ``env`` (the object terms), ``wrist`` ``[X, Y, Z]``, ``angles``
   ``[[f1], [f2], [f3]]``, ``finger``, ``contact`` ``[X, Y, Z]``, ``weights``
   ``[Wd, Wo]`` (or ``[Wd, Wo, Wl]``), ``seed``, ``max_cycles``, ``params``
   (overrides of params.pl), optionally ``learned`` (a table file), ``context-true``
   and ``extra_agents`` (agents from outside the package), ``trace`` (``none``: no
   per-cycle snapshot, the default of :func:`run_episode`; ``memory``: kept for
   ``trace_json``; ``file(Path)``: streamed as JSON lines) and optionally
   ``progress-true``.  ``Outcome`` is ``tip_grasp``, ``ended`` or
   ``cycle_limit``.
2. ``eos:result_json(Json)``: a string holding the result object (outcome,
   cycles, executions, final, estimated_shapes, config).
3. ``eos:trace_json(Json)``: a string holding the list of per-cycle entries
   (asked only with ``trace=True`` and no ``trace_file``).
"""

from __future__ import annotations

import json
import math
import numbers
import sys
import time
from collections.abc import Iterable, Mapping, Set
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Optional

import numpy as np

from ..bridge import Compound, Var, engine
from ..checks.limits import MAX_CYCLES_MAX, SEED_MAX, check_int, shown
from ..checks.paths import Outputs, atomic_open, check_writable_file, write_into
from ..quality.acceptance import merge
from ..quality.measures import final_quality
from .calibrations import with_calibration
from .extensions import agents_dirs, load_agents_dirs
from .learned import check_table
from .overrides import override_terms, validate_overrides
from .scene import ArgumentError, Scene, initial_scene

__all__ = ["run_episode", "Episode", "validate_run", "check_weights", "check_learned",
           "episode_from_json", "loads_result", "with_constants", "run_prepared",
           "OUTCOMES", "AGENTS", "JSON_KEYS"]

#: The three ends of a run (design.md §4, §6).
OUTCOMES = ("tip_grasp", "ended", "cycle_limit")

#: The eleven agents of Table 2 (seed line 1062).
AGENTS = ("finger1", "finger2", "finger3", "wrist", "ep3", "tip",
          "ep1_set", "ep1", "post_shape", "orientation", "end")

#: The keys of the ``--json`` object, in order (design.md §6).
JSON_KEYS = ("outcome", "success", "cycles", "executions", "final", "estimated_shapes",
             "objects", "config", "seed", "wall_s")

_RESULT_KEYS = ("outcome", "cycles", "executions", "final", "estimated_shapes", "config")


def _engine():
    """The process's embedded Prolog (started on first use); tests replace this."""
    return engine()


# ---------------------------------------------------------------------------
# Validation
# ---------------------------------------------------------------------------


def check_weights(weights) -> list:
    """``weights`` as two or three floats (wd, wo[, wl]), each >= 0, summing to 1; ArgumentError otherwise."""
    message = (f"must be two numbers (wd, wo) or three (wd, wo, wl), each >= 0, summing to 1, "
               f"got {shown(weights)}")
    if isinstance(weights, (str, bytes, Mapping, Set)) or not isinstance(weights, Iterable):
        raise ArgumentError("weights", message)  # a dict or set has no order: which is wd?
    items = list(weights)
    if len(items) not in (2, 3) or any(isinstance(v, (bool, np.bool_))
                                       or not isinstance(v, numbers.Real) for v in items):
        raise ArgumentError("weights", message)
    try:
        values = [float(v) for v in items]
    except OverflowError:
        raise ArgumentError("weights", message) from None
    if not all(math.isfinite(v) and v >= 0 for v in values):
        raise ArgumentError("weights", message)
    if abs(sum(values) - 1.0) > 1e-9:
        terms = " + ".join(f"{v:g}" for v in values)
        raise ArgumentError("weights", f"must sum to 1, got {terms} = {sum(values):.12g}")
    return values


def _integer(value, name: str, minimum: int, maximum: int) -> int:
    return check_int(value, name, minimum, maximum)


def validate_run(shape=None, radius=30.0, axis="z", length=None, center=None, case=None,
                 finger=None, position="1", weights=(0.30, 0.70), seed=0, max_cycles=2000,
                 *, allow_other_contacts=False) -> tuple:
    """Check every argument of :func:`run_episode` and build its scene; start no Prolog.

    Returns
    -------
    (Scene, dict)
        The initial condition and the run's parameters (``weights`` as a list,
        ``seed`` and ``max_cycles`` as ints, and the scene's description).

    Raises
    ------
    eos_bridge.episode.scene.ArgumentError
        (a ``ValueError``) naming the first bad argument.
    """
    w = check_weights(weights)
    s = _integer(seed, "seed", 0, SEED_MAX)
    n = _integer(max_cycles, "max_cycles", 1, MAX_CYCLES_MAX)
    scene = initial_scene(shape=shape, radius=radius, axis=axis, length=length, center=center,
                          case=case, finger=finger, position=position,
                          allow_other_contacts=allow_other_contacts)
    params = {
        "shape": scene.shape, "radius": scene.radius, "axis": scene.axis,
        "length": scene.length, "center": None if center is None else [float(v) for v in center],
        "case": scene.case, "finger": scene.finger, "position": scene.position,
        "weights": w, "seed": s, "max_cycles": n,
        "allow_other_contacts": bool(allow_other_contacts),
    }
    return scene, params


def setup_terms(scene: Scene, weights, seed: int, max_cycles: int,
                overrides: Optional[dict] = None, learned: Optional[str] = None,
                context: bool = False, extra_agents=(), *, trace: Any = "memory",
                progress: bool = False, detail: bool = False) -> list:
    """The ``Setup`` argument of ``eos:episode/2``: a list of ``Key-Value`` pairs.

    ``overrides`` (from :func:`eos_bridge.episode.overrides.validate_overrides`) becomes
    the ``params`` entry: constants of ``params.pl`` changed for this run.
    ``learned`` (a table file, Equation 24) and ``context`` add the ``learned``
    and ``context`` entries, only when given (see :mod:`eos_bridge.learning.credit`).
    ``extra_agents`` (from :func:`eos_bridge.episode.extensions.load_agents_dirs`) are
    agents from outside the package, added to this run's ``agents`` list.
    ``trace`` is ``"memory"``, ``"none"`` or a path (the ``file(Path)`` trace,
    streamed as the cycles run); ``progress`` asks for a progress line on
    standard error once the run has taken 5 s; ``detail`` adds the ``detail``
    entry (the viewer's sub-ratings and estimated shapes in every trace entry).
    """
    pairs = [
        ("env", scene.env),
        ("wrist", list(scene.wrist)),
        ("angles", [list(scene.angles[f]) for f in (1, 2, 3)]),
        ("finger", int(scene.finger)),
        ("contact", list(scene.contact)),
        ("weights", [float(v) for v in weights]),
        ("seed", int(seed)),
        ("max_cycles", int(max_cycles)),
        ("params", override_terms(overrides or {})),
        ("trace", trace if trace in ("memory", "none") else Compound("file", (str(trace),))),
    ]
    if learned is not None:
        pairs.append(("learned", str(learned)))
    if context:
        pairs.append(("context", True))
    if extra_agents:
        pairs.append(("extra_agents", [str(a) for a in extra_agents]))
    if progress:
        pairs.append(("progress", "true"))
    if detail:
        pairs.append(("detail", "true"))
    return [Compound("-", (key, value)) for key, value in pairs]


# ---------------------------------------------------------------------------
# The episode
# ---------------------------------------------------------------------------


@dataclass
class Episode:
    """The result of one run: the ``--json`` fields as attributes, and the trace.

    Attributes
    ----------
    outcome : str
        ``"tip_grasp"``, ``"ended"`` or ``"cycle_limit"``.
    cycles : dict
        ``{"info": n, "grasp": n, "total": n}``.
    executions : dict
        How often each of the eleven agents executed.
    final : dict
        The final contacts (``finger``, ``link``, ``point``, ``tip``), the grasp
        triangle's angles (degrees, or None), ``plane_offset``,
        ``plane_offset_max`` and ``active_closure``.
    estimated_shapes : list of dict
        ``{"shape", "params", "confidence"}`` per estimated shape.
    objects : list
        The scene's objects (the initial ``env``).
    config : dict
        Every constant the Prolog side reported, plus the run's parameters
        (shape, radius, axis, length, center, case, finger, position, weights,
        seed, max_cycles).
    seed : int
    wall_s : float
        Wall-clock seconds of the Prolog run (engine start-up excluded).
    trace : list of dict
        One entry per cycle (cycle, stage, agent, ratings, wrist, angles,
        contacts, objects).
    scene : Scene
        The initial condition.
    """

    outcome: str
    cycles: dict
    executions: dict
    final: dict
    estimated_shapes: list
    objects: list
    config: dict
    seed: int
    wall_s: float
    trace: list = field(default_factory=list, repr=False)
    scene: Optional[Scene] = field(default=None, repr=False)

    @property
    def success(self) -> bool:
        """True if the run ended in a tip grasp (a cycle limit is never a success)."""
        return self.outcome == "tip_grasp"

    def to_json(self) -> dict:
        """The design.md §6 object, JSON-ready (``json.dumps`` it), keys in order."""
        return {
            "outcome": self.outcome,
            "success": self.success,
            "cycles": self.cycles,
            "executions": self.executions,
            "final": self.final,
            "estimated_shapes": self.estimated_shapes,
            "objects": self.objects,
            "config": self.config,
            "seed": self.seed,
            "wall_s": self.wall_s,
        }

    def write_trace(self, path) -> Path:
        """Write the trace as JSON lines, one per cycle, atomically; returns the path."""
        path = Path(path)
        with atomic_open(path) as out:
            for entry in self.trace:
                out.write(json.dumps(entry, separators=(",", ":")) + "\n")
        return path

    def plot(self, directory) -> list:
        """Write the execution profiles and the snapshots into ``directory``, as one set.

        The figures are drawn into a temporary folder beside ``directory`` and
        moved in only when all are drawn (:func:`eos_bridge.checks.paths.write_into`).

        Returns
        -------
        list of pathlib.Path
            The PNG files written (see :func:`eos_bridge.plot.episode.plot_episode`).

        Raises
        ------
        ValueError
            If the episode kept no trace (run it with ``trace=True``): the
            figures are drawn from the trace.
        """
        from ..plot import plot_episode

        if not self.trace:
            raise ValueError("the episode kept no trace to plot: run it with trace=True")

        return write_into(directory, lambda stage: plot_episode(self, stage))

    def view(self, path) -> Path:
        """Write the episode's viewer page, one HTML file that works offline, atomically.

        The page (:func:`eos_bridge.view.write_view`) shows the hand and the
        objects at each cycle in 3D, a cycle slider, the agent execution
        profile and every agent's ratings.  Run the episode with
        ``trace=True, detail=True`` for the sub-ratings and the estimated
        shapes; without ``detail`` the page shows the ratings alone.

        Returns
        -------
        pathlib.Path

        Raises
        ------
        ValueError
            If the episode kept no trace, or ``path`` cannot be written (an
            :class:`eos_bridge.episode.scene.ArgumentError` naming ``path``).
        eos_bridge.view.ViewerUnavailable
            If plotly (the ``view`` extra) is not installed.
        """
        from ..view import write_view

        check_writable_file("path", path)
        return write_view(self, path)["path"]


@contextmanager
def atomic_path(path):
    """A temporary path beside ``path`` to write; renamed to ``path`` on success.

    On an exception the temporary file is removed and ``path`` is left as it was
    (:class:`eos_bridge.checks.paths.Outputs`).
    """
    with Outputs() as out:
        yield str(out.file(path))


def read_trace(path) -> list:
    """The trace entries of a JSON-lines trace file (``--trace FILE``)."""
    with open(path, encoding="utf-8") as lines:
        return [json.loads(line) for line in lines if line.strip()]


def loads_result(text: Any, what: str) -> Any:
    """The JSON value of a result text that a Prolog call returned; RuntimeError if it is not one."""
    if not isinstance(text, str):
        raise RuntimeError(f"eos:{what}/1 returned {type(text).__name__}, not a JSON string")
    try:
        return json.loads(text)
    except json.JSONDecodeError as exc:
        raise RuntimeError(f"eos:{what}/1 returned text that is not JSON: {exc}") from exc


def episode_from_json(result: dict, trace: list, scene: Scene, params: dict,
                      wall_s: float, outcome: Optional[str] = None) -> Episode:
    """Assemble an :class:`Episode` from the Prolog side's two JSON documents.

    Parameters
    ----------
    result : dict
        The object of ``eos:result_json/1``.
    trace : list
        The list of ``eos:trace_json/1``.
    scene : Scene
    params : dict
        The run's parameters (from :func:`validate_run`).
    wall_s : float
    outcome : str, optional
        The outcome atom of ``eos:episode/2``; it must agree with ``result``.

    Raises
    ------
    RuntimeError
        If the documents break the contract (a missing key, an unknown outcome,
        two outcomes that disagree).
    """
    if not isinstance(result, dict):
        raise RuntimeError("eos:result_json/1 is not a JSON object")
    missing = [k for k in _RESULT_KEYS if k not in result]
    if missing:
        raise RuntimeError(f"eos:result_json/1 lacks {', '.join(missing)}")
    if result["outcome"] not in OUTCOMES:
        raise RuntimeError(f"unknown outcome {result['outcome']!r}; expected one of {OUTCOMES}")
    if outcome is not None and outcome != result["outcome"]:
        raise RuntimeError(f"eos:episode/2 says {outcome!r} but eos:result_json/1 says "
                           f"{result['outcome']!r}")
    if not isinstance(trace, list):
        raise RuntimeError("eos:trace_json/1 is not a JSON list")
    config = dict(result["config"] or {})
    config.update(params)
    final = dict(result["final"])
    if "objects" in final and "mu" in config:
        final["quality"] = final_quality(final, config["mu"])  # design.md §9: on the true object
    return Episode(
        outcome=result["outcome"],
        cycles=dict(result["cycles"]),
        executions=dict(result["executions"]),
        final=final,
        estimated_shapes=list(result["estimated_shapes"]),
        objects=scene.env,
        config=config,
        seed=int(params["seed"]),
        wall_s=float(wall_s),
        trace=trace,
        scene=scene,
    )


def check_learned(learned, weights) -> Optional[str]:
    """The checked table file of a run, or None; raise ``ArgumentError("learned", ...)``."""
    if learned is None:
        if len(weights) == 3 and weights[2] > 0:
            raise ArgumentError("learned", "a table is needed when the learned weight wl > 0 "
                                           "(write one with eos learn)")
        return None

    check_table(learned)
    return str(Path(learned).resolve())


def run_episode(shape=None, radius=30.0, axis="z", length=None, center=None, case=None,
                finger=None, position="1", weights=(0.30, 0.70), seed=0, max_cycles=2000,
                *, allow_other_contacts=False, params=None, trace=False,
                trace_file=None, learned=None, context=False, agents_dir=None,
                closure=None, detail=False, calibration=None) -> Episode:
    """Run one EOS episode in the embedded Prolog.

    Parameters
    ----------
    shape : {"sphere", "cylinder"}, optional
        The object (default ``"sphere"``, or the case's primary).
    radius : float, optional
        Its radius, 0.01 to 1000 (default 30; :mod:`eos_bridge.checks.limits` gives every range).
    axis : {"z", "y", "x"}, optional
        A cylinder's axis (default ``"z"``, standing; ``"x"`` has no contact
        position, see :mod:`eos_bridge.episode.scene`).
    length : float, optional
        A cylinder's length, 0.01 to 10000 (default 80); refused for a sphere by
        ``eos run``, ignored here.
    center : sequence of 3 numbers, optional
        The object's centre, each coordinate within 10000 of the origin
        (default: the wrist at the origin, the object placed to touch the fingertip).
    case : str, optional
        A composite object, ``"sphere-I"`` ... ``"cylinder-V"`` (Figures 33, 36).
    finger : {1, 2, 3}, optional
        The finger in initial contact (default 3; 2 for a case).
    position : str, optional
        Its contact position on the map of Figure 39 (default ``"1"``).
    weights : (float, float) or (float, float, float), optional
        ``(wd, wo)`` or ``(wd, wo, wl)``, each >= 0, summing to 1 (default
        ``(0.30, 0.70)``, Section 5); ``wl`` weighs the learned sub-rating of
        Equation (24), and ``wl = 0`` gives the run of ``(wd, wo)``.
    seed : int, optional
        Seed of the EP1 measurement noise, 0 to 2**32 - 1.
    max_cycles : int, optional
        The cycle limit, 1 to 10**7; reaching it is the outcome ``"cycle_limit"``.
    allow_other_contacts : bool, optional
        Accept a start where the object also touches another finger (see
        :func:`eos_bridge.episode.scene.initial_scene`).
    params : dict, optional
        Constants of ``prolog/params.pl`` changed for this run only, e.g.
        ``{"ep1_noise": 0}`` (see :mod:`eos_bridge.episode.overrides`).  They are in
        the result's ``config`` and, as given, in ``config["overrides"]``.
    trace : bool, optional
        Keep the trace (one entry per cycle) in memory, as ``Episode.trace``.
        Default False: no per-cycle snapshot is taken at all (``Episode.trace``
        is empty, unless ``context`` is true); the result needs none.
    trace_file : path, optional
        Stream the trace to this file as JSON lines while the cycles run, written
        atomically (a temporary file in the same folder, renamed at the end);
        nothing of it is kept in memory (``Episode.trace`` stays empty unless
        ``trace`` is also true, then it is read back from the file).

    learned : str or path, optional
        A table of learned sub-ratings (``learned(Agent, Context, Value)``
        facts, written by ``eos learn``); needed when ``wl > 0``.  It is checked
        before the run (a bad one raises naming its file and line) and named in
        ``config["learned"]``.
    context : bool, optional
        Record in every trace entry the learned context in which its agent was
        chosen (``entry["context"]``; :mod:`eos_bridge.learning.credit`).  It changes
        no decision.  The context is what the learner reads, so ``context=True``
        keeps the trace as with ``trace=True`` (read back from ``trace_file``
        if one is given).
    agents_dir : path or list of paths, optional
        Directories of agent files from outside the package (Listing 1's
        clauses and an ``agents:extra_agent/3`` declaration each, see
        :mod:`eos_bridge.episode.extensions`); their agents join this run's list, after
        the thesis's, and appear in ``executions`` and
        ``config["extra_agents"]``.
    closure : {"thesis", "epsilon:E", "physics"}, optional
        Beyond the thesis (issue 12, :mod:`eos_bridge.quality.acceptance`): what the
        grasp stage asks besides the thesis's active-closure test before the
        goal is reached.  ``"thesis"`` (the default) nothing; ``"epsilon:E"``
        (0 < E <= 1) the Ferrari-Canny epsilon of the contacts on the estimated
        shape >= E; ``"physics"`` the MuJoCo check holding the true object.  It
        sets the constants ``closure_acceptance`` and ``closure_epsilon``
        (in ``config`` and ``config["overrides"]``).
    detail : bool, optional
        Record in every trace entry what the episode viewer shows besides the
        default trace (:mod:`eos_bridge.view`): ``subratings``, each agent's
        ``[default, opportunistic]`` sub-ratings as its cycle rated it (the
        agents whose pre-condition failed too), and ``estimated``, the
        estimated shapes at the end of the cycle.  It changes no decision,
        and implies nothing about keeping the trace (give ``trace`` or
        ``trace_file``).
    calibration : str or path, optional
        A named calibration or a calibration file (``eos calibrate``,
        :mod:`eos_bridge.calibration`): its overrides of ``params.pl`` apply
        beneath ``params`` (an explicit override wins).  Default None: the
        uncalibrated model of ``prolog/params.pl``.

    A run on a terminal that takes over 5 s shows a progress line on standard error.

    Returns
    -------
    Episode

    Raises
    ------
    ValueError
        (an :class:`eos_bridge.episode.scene.ArgumentError`) naming the bad argument.
    eos_bridge.bridge.PrologError
        If the Prolog side raised an exception.
    """
    scene, run_params = validate_run(shape, radius, axis, length, center, case, finger, position,
                                 weights, seed, max_cycles,
                                 allow_other_contacts=allow_other_contacts)


    if calibration is not None:
        params = with_calibration(calibration, params)
    run_params["overrides"] = validate_overrides(merge(params, closure))
    table = check_learned(learned, run_params["weights"])
    if table is not None:
        run_params["learned"] = table
    if context:
        run_params["context"] = True
    agents_dirs(agents_dir)                      # checked before anything loads
    run_params["extra_agents"] = load_agents_dirs(agents_dir)
    return run_scene(scene, run_params, trace=trace or bool(context), trace_file=trace_file,
                     detail=bool(detail))


def run_scene(scene: Scene, run_params: dict, *, trace=False, trace_file=None,
              detail=False) -> Episode:
    """:func:`run_episode` on a built scene and validated parameters (see it).

    ``run_params`` may hold ``learned`` (a checked table file), ``context`` and
    ``extra_agents``, as :func:`run_episode` sets them.
    """
    progress = _on_terminal()
    extra = (run_params.get("learned"), bool(run_params.get("context")),
             run_params.get("extra_agents") or ())
    eng = _engine()
    if trace_file is not None:
        with atomic_path(trace_file) as temporary:
            setup = setup_terms(scene, run_params["weights"], run_params["seed"],
                                run_params["max_cycles"], run_params["overrides"], *extra,
                                trace=temporary, progress=progress, detail=detail)
            outcome, wall_s = run_prepared(eng, setup)
        entries = read_trace(trace_file) if trace else []
    else:
        setup = setup_terms(scene, run_params["weights"], run_params["seed"],
                            run_params["max_cycles"], run_params["overrides"], *extra,
                            trace="memory" if trace else "none", progress=progress,
                            detail=detail)
        outcome, wall_s = run_prepared(eng, setup)
        entries = None
    result_text, constants_text = eng.once("eos", "result_json", Var(), Var())
    if entries is None:
        if trace:
            (trace_text,) = eng.once("eos", "trace_json", Var())
            entries = loads_result(trace_text, "trace_json")
        else:
            entries = []
    return episode_from_json(with_constants(loads_result(result_text, "result_json"), constants_text),
                             entries, scene, run_params, wall_s, outcome)


def with_constants(result: Any, constants_text: Any) -> Any:
    """``result`` of ``eos:result_json/2`` with its ``config`` completed by the
    constants: the keys in standard order, as json_write_dict/3 writes a dict's,
    so that it is ``eos:result_json/1``'s object, key order included (tested)."""
    if not isinstance(result, dict) or not isinstance(result.get("config"), dict):
        return result  # episode_from_json names what is wrong
    merged = loads_result(constants_text, "result_json")  # parsed anew: a result owns its values
    if not isinstance(merged, dict):
        raise RuntimeError("eos:result_json/2's constants are not a JSON object")
    merged.update(result["config"])
    result["config"] = {key: merged[key] for key in sorted(merged)}
    return result


def _on_terminal() -> bool:
    try:
        return sys.stderr.isatty()
    except (AttributeError, ValueError):
        return False


def run_prepared(eng, setup) -> tuple:
    """Reset the engine and run one episode of built setup terms: ``(outcome, wall_s)``."""
    start = time.perf_counter()
    eng.reset()
    (_, outcome) = eng.once("eos", "episode", setup, Var())
    return outcome, time.perf_counter() - start
