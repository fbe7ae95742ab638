"""``eos learn --evaluate``: does the learned sub-rating of Equation (24) help?

The plan (docs/learning.md):

1. **Split.**  Scenes are (shape, radius, finger, contact position, seed).  The
   training set takes the radii 22.5, 27.5, 32.5, the contact positions at odd
   places of the map's order (2a, 2c, ..., :func:`eos_bridge.episode.scene.positions`) and odd
   seeds; the held-out set takes the radii 25 and 30, the even places (1, 2b, 2d,
   ...) and even seeds.  The two share no radius, no position and no seed
   (:func:`role` says which set a scene is in; :func:`check_split` proves it of
   the records used).  Shapes (sphere, cylinder) and fingers (2, 3) are drawn in
   both.
2. **Learn.**  Training episodes (run here with ``context=True``, or read from a
   store, keeping only its training scenes) make the table (:func:`eos_bridge.
   learning.credit`); prefixes of them make the tables of the learning curve.
3. **Compare.**  Every held-out scene is run with the thesis's weights (0.30, 0.70)
   and, on the same scene and seed, with ``(0.30 (1 - WL), 0.70 (1 - WL), WL)``
   and the table, for each WL tried: a paired comparison.
4. **Stability.**  Table 12's sweep (Wd = 0, 0.05, ..., 1, Wo = 1 - Wd, on the
   baseline scene) rerun with the learned term, WL taken from Wd
   (``[Wd - WL, Wo, WL]``) and from Wo (``[Wd, Wo - WL, WL]``).

What is written into ``--out`` (default ``out/learn``): ``train.jsonl.gz`` (the
training episodes, so that ``eos learn out/learn/train.jsonl.gz --out t.pl`` makes
the table again), ``table.pl`` and the curve's ``table_N.pl``, ``evaluation.json``
(every run) and ``report.md`` with its PNG figures.
"""

from __future__ import annotations

import json
import math
import os
import random
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

from ..bridge import PrologError
from ..checks.limits import ArgumentError
from ..checks.paths import atomic_open, atomic_write
from ..episode.api import run_episode
from ..episode.scene import positions
from ..experiments import run_local
from ..plot import pyplot
from .credit import (EpisodeRecord, LearnError, Row, credit, learn_table, slim_trace,
                     write_episodes, write_table)
from .store import open_episodes

__all__ = ["Plan", "RADII", "SHAPES", "FINGERS", "split_sets", "role", "draw_scenes",
           "check_split", "paired", "evaluate", "verdict"]

#: The radii of the split (graspable spheres and cylinders, Table 8 here).
RADII = (22.5, 25.0, 27.5, 30.0, 32.5)
SHAPES = ("sphere", "cylinder")
FINGERS = (2, 3)
#: The thesis's weights (Section 5.1), the comparison's baseline.
BASE_WEIGHTS = (0.30, 0.70)
#: Seeds are drawn from range(SEED_RANGE), odd for training, even held out.
SEED_RANGE = 1000
#: Table 12's default weights.
TABLE12_WD = tuple(round(0.05 * k, 2) for k in range(21))
#: The baseline scene of Table 12 (Section 5.4).
TABLE12_SCENE = {"shape": "sphere", "radius": 30.0, "finger": 3, "position": "1", "seed": 0}


@dataclass
class Plan:
    """The sizes of one evaluation (stated in the report)."""

    train: int = 96
    heldout: int = 16
    wl: tuple = (0.1, 0.2, 0.3)
    curve: tuple = (12, 24, 48)          # plus ``train`` itself
    curve_wl: float = 0.2
    stability_wl: float = 0.2
    stability_seeds: tuple = (0, 2)
    stability_wd: tuple = TABLE12_WD
    max_cycles: int = 2000
    jobs: int = 2
    draw_seed: int = 14

    @classmethod
    def quick(cls) -> "Plan":
        """A few short episodes: checks the pipeline, proves nothing."""
        return cls(train=4, heldout=2, wl=(0.2,), curve=(2,), stability_wd=(0.3,),
                   stability_seeds=(0,), max_cycles=150, jobs=1)


# ---------------------------------------------------------------------------
# The split
# ---------------------------------------------------------------------------


def split_sets() -> dict:
    """``{"train": {...}, "heldout": {...}}``: each set's radii, positions and seed parity."""
    names = positions()
    return {
        "train": {"radius": RADII[0::2], "position": tuple(names[1::2]), "seed_parity": 1},
        "heldout": {"radius": RADII[1::2], "position": tuple(names[0::2]), "seed_parity": 0},
    }


