"""``eos reproduce``: every Chapter 5 experiment rerun and set beside the thesis.

Chapter 5 of the thesis (seed lines 2687-3650) runs six experiments; this module
reruns them all (issue 4):

============  ==========================================================  ======
name          what                                                        runs
============  ==========================================================  ======
behaviour     the baseline and its figures (Figures 24-29, Section 5.1)   1
table8        sphere and cylinder, radius 10.0 ... 37.5 step 2.5, and 40  26
complex       sphere-I ... sphere-V, cylinder-I ... cylinder-V (5.2.2)    10
table9        finger 1, 2, 3 at position 1, sphere and cylinder (5.3.1)   6
positions     the whole contact-position map, finger 2 and finger 3       66
table12       Wd = 0.00 ... 1.00 step 0.05, Wo = 1 - Wd (Section 5.4)     21
============  ==========================================================  ======

Every run is the baseline (sphere r 30, finger 3 at position 1, weights
0.30/0.70, seed 0) but for what its experiment varies, with a cycle limit of
:data:`MAX_CYCLES` so that a run that never ends ("unstable", Section 5.4) shows
as ``cycle_limit``.  The ``positions`` runs accept a start where another finger
already touches the object (``allow_other_contacts=True``): the thesis ran those
double-contact starts (``docs/contact-map.md``); a position whose scene is still
refused is recorded with the result ``{"outcome": "refused", "reason": ...}``.

The runs are spread over worker processes (``spawn``), each with its own embedded
engine; the parent never starts Prolog.  What is written into ``DIR``:

* ``results.json``: one record ``{"experiment", "params", "result"}`` per run,
  ``params`` with ``eos run``'s option names and ``result`` the ``eos run --json``
  object, sorted by :func:`record_key` (experiment name, then parameters), the
  same whatever ``--jobs``;
* ``findings.json``: :func:`findings` of those records, the verdict on each claim
  Sections 5.1-5.5 make in words;
* ``report.md`` with its PNG figures beside it (the behaviour figures in
  ``DIR/behaviour/``).

:func:`findings` is a pure function of the records, so the verdicts can be
recomputed from ``results.json`` alone (``tests/test_reproduce.py`` does).  The
model's constants are calibrated on the baseline only (design.md §8); nothing
here tunes anything, and a disagreement is reported as it comes out.
"""

from __future__ import annotations

import json
import math
import os
import shutil
import sys
import time
from collections import Counter
from pathlib import Path
from typing import Iterable, Optional

__all__ = [
    "EXPERIMENTS",
    "MAX_CYCLES",
    "plan",
    "record_key",
    "findings",
    "write_report",
    "reproduce",
    "main_reproduce",
]

#: The experiments, in the order of Chapter 5.
EXPERIMENTS = ("behaviour", "table8", "complex", "table9", "positions", "table12", "jaw")

#: The cycle limit of every run: far above any grasp seen (the thesis's largest
#: total is about 930), so a run that reaches it is one that never ends.
MAX_CYCLES = 2000

#: The baseline (Section 5.1, seed lines 2701-2716): what every run starts from.
BASELINE = {"shape": "sphere", "radius": 30.0, "case": None, "finger": 3, "position": "1",
            "weights": [0.30, 0.70], "seed": 0, "max_cycles": MAX_CYCLES}

#: Table 8's radii: 10.0 to 37.5 in steps of 2.5, and 40.0 for the upper bound.
TABLE8_RADII = tuple(10.0 + 2.5 * k for k in range(12)) + (40.0,)

#: Table 12's default weights Wd (Wo = 1 - Wd).
TABLE12_WD = tuple(round(0.05 * k, 2) for k in range(21))

_SHAPES = ("sphere", "cylinder")

# ---------------------------------------------------------------------------
# What the thesis says (seed line numbers of 000_d9b90850dc172b64.txt)
# ---------------------------------------------------------------------------

#: Section 5.1 (seed lines 2714-2728): the baseline.
THESIS_BASELINE = {"info": 471, "grasp": 208, "total": 679}

#: Table 9 (seed lines 3313-3323): the same for fingers 1, 2 and 3.
THESIS_TABLE9 = {"sphere": {"info": 471, "grasp": 208, "total": 679},
                 "cylinder": {"info": 418, "grasp": 217, "total": 635}}

#: Table 8 (seed lines 2988-3008) with the text (lines 3017-3019, 3573-3609):
#: spheres grasped for 17.5 <= r <= 37.5, cylinders for 10 <= r <= 37.5; r = 40
#: (80 units tall) is "not graspable and the program ends" (lines 3586-3592).
THESIS_GRASPED = {"sphere": (17.5, 37.5), "cylinder": (10.0, 37.5)}

#: What survives of Table 8's cells, radius -> (sphere cell, cylinder cell).
#: "Yes" survives in the scan; "lost" is a cell the scan dropped; the text's
#: reading is in :func:`_thesis_table8_cell`.
_TABLE8_SEED = {
    10.0: (None, "Yes"), 12.5: (None, "Yes"), 15.0: (None, "Yes"),
    17.5: ("Yes", "Yes"), 20.0: ("lost", "lost"), 22.5: ("Yes", "Yes"), 25.0: ("Yes", "Yes"),
    27.5: ("Yes", "Yes"), 30.0: ("Yes", "Yes"), 32.5: ("Yes?", "Yes?"), 35.0: ("Yes?", "Yes?"),
    37.5: ("Yes", "Yes"), 40.0: (None, None),
}

#: Table 10's finger-2 positions the text names (seed lines 3404-3411, 3459-3469).
DOUBLE_CONTACT = ("2a", "3a", "4f", "5f", "4g", "5g")
SPECIAL_3FG = ("3f", "3g")

#: Section 5.4 (seed lines 3526-3533): the total at the lowest stable Wo, where the
#: monotonic fall ends, and the optimum.
THESIS_LOWEST_STABLE_TOTAL = 932
THESIS_FALL_END_WO = 0.75
THESIS_OPTIMUM_WO = 0.80

#: Tolerances of the verdicts (stated in the report beside each use).
SLIGHT = 0.10      # "slightly fewer info cycles": at most 10% fewer
MARKED = 0.10      # "markedly different": at least 10% apart
NEAR_NUMBER = 0.10  # a single number of the thesis (932) "holds" within 10%
ABOUT = 0.20       # "about 900 ... about 400": within 20%
SIMILAR = 0.05     # "similar to Case I": within 5%

_EPS = 1e-9


# ---------------------------------------------------------------------------
# The plan
# ---------------------------------------------------------------------------


def _params(**changes) -> dict:
    p = dict(BASELINE)
    p["weights"] = list(BASELINE["weights"])
    p.update(changes)
    return p


def _experiment_params(name: str) -> list:
    from .scene import CASES, positions

    if name == "behaviour":
        return [_params()]
    if name == "table8":
        return [_params(shape=s, radius=r) for s in _SHAPES for r in TABLE8_RADII]
    if name == "complex":
        return [_params(shape=c.split("-")[0], case=c, finger=2) for c in CASES]
    if name == "table9":
        return [_params(shape=s, finger=f) for s in _SHAPES for f in (1, 2, 3)]
    if name == "positions":
        return [_params(finger=f, position=p) for f in (2, 3) for p in positions()]
    if name == "table12":
        return [_params(weights=[wd, round(1.0 - wd, 2)]) for wd in TABLE12_WD]
    if name == "jaw":  # Chapter 6, Tables 15-17: the jaw gripper's EOS on each face
        from .jaw import FACES

        return [{"face": face, "weights": [0.4, 0.6], "max_cycles": 631} for face in FACES]
    raise ValueError(f"unknown experiment {name!r}")


def plan(only: Optional[Iterable[str]] = None) -> list:
    """The runs: a list of ``(experiment, params)`` in :func:`record_key` order.

    Parameters
    ----------
    only : iterable of str, optional
        Experiment names (default: all of :data:`EXPERIMENTS`).
    """
    names = EXPERIMENTS if only is None else tuple(only)
    for name in names:
        if name not in EXPERIMENTS:
            raise ValueError(f"unknown experiment {name!r}; expected one of {', '.join(EXPERIMENTS)}")
    runs = [(name, p) for name in EXPERIMENTS if name in names for p in _experiment_params(name)]
    return sorted(runs, key=lambda run: record_key({"experiment": run[0], "params": run[1]}))


def run_kwargs(experiment: str, params: dict) -> dict:
    """The keywords of :func:`eos_bridge.api.run_episode` (or, for ``jaw``,
    :func:`eos_bridge.jaw.run_jaw`) for one run."""
    if experiment == "jaw":
        return {"face": params["face"], "weights": tuple(params["weights"]),
                "max_cycles": params["max_cycles"]}
    return {
        "shape": params["shape"], "radius": params["radius"], "case": params["case"],
        "finger": params["finger"], "position": params["position"],
        "weights": tuple(params["weights"]), "seed": params["seed"],
        "max_cycles": params["max_cycles"],
        "allow_other_contacts": experiment == "positions",
    }


def _position_index(position) -> int:
    from .scene import positions

    names = positions()
    return names.index(position) if position in names else len(names)


def record_key(record: dict) -> tuple:
    """The sort key of a record: experiment name, then its parameters.

    Parameters sort naturally (numbers as numbers, positions in map order:
    1, 2a ... 5h), so the order of ``results.json`` never depends on which run
    finished first.
    """
    p = record.get("params", {})
    w = p.get("weights") or [0.0, 0.0]
    return (str(record.get("experiment")), str(p.get("shape")), str(p.get("case") or ""),
            int(p.get("finger") or 0), _position_index(p.get("position")),
            float(p.get("radius") or 0.0), float(w[0]), int(p.get("seed") or 0),
            _face_index(p.get("face")))


def _face_index(face) -> int:
    from .jaw import FACES

    return FACES.index(face) if face in FACES else -1


def describe(experiment: str, params: dict) -> str:
    """A short label of a run: what differs from the baseline."""
    if experiment == "jaw":
        return f"jaw face={params['face']}"
    parts = []
    for key in ("case", "shape", "radius", "finger", "position", "weights", "seed"):
        value = params.get(key)
        if key == "case" and value is None:
            continue
        if key != "case" and value == BASELINE[key] and key not in _VARIED.get(experiment, ()):
            continue
        if key == "shape" and params.get("case"):
            continue
        if key == "weights":
            value = ",".join(f"{v:.2f}" for v in value)
        elif isinstance(value, float):
            value = f"{value:g}"
        parts.append(f"{key}={value}")
    return f"{experiment} {' '.join(parts)}".strip()


_VARIED = {"table8": ("shape", "radius"), "table9": ("shape", "finger"),
           "positions": ("finger", "position"), "table12": ("weights",)}


# ---------------------------------------------------------------------------
# Running
# ---------------------------------------------------------------------------


