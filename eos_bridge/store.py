"""The results store of ``eos sweep`` (design.md §10): one SQLite file, one row per episode.

A row is keyed by :func:`episode_key`, a digest of what decides the episode (its
kind, its parameters with ``eos run``'s option names, its seed) and of the model
version (:func:`model_version`, a digest of every source file of the package and of
the versions of the libraries under it),
so a rerun of the same sweep finds what is done and a changed model starts afresh.
The same episode in two sweeps (the baseline is in several of the reproduction's
experiments) is one row, written once.

The store is written by one writer per sweep, the sweep's parent process, one
short transaction per finished episode (``INSERT OR REPLACE`` on the key), in WAL
mode.  A SIGKILL at any moment therefore leaves every finished episode and no half
row; two sweeps writing into one store at once serialise on SQLite's lock (a busy
timeout, not an error) and never write a key twice.

Columns: ``key``, ``sweep`` (the spec's name, of the sweep that wrote the row),
``kind`` (``episode`` or ``jaw``), ``params`` (JSON, without the seed), ``seed``,
``model``, ``status`` (``done`` or ``error``), ``outcome``, ``info``, ``grasp``,
``total`` (cycles), ``quality`` (JSON, the result's ``final.quality`` where it is
computed), ``wall_s``, ``host``, ``pid``, ``error`` (the message of an error row),
``result`` (the ``eos run --json`` object), ``finished`` (Unix time).  Traces, when a
sweep asks for them, are in the side table ``traces`` (zlib-compressed JSON lines).
"""

from __future__ import annotations

import hashlib
import json
import sqlite3
import time
import zlib
from pathlib import Path
from typing import Iterable, Iterator, Optional

__all__ = ["Store", "StoreError", "episode_key", "model_version", "model_digest", "COLUMNS",
           "STATUSES"]

#: The statuses of a row.
STATUSES = ("done", "error")

#: The columns of ``episodes``, in order.
COLUMNS = ("key", "sweep", "kind", "params", "seed", "model", "status", "outcome", "info",
           "grasp", "total", "quality", "wall_s", "host", "pid", "error", "result", "finished")

_SCHEMA = """
CREATE TABLE IF NOT EXISTS episodes (
    key      TEXT PRIMARY KEY,
    sweep    TEXT NOT NULL,
    kind     TEXT NOT NULL,
    params   TEXT NOT NULL,
    seed     INTEGER NOT NULL,
    model    TEXT NOT NULL,
    status   TEXT NOT NULL CHECK (status IN ('done', 'error')),
    outcome  TEXT,
    info     INTEGER,
    grasp    INTEGER,
    total    INTEGER,
    quality  TEXT,
    wall_s   REAL,
    host     TEXT,
    pid      INTEGER,
    error    TEXT,
    result   TEXT,
    finished REAL NOT NULL
);
CREATE TABLE IF NOT EXISTS traces (
    key   TEXT PRIMARY KEY REFERENCES episodes(key) ON DELETE CASCADE,
    trace BLOB NOT NULL
);
CREATE TABLE IF NOT EXISTS meta (name TEXT PRIMARY KEY, value TEXT NOT NULL);
"""

_SCHEMA_VERSION = "1"

#: The files of the package that can decide a result, by how their names end: the
#: Python (the numeric core, the bridge and what an episode or its extras import),
#: the Prolog rules, the shipped specs and the C helper's source.  Left out: the
#: plunit files (``.plt``, loaded by the tests alone), the built helper (``.so``,
#: made from ``csrc/*.c``, which is covered) and the byte code.
_MODEL_SUFFIXES = (".py", ".pl", ".toml", ".c", ".h")

_MODEL: list = []


class StoreError(Exception):
    """The store cannot be opened or is not a store (the message names the file)."""


def _library_versions() -> dict:
    """The versions of the libraries that compute a result: numpy, scipy, pyswip and the
    SWI-Prolog that pyswip loads (asked of the library itself, without starting it)."""
    import ctypes
    from importlib import metadata

    import numpy
    import scipy

    versions = {"numpy": numpy.__version__, "scipy": scipy.__version__}
    try:
        versions["pyswip"] = metadata.version("pyswip")
    except metadata.PackageNotFoundError:
        versions["pyswip"] = "?"
    from ._swipl import pyswip_module

    core = pyswip_module().core

    query = core._lib.PL_query  # PL_QUERY_VERSION (10) needs no initialised engine
    query.restype, query.argtypes = ctypes.c_int64, [ctypes.c_int]
    versions["swipl"] = str(query(10))
    return versions


