"""``eos sweep``: a grid of episodes into a results store, locally or on a Dask cluster.

A sweep spec is a TOML file (design.md §10)::

    name = "radius-demo"
    seeds = [0, 1]
    [fixed]
    shape = "sphere"
    finger = 3
    [axes]
    radius = [25.0, 27.5, 30.0, 32.5]

``[fixed]`` and ``[axes]`` take ``eos run``'s option names (``shape``, ``radius``,
``axis``, ``length``, ``center``, ``case``, ``finger``, ``position``, ``weights``,
``max_cycles`` or ``max-cycles``) and ``allow_other_contacts``; the grid is every
combination of the axes' values (in the order written) times ``seeds``.  Constants of
``prolog/params.pl`` go in ``[params]`` (fixed) or as axes named ``params.NAME``.
Optional keys: ``description``, ``trace = true`` (keep each episode's trace in the
store), ``kind = "jaw"`` (Chapter 6's gripper: options ``face``, ``weights``,
``max_cycles``; it has no seed, so ``seeds`` is ignored) and ``extras``, a list of
what else to read from the engine right after each episode, each into the stored
result under its own name (:data:`EXTRAS`: ``"stansfield"``, Stansfield's grasp sets
of :func:`eos_bridge.stansfield.rules.episode_stansfield`; the reproduction's ``complex``
spec asks for it).  An episode with extras is keyed apart from the same episode
without them, so a store never answers one with the other.

Every grid point is checked in the parent before anything runs (pure Python, no
Prolog): a spec that names an unknown option or gives a value of the wrong kind, gives
an option twice (``max_cycles`` and ``max-cycles``; a constant both in ``[params]``
and as an axis) or lists an axis value twice is refused with one line naming it, and
so is a grid of more than :data:`~eos_bridge.checks.limits.MAX_EPISODES` episodes (counted
before it is built) unless ``--force``; a point whose scene does not fit (a contact
position where the object would overlap another finger, say) is recorded as an error
row (outcome ``refused``) and the sweep goes on, as is a run that raises.

The episodes run on one executor seam (:mod:`eos_bridge.experiments._executor`): a local pool of
worker processes (a ``ProcessPoolExecutor`` of :mod:`eos_bridge._worker` processes, one
embedded engine each; ``--jobs``, default the cores) or a Dask ``distributed`` cluster
through its client's executor (``--scheduler ADDRESS``; ``local:N`` starts a cluster of
N one-thread worker processes on the loopback interface that admits no one else,
:mod:`eos_bridge.cluster`).
Local workers are capped at the episodes to run and at the cores.  Either way the parent process is the
store's one writer and commits each episode as it finishes (:mod:`eos_bridge.experiments.store`).

The command line (``--set``, ``--vary``, ``--seeds``, ``--jobs``, ``--scheduler``, the
summary, ``eos results``) is the cli room's, ``eos_bridge/cli/_sweep.py``; this module
is the work, callable from Python (:func:`run_sweep`).
"""

from __future__ import annotations

import itertools
import json
import os
import socket
import sys
import time
from dataclasses import dataclass, field
from importlib import resources
from pathlib import Path
from typing import Callable, Optional

from ..checks.limits import SEED_MAX, ArgumentError, check_int
from ..episode.api import check_weights, run_episode, validate_run
from ..jaw.gripper import check_face, check_max_cycles, run_jaw
from ..quality.acceptance import merge
from ..stansfield.rules import episode_stansfield
from ._executor import PREFETCH, run_local, stream  # noqa: F401 - PREFETCH: said here
from .store import Store, StoreFull, episode_key, model_version

__all__ = ["Spec", "SpecError", "EXTRAS", "load_spec", "load_spec_table", "parse_spec",
           "shipped_specs", "spec_tasks", "execute", "run_tasks", "run_sweep", "SweepInterrupted",
           "cluster_client"]

#: The options of an episode spec, with the kind of value each takes.
EPISODE_OPTIONS = {
    "shape": "str", "radius": "number", "axis": "str", "length": "number",
    "center": "numbers3", "case": "str", "finger": "int", "position": "position",
    "weights": "numbers2", "max_cycles": "int", "allow_other_contacts": "bool",
    "closure": "str",
}

#: The options of a jaw spec.
JAW_OPTIONS = {"face": "str", "weights": "numbers2", "max_cycles": "int"}