def _run_task(task: tuple) -> tuple:
    """One run in a worker process (its engine starts on its first run).

    ``task`` is ``(index, experiment, params, kwargs, plot_dir)``; returns
    ``(index, result, extra)`` with ``extra`` the run's seconds in the worker and,
    for a plotted run, the figures written.
    """
    index, experiment, params, kwargs, plot_dir = task
    from .api import run_episode
    from .foreign import PrologError
    from .scene import ArgumentError

    start, cpu = time.perf_counter(), time.process_time()
    if experiment == "jaw":
        from .jaw import run_jaw

        result = run_jaw(**kwargs).to_json()
        return index, result, {"seconds": time.perf_counter() - start,
                               "cpu_seconds": time.process_time() - cpu, "pid": os.getpid()}
    try:
        episode = run_episode(**kwargs)
    except ArgumentError as error:
        return index, {"outcome": "refused", "reason": str(error)}, \
            {"seconds": time.perf_counter() - start}
    except PrologError as error:
        return index, {"outcome": "error", "reason": " ".join(str(error).split())}, \
            {"seconds": time.perf_counter() - start}
    result = episode.to_json()
    if experiment == "complex":  # Stansfield's rules on what the EOS perceived (issue 15)
        from .stansfield import episode_stansfield

        result["stansfield"] = episode_stansfield()
    extra = {"seconds": time.perf_counter() - start, "cpu_seconds": time.process_time() - cpu,
             "pid": os.getpid()}
    if plot_dir is not None:
        from .plot import execution_profile

        directory = Path(plot_dir)
        plot_start = time.perf_counter()
        figures = episode.plot(directory)
        figures.append(execution_profile(episode.trace, directory / "profile_first100.png",
                                         title="Agent Execution Profile - first 100 cycles",
                                         cycles=(1, 100)))
        episode.write_trace(directory / "trace.jsonl")
        extra["figures"] = [str(p) for p in figures]
        extra["plot_seconds"] = time.perf_counter() - plot_start
    return index, result, extra