def model_digest(roots, versions: dict) -> str:
    """A digest of every model file under ``roots`` and of ``versions``.

    Parameters
    ----------
    roots : sequence of (str, Path)
        ``(label, folder)``: every file below ``folder`` whose name ends in one of
        :data:`_MODEL_SUFFIXES` (outside ``__pycache__``) is read, named by the
        label and its path below the folder, so that a file added, removed,
        renamed or edited gives another digest, whatever the package's layout.
        A folder inside another root is walked under its own label only (the
        Prolog folder is ``prolog`` whether installed inside the package or
        beside it, as an editable install has it).
    versions : dict
        ``{library: version}``.
    """
    digest = hashlib.sha256()
    roots = [(label, Path(root).resolve()) for label, root in roots]
    for label, root in roots:
        inner = [r for _, r in roots if root in r.parents]  # walked under their own label
        files = sorted(p for p in root.rglob("*") if p.is_file()
                       and p.name.endswith(_MODEL_SUFFIXES)
                       and "__pycache__" not in p.relative_to(root).parts
                       and not any(r in p.parents for r in inner))
        for path in files:
            name = f"{label}/{path.relative_to(root).as_posix()}"
            data = path.read_bytes()
            digest.update(f"{name}\0{len(data)}\0".encode() + data)
    digest.update(_canonical(versions).encode())
    return digest.hexdigest()[:12]


def model_version() -> str:
    """``VERSION+DIGEST``: the package version and :func:`model_digest` of its files.

    The digest covers every Python, Prolog, spec and C source file of the package
    (``eos_bridge`` and its Prolog folder, found by walking them, not from a list
    of names) and the versions of numpy, scipy, pyswip and SWI-Prolog, so any
    change of the rules, of the numeric core or of the libraries under them gives
    new keys.
    """
    if not _MODEL:
        from . import __version__
        from .engine import prolog_dir

        roots = [("eos_bridge", Path(__file__).resolve().parent), ("prolog", prolog_dir())]
        _MODEL.append(f"{__version__}+{model_digest(roots, _library_versions())}")
    return _MODEL[0]


def _canonical(value) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"))


def episode_key(kind: str, params: dict, seed: int, model: Optional[str] = None) -> str:
    """The key of one episode: a digest of kind, parameters, seed and model version."""
    text = _canonical({"kind": kind, "params": params, "seed": int(seed),
                       "model": model or model_version()})
    return hashlib.sha256(text.encode()).hexdigest()[:32]


