"""The sensitivity spec (TOML): which open constants, over what ranges, on which experiments."""

from __future__ import annotations

import numbers
from dataclasses import dataclass, field
from pathlib import Path

from ..experiments.sweep import SpecError
from ._open import OPEN_CONSTANTS

#: The reproduction's seeded experiments (``eos_bridge.experiments.reproduce.EXPERIMENTS`` without the
#: seedless jaw and the figures' behaviour run): the default of ``experiments``.
SEEDED = ("table8", "complex", "table9", "positions", "table12")

_KEYS = ("name", "description", "experiments", "seeds", "trajectories", "levels", "seed",
         "constants", "ranges", "params")


@dataclass
class SensitivitySpec:
    """A Morris screening: ``constants`` over ``ranges``, each point the ``experiments`` at
    ``seeds``, ``trajectories`` trajectories on a grid of ``levels`` levels (SALib), drawn
    from the sampler's ``seed``; ``params`` are fixed overrides of every point."""

    name: str
    constants: list
    ranges: dict
    experiments: list = field(default_factory=lambda: list(SEEDED))
    seeds: list = field(default_factory=lambda: [0, 1, 2])
    trajectories: int = 4
    levels: int = 4
    seed: int = 0
    params: dict = field(default_factory=dict)
    description: str = ""

    @property
    def points(self) -> int:
        """How many parameter points the screening runs: trajectories x (constants + 1)."""
        return self.trajectories * (len(self.constants) + 1)


def _int(source: str, key: str, value, low: int) -> int:
    if isinstance(value, bool) or not isinstance(value, int) or value < low:
        raise SpecError(f"{source}: {key} must be an integer >= {low}, got {value!r}")
    return value


def parse_sensitivity_spec(data: dict, source: str = "<spec>") -> SensitivitySpec:
    """Check a spec's keys and values (no engine for these; ``params`` are checked when
    the screening starts, against the loaded constants).

    Raises
    ------
    eos_bridge.experiments.sweep.SpecError
        One line naming the first bad key or value.
    """
    unknown = [k for k in data if k not in _KEYS]
    if unknown:
        raise SpecError(f"{source}: unknown key {unknown[0]!r}; expected one of "
                        f"{', '.join(_KEYS)}")
    name = data.get("name", Path(source).stem)
    if not isinstance(name, str) or not name or "+" in name:
        raise SpecError(f"{source}: name must be a non-empty string without '+', got {name!r}")
    constants = data.get("constants")
    if constants == "all":
        constants = list(OPEN_CONSTANTS)
    if not isinstance(constants, list) or not constants:
        raise SpecError(f"{source}: constants must be \"all\" or a non-empty list of open "
                        f"constants (eos_bridge.calibration.OPEN_CONSTANTS)")
    for c in constants:
        if c not in OPEN_CONSTANTS:
            raise SpecError(f"{source}: {c!r} is not an open constant; expected one of "
                            f"{', '.join(OPEN_CONSTANTS)}")
    if len(set(constants)) != len(constants):
        raise SpecError(f"{source}: constants names one twice")
    ranges = {c: OPEN_CONSTANTS[c][:2] for c in constants}
    given = data.get("ranges", {})
    if not isinstance(given, dict):
        raise SpecError(f"{source}: [ranges] must be a table of NAME = [LOW, HIGH]")
    for c, r in given.items():
        if c not in ranges:
            raise SpecError(f"{source}: [ranges] {c!r} is not among the constants screened")
        if (not isinstance(r, list) or len(r) != 2
                or not all(isinstance(v, numbers.Real) and not isinstance(v, bool) for v in r)
                or not r[0] < r[1]):
            raise SpecError(f"{source}: [ranges] {c} must be [LOW, HIGH] with LOW < HIGH, "
                            f"got {r!r}")
        lo, hi = OPEN_CONSTANTS[c][:2]
        if r[0] < lo or r[1] > hi:
            raise SpecError(f"{source}: [ranges] {c} = {r!r} leaves the range the text allows, "
                            f"[{lo}, {hi}] ({OPEN_CONSTANTS[c][2]})")
        ranges[c] = (float(r[0]), float(r[1]))
    experiments = data.get("experiments", list(SEEDED))
    if (not isinstance(experiments, list) or not experiments
            or any(e not in SEEDED for e in experiments)):
        raise SpecError(f"{source}: experiments must be a non-empty list of "
                        f"{', '.join(SEEDED)}, got {experiments!r}")
    seeds = data.get("seeds", [0, 1, 2])
    if (not isinstance(seeds, list) or not seeds
            or any(isinstance(s, bool) or not isinstance(s, int) or s < 0 for s in seeds)
            or len(set(seeds)) != len(seeds)):
        raise SpecError(f"{source}: seeds must be a list of distinct integers >= 0, "
                        f"got {seeds!r}")
    trajectories = _int(source, "trajectories", data.get("trajectories", 4), 2)
    levels = _int(source, "levels", data.get("levels", 4), 2)
    if levels % 2:
        raise SpecError(f"{source}: levels must be even (Morris's grid), got {levels}")
    seed = _int(source, "seed", data.get("seed", 0), 0)
    params = data.get("params", {})
    if not isinstance(params, dict):
        raise SpecError(f"{source}: [params] must be a table of constants")
    clash = [c.partition(".")[0] for c in constants if c.partition(".")[0] in params]
    if clash:
        raise SpecError(f"{source}: [params] fixes {clash[0]}, which the screening varies")
    description = data.get("description", "")
    if not isinstance(description, str):
        raise SpecError(f"{source}: description must be a string")
    return SensitivitySpec(name=name, constants=list(constants), ranges=ranges,
                           experiments=list(experiments), seeds=list(seeds),
                           trajectories=trajectories, levels=levels, seed=seed,
                           params=dict(params), description=description)


