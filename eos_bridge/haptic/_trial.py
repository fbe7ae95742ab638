"""One grasp trial: the contacts on an object, probed and moved as the supervisor
(``prolog/haptic/supervisor.pl``) decides, through the foreign predicates here.

A trial lives in :data:`_TRIALS` under an integer handle while the supervisor runs
it; the foreign predicates take the handle.  :func:`run_trial` is the whole round:
make the trial, call ``haptic_supervisor:supervise/4``, read the record.
"""

from __future__ import annotations

import math
import random
from dataclasses import dataclass, field
from typing import Optional, Sequence

from ..bridge import Compound, Var, engine, register
from . import _core as core
from ._model import Recogniser

__all__ = ["Trial", "TrialResult", "run_trial", "params", "ensure_loaded"]

_TRIALS: dict = {}
_NEXT: list = [0]
_PARAMS: dict = {}
_LOADED: list = []


def ensure_loaded() -> None:
    """Start the engine, register the haptic foreign predicates and load the
    supervisor (once per process)."""
    if _LOADED:
        return

    eng = engine()
    for row in _PREDICATES:
        register(*row)
    folder = eng.prolog_dir / "haptic"
    eng.call("user", "use_module", str(folder / "params.pl"))
    eng.call("user", "use_module", str(folder / "supervisor.pl"))
    _LOADED.append(True)


def params() -> dict:
    """The constants of ``prolog/haptic/params.pl`` (read once)."""
    if not _PARAMS:
        ensure_loaded()
        (pairs,) = engine().once("haptic_params", "haptic_constants", Var())
        for pair in pairs:
            name, value = pair.args
            _PARAMS[name] = tuple(value) if isinstance(value, list) else value
    return dict(_PARAMS)


@dataclass
class TrialResult:
    """The record of one trial."""

    object: str
    contacts: int
    seed: int
    outcome: str
    probes: int
    states: list                 # per probe: [t, k, eps, rate, eps_true]
    interpolated: list           # (eps, rate, probe) with Section 3.1.2's interpolated states
    mu0: float                   # from the final sensed contacts
    mu0_true: float              # from the final true contacts
    final_points: list
    final_normals: list
    events: list = field(default_factory=list)
    candidates: Optional[list] = None
    notes: list = field(default_factory=list)
    gradients: list = field(default_factory=list)   # per probe: Φ1's normalised gradient

    @property
    def final_state(self):
        for state in reversed(self.states):
            if state[3] is not None:
                return state[2], state[3]
        return self.states[-1][2], None

    def to_dict(self) -> dict:
        mu = (lambda v: v if math.isfinite(v) else None)
        return {"object": self.object, "contacts": self.contacts, "seed": self.seed,
                "outcome": self.outcome, "probes": self.probes, "mu0": mu(self.mu0),
                "mu0_true": mu(self.mu0_true), "final_eps": self.states[-1][2],
                "final_points": self.final_points, "final_normals": self.final_normals,
                "events": self.events, "candidates": self.candidates, "notes": self.notes,
                "states": self.states}