def role(params: dict, seed: int) -> Optional[str]:
    """``"train"``, ``"heldout"`` or None (a scene of neither: it mixes the two sets).

    Parameters
    ----------
    params : dict
        With ``radius`` and ``position`` (a case or another radius is in neither).
    seed : int
    """
    sets = split_sets()
    for name, s in sets.items():
        radius = params.get("radius")
        if params.get("case") is None and radius is not None \
                and any(abs(float(radius) - r) < 1e-9 for r in s["radius"]) \
                and str(params.get("position")) in s["position"] \
                and int(seed) % 2 == s["seed_parity"]:
            return name
    return None


def draw_scenes(which: str, n: int, draw_seed: int = 14) -> list:
    """``n`` distinct scenes of one set, as ``run_episode`` keywords with ``seed``.

    The draw is fixed by ``draw_seed``; the same call gives the same scenes.
    """
    if which not in ("train", "heldout"):
        raise ValueError(f"which must be train or heldout, got {which!r}")
    s = split_sets()[which]
    rng = random.Random(f"{draw_seed}-{which}")
    seeds = [k for k in range(SEED_RANGE) if k % 2 == s["seed_parity"]]
    scenes, seen = [], set()
    space = len(SHAPES) * len(s["radius"]) * len(FINGERS) * len(s["position"]) * len(seeds)
    if n > space:
        raise ValueError(f"only {space} {which} scenes, asked for {n}")
    while len(scenes) < n:
        scene = (rng.choice(SHAPES), rng.choice(s["radius"]), rng.choice(FINGERS),
                 rng.choice(s["position"]), rng.choice(seeds))
        if scene in seen:
            continue
        seen.add(scene)
        shape, radius, finger, position, seed = scene
        scenes.append({"shape": shape, "radius": radius, "finger": finger,
                       "position": position, "seed": seed})
    return scenes


def check_split(training: list, heldout: list) -> dict:
    """Prove the split of the records used: what the report says of it.

    Parameters
    ----------
    training : list of EpisodeRecord
        The episodes that fed the table.
    heldout : list of dict
        The held-out scenes (with ``seed``).

    Returns
    -------
    dict
        The counts and the overlaps (empty lists when the split holds).

    Raises
    ------
    LearnError
        If a training episode is not a training scene, or a held-out scene shares a
        radius, a position or a seed with a training episode.
    """
    bad = [r for r in training if role(r.params, r.seed) != "train"]
    if bad:
        raise LearnError(f"{len(bad)} episodes that fed the table are not training scenes, "
                         f"e.g. {bad[0].params} seed {bad[0].seed}")
    train_r = {float(r.params["radius"]) for r in training}
    train_p = {str(r.params["position"]) for r in training}
    train_s = {int(r.seed) for r in training}
    overlap = {
        "radius": sorted({float(h["radius"]) for h in heldout} & train_r),
        "position": sorted({str(h["position"]) for h in heldout} & train_p),
        "seed": sorted({int(h["seed"]) for h in heldout} & train_s),
        "scene": sorted(str(h) for h in heldout if role(h, h["seed"]) != "heldout"),
    }
    if any(overlap.values()):
        raise LearnError(f"the held-out scenes overlap the training episodes: {overlap}")
    return {"training_episodes": len(training), "heldout_scenes": len(heldout),
            "training_radii": sorted(train_r), "training_positions": sorted(train_p),
            "overlap": overlap}


# ---------------------------------------------------------------------------
# Running episodes in worker processes
# ---------------------------------------------------------------------------


def _task(task: dict) -> dict:
    """One episode in a worker: ``task`` has ``kwargs`` and ``context``."""
    start = time.perf_counter()
    try:
        ep = run_episode(**task["kwargs"])
    except (ArgumentError, PrologError) as error:
        return {"id": task["id"], "outcome": "error", "reason": " ".join(str(error).split())}
    final = ep.final or {}
    out = {"id": task["id"], "outcome": ep.outcome, "cycles": ep.cycles,
           "final": {k: final.get(k) for k in ("active_closure", "grasp_triangle_deg",
                                                "plane_offset", "plane_offset_max", "quality")
                     if k in final},
           "executions": ep.executions, "seconds": time.perf_counter() - start}
    if task.get("context"):
        out["trace"] = slim_trace(ep.trace)
    return out


def _raise(task: dict, message: str):
    raise RuntimeError(f"episode {task['id']} failed in its worker: {message}")