def read_spec_file(path, shown) -> dict:
    """The TOML table of the spec file ``path``; a :class:`SpecError` names ``shown``."""
    import tomllib

    try:
        return tomllib.loads(Path(path).read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise SpecError(f"{shown}: no such file") from None
    except (OSError, UnicodeDecodeError) as exc:
        raise SpecError(f"{shown}: cannot be read ({exc})") from None
    except tomllib.TOMLDecodeError as exc:
        raise SpecError(f"{shown}: not TOML ({exc})") from None


def load_sensitivity_spec(path) -> SensitivitySpec:
    """Read and check a sensitivity spec file (TOML)."""
    return parse_sensitivity_spec(read_spec_file(path, path), str(path))


def check_workers(jobs, scheduler) -> tuple:
    """``--jobs`` and ``--scheduler`` of ``eos sensitivity`` and ``eos calibrate``,
    checked as ``eos sweep`` checks them: ``(jobs, scheduler)``, each None if not given
    (a scheduler address as :func:`eos_bridge.cluster.check_address` writes it); a
    :class:`SpecError` names the flag."""
    if jobs is not None and scheduler is not None:
        raise SpecError("--jobs and --scheduler exclude each other")
    if jobs is not None:
        text = str(jobs).strip()
        jobs = int(text) if text.isdigit() else 0
        if jobs < 1:
            raise SpecError(f"--jobs must be an integer >= 1, got {text[:40]!r}")
    if scheduler is not None:
        sched = scheduler.strip()
        if sched.startswith("local:"):
            if not (sched[6:].isdigit() and int(sched[6:]) >= 1):
                raise SpecError(f"--scheduler local:N needs N >= 1, got {sched[:40]!r}")
        else:
            from ..cluster import ClusterError, check_address

            try:
                sched = check_address(sched)
            except ClusterError as error:
                raise SpecError(str(error)) from None
        scheduler = sched
    return jobs, scheduler