_KINDS = ("episode", "jaw")
_TOP_KEYS = ("name", "description", "kind", "seeds", "trace", "extras", "fixed", "axes",
             "params")


def _stansfield_extra() -> dict:
    return episode_stansfield()


#: What a spec's ``extras`` may ask for after each episode (episode kind only): the
#: name, which is also the key of the result it adds, and the function that reads it
#: from the engine right after the episode, in the same process.
EXTRAS = {"stansfield": _stansfield_extra}


class SpecError(ValueError):
    """A bad sweep spec: the message names the file and the key."""


class SweepInterrupted(Exception):
    """The sweep was interrupted (SIGINT): ``done`` of ``total`` episodes are in the store."""

    def __init__(self, done: int, total: int):
        super().__init__(f"{done} of {total} done")
        self.done, self.total = done, total


@dataclass
class Spec:
    """A parsed sweep spec (see the module docstring)."""

    name: str
    kind: str = "episode"
    seeds: list = field(default_factory=lambda: [0])
    fixed: dict = field(default_factory=dict)
    axes: dict = field(default_factory=dict)
    params: dict = field(default_factory=dict)
    trace: object = False  # True, False or a list of seeds
    extras: list = field(default_factory=list)  # names of EXTRAS
    description: str = ""
    source: str = "<spec>"

    def size(self) -> int:
        n = 1
        for values in self.axes.values():
            n *= len(values)
        return n * (1 if self.kind == "jaw" else len(self.seeds))


# ---------------------------------------------------------------------------
# Specs
# ---------------------------------------------------------------------------


def _kind_ok(kind: str, value) -> bool:
    number = isinstance(value, (int, float)) and not isinstance(value, bool)
    if kind == "str":
        return isinstance(value, str)
    if kind == "number":
        return number
    if kind == "int":
        return isinstance(value, int) and not isinstance(value, bool)
    if kind == "bool":
        return isinstance(value, bool)
    if kind == "position":
        return isinstance(value, str) or (isinstance(value, int) and not isinstance(value, bool))
    if kind.startswith("numbers"):
        n = int(kind[-1])
        return isinstance(value, list) and len(value) == n and all(
            isinstance(v, (int, float)) and not isinstance(v, bool) for v in value)
    return False


_WHAT = {"str": "a string", "number": "a number", "int": "an integer", "bool": "true or false",
         "position": "a position such as \"1\" or \"3f\"", "numbers3": "a list of 3 numbers",
         "numbers2": "a list of 2 numbers"}


def _option(name: str) -> str:
    return name.replace("-", "_")


def _check_value(source: str, where: str, kind: str, value) -> None:
    if not _kind_ok(kind, value):
        raise SpecError(f"{source}: {where} must be {_WHAT[kind]}, got {_short(value)}")


def _short(value) -> str:
    text = json.dumps(value) if not isinstance(value, str) else repr(value)
    return text if len(text) <= 60 else text[:57] + "..."


def _no_twice(source: str, table: str, entries) -> None:
    """Refuse one option given twice in a table under its two spellings (``max_cycles``
    and ``max-cycles``), which TOML reads as two keys."""
    if not isinstance(entries, dict):
        return
    seen: dict = {}
    for key in entries:
        other = seen.setdefault(_option(key), key)
        if other != key:
            raise SpecError(f"{source}: [{table}] gives {_option(key)} twice ({other} and {key})")


def _same(value):
    """A value as compared for repeats: numbers as floats (30 and 30.0 are one value)."""
    if isinstance(value, bool) or not isinstance(value, (int, float, list)):
        return json.dumps(value, sort_keys=True)
    if isinstance(value, list):
        return "[" + ",".join(_same(v) for v in value) + "]"
    return repr(float(value))


def _no_repeats(source: str, key: str, values: list) -> None:
    seen = set()
    for value in values:
        same = _same(value)
        if same in seen:
            raise SpecError(f"{source}: [axes] {key} lists {_short(value)} twice")
        seen.add(same)


