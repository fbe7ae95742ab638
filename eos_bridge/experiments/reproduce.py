"""``eos reproduce``: every Chapter 5 (and 6) experiment rerun over seeds and set beside the thesis.

The reproduction is three parts, each in its own place:

* the experiments are data, sweep specs shipped in the package
  (``eos_bridge/experiments/specs/<name>.toml``, listed by ``eos sweep --list``):

  ============  ==========================================================  ======
  name          what                                                        runs
  ============  ==========================================================  ======
  behaviour     the baseline and its figures (Figures 24-29, Section 5.1)   1
  table8        sphere and cylinder, radius 10.0 ... 37.5 step 2.5, and 40  26
  complex       sphere-I ... sphere-V, cylinder-I ... cylinder-V (5.2.2)    10
  table9        finger 1, 2, 3 at position 1, sphere and cylinder (5.3.1)   6
  positions     the whole contact-position map, finger 2 and finger 3       66
  table12       Wd = 0.00 ... 1.00 step 0.05, Wo = 1 - Wd (Section 5.4)     21
  jaw           the jaw gripper on the nine faces (Tables 15-17)            9
  ============  ==========================================================  ======

  each run at every seed of ``--seeds N`` (0 ... N-1, default 10; the jaw runs have
  no seed), and the :data:`ABLATIONS` beside them;
* the findings are :mod:`eos_bridge.experiments.findings`, one small function per claim over
  the records;
* the figures and the report are :mod:`eos_bridge.experiments.report`.

This module runs the specs into the results store (``DIR/store.sqlite`` by default:
a rerun resumes, and a run already in the store is not run again), reads the rows
back as records ``{"experiment", "params", "result"}`` and writes into ``DIR``:
``results.json`` (one record per run, with its seed, sorted by :func:`record_key`),
``findings.json`` and ``report.md`` with its figures.  The verdicts are a pure
function of ``results.json`` (``tests/test_reproduce.py`` recomputes them).
Nothing here tunes anything (design.md §8).
"""

from __future__ import annotations

import json
import os
import re
import time
from pathlib import Path
from typing import Iterable, Optional

from ..bridge import prolog_dir
from ..checks.paths import Outputs, atomic_write
from ..episode.calibrations import apply_to_spec, load_calibration
from ..plot import pyplot
from .closure_report import verify_closure_records
from .findings import BASELINE  # noqa: F401 - re-exported: the thesis's numbers and the rules
from .findings import (BY_CONSTRUCTION, DOUBLE_CONTACT, MAX_CYCLES, SPECIAL_3FG, THESIS_BASELINE,
                       THESIS_GRASPED, THESIS_TABLE9, TITLES, _face_index, _position_index,
                       findings)
from .quality_report import PhysicsFollowUps, verify_records
from .readings import EXTRA, PASS3, READINGS
from .report import describe, write_report  # noqa: F401
from .store import Store
from .sweep import load_spec, run_tasks, spec_tasks

__all__ = ["EXPERIMENTS", "ABLATIONS", "MAX_CYCLES", "plan", "record_key", "findings",
           "write_report", "reproduce", "experiment_spec", "stored_records"]

#: The experiments, in the order of Chapter 5 (each a shipped spec of that name).
EXPERIMENTS = ("behaviour", "table8", "complex", "table9", "positions", "table12", "jaw")

#: Experiments beyond the default reproduction, run only when ``--only`` names them:
#: ``closure`` (issue 12), Table 8's radii under every ``--closure`` acceptance.
OPTIONAL_EXPERIMENTS = ("closure",)

#: The default number of seeds (0 ... N-1) of every seeded run.
DEFAULT_SEEDS = 10

#: The ablations: every seeded experiment again with one constant of params.pl
#: changed (design.md §8: the other reading of a conflict stays a named setting).
#: ``seeds`` caps their seeds; ``requires`` is the constant they need (an ablation
#: whose constant this model lacks is reported as not run).
ABLATIONS = (
    {"name": "ep1_noise_0", "label": "EP1 noise 0", "params": {"ep1_noise": 0},
     "requires": "ep1_noise", "seeds": 1,
     "reason": "EP1 without its measurement noise, against the assumed sigma of params.pl "
               "(ep1_noise). The seed only draws that noise, so without it every seed is the "
               "same run: one seed."},
    {"name": "centre_estimate", "label": "centring on the estimate",
     "params": {"orientation_centre": "estimate"}, "requires": "orientation_centre",
     "seeds": 3,
     "reason": "orientation centres the hand on the EP1 estimate (Section 2.3.1, seed lines "
               "985-987) instead of on the object (Listing 11, lines 1433-1444, the default); "
               "at the first 3 seeds, against the default at the same seeds."},
) + READINGS + PASS3 + EXTRA  # opt-in (``optional``): eos reproduce --ablations readings

