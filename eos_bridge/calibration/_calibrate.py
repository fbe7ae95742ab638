"""``eos calibrate SPEC.toml``: fit the open constants to the training findings (Optuna).

A calibration spec names some open constants (each within the range its text allows,
:data:`~eos_bridge.calibration.OPEN_CONSTANTS`), the training experiments it runs
(``table8``, ``table9``, ``table12``: the ones design.md §8's training findings read),
at least 3 seeds and a number of trials.  Each trial is a point Optuna's TPE sampler
draws; its episodes (the experiments at the seeds, with the trial's constants as
overrides) run on the sweep's workers into the results store, so an episode already
run (by an earlier trial, a rerun, a sweep) is read back, not run again.  The study
lives on SQLite (``optuna.create_study(storage="sqlite:///...", load_if_exists=True)``):
an interrupted fit resumes, its interrupted trials finished first.

The objective sees the training findings only, by construction: :func:`training_scores`
keeps the findings whose ``set`` is ``"training"`` (:data:`eos_bridge.experiments.findings.TRAINING`)
and the baseline's cycles, and :func:`objective` refuses any other name.  Written into
the output folder together: ``NAME.toml`` (the named calibration: the best trial's
overrides, for ``--calibration FILE``), ``calibration.json`` (every trial, the spread of
the best), ``calibration.md`` (the table) and ``history.png`` (the trials' history).
"""

from __future__ import annotations

import json
import statistics
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Optional

from ..checks.paths import Outputs
from ..checks.limits import ArgumentError
from ..episode.calibrations import calibration_text, load_calibration
from ..episode.overrides import param_defaults, validate_overrides
from ..experiments.findings import (THESIS_OPTIMUM_WO, TITLES, TRAINING, finding_set,
                                    findings)
from ..experiments.reproduce import experiment_spec, stored_records
from ..experiments.store import Store
from ..experiments.sweep import SpecError, run_tasks, spec_tasks
from ..plot import pyplot
from ._morris import _baseline
from ._open import open_overrides
from ._spec import parse_sensitivity_spec, read_spec_file

#: The experiments the training findings read (design.md §8): Table 8 (F3), Table 9's
#: baseline episode (F0's 471 + 208) and Table 12 (F9-F12).  The complex objects and
#: the position map feed held-out findings only, so a fit never runs them.
TRAINING_EXPERIMENTS = ("table8", "table9", "table12")

#: The baseline's cycles the fit aims at (Section 5.1, seed lines 2714-2728).
BASELINE_TARGET = {"info": 471, "grasp": 208}

#: At least this many seeds: a fit judged on one draw fits that draw.
MIN_SEEDS = 3

#: Bumped when the objective changes: a study made under another objective is refused.
OBJECTIVE_VERSION = 2


_OWN = ("trials", "batch", "top", "starts", "fixed_from")


@dataclass
class CalibrationSpec:
    """A fit: ``constants`` over ``ranges``, each trial the ``experiments`` at ``seeds``
    with ``params`` fixed; ``trials`` in all, ``batch`` asked at once (their episodes
    run together), the sampler's ``seed``; the spread is over the best ``top`` share."""

    name: str
    constants: list
    ranges: dict
    experiments: list
    seeds: list
    trials: int = 20
    batch: int = 2
    seed: int = 0
    top: float = 0.2
    params: dict = None
    description: str = ""
    starts: list = None

    def fingerprint(self) -> dict:
        """What makes two specs the same fit (a study resumes only under its own)."""
        return {"constants": list(self.constants),
                "ranges": {c: list(r) for c, r in self.ranges.items()},
                "experiments": list(self.experiments), "seeds": list(self.seeds),
                "params": self.params or {}, "objective": OBJECTIVE_VERSION}


