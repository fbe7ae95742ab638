"""The control basis's Python API: trials, models, recognition, the Figure 20 run."""

from __future__ import annotations

import math
import random
import time
from typing import Iterable, Optional, Sequence

from . import _core as core
from ._model import Grid, Model, Recogniser
from ._objects import shape as named_shape
from ._store import trial_key
from ._trial import TrialResult, params, run_trial

__all__ = ["grasp_trial", "build_model", "build_models", "recognise", "figure20_run",
           "figure20_lines", "compensation_study", "trials_per_second", "initial_contacts"]


def _shape(obj) -> core.Shape:
    return obj if isinstance(obj, core.Shape) else named_shape(obj)


def initial_contacts(obj, contacts: int, seed: int, thetas: Optional[Sequence] = None):
    """The trial's initial contacts: at the angles ``thetas`` (radians, about the
    centroid) if given, else uniform in arc length from ``Random("name/k/seed")``."""
    s = _shape(obj)
    if thetas is not None:
        return [core.contact_at_angle(s, float(t)) for t in thetas]
    return core.random_contacts(s, contacts, random.Random(f"{s.name}/{contacts}/{seed}"))


def grasp_trial(obj="square", contacts: int = 2, seed: int = 0, *, noise: bool = True,
                thetas: Optional[Sequence] = None, models: Optional[dict] = None,
                policy: Optional[dict] = None) -> TrialResult:
    """One grasp trial of Φ1 under the supervisor.

    Parameters
    ----------
    obj : str or Shape
        A named object (``eos haptic objects``), ``circle-R``, or a :class:`Shape`
        of your own (:func:`polygon`, :func:`rounded_polygon`, :func:`circle`,
        :func:`two_lobes`, :func:`leaf`).
    contacts : {2, 3}
    seed : int
        Seeds the initial contacts and the sensor noise.
    noise : bool
        The seed's sensor noise (Tables 1, 3).
    thetas : sequence of float, optional
        Initial contacts at these angles (radians) instead of random ones.
    models : dict, optional
        ``{name: {contacts: Model}}``: candidates for recognition and the
        supervisor's compensation and (de)allocation rules.
    policy : dict, optional
        ``mu_task``, ``allocate``, ``compensate``.

    Returns
    -------
    TrialResult
    """
    if contacts not in (2, 3):
        raise ValueError(f"contacts must be 2 or 3, got {contacts}")
    s = _shape(obj)
    start = initial_contacts(s, contacts, seed, thetas)
    p = params()
    recogniser = None
    if models:
        recogniser = Recogniser(models, radius=p["match_radius"], allowance=p["miss_allowance"])
    return run_trial(s, start, seed, noise=noise, recogniser=recogniser, policy=policy, name=s.name)


def _grid() -> Grid:
    p = params()
    return Grid(eps=tuple(p["grid_eps"]), rate=tuple(p["grid_rate"]))


def _record(result: TrialResult) -> dict:
    record = result.to_dict()
    record["interpolated"] = [list(s) for s in result.interpolated]
    record["final_state"] = list(result.final_state)
    record["gradients"] = result.gradients
    return record


def build_model(obj, contacts: int, trials: int, *, seed: int = 0, noise: bool = True,
                store=None, progress=None) -> Model:
    """The haptic model of ``obj`` for ``contacts`` contacts from ``trials`` trials
    (seeds ``seed`` .. ``seed + trials - 1``), each from random initial contacts.

    With ``store`` (a :class:`~eos_bridge.haptic.HapticStore`) a trial already in it is
    read, not rerun, and every new trial is written.
    """
    shape = _shape(obj)
    model = Model(shape.name, contacts, grid=_grid())
    for s in range(seed, seed + trials):
        record = None
        key = None
        if store is not None:
            key = trial_key(shape, contacts, s, noise)
            record = store.get(key)
        if record is None:
            record = _record(grasp_trial(shape, contacts, s, noise=noise))
            if store is not None:
                store.put(key, record, noise)
        mu = record["mu0"]
        model.add_trial([tuple(x) for x in record["interpolated"]],
                        math.inf if mu is None else mu,
                        final=tuple(record["final_state"]), probes=record["probes"],
                        gradients=record["gradients"])
        if progress is not None:
            progress()
    return model


def build_models(objects: Iterable, contacts: Iterable[int], trials: int, **kwargs) -> dict:
    """``{name: {k: Model}}`` for every object (a name or a Shape) and contact count."""
    contacts = list(contacts)
    return {_shape(obj).name: {k: build_model(obj, k, trials, **kwargs) for k in contacts}
            for obj in objects}


def recognise(states: Sequence, models: dict, contacts: int) -> list:
    """The candidates of ``models`` still consistent with a trace of ``(eps, rate)``
    states (``rate`` None at a first probe) of ``contacts`` contacts."""
    p = params()
    rec = Recogniser(models, radius=p["match_radius"], allowance=p["miss_allowance"])
    for eps, rate in states:
        rec.observe(contacts, eps, rate)
    return rec.candidates