def parse_spec(data: dict, source: str = "<spec>") -> Spec:
    """Check a spec's table (as ``tomllib`` reads it) and return the :class:`Spec`.

    Raises
    ------
    SpecError
        Naming ``source`` and the first bad key or value.
    """
    if not isinstance(data, dict):
        raise SpecError(f"{source}: a spec is a TOML table")
    unknown = [k for k in data if k not in _TOP_KEYS]
    if unknown:
        raise SpecError(f"{source}: unknown key {unknown[0]!r}; a spec has "
                        f"{', '.join(_TOP_KEYS)}")
    name = data.get("name")
    if not isinstance(name, str) or not name.strip():
        raise SpecError(f"{source}: name must be a non-empty string, got {_short(name)}")
    kind = data.get("kind", "episode")
    if kind not in _KINDS:
        raise SpecError(f"{source}: kind must be episode or jaw, got {_short(kind)}")
    seeds = data.get("seeds", [0])
    if not isinstance(seeds, list) or not seeds or not all(
            isinstance(s, int) and not isinstance(s, bool) and 0 <= s <= SEED_MAX
            for s in seeds):
        raise SpecError(f"{source}: seeds must be a non-empty list of integers from 0 to "
                        f"{SEED_MAX} (as eos run --seed), got {_short(seeds)}")
    if len(set(seeds)) != len(seeds):
        raise SpecError(f"{source}: seeds lists a seed twice: {_short(seeds)}")
    trace = data.get("trace", False)
    if not isinstance(trace, bool) and not (isinstance(trace, list) and all(
            isinstance(s, int) and not isinstance(s, bool) for s in trace)):
        raise SpecError(f"{source}: trace must be true, false or a list of seeds, "
                        f"got {_short(trace)}")
    description = data.get("description", "")
    if not isinstance(description, str):
        raise SpecError(f"{source}: description must be a string")
    extras = data.get("extras", [])
    if not isinstance(extras, list) or not all(isinstance(e, str) for e in extras):
        raise SpecError(f"{source}: extras must be a list of names ({', '.join(EXTRAS)}), "
                        f"got {_short(extras)}")
    unknown = [e for e in extras if e not in EXTRAS]
    if unknown:
        raise SpecError(f"{source}: extras has no {unknown[0]!r}; expected some of "
                        f"{', '.join(EXTRAS)}")
    if len(set(extras)) != len(extras):
        raise SpecError(f"{source}: extras names {_short(extras)} twice")
    if extras and kind == "jaw":
        raise SpecError(f"{source}: extras are for episodes; a jaw spec has none")
    options = JAW_OPTIONS if kind == "jaw" else EPISODE_OPTIONS
    fixed, axes, params = {}, {}, {}
    for table in ("fixed", "axes", "params"):
        if not isinstance(data.get(table, {}), dict):
            raise SpecError(f"{source}: [{table}] must be a table")
    for table in ("fixed", "axes"):
        _no_twice(source, table, data.get(table, {}))
    for key, value in data.get("fixed", {}).items():
        name_ = _option(key)
        if name_ not in options:
            raise SpecError(f"{source}: [fixed] has no option {key!r}; expected one of "
                            f"{', '.join(options)}")
        _check_value(source, f"[fixed] {key}", options[name_], value)
        fixed[name_] = value
    for key, value in data.get("params", {}).items():
        params[key] = value

    def param_axis(pname, pvalues):
        if not isinstance(pvalues, list) or not pvalues:
            raise SpecError(f"{source}: [axes] params.{pname} must be a non-empty list")
        if f"params.{pname}" in axes:
            raise SpecError(f"{source}: [axes] gives params.{pname} twice")
        if pname in params:
            raise SpecError(f"{source}: {pname} is both in [params] and an axis")
        _no_repeats(source, f"params.{pname}", pvalues)
        axes[f"params.{pname}"] = pvalues

    for key, values in data.get("axes", {}).items():
        if key == "params" and isinstance(values, dict):  # [axes.params] NAME = [...]
            for pname, pvalues in values.items():
                param_axis(pname, pvalues)
            continue
        if not isinstance(values, list) or not values:
            raise SpecError(f"{source}: [axes] {key} must be a non-empty list of values, "
                            f"got {_short(values)}")
        if key.startswith("params."):
            param_axis(key[len("params."):], values)
            continue
        name_ = _option(key)
        if name_ not in options:
            raise SpecError(f"{source}: [axes] has no option {key!r}; expected one of "
                            f"{', '.join(options)} or params.NAME")
        if name_ in fixed:
            raise SpecError(f"{source}: {key} is both fixed and an axis")
        for value in values:
            _check_value(source, f"[axes] {key}", options[name_], value)
        _no_repeats(source, key, values)
        axes[name_] = values
    return Spec(name=name.strip(), kind=kind, seeds=list(seeds), fixed=fixed, axes=axes,
                params=params, trace=trace, extras=list(extras), description=description,
                source=source)