class Progress:
    """A progress line on a stream: one updating line on a TTY, plain lines otherwise.

    Parameters
    ----------
    total : int
        The number of steps.
    stream : file, optional
        Default ``sys.stderr``.
    every_s : float, optional
        Off a TTY, a line at least this often (and at every tenth of the way).
    """

    def __init__(self, total: int, stream=None, every_s: float = 5.0):
        self.total = total
        self.stream = sys.stderr if stream is None else stream
        self.tty = bool(getattr(self.stream, "isatty", lambda: False)())
        self.every_s = every_s
        self.step = max(1, total // 10)
        self.last = time.monotonic()
        self.done = 0

    def start(self, label: str) -> None:
        """Say what is about to run (``[0/N] label``)."""
        text = f"[0/{self.total}] {label}"
        self.stream.write(("\r\x1b[K" + text) if self.tty else text + "\n")
        self.stream.flush()

    def update(self, label: str) -> None:
        self.done += 1
        text = f"[{self.done}/{self.total}] {label}"
        if self.tty:
            width = max(20, shutil.get_terminal_size((100, 20)).columns - 1)
            self.stream.write("\r\x1b[K" + text[:width])
            self.stream.flush()
            return
        now = time.monotonic()
        if self.done == self.total or self.done % self.step == 0 or now - self.last >= self.every_s:
            self.stream.write(text + "\n")
            self.stream.flush()
            self.last = now

    def close(self) -> None:
        if self.tty and self.done:
            self.stream.write("\n")
            self.stream.flush()


#: The order runs are handed to the workers (not the order of the records).
_SUBMIT_ORDER = ("behaviour", "table12", "table8", "complex", "table9", "positions", "jaw")


def run_all(runs: list, jobs: int, out: Path, progress: Optional[Progress] = None) -> tuple:
    """Run ``runs`` (from :func:`plan`) on ``jobs`` worker processes.

    Returns
    -------
    (list, list)
        The records in the order of ``runs`` and, for each, ``extra`` (the
        worker's seconds, and the figures of the behaviour run).
    """
    import multiprocessing
    from concurrent.futures import ProcessPoolExecutor, as_completed

    from .api import validate_run
    from .scene import ArgumentError

    results: list = [None] * len(runs)
    extras: list = [None] * len(runs)
    tasks = []
    for i, (experiment, params) in enumerate(runs):
        kwargs = run_kwargs(experiment, params)
        try:
            if experiment != "jaw":
                validate_run(**kwargs)  # pure Python: a refused scene never reaches a worker
        except ArgumentError as error:
            results[i] = {"outcome": "refused", "reason": str(error)}
            extras[i] = {"seconds": 0.0}
            if progress:
                progress.update(describe(experiment, params) + " (refused)")
            continue
        plot_dir = str(out / "behaviour") if experiment == "behaviour" else None
        tasks.append((i, experiment, params, kwargs, plot_dir))
    # load balance only (the records' order is fixed above): the plotted run first,
    # then the experiments that have runs to the cycle limit, the many short runs last
    tasks.sort(key=lambda t: _SUBMIT_ORDER.index(t[1]))
    if tasks:
        context = multiprocessing.get_context("spawn")
        with ProcessPoolExecutor(max_workers=min(jobs, len(tasks)), mp_context=context) as pool:
            futures = [pool.submit(_run_task, task) for task in tasks]
            try:
                for future in as_completed(futures):
                    i, result, extra = future.result()
                    results[i], extras[i] = result, extra
                    if progress:
                        experiment, params = runs[i]
                        progress.update(describe(experiment, params))
            except BaseException:
                for future in futures:
                    future.cancel()
                raise
    records = [{"experiment": e, "params": p, "result": r} for (e, p), r in zip(runs, results)]
    return records, extras


# ---------------------------------------------------------------------------
# Findings: pure functions of the records
# ---------------------------------------------------------------------------


def _runs(records, experiment: str) -> list:
    return [r for r in records if r.get("experiment") == experiment]


def _ok(result) -> bool:
    return isinstance(result, dict) and result.get("outcome") == "tip_grasp"


def _cyc(result) -> tuple:
    c = (result or {}).get("cycles") or {}
    return c.get("info"), c.get("grasp"), c.get("total")


def _fmt(result) -> str:
    """``info/grasp/total`` of a grasp, else the outcome."""
    if result is None:
        return "not run"
    if not _ok(result):
        outcome = result.get("outcome")
        total = _cyc(result)[2]
        return f"{outcome}" + (f" at {total}" if total is not None else "")
    i, g, t = _cyc(result)
    return f"{i}/{g}/{t}"


def _pct(ours, thesis) -> str:
    return f"{100.0 * (ours - thesis) / thesis:+.0f}%"


def _by(records, experiment: str, *keys) -> dict:
    """``{(param values...): result}`` of one experiment (one key: the bare value)."""
    out = {}
    for r in _runs(records, experiment):
        p = r.get("params", {})
        k = tuple(tuple(p.get(x)) if isinstance(p.get(x), list) else p.get(x) for x in keys)
        out[k[0] if len(keys) == 1 else k] = r.get("result")
    return out


def _finding(fid, claim, thesis, ours, verdict, evidence) -> dict:
    return {"id": fid, "claim": claim, "thesis": thesis, "ours": ours, "verdict": verdict,
            "evidence": evidence}


def _no_data(fid, claim, thesis, what) -> dict:
    return _finding(fid, claim, thesis, f"no data: {what} not in the records", "no data", {})


def _holds(flag: bool) -> str:
    return "holds" if flag else "differs"


def _slope(xs, ys) -> float:
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx else 0.0


def _table8(records) -> dict:
    """``{shape: {radius: result}}``."""
    out = {s: {} for s in _SHAPES}
    for (shape, radius), result in _by(records, "table8", "shape", "radius").items():
        out.setdefault(shape, {})[float(radius)] = result
    return out


def _weights_runs(records) -> list:
    """``[(wd, wo, result)]`` of table12, by ascending Wo."""
    rows = [(float(w[0]), float(w[1]), res)
            for w, res in _by(records, "table12", "weights").items()]
    return sorted(rows, key=lambda row: row[1])


def _stable_by_23(wd: float, wo: float) -> bool:
    """Equation (23) read as the stable region: Wo > Wd and Wd != 0 (seed line 3497)."""
    return wo > wd + _EPS and wd > _EPS


def _f0_baseline(records):
    fid, claim = "F0", "the baseline episode takes 471 info + 208 grasp = 679 cycles (§5.1)"
    thesis = "471 + 208 = 679 (sphere r 30, finger 3, position 1, weights 0.30/0.70)"
    runs = _runs(records, "behaviour")
    if not runs:
        return _no_data(fid, claim, thesis, "the behaviour run")
    res = runs[0]["result"]
    if not _ok(res):
        return _finding(fid, claim, thesis, _fmt(res), "differs", {"outcome": res.get("outcome")})
    i, g, t = _cyc(res)
    ours = (f"{i} + {g} = {t} (the calibration target, design.md §8: the total is fitted; "
            f"info {i - 471:+d}, grasp {g - 208:+d})")
    return _finding(fid, claim, thesis, ours, _holds(t == THESIS_BASELINE["total"]),
                    {"info": i, "grasp": g, "total": t, "thesis": THESIS_BASELINE,
                     "calibrated": True})


def _f1_sphere_vs_cylinder(records):
    fid = "F1"
    claim = "spheres need more cycles than cylinders (§5.2.1 summary (i), Figures 30 and 32)"
    thesis = "sphere > cylinder in most cases (info stage and total); r 30: 679 vs 635 (Table 9)"
    t8 = _table8(records)
    common = sorted(r for r in t8["sphere"] if _ok(t8["sphere"][r]) and _ok(t8["cylinder"].get(r)))
    if not common:
        return _no_data(fid, claim, thesis, "radii where both shapes are grasped (table8)")
    sph = [_cyc(t8["sphere"][r]) for r in common]
    cyl = [_cyc(t8["cylinder"][r]) for r in common]
    more_total = [r for r, s, c in zip(common, sph, cyl) if s[2] > c[2]]
    more_info = [r for r, s, c in zip(common, sph, cyl) if s[0] > c[0]]
    mean_diff = sum(s[2] - c[2] for s, c in zip(sph, cyl)) / len(common)
    n = len(common)
    ours = (f"sphere total > cylinder total at {len(more_total)} of {n} radii both grasp "
            f"(info: {len(more_info)} of {n}); mean total difference {mean_diff:+.0f} cycles")
    return _finding(fid, claim, thesis, ours, _holds(len(more_total) > n / 2),
                    {"radii": common, "sphere_total": [s[2] for s in sph],
                     "cylinder_total": [c[2] for c in cyl], "sphere_info": [s[0] for s in sph],
                     "cylinder_info": [c[0] for c in cyl],
                     "sphere_more_total": len(more_total), "sphere_more_info": len(more_info),
                     "mean_total_difference": round(mean_diff, 1)})


def _f2_radius_trend(records):
    fid = "F2"
    claim = "cycles fall as the radius grows: the general trend, not monotonic (§5.2.1, Fig. 30-32)"
    thesis = "decreasing for both shapes, not monotonically"
    t8 = _table8(records)
    evidence, parts, flags = {}, [], []
    for shape in _SHAPES:
        rs = sorted(r for r, res in t8[shape].items() if _ok(res))
        if len(rs) < 2:
            continue
        totals = [_cyc(t8[shape][r])[2] for r in rs]
        slope = _slope(rs, totals)
        monotonic = all(b < a for a, b in zip(totals, totals[1:]))
        rises = sum(1 for a, b in zip(totals, totals[1:]) if b > a)
        evidence[shape] = {"radii": rs, "total": totals, "slope_per_unit": round(slope, 2),
                           "monotonic_decrease": monotonic, "rises": rises}
        flags.append(slope < 0)
        parts.append(f"{shape} {slope * 10:+.0f} cycles per 10 units of radius "
                     f"({'monotonic' if monotonic else f'not monotonic, {rises} rises'}, "
                     f"{totals[0]} at r {rs[0]:g} to {totals[-1]} at r {rs[-1]:g})")
    if len(flags) < 2:
        return _no_data(fid, claim, thesis, "at least two grasped radii per shape (table8)")
    return _finding(fid, claim, thesis, "; ".join(parts), _holds(all(flags)), evidence)


def _f3_radius_ranges(records):
    fid = "F3"
    claim = ("grasped radii: spheres 17.5-37.5, cylinders 10-37.5; r 40 fails for both "
             "(Table 8, §5.5)")
    thesis = "sphere 17.5-37.5, cylinder 10.0-37.5, r 40 not graspable"
    t8 = _table8(records)
    if not any(t8[s] for s in _SHAPES):
        return _no_data(fid, claim, thesis, "table8")
    mismatches, grasped = [], {}
    for shape in _SHAPES:
        lo, hi = THESIS_GRASPED[shape]
        grasped[shape] = sorted(r for r, res in t8[shape].items() if _ok(res))
        for r, res in sorted(t8[shape].items()):
            expected = lo - _EPS <= r <= hi + _EPS
            if _ok(res) != expected:
                mismatches.append(f"{shape} r {r:g}: {'grasped' if _ok(res) else res.get('outcome')}"
                                  f" (thesis: {'grasped' if expected else 'not grasped'})")

    def span(rs):
        return f"{rs[0]:g}-{rs[-1]:g} ({len(rs)} radii)" if rs else "none"

    ours = (f"sphere grasped {span(grasped['sphere'])}, cylinder {span(grasped['cylinder'])}; "
            + ("every radius as the thesis" if not mismatches else
               f"{len(mismatches)} radii differ: " + "; ".join(mismatches)))
    return _finding(fid, claim, thesis, ours, _holds(not mismatches),
                    {"grasped": grasped, "mismatches": mismatches})


def _f4_initial_finger(records):
    fid = "F4"
    claim = "the initial finger does not matter at position 1 (Table 9, §5.3.1)"
    thesis = "fingers 1, 2, 3 alike: sphere 471/208/679, cylinder 418/217/635"
    t9 = _by(records, "table9", "shape", "finger")
    evidence, parts, flags = {}, [], []
    for shape in _SHAPES:
        rows = {f: t9[(shape, f)] for f in (1, 2, 3) if (shape, f) in t9}
        if len(rows) < 2:
            continue
        same = all(_ok(r) for r in rows.values()) and \
            len({_cyc(r)[:2] for r in rows.values()}) == 1
        totals = [_cyc(r)[2] for r in rows.values() if _ok(r)]
        spread = max(totals) - min(totals) if totals else None
        evidence[shape] = {str(f): _fmt(r) for f, r in rows.items()}
        evidence[shape]["spread_total"] = spread
        flags.append(same)
        th = THESIS_TABLE9[shape]
        thesis_cells = f"thesis {th['info']}/{th['grasp']}/{th['total']}"
        if same:
            parts.append(f"{shape}: {_fmt(next(iter(rows.values())))} for every finger "
                         f"({thesis_cells}; total {_pct(totals[0], th['total'])})")
        else:
            parts.append(f"{shape}: " + ", ".join(f"finger {f} {_fmt(r)}" for f, r in rows.items())
                         + (f" (spread {spread} cycles" if spread is not None else " (")
                         + f"; {thesis_cells} for every finger)")
    if not flags:
        return _no_data(fid, claim, thesis, "table9")
    return _finding(fid, claim, thesis, "; ".join(parts), _holds(all(flags)), evidence)


def _f5_info_longer(records):
    fid = "F5"
    claim = "the info stage usually takes more cycles than the grasp stage (§5.1, §5.2.1 (ii))"
    thesis = "usually info > grasp (baseline 471 > 208)"
    ok = [r for r in records if _ok(r.get("result"))]
    if not ok:
        return _no_data(fid, claim, thesis, "a grasped run")
    longer = [r for r in ok if _cyc(r["result"])[0] > _cyc(r["result"])[1]]
    per = {}
    for r in ok:
        e = per.setdefault(r["experiment"], [0, 0])
        e[1] += 1
        e[0] += _cyc(r["result"])[0] > _cyc(r["result"])[1]
    ratio = sum(_cyc(r["result"])[0] / max(_cyc(r["result"])[1], 1) for r in ok) / len(ok)
    ours = f"info > grasp in {len(longer)} of {len(ok)} grasped runs; mean info/grasp {ratio:.2f}"
    return _finding(fid, claim, thesis, ours, _holds(len(longer) > len(ok) / 2),
                    {"info_longer": len(longer), "grasped_runs": len(ok),
                     "mean_info_over_grasp": round(ratio, 3),
                     "by_experiment": {k: {"info_longer": v[0], "grasped": v[1]}
                                       for k, v in sorted(per.items())}})


def _positions(records, finger: int) -> dict:
    return {pos: res for (f, pos), res in _by(records, "positions", "finger", "position").items()
            if f == finger}


def _majority(pos_results: dict) -> tuple:
    """The reference of Table 10's comparisons: position 1's (info, grasp).

    The text compares positions with "the majority" (seed lines 3363-3366), and the
    one surviving row of Table 10, position 1 (471/208/679), is the majority's value
    (Tables 10 and 11 agree on it).  Returns ``((info, grasp), matching, others)``:
    the reference, how many of the other (unnamed) grasped positions equal it,
    and how many there are; ``(None, 0, 0)`` if position 1 is missing or failed.
    """
    one = pos_results.get("1")
    if not _ok(one):
        return None, 0, 0
    ref = _cyc(one)[:2]
    named = set(DOUBLE_CONTACT) | set(SPECIAL_3FG) | {"1"}
    pairs = [_cyc(res)[:2] for p, res in pos_results.items() if p not in named and _ok(res)]
    return ref, sum(1 for pair in pairs if pair == ref), len(pairs)


def _median(values: list) -> float:
    v = sorted(values)
    n = len(v)
    return float(v[n // 2]) if n % 2 else (v[n // 2 - 1] + v[n // 2]) / 2.0


def _f6_double_contact(records):
    fid = "F6"
    claim = ("finger 2 at 2a, 3a, 4f, 5f, 4g, 5g (a double finger contact): slightly fewer info "
             "cycles than the majority, the same grasp cycles (Table 10 text, §5.3.2)")
    thesis = ("one 3-agent shape-description pattern fewer (about 3 info cycles fewer), grasp "
              "unchanged")
    pos = _positions(records, 2)
    major, count, n = _majority(pos)
    if major is None or not any(p in pos for p in DOUBLE_CONTACT):
        return _no_data(fid, claim, thesis, "finger 2's positions")
    mi, mg = major
    rows, good = {}, 0
    for p in DOUBLE_CONTACT:
        res = pos.get(p)
        if res is None:
            continue
        if not _ok(res):
            rows[p] = {"result": _fmt(res), "fits": False}
            continue
        i, g, _ = _cyc(res)
        fits = 0 < mi - i <= SLIGHT * mi and g == mg
        good += fits
        rows[p] = {"info": i, "grasp": g, "info_minus_majority": i - mi,
                   "grasp_minus_majority": g - mg, "fits": fits}
    desc = ", ".join(f"{p} {r['info_minus_majority']:+d} info/{r['grasp_minus_majority']:+d} grasp"
                     if "info" in r else f"{p} {r['result']}" for p, r in rows.items())
    ours = (f"against position 1's {mi}/{mg} (the majority's value; {count} of {n} other "
            f"positions equal it): {good} of {len(rows)} fit (fewer info cycles by at most "
            f"{SLIGHT:.0%}, grasp equal): {desc}")
    return _finding(fid, claim, thesis, ours, _holds(good == len(rows) == len(DOUBLE_CONTACT)),
                    {"majority": {"info": mi, "grasp": mg, "count": count, "of": n},
                     "positions": rows})


def _f7_3f_3g(records):
    fid = "F7"
    claim = ("finger 2 at 3f and 3g: markedly different from the majority (faster), identical "
             "to each other (§5.3.2)")
    thesis = "3f = 3g, a big variation, the faster achievement of each stage's goal"
    pos = _positions(records, 2)
    major, count, n = _majority(pos)
    if major is None or not all(p in pos for p in SPECIAL_3FG):
        return _no_data(fid, claim, thesis, "finger 2's positions 3f and 3g")
    f, g = pos["3f"], pos["3g"]
    mtotal = major[0] + major[1]
    if not (_ok(f) and _ok(g)):
        return _finding(fid, claim, thesis, f"3f {_fmt(f)}, 3g {_fmt(g)}", "differs",
                        {"3f": _fmt(f), "3g": _fmt(g)})
    identical = _cyc(f)[:2] == _cyc(g)[:2]
    dev = [(_cyc(x)[2] - mtotal) / mtotal for x in (f, g)]
    marked = all(d <= -MARKED for d in dev)
    ours = (f"3f {_fmt(f)}, 3g {_fmt(g)} ({'identical' if identical else 'not identical'}); "
            f"against position 1's total {mtotal}: {dev[0]:+.0%} and {dev[1]:+.0%} "
            f"(marked = at least {MARKED:.0%} fewer)")
    return _finding(fid, claim, thesis, ours, _holds(identical and marked),
                    {"3f": _fmt(f), "3g": _fmt(g), "identical": identical,
                     "majority_total": mtotal, "relative_difference": [round(d, 3) for d in dev]})


def _uniform(pos: dict) -> tuple:
    pairs = Counter(_cyc(res)[:2] for res in pos.values() if _ok(res))
    failed = sorted(p for p, res in pos.items() if not _ok(res))
    return pairs, failed


def _f8_finger3_uniform(records):
    fid = "F8"
    claim = "finger 3: the same cycles at every contact position (Table 11)"
    thesis = "471/208/679 at every position"
    pos = _positions(records, 3)
    if not pos:
        return _no_data(fid, claim, thesis, "finger 3's positions")
    pairs, failed = _uniform(pos)
    totals = [_cyc(r)[2] for r in pos.values() if _ok(r)]
    one = pos.get("1")
    ref = _cyc(one)[:2] if _ok(one) else None
    same = sorted((p for p, r in pos.items() if _ok(r) and _cyc(r)[:2] == ref),
                  key=_position_index)
    ours = (f"{len(pairs)} distinct info/grasp pairs over {len(pos)} positions; "
            f"{len(same)} of {len(pos)} equal position 1's {_fmt(one)}"
            + (f"; totals {min(totals)}-{max(totals)} (median {_median(totals):g})"
               if totals else "")
            + (f"; not grasped: {', '.join(sorted(failed, key=_position_index))}"
               if failed else ""))
    return _finding(fid, claim, thesis, ours, _holds(len(pairs) == 1 and not failed),
                    {"distinct_pairs": len(pairs), "positions": len(pos),
                     "equal_to_position_1": same, "not_grasped": failed,
                     "total_min": min(totals) if totals else None,
                     "total_max": max(totals) if totals else None})


def _f16_finger2_majority(records):
    fid = "F16"
    claim = ("finger 2: the positions other than 2a, 3a, 3f, 3g, 4f, 4g, 5f, 5g (the "
             "\"majority\") all take the cycles of position 1 (Table 10)")
    thesis = "the majority: 471/208/679, as position 1"
    pos = _positions(records, 2)
    named = set(DOUBLE_CONTACT) | set(SPECIAL_3FG)
    rest = {p: r for p, r in pos.items() if p not in named}
    if not rest:
        return _no_data(fid, claim, thesis, "finger 2's positions")
    pairs, failed = _uniform(rest)
    one = rest.get("1")
    ref = _cyc(one)[:2] if _ok(one) else None
    same = sorted((p for p, r in rest.items() if _ok(r) and _cyc(r)[:2] == ref),
                  key=_position_index)
    totals = [_cyc(r)[2] for r in rest.values() if _ok(r)]
    ours = (f"{len(pairs)} distinct info/grasp pairs over {len(rest)} positions; {len(same)} of "
            f"{len(rest)} equal position 1's {_fmt(one)}"
            + (f"; totals {min(totals)}-{max(totals)} (median {_median(totals):g})"
               if totals else "")
            + (f"; not grasped: {', '.join(sorted(failed, key=_position_index))}" if failed else ""))
    return _finding(fid, claim, thesis, ours, _holds(len(pairs) == 1 and not failed),
                    {"distinct_pairs": len(pairs), "positions": len(rest),
                     "equal_to_position_1": same, "not_grasped": failed,
                     "total_min": min(totals) if totals else None,
                     "total_max": max(totals) if totals else None})


def _f9_instability(records):
    fid = "F9"
    claim = "the system is unstable for Wo <= Wd or Wd = 0, stable otherwise (Equation (23), §5.4)"
    thesis = "stable exactly where Wo > Wd and Wd != 0 (Wd 0.05 ... 0.45 on the grid)"
    rows = _weights_runs(records)
    if not rows:
        return _no_data(fid, claim, thesis, "table12")
    wrong = []
    for wd, wo, res in rows:
        if _ok(res) != _stable_by_23(wd, wo):
            wrong.append(f"Wd {wd:.2f}: {res.get('outcome')} ({'stable' if _ok(res) else 'unstable'}"
                         f", (23): {'stable' if _stable_by_23(wd, wo) else 'unstable'})")
    stable = [round(wd, 2) for wd, wo, res in rows if _ok(res)]
    ours = (f"stable (tip grasp) at Wd {', '.join(f'{w:.2f}' for w in sorted(stable)) or 'none'}; "
            + ("every Wd as (23)" if not wrong else f"{len(wrong)} of {len(rows)} differ: "
               + "; ".join(wrong)))
    outcomes = {f"{wd:.2f}": res.get("outcome") for wd, wo, res in rows}
    return _finding(fid, claim, thesis, ours, _holds(not wrong),
                    {"outcomes_by_wd": outcomes, "disagreements": len(wrong), "runs": len(rows)})


def _stable_totals(rows) -> list:
    """``[(wo, result)]`` of the runs stable both by (23) and in fact, ascending Wo."""
    return [(wo, res) for wd, wo, res in rows if _stable_by_23(wd, wo) and _ok(res)]


def _f10_optimum(records):
    fid = "F10"
    claim = "the optimum weights (fewest total cycles) are near Wo = 0.80, Wd = 0.20 (§5.4)"
    thesis = "optimum Wo = 0.80, Wd = 0.20 (the design's 0.70 is not the best)"
    rows = _weights_runs(records)
    ok = [(wo, res) for wd, wo, res in rows if _ok(res)]
    if not ok:
        return _no_data(fid, claim, thesis, "a stable table12 run")
    best = min(_cyc(res)[2] for _, res in ok)
    argmin = [round(wo, 2) for wo, res in ok if _cyc(res)[2] == best]
    at = {round(wo, 2): _cyc(res)[2] for wo, res in ok}
    near = any(abs(wo - THESIS_OPTIMUM_WO) <= 0.05 + _EPS for wo in argmin)
    ours = (f"fewest total {best} at Wo {', '.join(f'{w:.2f}' for w in argmin)}; "
            f"Wo 0.80: {at.get(0.8, 'not grasped')}, Wo 0.70: {at.get(0.7, 'not grasped')} "
            f"(near = within one 0.05 step)")
    return _finding(fid, claim, thesis, ours, _holds(near),
                    {"best_total": best, "best_wo": argmin, "total_by_wo":
                     {f"{w:.2f}": t for w, t in sorted(at.items())}})


def _f11_lowest_stable(records):
    fid = "F11"
    claim = "the total at the lowest stable Wo is 932 cycles (§5.4)"
    thesis = "932 at the lowest stable Wo (0.55 by (23))"
    rows = _weights_runs(records)
    st = _stable_totals(rows)
    if not st:
        return _no_data(fid, claim, thesis, "a run stable by (23) and grasped (table12)")
    wo, res = st[0]
    total = _cyc(res)[2]
    diff = (total - THESIS_LOWEST_STABLE_TOTAL) / THESIS_LOWEST_STABLE_TOTAL
    ours = (f"{total} at Wo {wo:.2f} ({diff:+.0%} against 932; holds = within "
            f"{NEAR_NUMBER:.0%})")
    return _finding(fid, claim, thesis, ours, _holds(abs(diff) <= NEAR_NUMBER + _EPS),
                    {"wo": round(wo, 2), "total": total, "thesis": THESIS_LOWEST_STABLE_TOTAL,
                     "relative_difference": round(diff, 3)})


def _f12_monotonic_fall(records):
    fid = "F12"
    claim = ("from the lowest stable Wo the total falls monotonically until Wo = 0.75, then "
             "oscillates (§5.4, Figure 45)")
    thesis = "monotonic decrease from 932 to Wo 0.75; up and down beyond"
    rows = _weights_runs(records)
    st = _stable_totals(rows)
    head = [(wo, _cyc(res)[2]) for wo, res in st if wo <= THESIS_FALL_END_WO + _EPS]
    tail = [(wo, _cyc(res)[2]) for wo, res in st if wo >= THESIS_FALL_END_WO - _EPS]
    if len(head) < 2:
        return _no_data(fid, claim, thesis, "two stable table12 runs up to Wo 0.75")
    steps = [b - a for (_, a), (_, b) in zip(head, head[1:])]
    falls = all(s <= 0 for s in steps) and head[-1][1] < head[0][1]
    turns = sum(1 for (_, a), (_, b), (_, c) in zip(tail, tail[1:], tail[2:])
                if (b - a) * (c - b) < 0)
    ours = (f"totals {' -> '.join(str(t) for _, t in head)} for Wo "
            f"{head[0][0]:.2f}-{head[-1][0]:.2f} ({'monotonic fall' if falls else 'not a monotonic fall'}"
            f"; steps {', '.join(f'{s:+d}' for s in steps)}); beyond 0.75: "
            f"{' -> '.join(str(t) for _, t in tail)} ({turns} turns)")
    return _finding(fid, claim, thesis, ours, _holds(falls),
                    {"wo": [round(w, 2) for w, _ in head], "total": [t for _, t in head],
                     "steps": steps, "after_0.75": {f"{w:.2f}": t for w, t in tail},
                     "turns_after": turns})


def _f20_info_dominates(records):
    fid = "F20"
    claim = "the weights' effect on the total is mostly the info stage's (§5.4)"
    thesis = "the variation of the total is mostly due to the info stage"
    st = _stable_totals(_weights_runs(records))
    if len(st) < 2:
        return _no_data(fid, claim, thesis, "two stable table12 runs")
    info = [_cyc(r)[0] for _, r in st]
    grasp = [_cyc(r)[1] for _, r in st]
    ri, rg = max(info) - min(info), max(grasp) - min(grasp)
    ours = f"over the stable Wo: info ranges {min(info)}-{max(info)} ({ri}), grasp " \
           f"{min(grasp)}-{max(grasp)} ({rg})"
    return _finding(fid, claim, thesis, ours, _holds(ri > rg),
                    {"info_range": ri, "grasp_range": rg, "runs": len(st)})


def _complex(records) -> dict:
    return _by(records, "complex", "case")


def _f13_sphere_iii(records):
    fid = "F13"
    claim = "sphere case III (cylinder on the left) never meets the cylinder: the counts of case I (§5.2.2)"
    thesis = "case III = case I at each stage"
    cx = _complex(records)
    if "sphere-I" not in cx or "sphere-III" not in cx:
        return _no_data(fid, claim, thesis, "sphere-I and sphere-III")
    a, b = cx["sphere-I"], cx["sphere-III"]
    same = _ok(a) and _ok(b) and _cyc(a)[:2] == _cyc(b)[:2]
    ours = f"case I {_fmt(a)}, case III {_fmt(b)}"
    if _ok(a) and _ok(b) and not same:
        ours += f" (total {_cyc(b)[2] - _cyc(a)[2]:+d})"
    return _finding(fid, claim, thesis, ours, _holds(same),
                    {"sphere-I": _fmt(a), "sphere-III": _fmt(b)})


def _f14_cylinder_iii(records):
    fid = "F14"
    claim = "cylinder case III (r 30 cylinder, r 10 sphere on the left, 80 across) cannot be grasped: it stagnates (§5.2.2, §5.5)"
    thesis = "Figure 37 has no bar for case III: the hand stagnates and never grasps"
    cx = _complex(records)
    if "cylinder-III" not in cx:
        return _no_data(fid, claim, thesis, "cylinder-III")
    res = cx["cylinder-III"]
    outcome = res.get("outcome")
    kind = {"cycle_limit": "stagnation: the cycle limit", "ended": "the end agent stopped it",
            "tip_grasp": "grasped"}.get(outcome, outcome)
    ours = f"{_fmt(res)} ({kind})"
    one = cx.get("cylinder-I")
    if _ok(res) and one is not None:
        ours += f"; case I {_fmt(one)}"
    return _finding(fid, claim, thesis, ours, _holds(not _ok(res)),
                    {"outcome": outcome, "cycles": (res or {}).get("cycles")})


def _f17_cylinder_ii(records):
    fid = "F17"
    claim = "cylinder case II (sphere behind) is grasped, with more cycles than case I (§5.2.2)"
    thesis = "case II succeeds with a higher cycle requirement overall than case I"
    cx = _complex(records)
    if "cylinder-I" not in cx or "cylinder-II" not in cx:
        return _no_data(fid, claim, thesis, "cylinder-I and cylinder-II")
    a, b = cx["cylinder-I"], cx["cylinder-II"]
    holds = _ok(a) and _ok(b) and _cyc(b)[2] > _cyc(a)[2]
    ours = f"case I {_fmt(a)}, case II {_fmt(b)}"
    if _ok(a) and _ok(b):
        ours += f" (total {_cyc(b)[2] - _cyc(a)[2]:+d})"
    return _finding(fid, claim, thesis, ours, _holds(holds),
                    {"cylinder-I": _fmt(a), "cylinder-II": _fmt(b)})


def _f18_cylinder_iv(records):
    fid = "F18"
    claim = "cylinder case IV (sphere on top) is not detected: similar to case I (§5.2.2)"
    thesis = "case IV performs like case I"
    cx = _complex(records)
    if "cylinder-I" not in cx or "cylinder-IV" not in cx:
        return _no_data(fid, claim, thesis, "cylinder-I and cylinder-IV")
    a, b = cx["cylinder-I"], cx["cylinder-IV"]
    if not (_ok(a) and _ok(b)):
        return _finding(fid, claim, thesis, f"case I {_fmt(a)}, case IV {_fmt(b)}", "differs",
                        {"cylinder-I": _fmt(a), "cylinder-IV": _fmt(b)})
    d = (_cyc(b)[2] - _cyc(a)[2]) / _cyc(a)[2]
    ours = f"case I {_fmt(a)}, case IV {_fmt(b)} (total {d:+.1%}; similar = within {SIMILAR:.0%})"
    return _finding(fid, claim, thesis, ours, _holds(abs(d) <= SIMILAR + _EPS),
                    {"cylinder-I": _fmt(a), "cylinder-IV": _fmt(b), "relative_difference": round(d, 3)})


def _f19_complex_ranges(records):
    fid = "F19"
    claim = ("sphere-based objects vary within less than 200 cycles, cylinder-based ones are "
             "steadier (§5.5, Figures 34 and 37)")
    thesis = "sphere-based: a range under 200; cylinder-based: hardly any change (case III aside)"
    from .scene import CASES

    cx = _complex(records)
    tot = {k: [_cyc(cx[c])[2] for c in CASES if c.startswith(k) and _ok(cx.get(c))]
           for k in _SHAPES}
    if len(tot["sphere"]) < 2 or len(tot["cylinder"]) < 2:
        return _no_data(fid, claim, thesis, "two grasped cases of each kind")
    rs = max(tot["sphere"]) - min(tot["sphere"])
    rc = max(tot["cylinder"]) - min(tot["cylinder"])
    ours = (f"sphere-based range {rs} ({len(tot['sphere'])} grasped), cylinder-based {rc} "
            f"({len(tot['cylinder'])} grasped)")
    return _finding(fid, claim, thesis, ours, _holds(rs < 200 and rc < rs),
                    {"sphere_range": rs, "cylinder_range": rc, "sphere_totals": tot["sphere"],
                     "cylinder_totals": tot["cylinder"]})


def _f15_grasp_no_trend(records):
    fid = "F15"
    claim = "in the grasp stage neither shape consistently needs more cycles (§5.2.1, Figure 31)"
    thesis = "no sphere-vs-cylinder trend in grasp cycles"
    t8 = _table8(records)
    common = sorted(r for r in t8["sphere"] if _ok(t8["sphere"][r]) and _ok(t8["cylinder"].get(r)))
    if len(common) < 2:
        return _no_data(fid, claim, thesis, "radii where both shapes are grasped (table8)")
    more = [r for r in common if _cyc(t8["sphere"][r])[1] > _cyc(t8["cylinder"][r])[1]]
    share = len(more) / len(common)
    ours = (f"sphere grasp > cylinder grasp at {len(more)} of {len(common)} radii "
            f"(no trend = between 25% and 75%)")
    return _finding(fid, claim, thesis, ours, _holds(0.25 <= share <= 0.75),
                    {"sphere_more_grasp": len(more), "radii": len(common), "share": round(share, 3)})


def _f21_900_to_400(records):
    fid = "F21"
    claim = "from r 17.5 to 37.5 the total falls from about 900 to about 400 cycles (§5.5, Figure 32)"
    thesis = "about 900 -> about 400"
    t8 = _table8(records)
    tot = [_cyc(res)[2] for s in _SHAPES for r, res in t8[s].items()
           if 17.5 - _EPS <= r <= 37.5 + _EPS and _ok(res)]
    if len(tot) < 2:
        return _no_data(fid, claim, thesis, "grasped table8 runs between r 17.5 and 37.5")
    hi, lo = max(tot), min(tot)
    ok = abs(hi - 900) <= ABOUT * 900 and abs(lo - 400) <= ABOUT * 400
    ours = (f"largest total {hi} ({_pct(hi, 900)} against 900), smallest {lo} "
            f"({_pct(lo, 400)} against 400); about = within {ABOUT:.0%}")
    return _finding(fid, claim, thesis, ours, _holds(ok), {"max_total": hi, "min_total": lo})


def _f22_influence(records):
    fid = "F22"
    claim = ("of the factors varied, the radius has the most influence on the cycles, the "
             "secondary feature's location the least (§5.5)")
    thesis = ("radius: about 900 -> 400; secondary feature: under 200 (sphere-based), hardly "
              "any (cylinder-based); contact position and weights in between")

    def spread(results):
        t = [_cyc(r)[2] for r in results if _ok(r)]
        return (max(t) - min(t)) if len(t) >= 2 else None

    def widest(groups):
        """The largest spread of total cycles within one group (one shape, one finger)."""
        spreads = [v for v in (spread(g) for g in groups) if v is not None]
        return max(spreads) if spreads else None

    from .scene import CASES

    t8 = _table8(records)
    cx = _complex(records)
    # each factor varied on its own, with the rest fixed: one shape (or finger) at a time;
    # the initial finger alone is not a factor here (Table 9: no effect, §5.3.1)
    factors = {
        "radius": widest([list(t8[s].values()) for s in _SHAPES]),
        "contact position": widest([list(_positions(records, f).values()) for f in (2, 3)]),
        "weights": spread([res for _, res in _stable_totals(_weights_runs(records))]),
        "secondary feature": widest([[cx[c] for c in CASES if c.startswith(k) and c in cx]
                                     for k in _SHAPES]),
    }
    known = {k: v for k, v in factors.items() if v is not None}
    if "radius" not in known or "secondary feature" not in known or len(known) < 3:
        return _no_data(fid, claim, thesis, "table8, complex and one more experiment")
    most = max(known, key=known.get)
    least = min(known, key=known.get)
    ours = ("the widest total-cycle range when one factor is varied (one shape or finger at a "
            "time): " + ", ".join(f"{k} {v}" for k, v in sorted(known.items(), key=lambda kv: -kv[1]))
            + f"; most: {most}, least: {least}")
    return _finding(fid, claim, thesis, ours,
                    _holds(known["radius"] == known[most]
                           and known["secondary feature"] == known[least]),
                    {"ranges": known, "most": most, "least": least})


def _jaw_runs(records) -> dict:
    return {r["params"]["face"]: r["result"] for r in _runs(records, "jaw")}


def _f23_jaw_success(records):
    from .jaw import FACES, THESIS

    fid, claim = "F23", "which faces the jaw gripper grasps (Tables 15-17, §6.3)"
    thesis = ", ".join(f"{f} {'yes' if THESIS[f]['success'] else 'no'}" for f in FACES)
    runs = _jaw_runs(records)
    if set(runs) != set(FACES):
        return _no_data(fid, claim, thesis, "the jaw runs")
    differ = [f for f in FACES if bool(runs[f].get("success")) != THESIS[f]["success"]]
    ours = (", ".join(f"{f} {'yes' if runs[f].get('success') else 'no'}" for f in FACES)
            + (f"; differ: {', '.join(differ)}" if differ else "; all nine agree"))
    return _finding(fid, claim, thesis, ours, _holds(not differ), {"differ": differ})


def _f24_jaw_disc_order(records):
    from .jaw import FACES, THESIS

    fid, claim = "F24", "the discs tried and their order follow from the ratings (Tables 15-17)"
    thesis = "; ".join(f"{f} {','.join(THESIS[f]['discs_tried'])}" for f in FACES)
    runs = _jaw_runs(records)
    if set(runs) != set(FACES):
        return _no_data(fid, claim, thesis, "the jaw runs")
    differ = [f for f in FACES if list(runs[f].get("discs_tried", [])) != THESIS[f]["discs_tried"]]
    ours = ("; ".join(f"{f} {','.join(runs[f].get('discs_tried', []))}" for f in FACES)
            + (f"; differ: {', '.join(differ)}" if differ else "; all nine agree"))
    return _finding(fid, claim, thesis, ours, _holds(not differ), {"differ": differ})


def _f25_jaw_cycles(records):
    from .jaw import FACES, THESIS

    fid = "F25"
    claim = "the cycles each face takes (Tables 15-17; 631 is the cap)"
    thesis = ", ".join(f"{f} {THESIS[f]['cycles']}" for f in FACES)
    runs = _jaw_runs(records)
    if set(runs) != set(FACES):
        return _no_data(fid, claim, thesis, "the jaw runs")
    off = {f: runs[f].get("cycles") - THESIS[f]["cycles"] for f in FACES}
    far = [f for f in FACES if abs(off[f]) > NEAR_NUMBER * THESIS[f]["cycles"]]
    ours = (", ".join(f"{f} {runs[f].get('cycles')} ({off[f]:+d})" for f in FACES)
            + f"; {len(FACES) - len(far)} of {len(FACES)} within 10%"
            + (f" (off: {', '.join(far)})" if far else ""))
    return _finding(fid, claim, thesis, ours, _holds(not far), {"offsets": off, "far": far})


_FINDINGS = (
    _f0_baseline, _f1_sphere_vs_cylinder, _f2_radius_trend, _f3_radius_ranges,
    _f4_initial_finger, _f5_info_longer, _f6_double_contact, _f7_3f_3g, _f8_finger3_uniform,
    _f9_instability, _f10_optimum, _f11_lowest_stable, _f12_monotonic_fall, _f13_sphere_iii,
    _f14_cylinder_iii, _f15_grasp_no_trend, _f16_finger2_majority, _f17_cylinder_ii,
    _f18_cylinder_iv, _f19_complex_ranges, _f20_info_dominates, _f21_900_to_400, _f22_influence,
    _f23_jaw_success, _f24_jaw_disc_order, _f25_jaw_cycles,
)

#: Short titles of the findings, as printed in the report (``**F4 initial finger**``).
TITLES = {
    "F0": "baseline", "F1": "sphere vs cylinder", "F2": "radius trend",
    "F3": "radius ranges", "F4": "initial finger", "F5": "info longer than grasp",
    "F6": "double finger contact", "F7": "positions 3f and 3g", "F8": "finger 3 uniform",
    "F9": "instability (23)", "F10": "optimum weights", "F11": "total at lowest stable Wo",
    "F12": "fall to Wo 0.75", "F13": "sphere case III", "F14": "cylinder case III",
    "F15": "grasp stage no shape trend", "F16": "finger 2 majority",
    "F17": "cylinder case II", "F18": "cylinder case IV", "F19": "complex objects' ranges",
    "F20": "weights act on info", "F21": "900 to 400 cycles", "F22": "factor influence",
    "F23": "jaw faces grasped", "F24": "jaw disc order", "F25": "jaw cycles",
}


def findings(records: list) -> list:
    """The verdict on each claim Sections 5.1-5.5 make in words, from the records alone.

    Parameters
    ----------
    records : list of dict
        ``{"experiment", "params", "result"}`` as in ``results.json`` (any
        subset: a claim whose runs are missing gets the verdict ``"no data"``).

    Returns
    -------
    list of dict
        ``{"id", "claim", "thesis", "ours", "verdict", "evidence"}``; ``verdict``
        is ``"holds"``, ``"differs"`` or ``"no data"``, ``evidence`` a JSON-ready
        dict of the numbers it rests on.
    """
    return [f(records) for f in _FINDINGS]


# ---------------------------------------------------------------------------
# The report
# ---------------------------------------------------------------------------


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _fig_radius(records, out: Path) -> list:
    """Figures 30-32 analogs: info, grasp and total cycles against the radius."""
    t8 = _table8(records)
    if not any(t8[s] for s in _SHAPES):
        return []
    plt = _pyplot()
    paths = []
    for index, (number, stage, label) in enumerate(
            ((30, 0, "info Stage"), (31, 1, "grasp Stage"), (32, 2, "info + grasp"))):
        fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
        try:
            for shape, marker, color in (("cylinder", "x", "tab:orange"), ("sphere", "o", "tab:blue")):
                rs = sorted(r for r, res in t8[shape].items() if _ok(res))
                ax.plot(rs, [_cyc(t8[shape][r])[stage] for r in rs], marker=marker, color=color,
                        linestyle=":", label=shape)
                bad = sorted(r for r, res in t8[shape].items() if not _ok(res))
                if bad:
                    ax.plot(bad, [0] * len(bad), marker=marker, color=color, linestyle="none",
                            markersize=9, markeredgewidth=2, alpha=0.5)
            ax.set_xlim(5, 42)
            ax.set_ylim(bottom=-20)
            ax.set_xlabel("Radius [units]")
            ax.set_ylabel("Number of cycles")
            ax.set_title(f"Figure {number} analog: Sphere vs. Cylinder - {label}\n"
                         "(markers on 0: not grasped)", fontsize=10)
            ax.grid(True, linestyle=":", color="0.8")
            ax.legend()
            fig.tight_layout()
            path = out / f"fig{number}_{['info', 'grasp', 'total'][index]}_vs_radius.png"
            fig.savefig(path)
            paths.append(path)
        finally:
            plt.close(fig)
    return paths


def _fig_complex(records, out: Path) -> list:
    cx = _complex(records)
    if not cx:
        return []
    plt = _pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), dpi=110, sharey=True)
    try:
        for ax, kind, number in zip(axes, _SHAPES, (34, 37)):
            names = [c for c in cx if c.startswith(kind)]
            names.sort(key=lambda c: ("I", "II", "III", "IV", "V").index(c.split("-")[1]))
            xs = range(len(names))
            info = [_cyc(cx[c])[0] if _ok(cx[c]) else 0 for c in names]
            total = [_cyc(cx[c])[2] if _ok(cx[c]) else 0 for c in names]
            ax.bar([x - 0.2 for x in xs], total, width=0.4, color="0.25", label="Total")
            ax.bar([x + 0.2 for x in xs], info, width=0.4, color="0.75", label="Info")
            for x, c in zip(xs, names):
                if not _ok(cx[c]):
                    ax.text(x, 20, f"not grasped\n({cx[c].get('outcome')})", ha="center",
                            fontsize=7, color="tab:red", rotation=90, va="bottom")
            ax.set_xticks(list(xs), [f"Case {c.split('-')[1]}" for c in names])
            ax.set_title(f"Figure {number} analog: {kind.capitalize()}-Based Objects", fontsize=10)
            ax.set_ylabel("Number of cycles")
            ax.legend(fontsize=8)
        fig.tight_layout()
        path = out / "fig34_37_complex.png"
        fig.savefig(path)
    finally:
        plt.close(fig)
    return [path]


def _fig_table9(records, out: Path) -> list:
    t9 = _by(records, "table9", "shape", "finger")
    if not t9:
        return []
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(8, 4), dpi=110)
    try:
        labels, xs = [], 0
        for shape in _SHAPES:
            th = THESIS_TABLE9[shape]
            ax.bar(xs, th["info"], color="0.8", hatch="//", edgecolor="0.4", width=0.8,
                   label="thesis info" if shape == "sphere" else None)
            ax.bar(xs, th["grasp"], bottom=th["info"], color="0.95", hatch="//", edgecolor="0.4",
                   width=0.8, label="thesis grasp" if shape == "sphere" else None)
            labels.append(f"{shape}\nthesis")
            xs += 1
            for f in (1, 2, 3):
                res = t9.get((shape, f))
                if res is None:
                    continue
                i, g, _ = _cyc(res) if _ok(res) else (0, 0, 0)
                ax.bar(xs, i, color="tab:blue", width=0.8,
                       label="ours info" if (shape, f) == ("sphere", 1) else None)
                ax.bar(xs, g, bottom=i, color="tab:green", width=0.8,
                       label="ours grasp" if (shape, f) == ("sphere", 1) else None)
                if not _ok(res):
                    ax.text(xs, 20, res.get("outcome"), rotation=90, ha="center", color="tab:red")
                labels.append(f"{shape}\nfinger {f}")
                xs += 1
            xs += 0.5
        ticks, x = [], 0
        for shape in _SHAPES:
            n = 1 + sum(1 for f in (1, 2, 3) if (shape, f) in t9)
            ticks.extend(x + k for k in range(n))
            x += n + 0.5
        ax.set_xticks(ticks, labels, fontsize=8)
        ax.set_ylabel("Number of cycles (info + grasp)")
        ax.set_title("Table 9: varying the finger in contact (position 1)", fontsize=10)
        ax.legend(fontsize=8, ncol=2)
        fig.tight_layout()
        path = out / "table9.png"
        fig.savefig(path)
    finally:
        plt.close(fig)
    return [path]