class Trial:
    """The state of one trial between the supervisor's calls."""

    def __init__(self, shape: core.Shape, contacts: Sequence, seed: int, noise: bool = True,
                 recogniser: Optional[Recogniser] = None, constants: Optional[dict] = None):
        p = constants or params()
        self.p = p
        self.shape = shape
        self.contacts = list(contacts)
        self.rng = random.Random(seed)
        self.noise = (math.radians(p["normal_error_sd"]), p["force_error_sd"],
                      p["background_sd"]) if noise else (0.0, 0.0, 0.0)
        self.recogniser = recogniser
        self.t = -1
        self.sensed: Optional[core.Sensed] = None
        self.previous: Optional[tuple] = None         # (eps, sensed) of the last probe
        self.last_step: Optional[float] = None
        self.after_random = False
        self.states: list = []
        self.interpolated: list = []
        self.gradients: list = []
        self.notes: list = []           # [t, "inserted"/"removed", contact, theta_deg]

    # --- what the foreign predicates do
    def sense(self):
        self.t += 1
        lam = self.p["moment_length"]
        sensed = core.sense(self.shape, self.contacts, self.rng, *self.noise)
        eps = core.wrench_residual(sensed, lam)
        eps_true = core.wrench_residual(core.sense(self.shape, self.contacts, None), lam)
        rate = None
        if self.previous is not None and len(self.previous[1].points) == len(self.contacts):
            rate = eps - self.previous[0]
            self._interpolate(self.previous[1], sensed, self.previous[0], eps)
        self.interpolated.append((eps, rate, self.t))
        self.states.append([self.t, len(self.contacts), eps, rate, eps_true])
        self.gradients.append(None)
        if self.recogniser is not None:
            # a random action's transition is not the fixed policy's the models hold:
            # the state after it is matched by its eps_w alone
            self.recogniser.observe(len(self.contacts), eps, None if self.after_random else rate)
        self.after_random = False
        self.sensed = sensed
        self.previous = (eps, sensed)
        return eps, rate

    def _interpolate(self, before: core.Sensed, after: core.Sensed, eps0: float,
                     eps1: float) -> None:
        """Section 3.1.2: positions linear between two probes, each normal the
        average of its two measurements; the states between, with rates per probe."""
        m = int(self.p["interpolation_steps"])
        if m <= 0:
            return
        lam = self.p["moment_length"]
        normals = []
        for a, b in zip(before.normals, after.normals):
            x, y = a[0] + b[0], a[1] + b[1]
            norm = math.hypot(x, y) or 1.0
            normals.append((x / norm, y / norm))
        forces = [(a + b) / 2 for a, b in zip(before.forces, after.forces)]
        last = eps0
        for i in range(1, m + 1):
            s = i / (m + 1)
            points = [(a[0] + s * (b[0] - a[0]), a[1] + s * (b[1] - a[1]))
                      for a, b in zip(before.points, after.points)]
            eps = core.wrench_residual(core.Sensed(tuple(points), tuple(normals),
                                                   tuple(forces), after.curvatures), lam)
            self.interpolated.append((eps, (eps - last) * (m + 1), self.t - 1))
            last = eps

    def phi1(self, random_size: float = 0.0) -> None:
        new, steps, grads = core.phi1_step(self.shape, self.contacts, self.sensed,
                                           self.p["gain"], self.p["max_step"],
                                           self.p["moment_length"])
        norm = math.sqrt(sum(g * g for g in grads))
        if norm > 0:
            # the contacts have no identity across objects: the components sorted
            self.gradients[-1] = sorted((g / norm for g in grads), reverse=True)
        if random_size:
            new = [core.move(self.shape, c, self.rng.uniform(-random_size, random_size),
                             across_vertices=True) for c in new]
        self.last_step = None if random_size else max(abs(s) for s in steps)
        self.after_random = bool(random_size)
        self.contacts = new

    def add_contact(self) -> float:
        """A new contact where it spreads the contacts most (the largest angular gap
        about the object's centroid, halved): the seed's "maximise manipulability"
        needs a hand model that a planar trial has not."""
        cx, cy = self.shape.centroid()
        angles = sorted(math.atan2(p[1] - cy, p[0] - cx) % (2 * math.pi)
                        for p in self.sensed.points)
        gaps = [(angles[(i + 1) % len(angles)] - a) % (2 * math.pi) or 2 * math.pi
                for i, a in enumerate(angles)]
        i = max(range(len(gaps)), key=lambda j: (gaps[j], -j))
        theta = (angles[i] + gaps[i] / 2) % (2 * math.pi)
        self.contacts.append(core.contact_at_angle(self.shape, theta, (cx, cy)))
        self.notes.append([self.t, "inserted", len(self.contacts) - 1, math.degrees(theta)])
        self.previous = None
        self.last_step = None
        return theta

    def remove_contact(self, index: int) -> None:
        if not 0 <= index < len(self.contacts):
            raise ValueError(f"no contact {index} of {len(self.contacts)}")
        cx, cy = self.shape.centroid()
        p = core.geometry(self.shape, self.contacts[index])[0]
        self.notes.append([self.t, "removed", index, math.degrees(math.atan2(p[1] - cy, p[0] - cx))])
        del self.contacts[index]
        self.previous = None
        self.last_step = None

    def removals(self) -> list:
        """Per contact: the worst predicted μ0 of the consistent candidates after its
        removal and how many candidates the removal would eliminate."""
        if self.recogniser is None or len(self.contacts) < 3:
            return []
        names = self.recogniser.candidates
        lam = self.p["moment_length"]
        out = []
        for i in range(len(self.contacts)):
            keep = [j for j in range(len(self.contacts)) if j != i]
            rest = core.Sensed(*(tuple(getattr(self.sensed, f)[j] for j in keep)
                                 for f in ("points", "normals", "forces", "curvatures")))
            eps = core.wrench_residual(rest, lam)
            gone = self.recogniser.would_miss(names, len(keep), eps)
            staying = [n for n in names if n not in gone]
            predicted = self.recogniser.predict(staying, len(keep), eps, None)
            worst = max((mu for _, mu in predicted), default=math.inf)
            out.append((i, worst, len(gone)))
        return out

    def predicted(self, contacts: int) -> list:
        if self.recogniser is None or not self.states:
            return []
        _, _, eps, rate, _ = self.states[-1]
        return self.recogniser.predict(self.recogniser.candidates, contacts, eps, rate)