def load_spec_table(path) -> tuple:
    """``(table, source)`` of a spec file, or of a shipped spec by name, as ``tomllib``
    reads it: :func:`parse_spec` checks it (``eos sweep --set`` changes it first)."""
    import tomllib

    p, source = Path(path), str(path)
    if p.is_dir():
        raise SpecError(f"{path} is a directory, not a spec file")
    if not p.is_file() and not (not p.suffix and str(path) in shipped_specs()):
        raise SpecError(f"{path}: no such spec file or shipped spec (see eos sweep --list)")
    try:
        if p.is_file():
            text = p.read_text(encoding="utf-8")
        else:
            text = _spec_file(str(path)).read_text(encoding="utf-8")
            source = f"{path} (shipped)"
        return tomllib.loads(text), source
    except OSError as error:
        raise SpecError(f"{source}: cannot be read ({error.strerror})") from None
    except tomllib.TOMLDecodeError as error:
        raise SpecError(f"{source}: not valid TOML: {error}") from None
    except RecursionError:  # tomllib recurses once per level of nesting
        raise SpecError(f"{source}: nests too deep to be a spec") from None
    except UnicodeDecodeError:
        raise SpecError(f"{source}: not a text file") from None


def load_spec(path) -> Spec:
    """Read a spec file (TOML), or a shipped spec by name (``eos sweep --list``)."""
    return parse_spec(*load_spec_table(path))


def _specs_dir():
    return resources.files("eos_bridge.experiments") / "specs"


def _spec_file(name: str):
    return _specs_dir() / f"{name}.toml"


def shipped_specs() -> list:
    """The names of the specs shipped in the package (``eos_bridge/experiments/specs/*.toml``)."""
    return sorted(p.name[:-5] for p in _specs_dir().iterdir() if p.name.endswith(".toml"))


# ---------------------------------------------------------------------------
# Tasks
# ---------------------------------------------------------------------------


def _episode_kwargs(point: dict, seed: int) -> dict:
    kwargs = {k: v for k, v in point.items() if k != "params"}
    if "position" in kwargs:
        kwargs["position"] = str(kwargs["position"])
    for key in ("weights", "center"):
        if key in kwargs:
            kwargs[key] = [float(v) for v in kwargs[key]]
    kwargs["seed"] = seed
    return kwargs


def _normal_params(kind: str, point: dict, seed: int) -> tuple:
    """``(params, kwargs, refusal)``: the point's parameters as the run has them.

    ``params`` has every option with its default filled in (so the same episode
    has the same key whatever the spec left out), without the seed.
    """
    overrides = dict(sorted(point.get("params", {}).items()))
    if kind == "jaw":
        kwargs = {"face": point.get("face", "square1"),
                  "weights": [float(v) for v in point.get("weights", (0.4, 0.6))],
                  "max_cycles": point.get("max_cycles", 631)}
        try:
            params = {"face": check_face(kwargs["face"]), "weights": check_weights(kwargs["weights"]),
                      "max_cycles": check_max_cycles(kwargs["max_cycles"])}
        except ArgumentError as error:
            return dict(kwargs), kwargs, str(error)
        return params, kwargs, None

    if "closure" in point:  # issue 12: the acceptance is a setting of params.pl

        try:
            overrides = dict(sorted((merge(overrides, point["closure"]) or {}).items()))
        except ArgumentError as error:
            return dict(point), dict(point, seed=seed), str(error)
        point = {k: v for k, v in point.items() if k != "closure"}
    kwargs = _episode_kwargs(point, seed)
    try:
        _, params = validate_run(**kwargs)
    except ArgumentError as error:
        raw = {k: v for k, v in kwargs.items() if k != "seed"}
        if overrides:
            raw["params"] = overrides
        return raw, dict(kwargs, params=overrides or None), str(error)
    params.pop("seed")
    if overrides:
        params["params"] = overrides
    kwargs["params"] = overrides or None
    return params, kwargs, None


def _other_seed(first: tuple, seed: int) -> Optional[tuple]:
    """:func:`_normal_params` of an episode's point at another seed, from its first seed's
    ``(params, kwargs)`` (the scene and every check but the seed's do not depend on the
    seed); None if the seed itself is bad (the caller then checks it all again)."""
    import copy


    try:
        check_int(seed, "seed", 0, SEED_MAX)
    except ArgumentError:
        return None
    params, kwargs = copy.deepcopy(first)
    kwargs["seed"] = seed
    return params, kwargs, None