class Store:
    """One SQLite results store (created if missing).

    Parameters
    ----------
    path : str or Path
        The file.  Its folder must exist.
    timeout : float, optional
        Seconds to wait for another writer's lock before failing (default 60).
    """

    def __init__(self, path, timeout: float = 60.0):
        self.path = Path(path)
        if self.path.is_dir():
            raise StoreError(f"{self.path} is a directory, not a store")
        if not self.path.parent.is_dir():
            raise StoreError(f"the folder of {self.path} does not exist")
        try:
            self.db = sqlite3.connect(str(self.path), timeout=timeout, isolation_level=None)
            self.db.execute("PRAGMA journal_mode=WAL")
            self.db.execute("PRAGMA synchronous=NORMAL")
            self.db.execute("PRAGMA foreign_keys=ON")
            self.db.execute("BEGIN IMMEDIATE")
            try:
                for statement in _SCHEMA.split(";"):
                    if statement.strip():
                        self.db.execute(statement)
                self.db.execute("INSERT OR IGNORE INTO meta VALUES ('schema', ?)",
                                (_SCHEMA_VERSION,))
                self.db.execute("COMMIT")
            except BaseException:
                self.db.execute("ROLLBACK")
                raise
            (version,) = self.db.execute("SELECT value FROM meta WHERE name = 'schema'").fetchone()
        except sqlite3.DatabaseError as error:
            raise StoreError(f"{self.path} is not an eos results store ({error})") from None
        if version != _SCHEMA_VERSION:
            raise StoreError(f"{self.path} has store schema {version}, this eos reads "
                             f"{_SCHEMA_VERSION}")

    def close(self) -> None:
        self.db.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    # -- writing ----------------------------------------------------------------

    def put(self, key: str, *, sweep: str, kind: str, params: dict, seed: int, model: str,
            status: str, result: Optional[dict] = None, error: Optional[str] = None,
            wall_s: Optional[float] = None, host: Optional[str] = None,
            pid: Optional[int] = None, trace: Optional[list] = None) -> None:
        """Write one finished episode (and its trace) in one transaction."""
        if status not in STATUSES:
            raise ValueError(f"status must be one of {STATUSES}, got {status!r}")
        result = result if isinstance(result, dict) else None
        cycles = (result or {}).get("cycles")
        if isinstance(cycles, dict):
            info, grasp, total = cycles.get("info"), cycles.get("grasp"), cycles.get("total")
        else:
            info, grasp, total = None, None, cycles
        quality = ((result or {}).get("final") or {}).get("quality") \
            if isinstance((result or {}).get("final"), dict) else None
        row = (key, sweep, kind, _canonical(params), int(seed), model, status,
               (result or {}).get("outcome"), info, grasp, total,
               None if quality is None else _canonical(quality), wall_s, host, pid, error,
               None if result is None else json.dumps(result), time.time())
        self.db.execute("BEGIN IMMEDIATE")
        try:
            self.db.execute(f"INSERT OR REPLACE INTO episodes VALUES "
                            f"({', '.join('?' for _ in COLUMNS)})", row)
            if trace is not None:
                blob = zlib.compress("\n".join(json.dumps(e, separators=(",", ":"))
                                               for e in trace).encode(), 6)
                self.db.execute("INSERT OR REPLACE INTO traces VALUES (?, ?)", (key, blob))
            self.db.execute("COMMIT")
        except BaseException:
            self.db.execute("ROLLBACK")
            raise

    # -- reading ----------------------------------------------------------------

    def statuses(self, keys: Iterable[str]) -> dict:
        """``{key: (status, outcome)}`` of the keys that have a row."""
        keys = list(keys)
        out = {}
        for start in range(0, len(keys), 500):
            chunk = keys[start:start + 500]
            query = (f"SELECT key, status, outcome FROM episodes WHERE key IN "
                     f"({', '.join('?' for _ in chunk)})")
            for key, status, outcome in self.db.execute(query, chunk):
                out[key] = (status, outcome)
        return out

    def traced(self, keys: Iterable[str]) -> set:
        """The keys among ``keys`` that have a stored trace."""
        keys, out = list(keys), set()
        for start in range(0, len(keys), 500):
            chunk = keys[start:start + 500]
            query = f"SELECT key FROM traces WHERE key IN ({', '.join('?' for _ in chunk)})"
            out.update(k for (k,) in self.db.execute(query, chunk))
        return out

    def rows(self, where: Optional[dict] = None, keys: Optional[Iterable[str]] = None) -> list:
        """The rows as dicts (``params``, ``quality`` and ``result`` parsed), by key.

        Parameters
        ----------
        where : dict, optional
            ``{name: value}``: a column (``sweep``, ``status``, ``outcome``,
            ``seed``, ``kind``, ``model``, ``host``) or else a parameter, all of
            which must equal.  Values are compared as given (numbers as numbers).
        keys : iterable of str, optional
            Only these keys.
        """
        query, args = "SELECT * FROM episodes", []
        if keys is not None:
            keys = list(keys)
            if not keys:
                return []
        rows = []
        chunks = [None] if keys is None else [keys[i:i + 500] for i in range(0, len(keys), 500)]
        for chunk in chunks:
            q, a = query, list(args)
            if chunk is not None:
                q += f" WHERE key IN ({', '.join('?' for _ in chunk)})"
                a += chunk
            cursor = self.db.execute(q + " ORDER BY key", a)
            names = [d[0] for d in cursor.description]
            rows.extend(_parse(dict(zip(names, values))) for values in cursor)
        if where:
            rows = [r for r in rows if _matches(r, where)]
        return rows

    def trace(self, key: str) -> Optional[list]:
        """The stored trace of one episode, or None."""
        got = self.db.execute("SELECT trace FROM traces WHERE key = ?", (key,)).fetchone()
        if got is None:
            return None
        text = zlib.decompress(got[0]).decode()
        return [json.loads(line) for line in text.splitlines() if line]

    def count(self) -> int:
        return self.db.execute("SELECT COUNT(*) FROM episodes").fetchone()[0]

    def check(self) -> str:
        """SQLite's ``integrity_check`` (``"ok"`` for a sound file)."""
        return self.db.execute("PRAGMA integrity_check").fetchone()[0]


_COLUMN_FILTERS = ("key", "sweep", "status", "outcome", "seed", "kind", "model", "host")


def _parse(row: dict) -> dict:
    for name in ("params", "quality", "result"):
        if row.get(name) is not None:
            row[name] = json.loads(row[name])
    return row


def _matches(row: dict, where: dict) -> bool:
    for name, value in where.items():
        got = row.get(name) if name in _COLUMN_FILTERS else row["params"].get(name)
        if isinstance(got, list) and isinstance(value, (list, tuple)):
            got, value = [float(v) for v in got], [float(v) for v in value]
        elif isinstance(got, (int, float)) and isinstance(value, (int, float)) \
                and not isinstance(got, bool):
            got, value = float(got), float(value)
        elif got is not None and not isinstance(value, type(got)):
            value = str(value) if isinstance(got, str) else value
        if got != value:
            return False
    return True


def iter_export(rows: list) -> Iterator[dict]:
    """Flat records for CSV/Parquet: the scalar columns and one ``p_NAME`` per parameter."""
    names = sorted({k for r in rows for k in r["params"]})
    for r in rows:
        flat = {k: r[k] for k in COLUMNS if k not in ("params", "result", "quality")}
        for name in names:
            value = r["params"].get(name)
            flat[f"p_{name}"] = _canonical(value) if isinstance(value, (list, dict)) else value
        flat["params"] = _canonical(r["params"])
        flat["quality"] = None if r.get("quality") is None else _canonical(r["quality"])
        yield flat