def parse_calibration_spec(data: dict, source: str = "<spec>") -> CalibrationSpec:
    """Check a calibration spec (SpecError naming the first bad key or value).

    Its keys are a sensitivity spec's (``name``, ``description``, ``constants``,
    ``ranges``, ``experiments``, ``seeds``, ``seed``, ``params``; the same checks) without
    Morris's ``trajectories`` and ``levels``, with ``trials``, ``batch`` and ``top``.
    """
    for key in ("trajectories", "levels"):
        if key in data:
            raise SpecError(f"{source}: {key!r} is a sensitivity spec's key, not a "
                            f"calibration's (trials, batch, top)")
    base = parse_sensitivity_spec({k: v for k, v in data.items() if k not in _OWN}, source)
    experiments = data.get("experiments", list(TRAINING_EXPERIMENTS))
    if any(e not in TRAINING_EXPERIMENTS for e in experiments):
        raise SpecError(f"{source}: experiments must be some of {', '.join(TRAINING_EXPERIMENTS)}"
                        f" (the training findings' experiments), got {experiments!r}")
    if len(base.seeds) < MIN_SEEDS:
        raise SpecError(f"{source}: seeds must name at least {MIN_SEEDS} seeds, got "
                        f"{base.seeds!r}")
    values = {}
    for key, low, default in (("trials", 1, 20), ("batch", 1, 2)):
        value = data.get(key, default)
        if isinstance(value, bool) or not isinstance(value, int) or value < low:
            raise SpecError(f"{source}: {key} must be an integer >= {low}, got {value!r}")
        values[key] = value
    top = data.get("top", 0.2)
    if isinstance(top, bool) or not isinstance(top, (int, float)) or not 0 < top <= 1:
        raise SpecError(f"{source}: top must be a share in (0, 1], got {top!r}")
    spec = CalibrationSpec(name=base.name, constants=base.constants, ranges=base.ranges,
                           experiments=list(experiments), seeds=base.seeds,
                           trials=values["trials"], batch=values["batch"], seed=base.seed,
                           top=float(top), params=base.params, description=base.description)
    starts = data.get("starts", [])
    if not isinstance(starts, list) or not all(isinstance(x, str) for x in starts):
        raise SpecError(f"{source}: starts must be a list of calibrations (names or files), "
                        f"got {starts!r}")
    spec.starts = [_start_values(spec, start, source) for start in starts]
    fixed_from = data.get("fixed_from")
    if fixed_from is not None:
        spec.params = {**_fixed_from(spec, fixed_from, source), **(spec.params or {})}
    return spec


def _fixed_from(spec: CalibrationSpec, calibration, source: str) -> dict:
    """A calibration's overrides but those of the constants fitted (a fitted Table 7
    cell's whole table too, as ``[params]`` may not fix it): fixed in every trial."""
    if not isinstance(calibration, str) or not calibration.strip():
        raise SpecError(f"{source}: fixed_from must name a calibration (a name or a file), "
                        f"got {calibration!r}")
    try:
        overrides = load_calibration(calibration)
    except ArgumentError as error:
        raise SpecError(f"{source}: fixed_from: {error.reason}") from None
    fitted = {c.partition(".")[0] for c in spec.constants}
    return {name: value for name, value in overrides.items() if name not in fitted}


def _today(constant: str):
    base, _, key = constant.partition(".")
    value = param_defaults()[base]
    return value[key] if key else value


def _start_values(spec: CalibrationSpec, start: str, source: str) -> dict:
    """``{constant: value}`` of a start calibration (today's value where it is silent)."""
    try:
        overrides = load_calibration(start)
    except ArgumentError as error:
        raise SpecError(f"{source}: starts: {error.reason}") from None
    values = {}
    for constant in spec.constants:
        base, _, key = constant.partition(".")
        value = overrides.get(base, _today(constant))
        if key:
            value = value.get(key, _today(constant)) if isinstance(value, dict) else \
                _today(constant)
        low, high = spec.ranges[constant]
        if not low <= float(value) <= high:
            raise SpecError(f"{source}: starts: {start}'s {constant} = {value} is outside "
                            f"the range fitted, {low}-{high}")
        values[constant] = float(value)
    return values


def shipped_specs() -> list:
    """The names of the calibration specs shipped in ``eos_bridge/calibration/specs/``."""
    return sorted(p.stem for p in (Path(__file__).resolve().parent / "specs").glob("*.toml"))


def load_calibration_spec(path) -> CalibrationSpec:
    """Read and check a calibration spec: a TOML file, or the name of a shipped one
    (``eos_bridge/calibration/specs/NAME.toml``)."""
    p = Path(path)
    shipped = Path(__file__).resolve().parent / "specs" / f"{path}.toml"
    if not p.exists() and "/" not in str(path) and shipped.is_file():
        p = shipped
    return parse_calibration_spec(read_spec_file(p, path), str(path))


# ---------------------------------------------------------------------------
# The objective: the training findings only
# ---------------------------------------------------------------------------