def run_tasks(tasks: list, jobs: int, label: str = "episodes") -> list:
    """Run ``tasks`` (dicts with ``id``, ``kwargs``, ``context``) on ``jobs`` processes
    (:func:`eos_bridge.experiments._executor.run_local`).

    Returns the replies in the order of ``tasks``.  ``jobs = 1`` runs them here.
    """
    replies = {}
    stream = sys.stderr
    if jobs <= 1 or len(tasks) <= 1:
        for k, task in enumerate(tasks, 1):
            replies[task["id"]] = _task(task)
            if k % 10 == 0 or k == len(tasks):
                stream.write(f"[{k}/{len(tasks)}] {label}\n")
    else:
        def on_reply(reply: dict) -> None:
            replies[reply["id"]] = reply
            if len(replies) % 10 == 0 or len(replies) == len(tasks):
                stream.write(f"[{len(replies)}/{len(tasks)}] {label}\n")

        run_local(_task, tasks, jobs, on_reply, fail=_raise)
    stream.flush()
    return [replies[task["id"]] for task in tasks]


def _kwargs(scene: dict, weights, max_cycles: int, learned=None, context=False) -> dict:
    kwargs = {"shape": scene["shape"], "radius": scene["radius"], "finger": scene["finger"],
              "position": scene["position"], "seed": scene["seed"], "weights": tuple(weights),
              "max_cycles": max_cycles, "allow_other_contacts": True}
    if learned is not None:
        kwargs["learned"] = str(learned)
    if context:
        kwargs["context"] = True
    return kwargs


def learned_weights(wl: float, base=BASE_WEIGHTS) -> tuple:
    """``(Wd (1 - WL), Wo (1 - WL), WL)``: WL taken from both in proportion."""
    wd = round(base[0] * (1 - wl), 10)
    return (wd, round(1 - wl - wd, 10), wl)


# ---------------------------------------------------------------------------
# Statistics: pure functions of the runs
# ---------------------------------------------------------------------------


def cycles_to_goal(run: dict, max_cycles: int) -> int:
    """A run's cycles to the goal; a run that did not grasp counts as ``max_cycles``."""
    if run.get("outcome") == "tip_grasp":
        return int(run["cycles"]["total"])
    return int(max_cycles)


def _quantiles(values: list) -> dict:
    import numpy as np

    if not values:
        return {"n": 0}
    a = np.asarray(values, dtype=float)
    return {"n": int(a.size), "mean": float(a.mean()), "median": float(np.median(a)),
            "q25": float(np.quantile(a, 0.25)), "q75": float(np.quantile(a, 0.75)),
            "min": float(a.min()), "max": float(a.max())}


def arm_summary(runs: list, max_cycles: int) -> dict:
    """Cycles to the goal over runs, the fraction grasped, active closure."""
    grasped = [r for r in runs if r.get("outcome") == "tip_grasp"]
    return {
        "runs": len(runs),
        "grasped": len(grasped),
        "fraction_grasped": len(grasped) / len(runs) if runs else float("nan"),
        "outcomes": {o: sum(1 for r in runs if r.get("outcome") == o)
                     for o in sorted({r.get("outcome") for r in runs})},
        "cycles_to_goal": _quantiles([cycles_to_goal(r, max_cycles) for r in runs]),
        "cycles_grasped": _quantiles([r["cycles"]["total"] for r in grasped]),
        "quality_epsilon": _quantiles([r["final"]["quality"]["epsilon"] for r in grasped
                                       if isinstance((r.get("final") or {}).get("quality"), dict)
                                       and r["final"]["quality"].get("epsilon") is not None]),
    }


def paired(base: list, learned: list, max_cycles: int) -> dict:
    """The paired comparison of two arms over the same scenes and seeds.

    ``delta = learned - base`` in cycles to the goal (a run that did not grasp counts
    as ``max_cycles``): its mean and median, how many scenes got better, worse, the
    same, the Wilcoxon signed-rank test's two-sided p (zero differences dropped),
    and the scenes grasped by one arm only.
    """
    if len(base) != len(learned):
        raise ValueError("the arms differ in length")
    deltas = [cycles_to_goal(x, max_cycles) - cycles_to_goal(b, max_cycles)
              for b, x in zip(base, learned)]
    nonzero = [d for d in deltas if d != 0]
    p = None
    if nonzero:
        from scipy.stats import wilcoxon

        p = float(wilcoxon(nonzero).pvalue)
    return {
        "scenes": len(deltas),
        "delta": _quantiles(deltas),
        "better": sum(1 for d in deltas if d < 0),
        "worse": sum(1 for d in deltas if d > 0),
        "same": sum(1 for d in deltas if d == 0),
        "wilcoxon_p": p,
        "grasped_only_by_learned": sum(1 for b, x in zip(base, learned)
                                       if x.get("outcome") == "tip_grasp"
                                       and b.get("outcome") != "tip_grasp"),
        "grasped_only_by_base": sum(1 for b, x in zip(base, learned)
                                    if b.get("outcome") == "tip_grasp"
                                    and x.get("outcome") != "tip_grasp"),
        "deltas": deltas,
    }