#: Table 8's radii and Table 12's Wd, as the shipped specs give them.
TABLE8_RADII = (10.0, 12.5, 15.0, 17.5, 20.0, 22.5, 25.0, 27.5, 30.0, 32.5, 35.0, 37.5, 40.0)
TABLE12_WD = tuple(round(0.05 * k, 2) for k in range(21))


# ---------------------------------------------------------------------------
# The plan: the shipped specs
# ---------------------------------------------------------------------------


def experiment_spec(name: str, seeds: Optional[list] = None, params: Optional[dict] = None,
                    suffix: str = ""):
    """The shipped spec of one experiment, at ``seeds`` and with ``params`` added."""
    if name not in EXPERIMENTS + OPTIONAL_EXPERIMENTS:
        raise ValueError(f"unknown experiment {name!r}; expected one of "
                         f"{', '.join(EXPERIMENTS + OPTIONAL_EXPERIMENTS)}")
    spec = load_spec(name)
    if seeds is not None and spec.kind != "jaw":
        spec.seeds = list(seeds)
        if name == "behaviour":
            spec.trace = [seeds[0]]  # the figures need one trace: the first seed's
    if params:  # an ablation: its findings need neither the trace nor the extras
        spec.params = dict(spec.params, **params)
        spec.trace = False
        spec.extras = []
    spec.name = name + suffix
    return spec


def _task_params(task: dict) -> dict:
    """A task's parameters as a record has them (``eos run``'s names and the seed)."""
    if task["kind"] == "jaw":
        return dict(task["params"])
    p = {k: v for k, v in task["params"].items()}
    p["seed"] = task["seed"]
    return p


def plan(only: Optional[Iterable[str]] = None, seeds: Optional[list] = None) -> list:
    """The runs: a list of ``(experiment, params)`` in :func:`record_key` order.

    Parameters
    ----------
    only : iterable of str, optional
        Experiment names (default: all of :data:`EXPERIMENTS`).
    seeds : list of int, optional
        Default: the specs' own (seed 0).
    """
    names = EXPERIMENTS if only is None else tuple(only)
    for name in names:
        if name not in EXPERIMENTS:
            raise ValueError(f"unknown experiment {name!r}; expected one of {', '.join(EXPERIMENTS)}")
    runs = [(name, _task_params(t)) for name in EXPERIMENTS if name in names
            for t in spec_tasks(experiment_spec(name, seeds), model="plan")]
    return sorted(runs, key=lambda run: record_key({"experiment": run[0], "params": run[1]}))


def run_kwargs(experiment: str, params: dict) -> dict:
    """The keywords of :func:`eos_bridge.episode.api.run_episode` (or, for ``jaw``,
    :func:`eos_bridge.jaw.gripper.run_jaw`) for one run."""
    if experiment == "jaw":
        return {"face": params["face"], "weights": tuple(params["weights"]),
                "max_cycles": params["max_cycles"]}
    return {
        "shape": params["shape"], "radius": params["radius"], "case": params["case"],
        "finger": params["finger"], "position": params["position"],
        "weights": tuple(params["weights"]), "seed": params["seed"],
        "max_cycles": params["max_cycles"],
        "allow_other_contacts": bool(params.get("allow_other_contacts",
                                                experiment == "positions")),
    }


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


# ---------------------------------------------------------------------------
# Running and reading back
# ---------------------------------------------------------------------------


def _constant_exists(name: str) -> bool:
    """Whether ``prolog/params.pl`` defines the constant (read as text: no engine here)."""
    text = (prolog_dir() / "params.pl").read_text(encoding="utf-8")
    return re.search(rf"^constant\(\s*{re.escape(name)}\s*,", text, re.M) is not None


