"""``eos sensitivity SPEC.toml``: Morris screening of the open constants against every finding.

Each point of SALib's Morris sample is a set of the open constants a spec names (each
within the range its text allows, :data:`~eos_bridge.calibration.OPEN_CONSTANTS`); at
each point the spec's experiments (the reproduction's shipped specs) run at its seeds
into the results store, on the sweep's workers or a Dask cluster, a rerun resuming from
the store.  A finding's score at a point is the share of the seeds at which it holds
(:func:`eos_bridge.experiments.findings.findings`), and the elementary effects of each constant on
each score give Morris's mu* (the mean absolute effect) and sigma.  Written into the
output folder together: ``sensitivity.json`` (the sample, the scores, the indices),
``sensitivity.md`` (the table, and for each finding the constant that decides it most)
and ``sensitivity.png`` (mu* of every constant on every finding).
"""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Optional

from ..checks.paths import Outputs
from ..episode.overrides import param_defaults, validate_overrides
from ..experiments.findings import TITLES, finding_set, findings
from ..experiments.reproduce import experiment_spec, stored_records
from ..experiments.store import Store
from ..experiments.sweep import run_tasks, spec_tasks
from ..plot import pyplot
from ._open import open_overrides
from ._spec import SensitivitySpec


def _salib():
    """SALib's Morris sampler and analyser: the optional dependency, imported here only."""
    from SALib.analyze import morris as morris_analyze
    from SALib.sample import morris as morris_sample

    return morris_sample, morris_analyze


def _points(spec: SensitivitySpec):
    """``(problem, X, [overrides per row])``: SALib's Morris sample of the spec."""
    morris_sample, _ = _salib()

    problem = {"num_vars": len(spec.constants), "names": list(spec.constants),
               "bounds": [list(spec.ranges[c]) for c in spec.constants]}
    x = morris_sample.sample(problem, N=spec.trajectories, num_levels=spec.levels,
                             seed=spec.seed)
    defaults = param_defaults()
    fixed = validate_overrides(spec.params)
    rows = [validate_overrides(dict(fixed, **open_overrides(dict(zip(spec.constants, row)),
                                                            defaults)))
            for row in x.tolist()]
    return problem, x, rows


def _tasks(spec: SensitivitySpec, overrides: dict, index: int) -> list:
    """``[(experiment, tasks)]`` of one point (the reproduction's specs with ``overrides``)."""
    return [(name, spec_tasks(experiment_spec(name, spec.seeds, overrides,
                                              suffix=f"+{spec.name}.{index}")))
            for name in spec.experiments]


def _baseline(records: list, stage: str) -> Optional[float]:
    """The median over the seeds of the baseline's ``stage`` cycles (Table 9's sphere,
    finger 3 at position 1, the baseline's episode) as run (a run at the cycle limit
    counts its cycles), None if it was not run at every seed."""
    import statistics

    runs = [r["result"] for r in records if r["experiment"] == "table9"
            and r["params"].get("shape", "sphere") == "sphere"
            and int(r["params"].get("finger", 3)) == 3]
    if not runs or any("cycles" not in (r or {}) for r in runs):
        return None
    return float(statistics.median(r["cycles"][stage] for r in runs))


def _scores(found: list, records: list) -> dict:
    """``{finding: share of the seeds at which it holds}`` (None without data), and the
    baseline's info and grasp cycles, the training targets of F0 (design.md §8)."""
    out = {}
    for f in found:
        seeds = f.get("seeds") or {}
        out[f["id"]] = seeds["holds"] / seeds["of"] if seeds.get("of") else None
    out["F0 info"] = _baseline(records, "info")
    out["F0 grasp"] = _baseline(records, "grasp")
    return out


def run_sensitivity(spec: SensitivitySpec, out, *, store=None, jobs: Optional[int] = None,
                    scheduler: Optional[str] = None, quiet: bool = True, note=None) -> dict:
    """Run a Morris screening and write its table, figure and JSON into ``out``.

    Returns
    -------
    dict
        ``problem``, ``samples``, ``scores`` (one dict per point), ``indices``
        (``{finding: {"mu_star", "sigma", "mu_star_conf"}}``, lists in the order of
        ``problem["names"]``), ``flat`` (findings whose score never moved),
        ``no_data`` (findings without a score at some point), ``runs``, ``wall_s``.
    """
    import numpy as np


    _, morris_analyze = _salib()
    start = time.perf_counter()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    problem, x, rows = _points(spec)
    points = [_tasks(spec, overrides, i) for i, overrides in enumerate(rows)]
    tasks = [t for runs in points for _, ts in runs for t in ts]
    store_path = Path(store) if store is not None else out / "store.sqlite"
    with Store(store_path) as st:
        summary = run_tasks(tasks, st, jobs=jobs, scheduler=scheduler, quiet=quiet,
                            desc=spec.name, note=note)
        scores = []
        for runs in points:
            records, _ = stored_records(st, runs)
            for r in records:
                r["experiment"] = r["experiment"].split("+")[0]
            scores.append(_scores(findings(records), records))
    ids = list(scores[0])
    indices, flat, no_data = {}, [], []
    for fid in ids:
        ys = [s[fid] for s in scores]
        if any(y is None for y in ys):
            no_data.append(fid)
            continue
        if max(ys) == min(ys):
            flat.append(fid)
            continue
        si = morris_analyze.analyze(problem, x, np.array(ys, dtype=float),
                                    num_levels=spec.levels, seed=spec.seed)
        indices[fid] = {k: [float(v) for v in si[k]] for k in ("mu_star", "sigma",
                                                                "mu_star_conf")}
    result = {"spec": {"name": spec.name, "constants": spec.constants,
                       "ranges": {c: list(r) for c, r in spec.ranges.items()},
                       "experiments": spec.experiments, "seeds": spec.seeds,
                       "trajectories": spec.trajectories, "levels": spec.levels,
                       "seed": spec.seed, "params": spec.params},
              "problem": problem, "samples": x.tolist(), "scores": scores,
              "indices": indices, "flat": flat, "no_data": no_data,
              "runs": summary["total"], "ran": summary["ran"],
              "wall_s": time.perf_counter() - start}
    with Outputs() as staged:
        staged.file(out / "sensitivity.json").write_text(json.dumps(result, indent=1) + "\n",
                                                         encoding="utf-8")
        staged.file(out / "sensitivity.md").write_text(
            "\n".join(_table(result, TITLES, finding_set)) + "\n", encoding="utf-8")
        _figure(result, TITLES, staged.file(out / "sensitivity.png"))
    return result