def spec_tasks(spec: Spec, model: Optional[str] = None) -> list:
    """Every episode of a spec as a task dict, in grid order (axes as written, then seed).

    A task has ``key``, ``sweep``, ``kind``, ``params`` (without the seed),
    ``seed``, ``kwargs`` (of :func:`eos_bridge.episode.api.run_episode` or
    :func:`eos_bridge.jaw.gripper.run_jaw`), ``trace``, ``extras`` (the spec's) and
    ``refused`` (None, or why the scene does not fit).  The key covers the extras
    (when there are any): the same episode with and without them are two rows.
    """
    model = model or model_version()
    names = list(spec.axes)
    seeds = [0] if spec.kind == "jaw" else spec.seeds
    tasks = []
    for combo in itertools.product(*(spec.axes[n] for n in names)):
        point = dict(spec.fixed)
        overrides = dict(spec.params)
        for name, value in zip(names, combo):
            if name.startswith("params."):
                overrides[name[len("params."):]] = value
            else:
                point[name] = value
        if overrides:
            point["params"] = overrides
        first = None  # the point's first seed, checked: the others differ by the seed alone
        for seed in seeds:
            params, kwargs, refused = (first and _other_seed(first, seed)) or \
                _normal_params(spec.kind, point, seed)
            if first is None and refused is None and spec.kind == "episode":
                first = (params, kwargs)
            keyed = dict(params, extras=sorted(spec.extras)) if spec.extras else params
            tasks.append({"key": episode_key(spec.kind, keyed, seed, model), "sweep": spec.name,
                          "kind": spec.kind, "params": params, "seed": seed, "kwargs": kwargs,
                          "trace": spec.trace is True or (isinstance(spec.trace, list)
                                                          and seed in spec.trace),
                          "extras": list(spec.extras), "refused": refused, "model": model})
    return tasks


#: The kinds of follow-up task (:func:`run_tasks`' ``follow``) that :func:`execute`
#: runs besides episodes: ``kind -> "module:function"``, the function called with the
#: task and returning the reply's result (JSON).  ``physics``: the reproduction's
#: MuJoCo check of a grasped run (:func:`eos_bridge.experiments.quality_report.physics_task`).
FOLLOW_KINDS = {"physics": "eos_bridge.experiments.quality_report:physics_task"}


def execute(task: dict) -> dict:
    """Run one task in this process's engine; never raises (an error is a reply).

    A task of a kind in :data:`FOLLOW_KINDS` runs that function instead of an episode.

    Returns
    -------
    dict
        ``key``, ``status`` (``done`` or ``error``), ``result``, ``error``,
        ``wall_s``, ``host``, ``pid`` and, if the task asks, ``trace``.  The result
        has each of the task's ``extras`` under its name; an extra that raises makes
        the whole episode an error row (no result without the extras it was asked for).
    """
    start = time.perf_counter()
    reply = {"key": task["key"], "host": socket.gethostname(), "pid": os.getpid()}
    try:
        if task["kind"] in FOLLOW_KINDS:  # a follow-up (run_tasks' follow), not an episode
            module, name = FOLLOW_KINDS[task["kind"]].split(":")
            import importlib

            result = getattr(importlib.import_module(module), name)(task)
            reply.update(status="done", result=result, error=None)
            reply["wall_s"] = time.perf_counter() - start
            return reply
        if task["kind"] == "jaw":
            run = run_jaw(**task["kwargs"])
        else:
            run = run_episode(**task["kwargs"], trace=bool(task.get("trace")))
        result = run.to_json()
        for extra in task.get("extras") or ():  # read from the engine right after the episode
            result[extra] = EXTRAS[extra]()
        reply.update(status="done", result=result, error=None)
        if task.get("trace"):
            reply["trace"] = run.trace
    except Exception as error:  # noqa: BLE001 - a run that raises is an error row
        message = " ".join(f"{type(error).__name__}: {error}".split())
        reply.update(status="error", result=None, error=message[:2000])
    reply["wall_s"] = time.perf_counter() - start
    return reply


# ---------------------------------------------------------------------------
# Running: local worker processes
# ---------------------------------------------------------------------------