#: The smooth companions of the training findings, each read at every seed from the
#: finding's own evidence and averaged (the F11 gap: the median): a finding's verdict
#: moves by whole seeds, so a trial that mends one radius of Table 8 or one weight of
#: Table 12 would otherwise cost what a trial that mends none costs.  A share is lost as
#: ``1 - share``, a gap as itself.
COMPANIONS = {
    "F3 radii": "the share of Table 8's runs grasped or not as the thesis says",
    "F9 points": "the share of Table 12's weights stable or not as Equation (23) says",
    "F10 gap": "the distance of the fewest cycles' Wo from 0.80, over 0.45 (at most 1)",
    "F11 gap": "the relative gap of the total at the lowest stable Wo to 932 (at most 1)",
    "F12 steps": "the share of the steps from the lowest stable Wo to 0.75 that do not rise",
}


def _seed_of(record) -> int:
    return int(record["params"].get("seed") or 0)


def _companions(records: list) -> dict:
    """:data:`COMPANIONS` from the Table 8 and Table 12 runs, each finding judged at one
    seed at a time."""
    out: dict = {}
    for experiment, names in (("table8", ("F3",)), ("table12", ("F9", "F10", "F11", "F12"))):
        runs = [r for r in records if r["experiment"] == experiment]
        per_seed = []
        for seed in sorted({_seed_of(r) for r in runs}):
            one = [r for r in runs if _seed_of(r) == seed]
            per_seed.append((len(one), {f["id"]: f.get("evidence") or {}
                                        for f in findings(one) if f["id"] in names}))
        if not per_seed:
            continue
        if experiment == "table8":
            out["F3 radii"] = statistics.fmean(
                1.0 - len(ev["F3"].get("mismatches", [])) / n if "mismatches" in ev["F3"]
                else 0.0 for n, ev in per_seed)
            continue
        points, gaps10, gaps11, steps = [], [], [], []
        for _, ev in per_seed:
            f9 = ev.get("F9", {})
            points.append(1.0 - f9["disagreements"] / f9["runs"] if f9.get("runs") else 0.0)
            best = ev.get("F10", {}).get("best_wo") or []
            gaps10.append(min([1.0] + [abs(w - THESIS_OPTIMUM_WO) / 0.45 for w in best]))
            gap = ev.get("F11", {}).get("relative_difference")
            gaps11.append(1.0 if gap is None else min(1.0, abs(gap)))  # none stable: the worst
            st = ev.get("F12", {}).get("steps")
            steps.append(sum(1 for x in st if x <= 0) / len(st) if st else 0.0)
        out.update({"F9 points": statistics.fmean(points), "F10 gap": statistics.fmean(gaps10),
                    "F11 gap": statistics.median(gaps11), "F12 steps": statistics.fmean(steps)})
    return out


def training_scores(found: list, records: list) -> dict:
    """The scores the fit may see: ``{training finding: share of the seeds holding}``
    (those with data), ``F0 info`` and ``F0 grasp`` (the baseline's cycles, the median
    over the seeds) and the :data:`COMPANIONS` of the training findings whose experiment
    ran.  A held-out finding is dropped here, before the objective is computed."""
    out = {}
    for f in found:
        if finding_set(f["id"]) != "training" or f["id"] == "F0":
            continue   # F0 reads the behaviour run: the baseline's cycles stand for it
        seeds = f.get("seeds") or {}
        if seeds.get("of"):
            out[f["id"]] = seeds["holds"] / seeds["of"]
    for stage in ("info", "grasp"):
        value = _baseline(records, stage)
        if value is not None:
            out[f"F0 {stage}"] = value
    out.update(_companions(records))
    return out


def objective(scores: dict) -> float:
    """The loss of a trial (lower is better) from :func:`training_scores` alone.

    The sum of ``1 - share`` over the training findings and the companions' shares,
    ``|cycles / target - 1|`` of the baseline's info (471) and grasp (208) stages and the
    companions' gaps: a finding that holds at every seed costs 0, the thesis's baseline
    split costs 0.

    Raises
    ------
    ValueError
        For a score that is not a training target (a held-out finding never enters).
    """
    loss = 0.0
    for name, value in scores.items():
        fid = name.split()[0]
        if fid not in TRAINING:
            raise ValueError(f"{name} is not a training target (design.md §8)")
        if name in ("F0 info", "F0 grasp"):
            target = BASELINE_TARGET[name.split()[1]]
            loss += abs(value / target - 1.0)
        elif name.endswith(" gap"):
            loss += value
        else:                     # a finding's share of the seeds, or a companion's share
            loss += 1.0 - value
    return loss