def _table(result: dict, titles: dict, finding_set) -> list:
    spec, names = result["spec"], result["problem"]["names"]
    fids = list(result["indices"])
    lines = [f"# Sensitivity of the findings to the open constants: {spec['name']}", "",
             f"Morris screening (SALib): {spec['trajectories']} trajectories on a grid of "
             f"{spec['levels']} levels over {len(names)} open constants, "
             f"{len(result['samples'])} points, each the experiments "
             f"{', '.join(spec['experiments'])} at seeds "
             f"{', '.join(map(str, spec['seeds']))} ({result['runs']} episodes). A finding's "
             "score at a point is the share of the seeds at which it holds (F0 info and F0 "
             "grasp: the baseline's cycles, the median over the seeds); a cell is mu*, "
             "the mean absolute elementary effect of the constant on that score, the range "
             "scaled to 1 (a verdict that flips over one step of the grid, 2/3 of the range at "
             "4 levels, reads 1.5; sigma, the effects' spread, in sensitivity.json). Training "
             "findings "
             "(design.md §8) may be fitted; a held-out finding is never an objective.", ""]
    if fids:
        header = ["constant", "range"] + [
            f"{f} ({'T' if finding_set(f.split()[0]) == 'training' else 'H'})" for f in fids]
        rows = []
        for i, name in enumerate(names):
            lo, hi = spec["ranges"][name]
            rows.append([f"`{name}`", f"{lo:g}-{hi:g}"]
                        + [f"{result['indices'][f]['mu_star'][i]:.3g}" for f in fids])
        lines += ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
        lines += ["| " + " | ".join(r) + " |" for r in rows]
        lines += ["", "T: training, H: held out.", "", "Which constant decides each finding "
                  "most (largest mu*):", ""]
        for f in fids:
            mu = result["indices"][f]["mu_star"]
            best = max(range(len(names)), key=lambda i: mu[i])
            title = f"{f} {titles[f]}" if f in titles else f
            lines.append(f"- {title} ({finding_set(f.split()[0])}): `{names[best]}` "
                         f"(mu* {mu[best]:.2f})")
    else:
        lines.append("No finding's score moved over the points.")
    if result["flat"]:
        lines += ["", "Unmoved at every point (no effect measured): "
                  + ", ".join(f"{f} {titles.get(f, '')}" for f in result["flat"]) + "."]
    if result["no_data"]:
        lines += ["", "Without data at some point (their experiments not in the spec): "
                  + ", ".join(result["no_data"]) + "."]
    return lines


def _figure(result: dict, titles: dict, path: Path) -> None:
    plt = pyplot()
    names, fids = result["problem"]["names"], list(result["indices"])
    fig, ax = plt.subplots(figsize=(max(4.0, 0.55 * len(fids) + 3), max(3.0, 0.32 * len(names)
                                                                        + 1.5)))
    if fids:
        grid = [[result["indices"][f]["mu_star"][i] for f in fids] for i in range(len(names))]
        image = ax.imshow(grid, aspect="auto", cmap="viridis", vmin=0.0)
        fig.colorbar(image, ax=ax, label="mu* (share of seeds holding)")
        ax.set_xticks(range(len(fids)), fids, rotation=90)
    else:
        ax.text(0.5, 0.5, "no finding moved", ha="center", va="center",
                transform=ax.transAxes)
        ax.set_xticks([])
    ax.set_yticks(range(len(names)), names)
    ax.set_title(f"Morris mu*: {result['spec']['name']}")
    fig.tight_layout()
    fig.savefig(path, format="png", dpi=110)
    plt.close(fig)


def check_sensitivity(spec: SensitivitySpec) -> None:
    """What ``eos sensitivity`` checks before anything runs: SALib is installed
    (ImportError) and every point's overrides are constants of ``params.pl`` in their
    ranges (ArgumentError)."""
    _points(spec)


__all__ = ["run_sensitivity", "check_sensitivity"]