def _fig_positions(records, out: Path) -> list:
    from .scene import RING_POLAR_DEG, front_offset, positions

    data = {f: _positions(records, f) for f in (2, 3)}
    if not any(data.values()):
        return []
    plt = _pyplot()
    infos = [_cyc(r)[0] for d in data.values() for r in d.values() if _ok(r)]
    vmin, vmax = (min(infos), max(infos)) if infos else (0, 1)
    if vmin == vmax:
        vmin, vmax = vmin - 1, vmax + 1
    fig, axes = plt.subplots(1, 2, figsize=(11.5, 5.6), dpi=110)
    try:
        mappable = None
        for ax, finger in zip(axes, (2, 3)):
            pos = data[finger]
            ax.add_patch(plt.Circle((0, 0), 1.0, fill=False, color="k", linewidth=1.2))
            for alpha in RING_POLAR_DEG.values():
                ax.add_patch(plt.Circle((0, 0), math.sin(math.radians(alpha)), fill=False,
                                        color="0.85", linestyle="--", linewidth=0.7))
            for name in positions():
                res = pos.get(name)
                dy, dz = front_offset(name, 1.0)
                sx = -dy  # the hand's view: screen-right is -y
                if res is None:
                    continue
                if _ok(res):
                    mappable = ax.scatter([sx], [dz], c=[_cyc(res)[0]], cmap="viridis",
                                          vmin=vmin, vmax=vmax, s=140, edgecolors="k",
                                          linewidths=0.5)
                    text = f"{name}\n{_cyc(res)[0]}"
                elif res.get("outcome") == "refused":
                    ax.scatter([sx], [dz], facecolors="none", edgecolors="0.5", s=140)
                    text = f"{name}\nrefused"
                else:
                    ax.scatter([sx], [dz], marker="x", color="tab:red", s=90)
                    text = f"{name}\n{res.get('outcome')}"
                ax.annotate(text, (sx, dz), textcoords="offset points", xytext=(0, 8),
                            ha="center", fontsize=6)
            ax.set_xlim(-1.2, 1.2)
            ax.set_ylim(-1.2, 1.25)
            ax.set_aspect("equal")
            ax.set_xlabel("-Y axis (front view, seen from the hand)")
            ax.set_ylabel("+Z")
            ax.set_title(f"finger {finger}" + (" (Figure 40 analog)" if finger == 2 else
                                                " (Table 11)"), fontsize=10)
        if mappable is not None:
            fig.colorbar(mappable, ax=list(axes), label="info cycles", shrink=0.8)
        fig.suptitle("Contact positions on a sphere r 30, coloured by info cycles", fontsize=11)
        path = out / "fig40_positions.png"
        fig.savefig(path)
    finally:
        plt.close(fig)
    return [path]