# ---------------------------------------------------------------------------
# The evaluation
# ---------------------------------------------------------------------------


def _commit() -> str:
    here = Path(__file__).resolve().parents[1]   # the package
    try:
        head = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=here,
                              capture_output=True, text=True, timeout=10).stdout.strip()
        dirty = subprocess.run(["git", "status", "--porcelain", "--", "."], cwd=here.parent,
                               capture_output=True, text=True, timeout=10).stdout.strip()
    except (OSError, subprocess.SubprocessError):
        return "unknown"
    return (head or "unknown") + (" (with uncommitted changes)" if dirty else "")


def training_records(plan: Plan, out: Path, store: Optional[Path]) -> tuple:
    """The training episodes: from ``store`` (its training scenes only) or run here.

    Returns
    -------
    (list of EpisodeRecord, dict)
        The records and where they came from (counts of what a store held).
    """
    if store is not None:
        kept, dropped = [], {"heldout": 0, "neither": 0}
        for record in open_episodes(store):
            which = role(record.params, record.seed)
            if which == "train":
                kept.append(record)
            else:
                dropped["heldout" if which == "heldout" else "neither"] += 1
        if not kept:
            raise LearnError(f"{store}: no training scenes (radii {RADII[0::2]}, odd positions, "
                             "odd seeds) among its episodes")
        return kept[:plan.train], {"source": str(store), "kept": len(kept[:plan.train]),
                                   "dropped": dropped}
    scenes = draw_scenes("train", plan.train, plan.draw_seed)
    tasks = [{"id": k, "kwargs": _kwargs(s, BASE_WEIGHTS, plan.max_cycles, context=True),
              "context": True} for k, s in enumerate(scenes)]
    replies = run_tasks(tasks, plan.jobs, "training episodes")
    records = []
    for scene, reply in zip(scenes, replies):
        if reply["outcome"] == "error":
            continue
        params = {k: scene[k] for k in ("shape", "radius", "finger", "position")}
        params.update(weights=list(BASE_WEIGHTS), max_cycles=plan.max_cycles,
                      allow_other_contacts=True)
        records.append(EpisodeRecord(params, scene["seed"],
                                     {"outcome": reply["outcome"], "cycles": reply["cycles"],
                                      "final": reply["final"]}, reply["trace"]))
    write_episodes(records, out / "train.jsonl.gz")
    return records, {"source": "run here (weights 0.30/0.70, context=True)",
                     "kept": len(records), "errors": len(scenes) - len(records)}


def shuffle_table(records: list, path: Path, seed: int) -> Path:
    """The control table: the learned table's values dealt to its rows at random.

    Same rows, same values, no knowledge of which agent helps where: if it helps as
    much as the learned table, the gain is not what was learned.
    """
    rows = credit(records)
    values = [r.value for r in rows]
    random.Random(f"{seed}-shuffle").shuffle(values)
    shuffled = [Row(r.agent, r.context, v, r.visits, float("nan")) for r, v in zip(rows, values)]
    return write_table(shuffled, path, ["The control of eos learn --evaluate: the values of "
                                        "table.pl dealt to its rows at random (A: none)."])