def _record(experiment: str, task: dict, row: Optional[dict]) -> dict:
    if row is None:
        result = {"outcome": "not run", "reason": "not in the store"}
    elif row["status"] == "done":
        result = row["result"]
    elif (row.get("result") or {}).get("outcome") == "refused":
        result = row["result"]
    else:
        result = {"outcome": "error", "reason": row.get("error")}
    return {"experiment": experiment, "params": _task_params(task), "result": result}


def stored_records(store, experiment_tasks: list) -> tuple:
    """``(records, [(record, wall_s)])`` of ``[(experiment, tasks)]`` from the store."""
    keys = [t["key"] for _, tasks in experiment_tasks for t in tasks]
    rows = {r["key"]: r for r in store.rows(keys=sorted(set(keys)))}
    records, seconds = [], []
    for experiment, tasks in experiment_tasks:
        for t in tasks:
            rec = _record(experiment, t, rows.get(t["key"]))
            records.append(rec)
            seconds.append((rec, (rows.get(t["key"]) or {}).get("wall_s")))
    order = sorted(range(len(records)), key=lambda i: record_key(records[i]))
    return [records[i] for i in order], [seconds[i] for i in order]


def _write_json(path: Path, value) -> None:
    atomic_write(path, json.dumps(value, indent=1) + "\n")


def _preload_pyplot():
    """Import matplotlib's pyplot (the report's) in a thread: the parent mostly waits for
    its workers, and the import then costs nothing after them.  Returns the thread."""
    import threading


    def load() -> None:
        try:
            pyplot()
        except Exception:  # noqa: BLE001 - the report then meets (and says) it itself
            pass

    thread = threading.Thread(target=load, name="eos-preload", daemon=True)
    thread.start()
    return thread


def _label(calibration) -> str:
    """How the report names a calibration: its name or file, else its overrides' names."""
    if isinstance(calibration, dict):
        return "overrides of " + ", ".join(sorted(calibration))
    return str(calibration)