def _fig_weights(records, out: Path) -> list:
    rows = _weights_runs(records)
    if not rows:
        return []
    plt = _pyplot()
    fig, ax = plt.subplots(figsize=(7.2, 4.4), dpi=110)
    try:
        ok = [(wo, res) for wd, wo, res in rows if _ok(res)]
        for stage, name, style in ((2, "total", "-o"), (0, "info", "--s"), (1, "grasp", ":^")):
            ax.plot([w for w, _ in ok], [_cyc(r)[stage] for _, r in ok], style, label=f"ours {name}",
                    markersize=4)
        bad = [(wo, res) for wd, wo, res in rows if not _ok(res)]
        if bad:
            ax.plot([w for w, _ in bad], [0] * len(bad), "x", color="tab:red", markersize=8,
                    label="ours unstable (" + ", ".join(sorted({r.get('outcome') for _, r in bad}))
                    + ")")
        ax.axvspan(-0.025, 0.5 + 0.0001, color="tab:red", alpha=0.07,
                   label="unstable by (23): Wo <= Wd or Wd = 0")
        ax.axvspan(0.975, 1.025, color="tab:red", alpha=0.07)
        ax.plot([0.55], [THESIS_LOWEST_STABLE_TOTAL], "*", color="k", markersize=12,
                label="thesis: 932 at the lowest stable Wo")
        ax.axvline(THESIS_OPTIMUM_WO, color="k", linestyle="-.", linewidth=0.8,
                   label="thesis optimum Wo 0.80")
        ax.set_xlim(-0.03, 1.03)
        ax.set_xlabel("Opportunistic Weight (= 1 - Default Weight)")
        ax.set_ylabel("Number of cycles")
        ax.set_title("Figure 45 analog: system performance for various weighting factors",
                     fontsize=10)
        ax.legend(fontsize=7)
        ax.grid(True, linestyle=":", color="0.85")
        fig.tight_layout()
        path = out / "fig45_weights.png"
        fig.savefig(path)
    finally:
        plt.close(fig)
    return [path]