def evaluate(plan: Plan, out, store: Optional[Path] = None) -> dict:
    """Run the whole evaluation; write its files into ``out``; return the summary."""
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    start = time.perf_counter()
    records, source = training_records(plan, out, store)
    heldout = draw_scenes("heldout", plan.heldout, plan.draw_seed)
    split = check_split(records, heldout)
    # tables: the curve's prefixes and the whole
    sizes = sorted({n for n in plan.curve if n < len(records)} | {len(records)})
    tables = {}
    for n in sizes:
        path = out / ("table.pl" if n == len(records) else f"table_{n}.pl")
        rows, _, tau = learn_table(records[:n], path,
                                   source=f"the first {n} training episodes")
        tables[n] = {"path": path, "rows": len(rows), "tau": tau}
    full = tables[len(records)]["path"]
    # the control: the same values dealt to the rows at random
    shuffled = out / "table_shuffled.pl"
    shuffle_table(records, shuffled, plan.draw_seed)
    # held-out arms
    arms = {"base": (BASE_WEIGHTS, None)}
    for wl in plan.wl:
        arms[f"wl={wl:g}"] = (learned_weights(wl), full)
    for n in sizes[:-1]:
        arms[f"curve n={n}"] = (learned_weights(plan.curve_wl), tables[n]["path"])
    if plan.curve_wl not in plan.wl:
        arms[f"wl={plan.curve_wl:g}"] = (learned_weights(plan.curve_wl), full)
    arms[f"shuffled wl={plan.curve_wl:g}"] = (learned_weights(plan.curve_wl), shuffled)
    tasks, index = [], []
    for name, (weights, table) in arms.items():
        for s in heldout:
            tasks.append({"id": len(tasks), "kwargs": _kwargs(s, weights, plan.max_cycles, table)})
            index.append(name)
    # stability: Table 12 with the learned term
    stab = []
    for seed in plan.stability_seeds:
        scene = dict(TABLE12_SCENE, seed=seed)
        for wd in plan.stability_wd:
            wo = round(1 - wd, 2)
            variants = [("none", (wd, wo), None)]
            wl = plan.stability_wl
            if wd >= wl - 1e-9:
                variants.append(("from Wd", (round(wd - wl, 2), wo, wl), full))
            if wo >= wl - 1e-9:
                variants.append(("from Wo", (wd, round(wo - wl, 2), wl), full))
            for variant, weights, table in variants:
                stab.append({"variant": variant, "wd": wd, "wo": wo, "seed": seed,
                             "weights": list(weights)})
                tasks.append({"id": len(tasks),
                              "kwargs": _kwargs(scene, weights, plan.max_cycles, table)})
                index.append("stability")
    replies = run_tasks(tasks, plan.jobs, "evaluation episodes")
    runs = {name: [] for name in arms}
    stability = []
    for name, task, reply in zip(index, tasks, replies):
        if name == "stability":
            row = stab[len(stability)]
            stability.append(dict(row, outcome=reply["outcome"], cycles=reply.get("cycles")))
        else:
            runs[name].append(dict(reply, scene=heldout[len(runs[name])],
                                   weights=list(task["kwargs"]["weights"])))
    summary = summarise(plan, runs, stability, tables, split, source)
    summary["wall_s"] = time.perf_counter() - start
    summary["commit"] = _commit()
    summary["episodes_run"] = len(tasks) + (0 if store else len(records))
    atomic_write(out / "evaluation.json", json.dumps(
        {"summary": summary, "heldout": runs, "stability": stability}, indent=1, default=str))
    write_report(out, plan, summary, runs, stability)
    return summary


def summarise(plan: Plan, runs: dict, stability: list, tables: dict, split: dict,
              source: dict) -> dict:
    """The numbers of the report: a pure function of the runs."""
    base = runs["base"]
    arms = {name: arm_summary(r, plan.max_cycles) for name, r in runs.items()}
    comparisons = {name: {k: v for k, v in paired(base, r, plan.max_cycles).items()}
                   for name, r in runs.items() if name != "base"}
    curve = []
    for n, t in sorted(tables.items()):
        name = f"curve n={n}" if f"curve n={n}" in runs else f"wl={plan.curve_wl:g}"
        if name in arms:
            curve.append({"n": n, "rows": t["rows"], "arm": name,
                          "mean": arms[name]["cycles_to_goal"]["mean"],
                          "median": arms[name]["cycles_to_goal"]["median"],
                          "grasped": arms[name]["grasped"]})
    stable = {}
    for variant in ("none", "from Wd", "from Wo"):
        rows = [s for s in stability if s["variant"] == variant]
        stable[variant] = {
            "runs": len(rows),
            "stable_wd": sorted({s["wd"] for s in rows if s["outcome"] == "tip_grasp"}),
            "unstable_wd": sorted({s["wd"] for s in rows if s["outcome"] != "tip_grasp"}),
        }
    return {"plan": plan.__dict__, "source": source, "split": split,
            "tables": {n: {"path": str(t["path"]), "rows": t["rows"], "tau": t["tau"]}
                       for n, t in tables.items()},
            "arms": arms, "paired": comparisons, "curve": curve, "stability": stable}


# ---------------------------------------------------------------------------
# The report
# ---------------------------------------------------------------------------


def _fmt(q: dict, key: str = "mean") -> str:
    return "-" if not q or q.get("n", 0) == 0 else f"{q[key]:.0f}"