# ---------------------------------------------------------------------------
# The fit
# ---------------------------------------------------------------------------


def _optuna():
    """Optuna, the optional dependency, imported here only (its INFO lines silenced)."""
    import optuna

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    return optuna


def _overrides(spec: CalibrationSpec, values: dict) -> dict:
    fixed = validate_overrides(spec.params or {})
    return validate_overrides(dict(fixed, **open_overrides(values, param_defaults())))


def _tasks(spec: CalibrationSpec, overrides: dict, number: int) -> list:
    return [(name, spec_tasks(experiment_spec(name, spec.seeds, overrides,
                                              suffix=f"+{spec.name}.t{number}")))
            for name in spec.experiments]


def _evaluate(store, runs: list) -> tuple:
    """``(loss, scores)`` of one trial's runs, read back from the store."""
    records, _ = stored_records(store, runs)
    for r in records:
        r["experiment"] = r["experiment"].split("+")[0]
    scores = training_scores(findings(records), records)
    return objective(scores), scores


class StudyMismatch(SpecError):
    """The study storage holds a fit of another spec."""


def check_study(spec: CalibrationSpec, study_path: Path) -> int:
    """How many trials the study of ``spec`` already holds in ``study_path`` (0 if none);
    StudyMismatch if the study there was made by another spec."""
    if not Path(study_path).is_file():
        return 0
    optuna = _optuna()
    try:
        existing = optuna.load_study(study_name=spec.name, storage=f"sqlite:///{study_path}")
    except KeyError:
        return 0
    except Exception as exc:  # noqa: BLE001 - SQLAlchemy's and Optuna's errors alike
        raise StudyMismatch(f"--study {study_path}: not an Optuna study ({exc})") from None
    stored = existing.user_attrs.get("spec")
    if stored is not None and stored != spec.fingerprint():
        raise StudyMismatch(f"--study {study_path}: its study {spec.name!r} was made by "
                            "another spec or objective (constants, ranges, experiments, "
                            "seeds, params or the objective's version differ); use another "
                            "--study or name")
    return len(existing.trials)


def _study(spec: CalibrationSpec, study_path: Path):
    optuna = _optuna()
    storage = f"sqlite:///{study_path}"
    done = check_study(spec, study_path)
    # the sampler's seed moves on with the trials already made, so a resumed fit does
    # not draw its first trials' startup points again
    sampler = optuna.samplers.TPESampler(seed=spec.seed + done, n_startup_trials=5)
    study = optuna.create_study(study_name=spec.name, storage=storage, direction="minimize",
                                sampler=sampler, load_if_exists=True)
    if not study.trials:  # trial 0 is today's model: the fit's starting point, measured
        values = {c: _today(c) for c in spec.constants}
        if all(spec.ranges[c][0] <= v <= spec.ranges[c][1] for c, v in values.items()):
            study.enqueue_trial({c: float(v) for c, v in values.items()})
        for start in spec.starts or []:   # then the spec's starts, in their order
            study.enqueue_trial(start)
    study.set_user_attr("spec", spec.fingerprint())
    return optuna, study