def _md_table(header: list, rows: list) -> list:
    lines = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    lines += ["| " + " | ".join(str(c) for c in row) + " |" for row in rows]
    return lines


def _img(path: Path, out: Path, alt: str) -> str:
    return f"![{alt}]({path.relative_to(out).as_posix()})"


def _thesis_table8_cell(shape: str, radius: float) -> str:
    cell = _TABLE8_SEED.get(radius, (None, None))[_SHAPES.index(shape)]
    lo, hi = THESIS_GRASPED[shape]
    implied = "Yes" if lo - _EPS <= radius <= hi + _EPS else "No"
    if radius == 40.0:
        return "not in the table; §5.5 ⇒ No"
    if cell == "Yes":
        return "Yes"
    if cell == "Yes?":
        return "one of the two cells survives; text ⇒ Yes"
    if cell == "lost":
        return f"lost; text ⇒ {implied}"
    return f"blank; text ⇒ {implied}"


def _behaviour_section(records, out: Path, lines: list) -> None:
    runs = _runs(records, "behaviour")
    lines += ["## 5.1 Resultant behaviour (Figures 24-29)", ""]
    if not runs:
        lines += ["Not run (`--only`).", ""]
        return
    res = runs[0]["result"]
    lines.append(f"The baseline (sphere r 30, finger 3 at position 1, weights 0.30/0.70): "
                 f"thesis 471 info + 208 grasp = 679 cycles; ours {_fmt(res)} "
                 f"({res.get('outcome')}). The total is the calibration target (design.md §8).")
    lines.append("")
    trace_path = out / "behaviour" / "trace.jsonl"
    if trace_path.is_file():
        from .plot import SHAPE_DESCRIPTION_AGENTS

        trace = [json.loads(line) for line in trace_path.read_text().splitlines() if line.strip()]
        start = next((e["cycle"] for e in trace if e.get("stage", "info") == "info"
                      and e["agent"] not in SHAPE_DESCRIPTION_AGENTS), None)
        info_end = max((e["cycle"] for e in trace if e.get("stage") == "info"), default=None)
        if start is not None:
            lines.append(f"Shape description: thesis cycles 1-13, ours 1-{start - 1}; shape "
                         f"matching: thesis 14-471, ours {start}-{info_end} (Figure 26).")
            lines.append("")
    figs = [("profile.png", "Figure 24: agent execution profile"),
            ("profile_info.png", "Figure 26: info stage"),
            ("profile_first100.png", "Figure 27: the first 100 cycles"),
            ("profile_grasp.png", "Figure 29: grasp stage")]
    for name, alt in figs:
        p = out / "behaviour" / name
        if p.is_file():
            lines += [f"{alt} (ours; the thesis's plot survives only as its caption and axis "
                      "labels):", "", _img(p, out, alt), ""]
    snaps = sorted((out / "behaviour").glob("snapshot_cycle*.png"))
    if snaps:
        lines.append("Figures 25 and 28 (snapshots; thesis cycles 1, 13, 131, 331, 429, 471 and "
                     "471, 474, 529, 562, 617, 679; the drawings are lost). Ours, at the start, "
                     "the start of shape matching, the stage change and the end:")
        lines.append("")
        lines.append(" ".join(_img(p, out, p.stem) for p in snaps))
        lines.append("")