def _failed(task: dict, message: str, host: Optional[str] = None) -> dict:
    """The error reply of a task whose run raised in the pool (not in :func:`execute`)."""
    return {"key": task["key"], "status": "error", "result": None, "error": message,
            "wall_s": None, "host": host, "pid": None}


def _run_local(tasks: list, jobs: int, on_reply: Callable, take: Optional[Callable] = None,
               pool=None) -> None:
    """Run ``tasks`` on a local pool of ``min(jobs, len(tasks))`` workers
    (:func:`eos_bridge.experiments._executor.run_local`; or ``pool``, the caller's, left open);
    ``on_reply`` each reply, as :func:`eos_bridge.experiments._executor.stream` says.

    Each worker holds :data:`PREFETCH` tasks.  A worker that dies breaks the pool: it
    is renewed and the tasks that were in flight run again one at a time, so that only
    one whose worker dies again, alone, is an error reply; ``take(task)``, if given, is
    asked just before a task is sent (a task it refuses is dropped without a reply).
    """
    host = socket.gethostname()
    run_local(execute, tasks, jobs, on_reply, take=take, pool=pool,
              fail=lambda task, message: _failed(task, message, host))


# ---------------------------------------------------------------------------
# Running: a Dask cluster
# ---------------------------------------------------------------------------

def dask_execute(task: dict) -> dict:
    """:func:`execute` on a Dask worker, always on the same thread of the worker process
    (:func:`eos_bridge.cluster.on_engine_thread`: pyswip's engine belongs to the thread
    that attached it)."""
    from ..cluster import on_engine_thread

    return on_engine_thread(execute, task)


def cluster_client(scheduler: str):
    """``(client, cluster or None)`` for ``--scheduler`` (``local:N`` or an address).

    ``local:N`` starts :func:`eos_bridge.cluster.local_cluster` (TLS with a
    certificate made for the run, no HTTP port); an address is reached by
    :func:`eos_bridge.cluster.connect` (a :class:`~eos_bridge.cluster.ClusterError`
    of one line if it is bad or does not answer within a few seconds).
    """
    from ..cluster import EngineTeardown, connect, local_cluster

    if scheduler.startswith("local:"):
        client, cluster = local_cluster(int(scheduler.split(":", 1)[1]))
    else:
        client, cluster = connect(scheduler), None
    client.register_plugin(EngineTeardown())  # each worker's engine detached at its close
    return client, cluster


def _run_dask(tasks: list, client, on_reply: Callable, take: Optional[Callable] = None) -> None:
    """Run ``tasks`` on a Dask cluster through its client's executor
    (``Client.get_executor``): every task at once, each claimed (``take``) just before
    it is sent; a task that raises there (``KilledWorker``) is an error reply."""
    executor = client.get_executor(pure=False)
    stream(executor, dask_execute, tasks, on_reply, take=take, fail=_failed)
    executor.shutdown(wait=True)


# ---------------------------------------------------------------------------
# The sweep
# ---------------------------------------------------------------------------


def _progress(total: int, quiet: bool, desc: str):
    from tqdm import tqdm

    silent = quiet or not sys.stdout.isatty() or not sys.stderr.isatty()
    return tqdm(total=total, desc=desc, unit="ep", disable=silent, file=sys.stderr,
                dynamic_ncols=True, smoothing=0.1)