def write_report(out: Path, plan: Plan, summary: dict, runs: dict, stability: list) -> Path:
    """``report.md`` and its figures."""
    figs = _figures(out, plan, summary, runs, stability)
    s = summary
    arms = s["arms"]
    lines = [
        "# Does the learned sub-rating of Equation (24) help?",
        "",
        f"Written by `eos learn --evaluate` at commit {s.get('commit', 'unknown')}, "
        f"{s.get('episodes_run', '?')} episodes in {s.get('wall_s', 0):.0f} s on "
        f"{plan.jobs} worker processes; cycle limit {plan.max_cycles}. The method is "
        "docs/learning.md's: Monte Carlo credit assignment over a context of stage, best shape "
        "class, contact per finger and verification, squashed with tau = the median |A| of "
        f"the table's rows ({_tau(s)} cycles), rows seen fewer than 5 times left out "
        "(`learned_unseen` = 0.5 there).",
        "",
        "## The split",
        "",
        f"Training: radii {', '.join(f'{r:g}' for r in RADII[0::2])}, the odd places of the "
        "contact-position map (2a, 2c, ..., 5g), odd seeds. Held out: radii "
        f"{', '.join(f'{r:g}' for r in RADII[1::2])}, the even places (1, 2b, ..., 5h), even "
        "seeds. Both: spheres and cylinders, finger 2 or 3 in first contact (starts that touch "
        "another finger allowed, as Table 10 ran them).",
        "",
        f"- training episodes that fed the table: {s['split']['training_episodes']} "
        f"({s['source'].get('source')})",
        f"- held-out scenes: {s['split']['heldout_scenes']}, each run once per arm with the same "
        "seed",
        f"- overlap of the held-out scenes with the training episodes in radius, position or "
        f"seed: {'none' if not any(s['split']['overlap'].values()) else s['split']['overlap']} "
        "(checked on the records used, `check_split`): the evaluation set never fed the table.",
        "",
        "## Held-out cycles to the goal",
        "",
        "Cycles to the goal; a run that did not grasp counts as the cycle limit. Weights: base "
        "is the thesis's 0.30/0.70; `wl=W` is (0.30 (1-W), 0.70 (1-W), W) with the table of all "
        "training episodes.",
        "",
        "| arm | weights | grasped | mean | median | q25-q75 | grasped runs' mean |",
        "|---|---|---|---|---|---|---|",
    ]
    for name, a in arms.items():
        w = runs[name][0]["weights"] if runs[name] else []
        q = a["cycles_to_goal"]
        lines.append(f"| {name} | {'/'.join(f'{v:.3g}' for v in w)} | {a['grasped']}/{a['runs']} "
                     f"| {_fmt(q)} | {_fmt(q, 'median')} | "
                     f"{_fmt(q, 'q25')}-{_fmt(q, 'q75')} | {_fmt(a['cycles_grasped'])} |")
    lines += ["", f"`shuffled wl={plan.curve_wl:g}` is the control: the same table with its "
              "values dealt to its rows at random (`table_shuffled.pl`).", "",
              "What changed (means over the held-out scenes): cycles per stage, executions of "
              "the agents that move, the grasp found (smallest grasp-triangle angle, grasp-plane "
              "offset; every grasp passed the active-closure test of the goal).", "",
              "| arm | info | grasp | finger1 | finger2 | finger3 | wrist | ep3 | tip | "
              "smallest angle | plane offset |", "|---|---|---|---|---|---|---|---|---|---|---|"]
    for name, r in runs.items():
        lines.append(f"| {name} | " + " | ".join(_means(r)) + " |")
    lines += ["", f"![cycles]({figs['cycles'].name})", "",
              "## Paired comparison (same held-out scene and seed)", "",
              "delta = learned - base, cycles to the goal. Wilcoxon signed-rank, two-sided, zero "
              "differences dropped.", "",
              "| arm | mean delta | median delta | better | worse | same | p | grasped only by "
              "learned / only by base |",
              "|---|---|---|---|---|---|---|---|"]
    for name, c in s["paired"].items():
        p = "-" if c["wilcoxon_p"] is None else f"{c['wilcoxon_p']:.3g}"
        lines.append(f"| {name} | {c['delta'].get('mean', 0):+.1f} | "
                     f"{c['delta'].get('median', 0):+.1f} | {c['better']} | {c['worse']} | "
                     f"{c['same']} | {p} | {c['grasped_only_by_learned']} / "
                     f"{c['grasped_only_by_base']} |")
    lines += ["", f"![paired]({figs['paired'].name})", "",
              "## Learning curve", "",
              f"Held-out cycles to the goal at WL = {plan.curve_wl:g} against the number of "
              "training episodes whose table was used (the first N of the training list).", "",
              "| N | table rows | held-out mean | median | grasped |", "|---|---|---|---|---|"]
    for c in s["curve"]:
        lines.append(f"| {c['n']} | {c['rows']} | {c['mean']:.0f} | {c['median']:.0f} | "
                     f"{c['grasped']}/{plan.heldout} |")
    base_q = arms["base"]["cycles_to_goal"]
    lines += ["", f"Without the learned term: mean {_fmt(base_q)}, median "
              f"{_fmt(base_q, 'median')}.", "", f"![curve]({figs['curve'].name})", "",
              "## Stability: Table 12 with the learned term", "",
              f"The baseline scene (sphere r 30, finger 3, position 1; seeds "
              f"{', '.join(map(str, plan.stability_seeds))}), Wd = 0 ... 1 step 0.05, Wo = 1 - Wd; "
              f"WL = {plan.stability_wl:g} taken from Wd ([Wd - WL, Wo, WL], where Wd >= WL) or "
              "from Wo ([Wd, Wo - WL, WL], where Wo >= WL). Stable = a tip grasp (Section 5.4).",
              "", "| variant | runs | stable at Wd | unstable at Wd |", "|---|---|---|---|"]
    for variant, st in s["stability"].items():
        lines.append(f"| {variant} | {st['runs']} | {_ranges(st['stable_wd'])} | "
                     f"{_ranges(st['unstable_wd'])} |")
    lines += ["", f"![stability]({figs['stability'].name})", "",
              "Rows (Wd is the Table 12 row's, before WL is taken):", "",
              "| Wd | Wo | none | from Wd | from Wo |", "|---|---|---|---|---|"]
    for wd in sorted({st["wd"] for st in stability}):
        cells = []
        for variant in ("none", "from Wd", "from Wo"):
            got = [st for st in stability if st["wd"] == wd and st["variant"] == variant]
            cells.append(", ".join(_cell(st) for st in got) or "-")
        lines.append(f"| {wd:.2f} | {1 - wd:.2f} | " + " | ".join(cells) + " |")
    lines += ["", "## Verdict", "", *verdict(s, plan), ""]
    return atomic_write(out / "report.md", "\n".join(lines) + "\n")