# --- the foreign predicates (module foreign; documented in supervisor.pl)

def _mu_term(mu: float):
    return float(mu) if math.isfinite(mu) else "inf"


def _sense(handle):
    trial = _TRIALS[handle]
    eps, rate = trial.sense()
    return Compound("state", (trial.t, len(trial.contacts), eps, rate, trial.last_step))


def _phi1(handle):
    _TRIALS[handle].phi1()


def _mu0(handle):
    trial = _TRIALS[handle]
    return _mu_term(core.mu0(trial.sensed.points, trial.sensed.normals, trial.p["moment_length"]))


def _random(handle):
    trial = _TRIALS[handle]
    trial.phi1(random_size=trial.p["random_step"])


def _candidates(handle):
    trial = _TRIALS[handle]
    return [] if trial.recogniser is None else trial.recogniser.candidates


def _predicted(handle, contacts):
    return [Compound("-", (name, _mu_term(mu))) for name, mu in _TRIALS[handle].predicted(contacts)]


def _removals(handle):
    return [Compound("removal", (i, _mu_term(worst), gone))
            for i, worst, gone in _TRIALS[handle].removals()]


def _add(handle):
    return _TRIALS[handle].add_contact()


def _remove(handle, index):
    _TRIALS[handle].remove_contact(index)


_PREDICATES = (
    ("haptic_sense", ("int",), ("term",), _sense),
    ("haptic_phi1", ("int",), (), _phi1),
    ("haptic_random", ("int",), (), _random),
    ("haptic_mu0", ("int",), ("term",), _mu0),
    ("haptic_candidates", ("int",), ("term",), _candidates),
    ("haptic_predicted", ("int", "int"), ("term",), _predicted),
    ("haptic_removals", ("int",), ("term",), _removals),
    ("haptic_add", ("int",), ("term",), _add),
    ("haptic_remove", ("int", "int"), (), _remove),
)


def _event_text(event) -> list:
    """``event(T, What)`` as ``[T, what]`` (a candidate list stays a list)."""
    t, what = event.args
    if isinstance(what, str):
        return [t, what]
    if what.name == "candidates":
        return [t, "candidates", list(what.args[0])]
    return [t, what.name, *what.args]


def run_trial(shape: core.Shape, contacts: Sequence, seed: int, *, noise: bool = True,
              recogniser: Optional[Recogniser] = None, policy: Optional[dict] = None,
              name: Optional[str] = None) -> TrialResult:
    """Run one trial under the supervisor.

    Parameters
    ----------
    shape : Shape
    contacts : sequence of Contact
        The initial contacts (2 or 3).
    seed : int
        Seeds the sensor noise and the random compensation.
    noise : bool
        The seed's sensor noise (normal_error_sd, force_error_sd, background_sd).
    recogniser : Recogniser, optional
        Candidate models, for recognition, compensation and (de)allocation.
    policy : dict, optional
        ``mu_task``, ``allocate``, ``compensate`` (supervisor.pl's options).
    """
    ensure_loaded()
    constants = params()
    handle = _NEXT[0]
    _NEXT[0] += 1
    trial = Trial(shape, contacts, seed, noise=noise, recogniser=recogniser,
                  constants=constants)
    _TRIALS[handle] = trial
    policy = dict(policy or {})
    options = [Compound("mu_task", (float(policy.get("mu_task", constants["mu_task"])),)),
               Compound("allocate", ("true" if policy.get("allocate") else "false",)),
               Compound("compensate", ("true" if policy.get("compensate") else "false",))]
    try:
        _, _, outcome, events = engine().once("haptic_supervisor", "supervise", handle,
                                              options, Var(), Var())
    finally:
        del _TRIALS[handle]
    lam = constants["moment_length"]
    true = core.sense(shape, trial.contacts, None)
    return TrialResult(
        object=name or shape.name, contacts=len(contacts), seed=seed, outcome=outcome,
        probes=trial.t + 1, states=trial.states, interpolated=trial.interpolated,
        mu0=core.mu0(trial.sensed.points, trial.sensed.normals, lam),
        mu0_true=core.mu0(true.points, true.normals, lam),
        final_points=[list(p) for p in trial.sensed.points],
        final_normals=[list(n) for n in trial.sensed.normals],
        events=[_event_text(e) for e in events],
        candidates=None if recogniser is None else recogniser.candidates, notes=trial.notes,
        gradients=trial.gradients)
