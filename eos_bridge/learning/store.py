"""Episodes for the learner from a results store of ``eos sweep`` (design.md §10).

The store is one SQLite file: a row per episode in ``episodes`` (``key``, ``kind``,
``params`` as JSON without the seed, ``seed``, ``model``, ``status``, ``outcome``,
``result`` as JSON, ...) and, for a sweep run with ``trace = true``, the episode's
trace in ``traces`` (``key``, ``trace``: zlib-compressed JSON lines).  This module
opens the store read-only through :class:`eos_bridge.experiments.store.Store` (which refuses a
file that is not a store, or is damaged) and reads those two tables with one query.

The learner needs each cycle's context (``run_episode(..., context=True)``).  A trace
stored without contexts is *replayed*: the episode is run again from its parameters
and seed with ``context=True`` (an episode is a pure function of them, design.md §5)
and the replay must end as the stored one did (outcome and cycles), else the store
is of another model and the episode is refused with a message saying so.
"""

from __future__ import annotations

import json
import sqlite3
import zlib
from pathlib import Path
from typing import Iterator

from ..episode.api import run_episode
from ..experiments.store import Store, StoreError
from .credit import EpisodeRecord, LearnError, read_episodes, slim_trace

__all__ = ["episodes", "store_rows", "check_source", "episodes_from_store", "open_episodes"]

#: The ``params`` keys of a store row that are keywords of ``run_episode``.
_RUN_KEYS = ("shape", "radius", "axis", "length", "center", "case", "finger", "position",
             "weights", "max_cycles", "allow_other_contacts", "params")


def check_source(path: Path) -> None:
    """Raise :class:`LearnError` if ``path`` is an SQLite file but not a sound store.

    A file of another kind (JSON lines) is left to its reader.
    """
    with open(path, "rb") as head:
        if not head.read(16).startswith(b"SQLite format 3"):
            return
    try:
        Store(path, readonly=True).close()
    except StoreError as error:
        raise LearnError(str(error)) from None


def store_rows(path: Path) -> list:
    """``[(key, params, seed, result, trace_blob_or_None)]`` of the finished episodes.

    Raises
    ------
    LearnError
        If the file is not a results store.
    """
    try:  # read-only, and checked whole: a damaged store is said so here, in one line
        store = Store(path, readonly=True)
    except StoreError as error:
        raise LearnError(str(error)) from None
    db = store.db
    try:
        tables = {name for (name,) in db.execute(
            "SELECT name FROM sqlite_master WHERE type = 'table'")}
        has_traces = "traces" in tables
        query = ("SELECT e.key, e.params, e.seed, e.result, "
                 + ("t.trace" if has_traces else "NULL")
                 + " FROM episodes e "
                 + ("LEFT JOIN traces t ON t.key = e.key " if has_traces else "")
                 + "WHERE e.kind = 'episode' AND e.status = 'done' ORDER BY e.key")
        try:
            return [(key, json.loads(params), int(seed), json.loads(result), blob)
                    for key, params, seed, result, blob in db.execute(query)]
        except (sqlite3.Error, TypeError, ValueError) as error:
            raise LearnError(f"{path}: not a results store of eos sweep ({error})") from None
    finally:
        store.close()


def _trace(blob, key: str, path) -> list:
    try:
        text = zlib.decompress(blob).decode("utf-8")
        return [json.loads(line) for line in text.splitlines() if line]
    except (zlib.error, TypeError, ValueError) as error:
        raise LearnError(f"{path} is damaged: the trace of episode {key} does not read "
                         f"({error})") from None


def _replay(key: str, params: dict, seed: int, result: dict, path: Path) -> list:
    kwargs = {k: params[k] for k in _RUN_KEYS if params.get(k) is not None}
    if "weights" in kwargs:
        kwargs["weights"] = tuple(kwargs["weights"])
    episode = run_episode(seed=seed, context=True, **kwargs)
    if episode.outcome != result.get("outcome") or episode.cycles != result.get("cycles"):
        raise LearnError(f"{path}: episode {key} replays as {episode.outcome} "
                         f"{episode.cycles['total']} cycles, stored as {result.get('outcome')} "
                         f"{(result.get('cycles') or {}).get('total')}: the store is of another "
                         "model; sweep again with trace = true")
    return slim_trace(episode.trace)


def episodes(path: Path, replay: bool = True) -> Iterator[EpisodeRecord]:
    """The store's finished episodes (kind ``episode``, status ``done``) as records.

    Parameters
    ----------
    path : Path
    replay : bool, optional
        Replay an episode whose trace is missing or has no contexts (default);
        with ``False`` such an episode is an error.
    """
    rows = store_rows(Path(path))
    if not rows:
        raise LearnError(f"{path}: the store has no finished episodes")
    for key, params, seed, result, blob in rows:
        params = dict(params)
        params.setdefault("max_cycles", (result.get("config") or {}).get("max_cycles"))
        trace = _trace(blob, key, path) if blob is not None else None
        if trace and all("context" in e for e in trace):
            trace = slim_trace(trace)
        elif replay:
            trace = _replay(key, params, seed, result, Path(path))
        else:
            raise LearnError(f"{path}: episode {key} has no trace with contexts")
        yield EpisodeRecord(params, seed, {"outcome": result.get("outcome"),
                                           "cycles": result.get("cycles"),
                                           "final": result.get("final")}, trace)


def episodes_from_store(path) -> Iterator[EpisodeRecord]:
    """The finished episodes of an ``eos sweep`` results store (SQLite) with traces.

    Reads the episode rows and their traces; an episode without a trace, or whose
    trace has no contexts, is an error that says how to sweep with them.
    """
    return episodes(Path(path))


def open_episodes(path) -> Iterator[EpisodeRecord]:
    """Episodes from ``path``: a results store (SQLite) or a JSON-lines file."""
    path = Path(path)
    if not path.is_file():
        raise LearnError(f"{path}: no such file")
    with path.open("rb") as head:
        magic = head.read(16)
    if magic.startswith(b"SQLite format 3"):
        return episodes_from_store(path)
    return read_episodes(path)