def run_tasks(tasks: list, store, *, jobs: Optional[int] = None, scheduler: Optional[str] = None,
              force: bool = False, quiet: bool = True, desc: str = "episodes",
              note: Optional[Callable] = None, follow: Optional[Callable] = None,
              pool=None) -> dict:
    """Run the tasks not yet done into ``store``, committing each as it finishes.

    Parameters
    ----------
    tasks : list of dict
        From :func:`spec_tasks` (several specs' tasks may be joined; a key that
        appears twice runs once).
    store : eos_bridge.experiments.store.Store
    jobs : int, optional
        Local worker processes (default the cores), capped at the tasks to run and
        at the cores (the note says so).
    scheduler : str or distributed.Client, optional
        ``local:N`` (N capped as ``jobs`` is) or a Dask scheduler's address: run
        there instead; or a client of the caller's (left open).  The cluster is
        reached before anything is written (``eos_bridge.cluster.ClusterError``
        if it cannot be).
    force : bool
        Rerun what is done.
    quiet : bool
        No progress bar (it is also silent when stdout is not a terminal).
    note : callable, optional
        Called with one line saying what is about to run.
    follow : callable, optional
        ``follow(task, reply) -> [(task, done)]``, called once an episode run now is
        stored: further work for the same local workers (the reproduction's physics
        checks, :class:`eos_bridge.experiments.quality_report.PhysicsFollowUps`), each a task of a
        kind in :data:`FOLLOW_KINDS` with a key of its own, run before the episodes
        still queued, each key once; ``done(reply)`` gets its reply (an error reply
        too).  Nothing of it is stored here.  On a Dask cluster no follow-up runs (the caller does what
        is left afterwards).
    pool : concurrent.futures.ProcessPoolExecutor, optional
        A local pool of the caller's (:func:`eos_bridge.experiments._executor.local_pool`, its
        workers perhaps started already) to run on instead of one of its own (with
        ``jobs`` its size); left open.

    Returns
    -------
    dict
        ``total`` (distinct episodes), ``skipped`` (done before), ``ran``,
        ``errors`` (error rows written now, refusals included), ``workers``,
        ``capped`` (the ``--jobs`` or ``local:N`` asked, if more than the runs or
        the cores), ``followed``
        (follow-ups run), ``wall_s``.
        And ``elsewhere``: the episodes another sweep into the same store claimed or
        finished while this one ran (each episode is claimed in the store just before
        it is sent, :meth:`eos_bridge.experiments.store.Store.claim`).

    Raises
    ------
    SweepInterrupted
        On SIGINT, after stopping the workers; what finished is in the store.
    eos_bridge.experiments.store.StoreFull
        When the disk is full: its ``stored`` of ``total`` episodes are in the
        store, which is sound (a rerun resumes).
    """
    start = time.perf_counter()
    if scheduler is not None:
        follow = None  # local workers only
    unique = {}
    for t in tasks:
        first = unique.setdefault(t["key"], t)
        if t["trace"] and not first["trace"]:
            unique[t["key"]] = dict(first, trace=True)
    try:
        return _run_unique(unique, store, jobs=jobs, scheduler=scheduler, force=force,
                           quiet=quiet, desc=desc, note=note, follow=follow, start=start,
                           pool=pool)
    except StoreFull as full:  # rolled back: the store is sound; say what is in it
        try:
            full.stored, full.total = len(store.statuses(unique)), len(unique)
        except Exception:  # noqa: BLE001 - the count is a courtesy
            pass
        raise
    finally:
        try:
            store.release()  # the claims of what did not finish (a Ctrl-C, a full disk)
        except Exception:  # noqa: BLE001 - a claim left behind is taken over by its pid
            pass