def _means(runs: list) -> list:
    def mean(values):
        values = [v for v in values if v is not None]
        return "-" if not values else f"{sum(values) / len(values):.1f}"

    cells = [mean([r.get("cycles", {}).get(k) for r in runs if r.get("cycles")])
             for k in ("info", "grasp")]
    cells += [mean([(r.get("executions") or {}).get(a) for r in runs])
              for a in ("finger1", "finger2", "finger3", "wrist", "ep3", "tip")]
    cells.append(mean([min(r["final"]["grasp_triangle_deg"]) for r in runs
                       if (r.get("final") or {}).get("grasp_triangle_deg")]))
    cells.append(mean([r["final"].get("plane_offset") for r in runs if r.get("final")]))
    return cells


def _tau(s: dict) -> str:
    tables = s["tables"]
    full = tables[max(tables, key=int)]
    return f"{full['tau']:.3g}"


def _cell(st: dict) -> str:
    if st["outcome"] == "tip_grasp":
        return str(st["cycles"]["total"])
    return "X " + str(st["outcome"])


def _ranges(values: list) -> str:
    if not values:
        return "none"
    values = sorted(values)
    parts, start, prev = [], values[0], values[0]
    for v in values[1:]:
        if abs(v - prev - 0.05) < 1e-6:
            prev = v
            continue
        parts.append(f"{start:.2f}" if start == prev else f"{start:.2f}-{prev:.2f}")
        start = prev = v
    parts.append(f"{start:.2f}" if start == prev else f"{start:.2f}-{prev:.2f}")
    return ", ".join(parts)


def verdict(s: dict, plan: Plan) -> list:
    """The report's conclusion, in words drawn from the numbers."""
    lines = []
    for name, c in s["paired"].items():
        if not name.startswith("wl="):
            continue
        mean = c["delta"].get("mean", 0.0)
        p = c["wilcoxon_p"]
        significant = p is not None and p < 0.05
        if significant and mean < 0:
            word = "helps"
        elif significant and mean > 0:
            word = "hurts"
        else:
            word = "makes no difference we can tell from noise"
        lines.append(f"- {name}: {word} (mean delta {mean:+.1f} cycles, {c['better']} better, "
                     f"{c['worse']} worse, {c['same']} same of {c['scenes']}, p = "
                     f"{'-' if p is None else f'{p:.3g}'}).")
    control = s["paired"].get(f"shuffled wl={plan.curve_wl:g}")
    learned = s["paired"].get(f"wl={plan.curve_wl:g}")
    if control and learned:
        lines.append(f"- The control (the same values dealt at random, WL = {plan.curve_wl:g}): "
                     f"mean delta {control['delta'].get('mean', 0):+.1f} cycles "
                     f"({control['better']} better, {control['worse']} worse), against "
                     f"{learned['delta'].get('mean', 0):+.1f} for the learned table.")
    lines.append(f"- Sizes: {s['split']['training_episodes']} training episodes, "
                 f"{plan.heldout} held-out scenes; small by design (2 shared cores), so only a "
                 "large effect would show.")
    return lines


