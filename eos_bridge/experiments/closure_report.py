"""The reproduction's section on the stricter acceptances (issue 12, ``--closure``).

``eos reproduce --only closure`` runs the sweep ``eos_bridge/experiments/specs/closure.toml``:
Table 8's spheres and cylinders over its radii, each under every acceptance of
:mod:`eos_bridge.quality.acceptance` (the thesis's test alone, ``epsilon:E``,
``physics``).  It is not part of the default reproduction (the physics trials
cost about a second each).  :func:`verify_closure_records` checks each grasped
run's final grasp in MuJoCo (the 14-direction verdict, no grip search), and
:func:`closure_section` sets each acceptance beside the thesis's: its cycles,
its grasps, the grasps it loses (the thesis grasped the same run, it did not)
and the grasps that hold in physics it wins or loses.
"""

from __future__ import annotations

import statistics
from collections import Counter

from ..quality.acceptance import closure_label
from .quality_report import verify_results

__all__ = ["EXPERIMENT", "closure_records", "verify_closure_records", "closure_section"]

#: The reproduction's experiment (and the shipped spec) of this section.
EXPERIMENT = "closure"


def closure_records(records: list) -> list:
    """The records of the closure experiment."""
    return [r for r in records if r.get("experiment") == EXPERIMENT]


def _label(record: dict) -> str:
    return closure_label(record["params"].get("params"))


def _grasped(record: dict) -> bool:
    return record.get("result", {}).get("outcome") == "tip_grasp"


def verify_closure_records(records: list, jobs: int = 1, cache=None) -> float:
    """Add ``verify`` (the 14-direction verdict only, no grip search) to every grasped
    closure record (:func:`eos_bridge.experiments.quality_report.verify_results`); the seconds."""
    todo = [r for r in closure_records(records) if _grasped(r)
            and (r["result"].get("final") or {}).get("quality")]
    return verify_results(todo, jobs, cache, find_grip=False)


def _held(record: dict) -> bool:
    v = record.get("result", {}).get("verify")
    return bool(_grasped(record) and v is not None and v.get("held"))


def _order(label: str) -> tuple:
    if label == "thesis":
        return (0, 0.0)
    if label.startswith("epsilon:"):
        return (1, float(label.split(":", 1)[1]))
    return (2, 0.0)


def closure_section(records: list, out=None) -> list:
    """The report's lines (Markdown) on the acceptances, from the records alone.

    Parameters
    ----------
    records : list of dict
        ``results.json``'s records; the closure experiment's carry the
        acceptance in ``params["params"]`` and, once
        :func:`verify_closure_records` ran, ``verify``.
    out : Path, optional
        Unused (no figure).
    """
    rows = closure_records(records)
    lines = ["## Stricter acceptances: what `--closure` costs (beyond the thesis)", ""]
    if not rows:
        return lines + ["Not run: `eos reproduce --only closure` runs Table 8's radii under "
                        "each acceptance (not part of the default reproduction).", ""]
    by = {}
    for r in rows:
        p = r["params"]
        by.setdefault(_label(r), {})[(p["shape"], float(p["radius"]), int(p.get("seed") or 0))] = r
    labels = sorted(by, key=_order)
    base = by.get("thesis", {})
    checked = any(r["result"].get("verify") is not None for r in rows)
    lines += [
        "Table 8's spheres and cylinders (finger 3 at position 1, weights 0.30/0.70) under "
        "each acceptance: `thesis` ends the grasp stage when active closure (19)(22) holds on "
        "the estimate; `epsilon:E` also asks the Ferrari-Canny epsilon of the contacts on the "
        "estimated shape to reach E; `physics` also asks the MuJoCo check (5 N per finger, "
        "the weight in water, 14 directions) to hold the true object. *Lost*: runs the thesis "
        "grasps and this acceptance does not; *held*: grasps whose final grasp holds in the "
        "MuJoCo check" + ("" if checked else " (MuJoCo not installed: not checked)") + ".",
        "",
    ]
    header = ["acceptance", "runs", "grasped", "lost", "lost runs end", "held", "held won",
              "held lost", "cycles (grasped, median)", "extra cycles where the thesis grasps "
              "(median, max)"]
    table = []
    for label in labels:
        runs = by[label]
        grasped = [k for k, r in runs.items() if _grasped(r)]
        lost = [k for k in runs if k in base and _grasped(base[k]) and not _grasped(runs[k])]
        ends = Counter(runs[k]["result"].get("outcome") for k in lost)
        held = [k for k in grasped if _held(runs[k])]
        won_h = [k for k in held if k in base and not _held(base[k])]
        lost_h = [k for k in runs if k in base and _held(base[k]) and not _held(runs[k])]
        cycles = [runs[k]["result"]["cycles"]["total"] for k in grasped]
        extra = [runs[k]["result"]["cycles"]["total"] - base[k]["result"]["cycles"]["total"]
                 for k in runs if k in base and _grasped(base[k])]
        thesis = label == "thesis"
        table.append([f"`{label}`", str(len(runs)), str(len(grasped)),
                      "" if thesis else str(len(lost)),
                      "" if thesis else ", ".join(f"{o} {n}" for o, n in sorted(ends.items())),
                      str(len(held)) if checked else "",
                      "" if thesis or not checked else str(len(won_h)),
                      "" if thesis or not checked else str(len(lost_h)),
                      f"{statistics.median(cycles):g}" if cycles else "",
                      "" if thesis or not extra
                      else f"{statistics.median(extra):g}, {max(extra):g}"])
    lines += _md(header, table)
    # per radius: grasped (held) of the seeds, under each acceptance
    lines += ["By shape and radius: grasped runs of the seeds, with those that hold in "
              "physics in brackets, and the median total cycles of the grasped runs.", ""]
    keys = sorted({(k[0], k[1]) for runs in by.values() for k in runs})
    table = []
    for shape, radius in keys:
        cells = [shape, f"{radius:g}"]
        for label in labels:
            runs = [r for k, r in by[label].items() if (k[0], k[1]) == (shape, radius)]
            g = [r for r in runs if _grasped(r)]
            h = [r for r in g if _held(r)]
            cyc = [r["result"]["cycles"]["total"] for r in g]
            cell = f"{len(g)}/{len(runs)}" + (f" ({len(h)})" if checked else "")
            if cyc:
                cell += f", {statistics.median(cyc):g}"
            cells.append(cell)
        table.append(cells)
    lines += _md(["shape", "r"] + [f"`{label}`" for label in labels], table)
    walls = [r["result"].get("wall_s") for r in rows if r["result"].get("wall_s") is not None]
    if walls:
        per = {label: [r["result"]["wall_s"] for r in by[label].values()
                       if r["result"].get("wall_s") is not None] for label in labels}
        lines += ["Episode wall time (median s): " + ", ".join(
            f"`{label}` {statistics.median(v):.2f}" for label, v in per.items() if v) + ".", ""]
    return lines


def _md(header: list, rows: list) -> list:
    out = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    out += ["| " + " | ".join(row) + " |" for row in rows]
    return out + [""]