def _run_unique(unique: dict, store, *, jobs, scheduler, force, quiet, desc, note, follow,
                start, pool) -> dict:
    """:func:`run_tasks` on tasks with distinct keys."""
    store.join((key, t["sweep"]) for key, t in unique.items())
    have = store.statuses(unique)
    traced = store.traced([k for k, t in unique.items() if t["trace"]])

    def is_done(key: str, status, t: dict) -> bool:
        return status is not None and (
            (status[0] == "done" and (not t["trace"] or key in traced)) or status[1] == "refused")

    todo, refused = [], []
    for key, t in unique.items():
        if not force and is_done(key, have.get(key), t):
            continue
        (refused if t["refused"] else todo).append(t)
    skipped = len(unique) - len(todo) - len(refused)
    errors = [0]
    by_key = {t["key"]: t for t in todo}
    elsewhere: dict = {}  # key -> who ran it or holds it: another sweep at the same time

    def take(t: dict) -> bool:
        """Claim a task just before it is sent; False if another sweep has it or did it."""
        if t["key"] not in by_key:  # a follow-up: not stored, not claimed
            return True
        holder = store.claim(t["key"])
        if holder is None and not force:
            traced.update(store.traced([t["key"]]) if t["trace"] else ())
            if is_done(t["key"], store.statuses([t["key"]]).get(t["key"]), t):
                holder = "another sweep"  # it finished there since this sweep began
        if holder is None:
            return True
        elsewhere[t["key"]] = holder
        return False

    def write(t: dict, reply: dict) -> None:
        result = reply.get("result")
        store.put(t["key"], sweep=t["sweep"], kind=t["kind"], params=t["params"],
                  seed=t["seed"], model=t["model"], status=reply["status"], result=result,
                  error=reply.get("error"), wall_s=reply.get("wall_s"), host=reply.get("host"),
                  pid=reply.get("pid"), trace=reply.get("trace"))
        errors[0] += reply["status"] == "error"

    local = scheduler is None or (isinstance(scheduler, str) and scheduler.startswith("local:"))
    asked = (jobs or os.cpu_count() or 1) if scheduler is None else \
        int(scheduler[6:]) if local else None
    workers, capped, where = None, None, None
    if local:  # worker processes on this machine: no more than the runs and the cores
        cores = os.cpu_count() or 1
        workers = max(1, min(asked, len(todo), cores))
        flag = f"--jobs {asked}" if scheduler is None else f"--scheduler local:{asked}"
        if asked > workers and todo:
            capped = asked
            limit = f"the {len(todo)} to run" if workers == len(todo) else f"the {cores} cores"
        plural = "es" if workers != 1 else ""
        where = (f"on {workers} local worker process{plural}" if scheduler is None else
                 f"on a local Dask cluster of {workers} worker process{plural}") + \
            (f" ({flag} capped at {limit})" if capped else "")
    else:
        address = scheduler if isinstance(scheduler, str) else scheduler.scheduler.address
        where = f"on the Dask cluster {address}"
    if note and not todo:
        note(f"nothing to run: the {len(unique)} episodes are in the store"
             + (f" ({len(refused)} refused)" if refused else ""))
    elif note:
        note(f"{len(todo)} of {len(unique)} episodes to run {where}"
             + (f"; {skipped} done before" if skipped else "")
             + (f"; {len(refused)} refused" if refused else ""))
    client = cluster = None
    if todo and isinstance(scheduler, str):  # reached before anything is written
        client, cluster = cluster_client(f"local:{workers}" if local else scheduler)
    elif todo and scheduler is not None:  # a Client of the caller's
        client = scheduler
    for t in refused:
        write(t, {"status": "error", "result": {"outcome": "refused", "reason": t["refused"]},
                  "error": t["refused"], "host": socket.gethostname(), "pid": os.getpid(),
                  "wall_s": 0.0})
    bar = _progress(len(todo), quiet, desc)
    ran = [0]
    waiting: dict = {}  # follow-ups sent and not answered yet: key -> done
    asked: set = set()  # every follow-up key asked for: each runs once
    followed = [0]

    def on_reply(reply: dict) -> list:
        task = by_key.get(reply["key"])
        if task is None:  # a follow-up's reply
            waiting.pop(reply["key"])(reply)
            followed[0] += 1
            return []
        write(task, reply)
        ran[0] += 1
        bar.update(1)
        more = []
        for extra, done in (follow(task, reply) if follow is not None else ()):
            if extra["key"] not in asked and extra["key"] not in by_key:
                asked.add(extra["key"])
                waiting[extra["key"]] = done
                more.append(extra)
        return more

    try:
        if todo and scheduler is None:
            _run_local(todo, workers, on_reply, take, pool=pool)
        elif todo:  # a cluster gets every task at once, each claimed as it is sent
            _run_dask(todo, client, on_reply, take)
    except KeyboardInterrupt:
        done = sum(1 for s in store.statuses(unique).values() if s[0] == "done")
        raise SweepInterrupted(done, len(unique)) from None
    finally:
        if client is not None and client is not scheduler:
            client.close()
        if cluster is not None:
            cluster.close()
        bar.close()
    if note and elsewhere:
        holders = sorted(set(elsewhere.values()))
        note(f"{len(elsewhere)} of the episodes were left to another sweep into the same "
             f"store ({', '.join(holders[:3])}{', ...' if len(holders) > 3 else ''})")
    return {"total": len(unique), "skipped": skipped, "ran": ran[0], "errors": errors[0],
            "workers": workers, "capped": capped, "followed": followed[0],
            "elsewhere": len(elsewhere),
            "wall_s": time.perf_counter() - start}


def run_sweep(spec, store_path, **options) -> dict:
    """Run a spec (a :class:`Spec`, a file or a shipped name) into the store at ``store_path``.

    Keywords as :func:`run_tasks`.  Returns its summary.
    """
    if not isinstance(spec, Spec):
        spec = load_spec(spec)
    tasks = spec_tasks(spec)
    with Store(store_path) as store:
        return run_tasks(tasks, store, desc=spec.name, **options)