def _save(fig, path: Path) -> None:
    """``fig`` as a PNG at ``path``, written atomically (never into a pipe or a device)."""
    with atomic_open(path, "wb") as handle:
        fig.savefig(handle, format="png", dpi=110)


def _figures(out: Path, plan: Plan, summary: dict, runs: dict, stability: list) -> dict:
    plt = pyplot()

    figs = {}
    names = list(runs)
    fig, ax = plt.subplots(figsize=(max(5, 1.2 * len(names)), 4))
    data = [[cycles_to_goal(r, plan.max_cycles) for r in runs[n]] for n in names]
    ax.boxplot(data, showmeans=True)
    ax.set_xticks(range(1, len(names) + 1), names)
    for k, d in enumerate(data, 1):
        ax.plot([k] * len(d), d, ".", alpha=0.5, color="grey")
    ax.set_ylabel("held-out cycles to the goal")
    ax.set_title("Held-out scenes: cycles to the goal by arm")
    ax.tick_params(axis="x", rotation=30)
    fig.tight_layout()
    figs["cycles"] = out / "fig_cycles.png"
    _save(fig, figs["cycles"])
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5, 5))
    base = [cycles_to_goal(r, plan.max_cycles) for r in runs["base"]]
    for n in names:
        if n.startswith("wl="):
            ax.plot(base, [cycles_to_goal(r, plan.max_cycles) for r in runs[n]], "o", label=n,
                    alpha=0.7)
    lo, hi = min(base + [0]), max(base + [plan.max_cycles * 0.5])
    ax.plot([lo, hi], [lo, hi], "k--", lw=0.8)
    ax.set_xlabel("base (0.30/0.70): cycles")
    ax.set_ylabel("with the learned term: cycles")
    ax.set_title("Paired held-out runs")
    ax.legend()
    fig.tight_layout()
    figs["paired"] = out / "fig_paired.png"
    _save(fig, figs["paired"])
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(5.5, 4))
    curve = summary["curve"]
    if curve:
        ax.plot([c["n"] for c in curve], [c["mean"] for c in curve], "o-", label="mean")
        ax.plot([c["n"] for c in curve], [c["median"] for c in curve], "s--", label="median")
    bq = summary["arms"]["base"]["cycles_to_goal"]
    if bq.get("n"):
        ax.axhline(bq["mean"], color="k", lw=0.8, label="base mean")
        ax.axhline(bq["median"], color="k", lw=0.8, ls=":", label="base median")
    ax.set_xlabel("training episodes")
    ax.set_ylabel(f"held-out cycles to the goal (WL = {plan.curve_wl:g})")
    ax.set_title("Learning curve")
    ax.legend()
    fig.tight_layout()
    figs["curve"] = out / "fig_curve.png"
    _save(fig, figs["curve"])
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.5, 4))
    for variant, marker in (("none", "o-"), ("from Wd", "s-"), ("from Wo", "^-")):
        rows = sorted((st for st in stability if st["variant"] == variant),
                      key=lambda st: (st["seed"], st["wo"]))
        for seed in plan.stability_seeds:
            got = [st for st in rows if st["seed"] == seed]
            ok = [st for st in got if st["outcome"] == "tip_grasp"]
            bad = [st for st in got if st["outcome"] != "tip_grasp"]
            line, = ax.plot([st["wo"] for st in ok], [st["cycles"]["total"] for st in ok],
                            marker, label=f"{variant} (seed {seed})", alpha=0.8)
            if bad:
                ax.plot([st["wo"] for st in bad], [plan.max_cycles * 0.55] * len(bad), "x",
                        color=line.get_color())
    ax.set_xlabel("Table 12 row's Wo (= 1 - Wd)")
    ax.set_ylabel("total cycles (x: unstable)")
    ax.set_title(f"Table 12 with the learned term, WL = {plan.stability_wl:g}")
    ax.legend(fontsize=7)
    fig.tight_layout()
    figs["stability"] = out / "fig_stability.png"
    _save(fig, figs["stability"])
    plt.close(fig)
    return figs