def reproduce(out, only=None, jobs=None, seeds: int = DEFAULT_SEEDS, store=None,
              ablations=None, quiet: bool = True, note=None, physics: str = "table8",
              calibration=None) -> dict:
    """Run the experiments into the store and write ``results.json``, ``findings.json``
    and ``report.md``.

    Parameters
    ----------
    out : str or Path
        The directory (created if missing).
    only : iterable of str, optional
        Experiment names (default all).
    jobs : int, optional
        Worker processes (default ``os.cpu_count()``), capped at the runs to do.
    seeds : int
        Every seeded run at seeds ``0 ... seeds-1``.
    store : str or Path, optional
        The results store (default ``out/store.sqlite``).
    ablations : iterable of str, optional
        Names of :data:`ABLATIONS` to run (default all but the ``optional`` ones, issue
        8's readings; ``[]`` for none).
    quiet : bool
        No progress bar.
    physics : str
        Which grasped runs the MuJoCo check covers
        (:data:`eos_bridge.experiments.quality_report.PHYSICS_SCOPES`; default ``table8``).
    calibration : str, path or dict, optional
        A named calibration, a calibration file or its overrides
        (:func:`eos_bridge.calibration.load_calibration`): beneath every spec's and
        ablation's own constants.  Default None: the uncalibrated model.

    Returns
    -------
    dict
        ``records``, ``findings``, ``ablations``, ``wall_s``, ``summary`` (of the
        sweep) and the paths written.
    """
    start = time.perf_counter()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    names = [n for n in EXPERIMENTS + OPTIONAL_EXPERIMENTS
             if (n in EXPERIMENTS if only is None else n in set(only))]
    seed_list = list(range(seeds))

    calibrated = load_calibration(calibration)

    def shipped(name, seed_list, params=None, suffix=""):
        spec = experiment_spec(name, seed_list, params, suffix=suffix)
        apply_to_spec(spec, calibrated or None)
        return spec

    main = [(name, spec_tasks(shipped(name, seed_list))) for name in names]
    chosen = [a for a in ABLATIONS if (a["name"] in set(ablations) if ablations is not None
                                       else not a.get("optional"))]
    ablation_runs = []
    for ab in chosen:
        available = _constant_exists(ab["requires"])
        ab_seeds = seed_list[:ab["seeds"]]
        tasks = ([(name, spec_tasks(shipped(name, ab_seeds, ab["params"],
                                            suffix="+" + ab["name"])))
                 for name in names if name not in ("jaw", "behaviour") + OPTIONAL_EXPERIMENTS]
                if available else [])
        ablation_runs.append((ab, available, ab_seeds, tasks))
    all_tasks = [t for _, tasks in main for t in tasks]
    all_tasks += [t for _, ok, _, runs in ablation_runs if ok for _, tasks in runs for t in tasks]
    store_path = Path(store) if store is not None else out / "store.sqlite"

    with Store(store_path) as st:
        # issue 12: the physics check, each grasp once (its verdict kept in the store), on
        # the episodes' workers as soon as its episode is stored
        follow = PhysicsFollowUps(physics, main, seed_list, store_path)
        preload = _preload_pyplot()  # while the workers run, not after them
        try:
            summary = run_tasks(all_tasks, st, jobs=jobs, quiet=quiet, desc="reproduce",
                                note=note, follow=follow)
        finally:
            follow.close()
        phases = {"episodes and physics checks": time.perf_counter() - start}
        records, seconds = stored_records(st, main)
        # every verdict read back from the store (any check still missing is run here)
        verify_records(records, jobs or os.cpu_count() or 1, cache=store_path, scope=physics)
        if "closure" in names:  # the stricter acceptances' grasps, verdicts only

            verify_closure_records(records, jobs or os.cpu_count() or 1, cache=store_path)
        phases["physics read back"] = time.perf_counter() - start - sum(phases.values())
        trace = None
        if "behaviour" in names:
            first = next(t for t in main[names.index("behaviour")][1] if t["seed"] == 0)
            trace = st.trace(first["key"])
        ab_out = []
        for ab, available, ab_seeds, runs in ablation_runs:
            entry = {"name": ab["name"], "label": ab["label"], "params": ab["params"],
                     "available": available, "seeds": ab_seeds}
            if ab.get("group"):
                entry["group"] = ab["group"]
            if not available:
                entry["reason"] = (ab["reason"] + f" Not run: this model's params.pl has no "
                                   f"constant {ab['requires']} yet.")
                entry["found"] = None
            elif not runs:
                entry["reason"] = ab["reason"] + " Not run: no seeded experiment chosen."
                entry["found"] = None
            else:
                ab_records, _ = stored_records(st, runs)
                for r in ab_records:
                    r["experiment"] = r["experiment"].split("+")[0]
                # the default at the ablation's own seeds and experiments, beside it
                jaw = [r for r in records if r["experiment"] == "jaw"]
                subset = [r for r in records if r["experiment"] not in ("jaw", "behaviour")
                          and int(r["params"].get("seed") or 0) in set(ab_seeds)]
                entry["reason"] = ab["reason"]
                entry["found"] = findings(ab_records + jaw)
                entry["versus"] = findings(subset + jaw)
            ab_out.append(entry)
    found = findings(records)
    phases["findings"] = time.perf_counter() - start - sum(phases.values())
    timing = {"wall_s": time.perf_counter() - start, "phases": phases, "runs": summary["total"],
              "ran": summary["ran"],
              "workers": (f"{summary['workers']} worker processes" if summary["workers"]
                          else "no worker (everything was in the store)"),
              "seconds": seconds}

    preload.join()
    with Outputs() as staged:  # the JSON, the figures and the report appear together or not
        stage = staged.directory(out)

        def json_files() -> None:  # beside the report's sections (a child, with 2+ jobs)
            _write_json(stage / "results.json", records)
            _write_json(stage / "findings.json", found)
            _write_json(stage / "ablations.json", ab_out)

        write_report(stage, records, found, seeds=seed_list, ablations=ab_out, timing=timing,
                     trace=trace, jobs=jobs or os.cpu_count() or 1, beside=json_files,
                     calibration=_label(calibration) if calibrated else None)
    report_path = out / "report.md"
    return {"records": records, "findings": found, "ablations": ab_out,
            "wall_s": time.perf_counter() - start, "summary": summary,
            "results": out / "results.json", "findings_path": out / "findings.json",
            "report": report_path, "store": store_path}