def run_calibration(spec: CalibrationSpec, out, *, store=None, study=None,
                    trials: Optional[int] = None, jobs: Optional[int] = None,
                    scheduler: Optional[str] = None, quiet: bool = True, note=None) -> dict:
    """Fit ``spec``'s constants until the study holds ``trials`` finished trials (default
    the spec's), then write the calibration, its table, JSON and history figure in ``out``.

    Returns
    -------
    dict
        ``best`` (``number``, ``loss``, ``values``, ``scores``, ``params``), ``trials``
        (one dict per finished trial), ``spread`` (per constant), ``ran_now`` (trials
        evaluated by this call), ``episodes`` and ``episodes_run`` (by this call),
        ``wall_s``, ``paths``.
    """
    start = time.perf_counter()
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    store_path = Path(store) if store is not None else out / "store.sqlite"
    study_path = Path(study) if study is not None else out / "study.sqlite"
    target = spec.trials if trials is None else trials
    optuna, st_study = _study(spec, study_path)
    TrialState = optuna.trial.TrialState
    ran_now, episodes_run, episodes = 0, 0, 0
    with Store(store_path) as store_:
        # trials an interrupted fit asked but never told: finished first (their
        # episodes mostly in the store already), or failed if their point is incomplete
        pending = []
        for t in st_study.get_trials(deepcopy=False, states=(TrialState.RUNNING,)):
            if set(t.params) == set(spec.constants):
                pending.append((t.number, dict(t.params)))
            else:
                st_study.tell(t.number, state=TrialState.FAIL)
        while True:
            finished = len(st_study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,)))
            want = target - finished - len(pending)
            batch = list(pending)
            pending = []
            for _ in range(max(0, min(spec.batch - len(batch), want))):
                trial = st_study.ask()
                values = {c: trial.suggest_float(c, *spec.ranges[c]) for c in spec.constants}
                batch.append((trial.number, values))
            if not batch:
                break
            points = [(number, values, _tasks(spec, _overrides(spec, values), number))
                      for number, values in batch]
            tasks = [t for _, _, runs in points for _, ts in runs for t in ts]
            summary = run_tasks(tasks, store_, jobs=jobs, scheduler=scheduler, quiet=quiet,
                                desc=f"{spec.name} trials {batch[0][0]}-{batch[-1][0]}",
                                note=note)
            episodes_run += summary["ran"]
            episodes += summary["total"]
            for number, values, runs in points:
                loss, scores = _evaluate(store_, runs)
                st_study.tell(number, loss)
                st_study.set_user_attr(f"scores.{number}", scores)
                ran_now += 1
                if note is not None:
                    note(f"trial {number}: loss {loss:.3f} "
                         + ", ".join(f"{k} {v:.3g}" for k, v in scores.items()))
    result = _result(spec, st_study, TrialState)
    result.update(ran_now=ran_now, episodes=episodes, episodes_run=episodes_run,
                  wall_s=time.perf_counter() - start, store=str(store_path),
                  study=str(study_path))
    result["paths"] = _write(spec, result, out)
    return result


def _spread(spec: CalibrationSpec, best: list) -> dict:
    """Per constant, over the best trials: low, high, and their span as a share of the
    range fitted (small: the targets pin the constant down; near 1: they leave it loose)."""
    out = {}
    for c in spec.constants:
        lo, hi = spec.ranges[c]
        xs = [t["values"][c] for t in best]
        out[c] = {"low": min(xs), "high": max(xs), "median": statistics.median(xs),
                  "share_of_range": (max(xs) - min(xs)) / (hi - lo)}
    return out


def _result(spec: CalibrationSpec, study, TrialState) -> dict:
    attrs = study.user_attrs
    done = sorted((t for t in study.get_trials(deepcopy=False, states=(TrialState.COMPLETE,))),
                  key=lambda t: t.number)
    trials = [{"number": t.number, "loss": t.value, "values": dict(t.params),
               "scores": attrs.get(f"scores.{t.number}", {})} for t in done]
    if not trials:
        return {"trials": [], "best": None, "spread": {}, "top": []}
    ranked = sorted(trials, key=lambda t: (t["loss"], t["number"]))
    k = max(3, round(spec.top * len(ranked))) if len(ranked) >= 3 else len(ranked)
    top = ranked[:k]
    best = dict(ranked[0], params=_overrides(spec, ranked[0]["values"]))
    return {"trials": trials, "best": best, "top": [t["number"] for t in top],
            "spread": _spread(spec, top)}


def _write(spec: CalibrationSpec, result: dict, out: Path) -> dict:
    paths = {"json": out / "calibration.json", "table": out / "calibration.md",
             "figure": out / "history.png"}
    if result["best"] is not None:
        paths["calibration"] = out / f"{spec.name}.toml"
    with Outputs() as staged:
        staged.file(paths["json"]).write_text(json.dumps(
            {"spec": dict(spec.fingerprint(), name=spec.name, trials=spec.trials),
             **{k: v for k, v in result.items() if k != "paths"}}, indent=1) + "\n",
            encoding="utf-8")
        staged.file(paths["table"]).write_text("\n".join(_table(spec, result)) + "\n",
                                               encoding="utf-8")
        _figure(spec, result, staged.file(paths["figure"]))
        if "calibration" in paths:
            best = result["best"]
            header = [f"A calibration written by eos calibrate: spec {spec.name!r}, the best of "
                      f"{len(result['trials'])} trials (trial {best['number']}, loss "
                      f"{best['loss']:.4f}),",
                      f"fitted to the training findings only (design.md §8) at seeds "
                      f"{', '.join(map(str, spec.seeds))} on {', '.join(spec.experiments)}.",
                      "Use: eos run|sweep|reproduce --calibration THIS_FILE (--param wins)."]
            meta = {"description": spec.description or f"eos calibrate {spec.name}",
                    "seeds": list(spec.seeds), "trial": best["number"],
                    "loss": round(best["loss"], 6), "fitted": best["values"]}
            staged.file(paths["calibration"]).write_text(
                calibration_text(spec.name, best["params"], header, meta), encoding="utf-8")
    return {k: str(v) for k, v in paths.items()}