def _table8_section(records, out: Path, figures: list, lines: list) -> None:
    lines += ["## 5.2.1 Sphere vs. cylinder (Table 8, Figures 30-32)", ""]
    t8 = _table8(records)
    if not any(t8[s] for s in _SHAPES):
        lines += ["Not run (`--only`).", ""]
        return
    lines.append("Table 8 as the seed gives it (lines 2988-3008): the row for r 20.0 is lost, "
                 "r 32.5 and 35.0 keep one \"Yes\" each (which column is lost), and the sphere "
                 "column is blank below 17.5; the text (lines 3017-3019) gives the ranges "
                 "sphere 17.5-37.5 and cylinder 10.0-37.5, and §5.5 the upper bound (80 units "
                 "tall, within 5% not graspable: r 40 fails). Ours: outcome and "
                 "info/grasp/total cycles.")
    lines.append("")
    rows = []
    for r in TABLE8_RADII:
        row = [f"{r:.1f}"]
        for shape in _SHAPES:
            res = t8[shape].get(r)
            row += [_thesis_table8_cell(shape, r),
                    "—" if res is None else ("Yes " if _ok(res) else "No ") + f"({_fmt(res)})"]
        rows.append(row)
    lines += _md_table(["radius", "thesis sphere", "ours sphere", "thesis cylinder",
                        "ours cylinder"], rows)
    lines.append("")
    lines.append("Figures 30-32: the thesis's plotted points are unreadable in the seed; only "
                 "the text's trends survive (sphere above cylinder in the info stage, no trend "
                 "in the grasp stage, both falling with radius, not monotonically). Ours:")
    lines.append("")
    for p in figures:
        lines += [_img(p, out, p.stem), ""]


def _complex_section(records, out: Path, figures: list, lines: list) -> None:
    lines += ["## 5.2.2 Simple vs. complex (Figures 33-38)", ""]
    cx = _complex(records)
    if not cx:
        lines += ["Not run (`--only`).", ""]
        return
    lines.append("Figures 34 and 37 (the bar charts) are lost; what the text says is in the "
                 "thesis column. Finger 2 touches at position 1 (the y-z centre); the "
                 "placements are those of `docs/contact-map.md`.")
    lines.append("")
    thesis_text = {
        "sphere-I": "the simple sphere", "sphere-II": "cylinder met by finger 3 at cycle 154",
        "sphere-III": "cylinder never met: = case I", "sphere-IV":
            "cylinder met by fingers 1 and 2 at cycle 15",
        "sphere-V": "both shapes found during shape description",
        "cylinder-I": "the simple cylinder", "cylinder-II": "grasped, more cycles than case I",
        "cylinder-III": "cannot be grasped (stagnates)", "cylinder-IV":
            "sphere not detected: like case I",
        "cylinder-V": "sphere found during shape description",
    }
    rows = []
    from .scene import CASES

    for c in CASES:
        res = cx.get(c)
        if res is None:
            continue
        i, g, t = _cyc(res)
        rows.append([c, thesis_text[c], res.get("outcome"), i, g, t])
    lines += _md_table(["case", "thesis (text)", "ours outcome", "info", "grasp", "total"], rows)
    lines.append("")
    for p in figures:
        lines += [_img(p, out, p.stem), ""]


def _table9_section(records, out: Path, figures: list, lines: list) -> None:
    lines += ["## 5.3.1 The finger in initial contact (Table 9)", ""]
    t9 = _by(records, "table9", "shape", "finger")
    if not t9:
        lines += ["Not run (`--only`).", ""]
        return
    lines.append("Table 9 survives whole in the seed (lines 3313-3323).")
    lines.append("")
    rows = []
    for f in (1, 2, 3):
        row = [f"finger {f}"]
        for shape in _SHAPES:
            th = THESIS_TABLE9[shape]
            res = t9.get((shape, f))
            row += [f"{th['info']}/{th['grasp']}/{th['total']}", _fmt(res)]
        rows.append(row)
    lines += _md_table(["finger", "thesis sphere", "ours sphere", "thesis cylinder",
                        "ours cylinder"], rows)
    lines.append("")
    lines.append("(info/grasp/total cycles)")
    lines.append("")
    for p in figures:
        lines += [_img(p, out, p.stem), ""]


def _positions_section(records, out: Path, figures: list, lines: list) -> None:
    from .scene import positions

    lines += ["## 5.3.2 Contact location (Tables 10-11, Figure 40)", ""]
    data = {f: _positions(records, f) for f in (2, 3)}
    if not any(data.values()):
        lines += ["Not run (`--only`).", ""]
        return
    lines.append("Sphere r 30. The seed keeps only Table 10's row for position 1 (471/208/679) "
                 "and Table 11's single uniform row (471/208/679 at every position); the other "
                 "cells of Table 10 and Figure 40 are lost, and the text says which positions "
                 "differ. Every start here accepts another finger already touching "
                 "(`allow_other_contacts=True`): with finger 2, positions 4f, 4g, 5f and 5g "
                 "start with finger 1's tip inside the sphere (`docs/contact-map.md`).")
    lines.append("")
    text2 = {p: "slightly fewer info, same grasp" for p in DOUBLE_CONTACT}
    text2.update({p: "markedly different; 3f = 3g" for p in SPECIAL_3FG})
    text2["1"] = "471/208/679"
    rows = []
    for p in positions():
        r2, r3 = data[2].get(p), data[3].get(p)
        rows.append([p, text2.get(p, "majority (lost)"), _fmt(r2), "471/208/679", _fmt(r3)])
    lines += _md_table(["position", "thesis finger 2 (Table 10)", "ours finger 2",
                        "thesis finger 3 (Table 11)", "ours finger 3"], rows)
    lines.append("")
    refused = [(f, p, r.get("reason")) for f, d in data.items() for p, r in d.items()
               if r.get("outcome") == "refused"]
    if refused:
        lines.append("Refused scenes: " + "; ".join(f"finger {f} at {p}: {why}"
                                                     for f, p, why in refused))
        lines.append("")
    for p in figures:
        lines += [_img(p, out, p.stem), ""]