def figure20_run(models: dict, obj: str = "trapezoid", seed: int = 0, mu_task: float = 0.1,
                 thetas: Sequence = (0.0, math.pi)) -> TrialResult:
    """Section 4.2's run (Figure 20): ``obj`` among the candidates of ``models``, two
    contacts at θ = (0, π), recognition, the (de)allocation rules and Section 4.1's
    random compensation on (without it a contact never leaves its face of a polygon,
    and the trapezoid's slanted faces need μ ≥ 1/3)."""
    return grasp_trial(obj, len(thetas), seed, thetas=thetas, models=models,
                       policy={"mu_task": mu_task, "allocate": True, "compensate": True})


def figure20_lines(result: TrialResult, candidates: Sequence, mu_task: float = 0.1) -> list:
    """The run's steps in the seed's words (Section 4.2, Figure 20)."""
    lines = []
    known = list(candidates)
    notes = {(n[0], n[1]): n for n in result.notes}
    runs = []                                   # compensations: [first, last, count]
    for event in result.events:
        t, what = event[0], event[1]
        if what != "compensate" and runs and runs[-1][3] is None:
            runs[-1][3] = len(lines)
        if what == "compensate":
            if runs and runs[-1][3] is None:
                runs[-1][1], runs[-1][2] = t, runs[-1][2] + 1
            else:
                runs.append([t, t, 1, None])
        elif what == "candidates":
            now = event[2]
            gone = [n for n in known if n not in now]
            if gone:
                lines.append(f"t = {t}: rejects {', '.join(gone)}; candidates: "
                             f"{', '.join(now) if now else 'none'}")
            known = now
        elif what == "allocate":
            n = notes.get((t, "inserted"))
            lines.append(f"t = {t}: inserts contact {n[2]} at theta = {n[3]:.0f} deg"
                         if n else f"t = {t}: inserts a contact")
        elif what == "remove":
            n = notes.get((t, "removed"))
            lines.append(f"t = {t}: removes contact {event[2]}"
                         + (f" (theta = {n[3]:.0f} deg)" if n else ""))
        elif what in ("converged", "limit"):
            verdict = "<=" if result.mu0_true <= mu_task else ">"
            lines.append(f"t = {t}: {'converges' if what == 'converged' else 'stops at the probe limit'}"
                         f" with {len(result.final_points)} contacts, mu0 = {result.mu0_true:.3f} "
                         f"{verdict} mu_task = {mu_task:g}; candidates: "
                         f"{', '.join(result.candidates or []) or 'none'}")
    for first, last, count, at in reversed(runs):
        text = (f"t = {first}..{last}: {count} random compensatory actions" if count > 1
                else f"t = {first}: a random compensatory action")
        lines.insert(len(lines) if at is None else at, text)
    return lines


def compensation_study(obj, contacts: int, runs: int = 30, trials: int = 200, *,
                       mu_task: float = 0.1, seed: int = 5000, store=None) -> dict:
    """Section 4.1 measured: ``runs`` trials of ``obj`` (seeds ``seed`` ..), each once
    under the fixed policy π_c and once with random compensation against the object's
    own model (``trials`` trials, seeds from 0); how many end needing μ ≤ ``mu_task``,
    how many stop at the probe limit, the mean probes and random actions per trial
    (the seed's benchmark: "the average number of compensatory actions")."""
    models = {_shape(obj).name: {contacts: build_model(obj, contacts, trials, store=store)}}
    plain = [grasp_trial(obj, contacts, seed + i) for i in range(runs)]
    comp = [grasp_trial(obj, contacts, seed + i, models=models,
                        policy={"mu_task": mu_task, "compensate": True}) for i in range(runs)]

    def summary(results):
        return {"meets_task": sum(r.mu0_true <= mu_task for r in results),
                "limit": sum(r.outcome == "limit" for r in results),
                "mean_probes": sum(r.probes for r in results) / len(results),
                "mean_random_actions": sum(sum(1 for e in r.events if e[1] == "compensate")
                                           for r in results) / len(results)}

    return {"object": _shape(obj).name, "contacts": contacts, "runs": runs,
            "trials_per_model": trials, "mu_task": mu_task, "seed": seed,
            "fixed_policy": summary(plain), "compensated": summary(comp)}


def trials_per_second(obj: str = "square", contacts: int = 3, trials: int = 40) -> float:
    """Trials per second on this core (noise on, random initial contacts, no store)."""
    grasp_trial(obj, contacts, 0)          # the engine's start is not a trial's cost
    start = time.perf_counter()
    for s in range(trials):
        grasp_trial(obj, contacts, s)
    return trials / (time.perf_counter() - start)