def _table(spec: CalibrationSpec, result: dict) -> list:
    lines = [f"# Calibration {spec.name}", "",
             f"Optuna (TPE) over {len(spec.constants)} open constants, "
             f"{len(result['trials'])} trials, each the experiments "
             f"{', '.join(spec.experiments)} at seeds {', '.join(map(str, spec.seeds))}; "
             "the objective is the training findings' only (design.md §8): the sum of "
             "1 - share of the seeds holding over F3, F9, F10, F11, F12 (those with data), "
             "|cycles / target - 1| of the baseline's info (471) and grasp (208) stages, "
             "and the findings' smooth companions, each per seed and averaged (objective "
             f"version {OBJECTIVE_VERSION}): "
             + "; ".join(f"{name}, {what}" for name, what in COMPANIONS.items()) + ".", ""]
    best = result["best"]
    if best is None:
        return lines + ["No trial finished."]
    lines += [f"Best: trial {best['number']}, loss {best['loss']:.4f}.", "",
              f"| constant | range | best | best {len(result['top'])} trials: low-high | "
              "share of range | pinned? |", "|---|---|---|---|---|---|"]
    for c in spec.constants:
        lo, hi = spec.ranges[c]
        s = result["spread"][c]
        pinned = ("too few trials" if len(result["top"]) < 3
                  else "yes" if s["share_of_range"] <= 0.25 else "no")
        lines.append(f"| `{c}` | {lo:g}-{hi:g} | {best['values'][c]:.4g} | {s['low']:.4g}-"
                     f"{s['high']:.4g} | {s['share_of_range']:.2f} | {pinned} |")
    start = next((t for t in result["trials"] if t["number"] == 0), None)
    lines += ["", "Pinned: the best trials' span is at most a quarter of the range fitted.",
              "", "The training scores (a finding's: the share of the seeds at which it "
              "holds), the best trial's beside trial 0's (today's model, where it lies in "
              "the ranges):", "", "| target | best | trial 0 |", "|---|---|---|"]
    for name, value in best["scores"].items():
        fid = name.split()[0]
        title = TITLES.get(fid, "") if name == fid else ""
        before = (start or {}).get("scores", {}).get(name)
        lines.append(f"| {name}{' ' + title if title else ''} | {value:.4g} | "
                     f"{'-' if before is None else f'{before:.4g}'} |")
    if start is not None:
        lines += ["", f"Loss: best {best['loss']:.4f}, trial 0 {start['loss']:.4f}."]
    return lines


def _figure(spec: CalibrationSpec, result: dict, path: Path) -> None:
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(6.0, 3.6))
    trials = result["trials"]
    if trials:
        xs = [t["number"] for t in trials]
        ys = [t["loss"] for t in trials]
        best, running = float("inf"), []
        for y in ys:
            best = min(best, y)
            running.append(best)
        ax.plot(xs, ys, "o", ms=4, label="trial")
        ax.step(xs, running, where="post", label="best so far")
        ax.legend()
    ax.set_xlabel("trial")
    ax.set_ylabel("loss (training targets)")
    ax.set_title(f"eos calibrate {spec.name}: the trials' history")
    fig.tight_layout()
    fig.savefig(path, format="png", dpi=110)
    plt.close(fig)


def check_calibration(spec: CalibrationSpec, study_path: Path) -> int:
    """What ``eos calibrate`` checks before anything runs: the spec's overrides
    (ArgumentError), Optuna installed (ImportError), the study at ``study_path`` made by
    this spec (:class:`StudyMismatch`).  Returns the trials that study holds."""
    _overrides(spec, {c: spec.ranges[c][0] for c in spec.constants})
    _optuna()
    return check_study(spec, study_path)


__all__ = ["CalibrationSpec", "parse_calibration_spec", "load_calibration_spec",
           "training_scores", "objective", "run_calibration", "check_calibration",
           "check_study", "StudyMismatch", "TRAINING_EXPERIMENTS"]