def _table12_section(records, out: Path, figures: list, lines: list) -> None:
    lines += ["## 5.4 The rating system (Table 12, Figure 45)", ""]
    rows_w = _weights_runs(records)
    if not rows_w:
        lines += ["Not run (`--only`).", ""]
        return
    lines.append("Table 12's cells are all lost: the seed (lines 3481-3487) keeps only its "
                 "header (Wd, Wo, outcome, info and total cycles). What survives is Equation (23) "
                 "(line 3497, printed as the stable region {Wo > Wd, Wd != 0}: unstable for "
                 "Wo <= Wd or Wd = 0), the total 932 at the lowest stable Wo (0.55 on this "
                 "grid), the monotonic fall to Wo 0.75 and the optimum Wo 0.80 (lines "
                 "3526-3533). Unstable = the cycle limit (an endless loop) or the end agent "
                 f"(an inappropriate end); the cycle limit is {MAX_CYCLES}.")
    lines.append("")
    rows = []
    for wd, wo, res in sorted(rows_w):
        th = "stable" if _stable_by_23(wd, wo) else "unstable"
        tt = "932 (text)" if abs(wo - 0.55) < _EPS else ("optimum" if abs(wo - 0.80) < _EPS else "lost")
        i, g, t = _cyc(res)
        rows.append([f"{wd:.2f}", f"{wo:.2f}", th, tt, res.get("outcome"), i, g, t])
    lines += _md_table(["Wd", "Wo", "thesis (23)", "thesis total", "ours outcome", "info",
                        "grasp", "total"], rows)
    lines.append("")
    for p in figures:
        lines += [_img(p, out, p.stem), ""]


def _jaw_section(records, lines: list) -> None:
    from .jaw import FACES, THESIS

    runs = _jaw_runs(records)
    if not runs:
        return
    lines += ["## 6.3 The jaw gripper (Tables 15-17)", "",
              "The EOS of Chapter 6 on the nine faces (`eos jaw --face NAME`; the pins, the faces "
              "and Table 14's sub-ratings are chosen in `docs/jaw.md`, the faces from the chapter's "
              "words, so success and the disc order are not independent evidence). Thesis columns "
              "Tables 15, 16, 17 at seed lines 4160, 4301, 4377.", ""]
    rows = []
    for face in FACES:
        if face not in runs:
            continue
        o, t = runs[face], THESIS[face]
        rows.append([str(t["table"]), face,
                     f"{'yes' if o.get('success') else 'no'} / {'yes' if t['success'] else 'no'}",
                     f"{o.get('cycles')} / {t['cycles']}",
                     f"{','.join(o.get('discs_tried', []))} / {','.join(t['discs_tried'])}",
                     str(o.get("distinct_edges", ""))])
    lines += _md_table(["Table", "Face", "Success (ours / thesis)", "Cycles (ours / thesis)",
                        "Discs tried (ours / thesis)", "Distinct edges (ours)"], rows)
    lines.append("")


def _evidence_text(evidence: dict) -> str:
    return json.dumps(evidence, separators=(", ", ": "))


def _timing_section(records, extras, wall_s, jobs, lines: list) -> None:
    if extras is None:
        return
    secs = [(e or {}).get("seconds", 0.0) for e in extras]
    limited = [(r, s) for r, s in zip(records, secs)
               if r["result"].get("outcome") == "cycle_limit"]
    plot_s = sum((e or {}).get("plot_seconds", 0.0) for e in extras)
    lines += ["## Run time", ""]
    total_s = sum(secs)
    lines.append(f"{len(records)} runs on {jobs} worker processes in {wall_s:.1f} s wall, "
                 f"figures and report included (the runs' own seconds in their workers sum to "
                 f"{total_s:.1f} s, mean {total_s / max(len(secs), 1):.2f} s; the behaviour "
                 f"run's figures {plot_s:.1f} s more); {len(limited)} runs hit the cycle limit of "
                 f"{MAX_CYCLES}, taking {sum(s for _, s in limited):.1f} s of it.")
    lines.append("")
    by_exp = {}
    for r, s in zip(records, secs):
        e = by_exp.setdefault(r["experiment"], [0, 0.0, 0])
        e[0] += 1
        e[1] += s
        e[2] += r["result"].get("outcome") == "cycle_limit"
    lines += _md_table(["experiment", "runs", "seconds (sum)", "cycle limits"],
                       [[k, v[0], f"{v[1]:.1f}", v[2]] for k, v in sorted(by_exp.items())])
    lines.append("")
    slow = sorted(zip(records, secs), key=lambda rs: -rs[1])[:6]
    lines.append("The slowest runs: " + "; ".join(
        f"{describe(r['experiment'], r['params'])} {s:.1f} s ({_fmt(r['result'])}, "
        f"{1000.0 * s / max(_cyc(r['result'])[2] or 1, 1):.2f} ms per cycle)" for r, s in slow)
        + ".")
    lines.append("")


def write_report(out: Path, records: list, found: list, *, extras=None, wall_s=None,
                 jobs=None) -> Path:
    """Write ``report.md`` and its figures into ``out``; returns the report's path."""
    out = Path(out)
    figs = {
        "table8": _fig_radius(records, out),
        "complex": _fig_complex(records, out),
        "table9": _fig_table9(records, out),
        "positions": _fig_positions(records, out),
        "table12": _fig_weights(records, out),
    }
    ran = sorted({r["experiment"] for r in records}, key=EXPERIMENTS.index)
    limited = sum(1 for r in records if r["result"].get("outcome") == "cycle_limit")
    lines = [
        "# Chapter 5 side by side: the thesis and this rebuild",
        "",
        f"Written by `eos reproduce`: {len(records)} runs ({', '.join(ran)}), each the "
        f"baseline (sphere r 30, finger 3 at position 1, weights 0.30/0.70, seed 0) but for what "
        f"its experiment varies, with a cycle limit of {MAX_CYCLES} (a run that never ends shows "
        f"as `cycle_limit`; {limited} did). The model's constants are calibrated on the "
        "baseline's total only (design.md §8); every other number is as it came out. "
        "Thesis numbers are from the seed `000_d9b90850dc172b64.txt` (line numbers given); a "
        "cell the scan lost is marked lost. Every record is in `results.json`, the verdicts in "
        "`findings.json`.",
        "",
        "## Findings",
        "",
        "Each claim that Sections 5.1-5.5 make in words, with our verdict, computed by "
        "`eos_bridge.reproduce.findings` from `results.json` alone (`no data` when its runs were "
        "not run).",
        "",
    ]
    lines += _md_table(["id", "claim", "thesis", "ours", "verdict"],
                       [[f["id"], f["claim"], f["thesis"], f["ours"], f"**{f['verdict']}**"]
                        for f in found])
    lines.append("")
    _behaviour_section(records, out, lines)
    _table8_section(records, out, figs["table8"], lines)
    _complex_section(records, out, figs["complex"], lines)
    from .stansfield import stansfield_section

    lines += stansfield_section(records, out)
    _table9_section(records, out, figs["table9"], lines)
    _positions_section(records, out, figs["positions"], lines)
    _table12_section(records, out, figs["table12"], lines)
    _jaw_section(records, lines)
    from .quality_report import quality_section

    lines += quality_section(records, out)
    lines += ["## The findings in detail", ""]
    for f in found:
        lines.append(f"**{f['id']} {TITLES.get(f['id'], '')}** — verdict: {f['verdict']}")
        lines.append("")
        lines.append(f"- claim: {f['claim']}")
        lines.append(f"- thesis: {f['thesis']}")
        lines.append(f"- ours: {f['ours']}")
        lines.append(f"- evidence: `{_evidence_text(f['evidence'])}`")
        lines.append("")
    if wall_s is not None:
        _timing_section(records, extras, wall_s, jobs, lines)
    path = out / "report.md"
    path.write_text("\n".join(lines) + "\n", encoding="utf-8")
    return path


# ---------------------------------------------------------------------------
# The command
# ---------------------------------------------------------------------------


def reproduce(out, only=None, jobs=None, progress=True) -> dict:
    """Run the experiments and write ``results.json``, ``findings.json`` and ``report.md``.

    Parameters
    ----------
    out : str or Path
        The directory (created if missing).
    only : iterable of str, optional
        Experiment names (default all).
    jobs : int, optional
        Worker processes (default ``os.cpu_count()``).
    progress : bool, optional
        Show the progress line on standard error.

    Returns
    -------
    dict
        ``records``, ``findings``, ``wall_s`` and the paths written.
    """
    start = time.perf_counter()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    jobs = jobs or os.cpu_count() or 1
    runs = plan(only)
    bar = Progress(len(runs)) if progress else None
    if bar:
        bar.start(f"{len(runs)} runs on {min(jobs, len(runs))} worker processes")
    try:
        records, extras = run_all(runs, jobs, out, bar)
    finally:
        if bar:
            bar.close()
    from .quality_report import verify_records

    verify_records(records, jobs)  # issue 12: the physics check of every grasped run
    results_path = out / "results.json"
    results_path.write_text(json.dumps(records, indent=1) + "\n", encoding="utf-8")
    found = findings(records)
    findings_path = out / "findings.json"
    findings_path.write_text(json.dumps(found, indent=1) + "\n", encoding="utf-8")
    wall_s = time.perf_counter() - start
    report_path = write_report(out, records, found, extras=extras, wall_s=wall_s, jobs=jobs)
    return {"records": records, "findings": found, "wall_s": time.perf_counter() - start,
            "results": results_path, "findings_path": findings_path, "report": report_path}


def _error(message: str) -> int:
    print(f"eos: error: {message}", file=sys.stderr)
    return 2


def main_reproduce(out: Optional[str], only: Optional[str], jobs: Optional[str]) -> int:
    """``eos reproduce``: check the options (one line and exit 2 if bad), then run."""
    names = None
    if only is not None:
        names = [n.strip() for n in only.split(",") if n.strip()]
        unknown = [n for n in names if n not in EXPERIMENTS]
        if not names or unknown:
            return _error(f"--only must be a comma-separated list of {', '.join(EXPERIMENTS)}, "
                          f"got {only}")
        names = list(dict.fromkeys(names))
    if jobs is None:
        n_jobs = os.cpu_count() or 1
    else:
        try:
            n_jobs = int(str(jobs).strip())
        except ValueError:
            n_jobs = 0
        if n_jobs < 1:
            return _error(f"--jobs must be an integer >= 1, got {jobs}")
    target = Path(out or "out/reproduce")
    if target.exists() and not target.is_dir():
        return _error(f"--out must name a directory, got the file {target}")
    try:
        done = reproduce(target, names, n_jobs)
    except KeyboardInterrupt:
        print("\neos: interrupted", file=sys.stderr)
        return 130
    verdicts = Counter(f["verdict"] for f in done["findings"])
    print(f"{len(done['records'])} runs in {done['wall_s']:.1f} s on {n_jobs} processes; "
          f"findings: " + ", ".join(f"{v} {k}" for k, v in sorted(verdicts.items())))
    for key in ("results", "findings_path", "report"):
        print(f"wrote {done[key]}")
    return 0
