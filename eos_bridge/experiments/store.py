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
timeout, not an error) and never write a key twice.  Before a sweep runs an episode
it *claims* it (a row of ``claims``: host, pid and the process's start time, removed
with the episode's row): a second sweep skips what a live one has claimed, and a
claim of a process that is gone (a SIGKILL) is taken over.  ``sweeps`` lists every
sweep that asked for a key, so an episode shared by two sweeps is credited to both.

Opening a store checks it: a path that exists and is not a regular file (a device,
a pipe) is refused before SQLite opens it; a database without the store's tables
is refused, naming what is missing, and left as it is; ``PRAGMA quick_check`` and a
scan of the rows (every JSON column parses, every status is known) must pass, or the
store is :class:`StoreDamaged`, with what is still readable.  A reader
(``Store(path, readonly=True)``: ``eos results``, ``eos learn``) opens the file with
SQLite's ``mode=ro``: it writes nothing, works on a read-only file or folder, and
never waits on a writer (WAL readers).  A writer leaves the file in rollback-journal
mode when it is the last to close it, so a store at rest is one file.  A full disk
is :class:`StoreFull`: the transaction is rolled back, the store stays sound.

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
import os
import socket
import sqlite3
import stat
import time
import urllib.parse
import zlib
from pathlib import Path
from typing import Iterable, Iterator, Optional

from .. import __version__
from ..bridge import prolog_dir, pyswip_module
from ..checks.paths import file_kind

__all__ = ["Store", "StoreError", "StoreDamaged", "StoreFull", "episode_key", "model_version",
           "model_digest", "parse_where", "select", "iter_export", "COLUMNS", "STATUSES"]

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

#: Side tables a writer adds to a store of schema 1 (older stores lack them; a reader
#: does without).
_SIDE_SCHEMA = """
CREATE TABLE IF NOT EXISTS claims (
    key   TEXT PRIMARY KEY,
    host  TEXT NOT NULL,
    pid   INTEGER NOT NULL,
    token TEXT NOT NULL,
    at    REAL NOT NULL
);
CREATE TABLE IF NOT EXISTS sweeps (
    key   TEXT NOT NULL,
    sweep TEXT NOT NULL,
    PRIMARY KEY (key, sweep)
) WITHOUT ROWID;
"""

#: The tables a store has.
_TABLES = ("episodes", "traces", "meta")

#: Tables that eos adds to a store besides them (the reproduction's physics verdicts,
#: :mod:`eos_bridge.experiments.quality_report`): a file with only these is a store to create.
_OWN = {"claims", "sweeps", "physics"}

#: A row that reads whole: what every row written by :meth:`Store.put` satisfies.
_ROW_OK = """coalesce(typeof(key) = 'text' AND typeof(sweep) = 'text' AND typeof(kind) = 'text'
    AND typeof(seed) = 'integer' AND typeof(model) = 'text' AND status IN ('done', 'error')
    AND (CASE WHEN json_valid(params) THEN json_type(params) END) = 'object'
    AND (result IS NULL OR json_valid(result)) AND (quality IS NULL OR json_valid(quality))
    AND typeof(finished) IN ('real', 'integer'), 0)"""

_SCHEMA_VERSION = "1"

#: The files of the package that can decide a result, by how their names end: the
#: Python (the numeric core, the bridge and what an episode or its extras import),
#: the Prolog rules, the shipped specs and the bridge's C source.  Left out: the
#: plunit files (``.plt``, loaded by the tests alone), the built extension (``.so``,
#: made from ``bridge/_native.c``, which is covered) and the byte code.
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
        roots = [("eos_bridge", Path(__file__).resolve().parents[1]), ("prolog", prolog_dir())]
        _MODEL.append(f"{__version__}+{model_digest(roots, _library_versions())}")
    return _MODEL[0]


def _canonical(value) -> str:
    return json.dumps(value, sort_keys=True, separators=(",", ":"))


def episode_key(kind: str, params: dict, seed: int, model: Optional[str] = None) -> str:
    """The key of one episode: a digest of kind, parameters, seed and model version."""
    text = _canonical({"kind": kind, "params": params, "seed": int(seed),
                       "model": model or model_version()})
    return hashlib.sha256(text.encode()).hexdigest()[:32]


class StoreDamaged(StoreError):
    """The store's file is damaged: the message says how, and what is still readable."""


class StoreFull(StoreError):
    """The disk is full: the transaction was rolled back and the store is sound.

    :func:`eos_bridge.experiments.sweep.run_tasks` sets :attr:`stored` and :attr:`total` (the
    sweep's episodes in the store, of how many) before passing it on.
    """

    def __init__(self, path, stored: Optional[int] = None, total: Optional[int] = None):
        self.path, self.stored, self.total = Path(path), stored, total
        super().__init__(str(self))

    def __str__(self) -> str:
        if self.stored is None:
            return f"the disk is full (store {self.path})"
        return f"{self.stored} of {self.total} stored; the disk is full (store {self.path})"


def _code(error: sqlite3.Error) -> Optional[int]:
    code = getattr(error, "sqlite_errorcode", None)
    return None if code is None else code & 0xFF


def _full(error: BaseException) -> bool:
    return isinstance(error, sqlite3.Error) and (
        _code(error) == sqlite3.SQLITE_FULL or "disk is full" in str(error))


def _opening_error(path: Path, error: sqlite3.Error) -> StoreError:
    """The :class:`StoreError` for an error SQLite raised while a store was opened."""
    code = _code(error)
    if _full(error):
        return StoreFull(path)
    if code == sqlite3.SQLITE_CORRUPT or "malformed" in str(error):
        return StoreDamaged(f"{path} is damaged ({error}); nothing of it could be read")
    if code == sqlite3.SQLITE_NOTADB:
        return StoreError(f"{path} is not an eos results store ({error})")
    if code in (sqlite3.SQLITE_READONLY, sqlite3.SQLITE_CANTOPEN, sqlite3.SQLITE_PERM,
                sqlite3.SQLITE_IOERR, sqlite3.SQLITE_BUSY, sqlite3.SQLITE_LOCKED):
        return StoreError(f"{path} cannot be opened ({error})")
    return StoreError(f"{path} is not an eos results store ({error})")


def _check_file(path: Path, readonly: bool) -> None:
    """Refuse, before SQLite opens it, a path that is not (or cannot become) a store file.

    SQLite given ``/dev/null`` or a FIFO would open it and leave ``-journal`` files
    beside it (in ``/dev``); nothing reaches SQLite here but a regular file, or a
    missing one in an existing folder for a writer.
    """
    try:
        info = os.stat(path)
    except FileNotFoundError:
        if readonly:
            raise StoreError(f"{path}: no such store file") from None
        if not path.parent.is_dir():
            raise StoreError(f"the folder of {path} does not exist") from None
        return
    except OSError as error:
        raise StoreError(f"{path} cannot be examined ({error.strerror or error})") from None
    if stat.S_ISDIR(info.st_mode):
        raise StoreError(f"{path} is a directory, not a store")
    if not stat.S_ISREG(info.st_mode):
        raise StoreError(f"{path} is {file_kind(info.st_mode)}, not a store file; it is "
                         "left as it is")
    if info.st_size:
        try:
            with open(path, "rb") as head:
                magic = head.read(16)
        except OSError as error:
            raise StoreError(f"{path} cannot be read ({error.strerror or error})") from None
        if magic != b"SQLite format 3\0":
            raise StoreError(f"{path} is not an eos results store (not an SQLite file); it is "
                             "left as it is")


def _start_token(pid: int) -> Optional[str]:
    """A token of the live process ``pid`` that changes if the pid is reused, or None."""
    try:
        text = Path(f"/proc/{pid}/stat").read_text()
    except FileNotFoundError:
        return None
    except OSError:  # no /proc: whether it exists at all
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return None
        except PermissionError:
            pass
        return "?"
    fields = text.rsplit(")", 1)[1].split()
    if fields[0] in ("Z", "X"):  # a zombie has ended
        return None
    return fields[19]  # starttime, field 22 of proc(5)


class Store:
    """One SQLite results store (created if missing, unless ``readonly``).

    Parameters
    ----------
    path : str or Path
        The file.  Its folder must exist.
    timeout : float, optional
        Seconds to wait for another writer's lock before failing (default 60).
    readonly : bool, optional
        Open to read only (SQLite's ``mode=ro``): the file must be a store; nothing
        is written, not even SQLite's side files where the folder is read-only.

    Raises
    ------
    StoreError
        The path is not a store file (the message names it and what is missing);
        :class:`StoreDamaged` if it is damaged, :class:`StoreFull` if the disk is.
    """

    def __init__(self, path, timeout: float = 60.0, readonly: bool = False):
        self.path = Path(path)
        self.readonly = readonly
        self._me = (socket.gethostname(), os.getpid(), _start_token(os.getpid()) or "?")
        _check_file(self.path, readonly)
        try:
            self.db = (self._reader(timeout) if readonly else
                       sqlite3.connect(str(self.path), timeout=timeout, isolation_level=None))
        except sqlite3.Error as error:
            raise _opening_error(self.path, error) from None
        try:
            self._open()
        except BaseException:
            self.db.close()
            raise

    def _reader(self, timeout: float) -> sqlite3.Connection:
        uri = "file:" + urllib.parse.quote(str(self.path.resolve())) + "?mode=ro"
        db = sqlite3.connect(uri, uri=True, timeout=timeout, isolation_level=None)
        try:
            db.execute("SELECT COUNT(*) FROM sqlite_master").fetchone()
            return db
        except sqlite3.OperationalError as error:
            db.close()
            wal = self.path.with_name(self.path.name + "-wal")
            if _code(error) != sqlite3.SQLITE_CANTOPEN or wal.exists():
                raise
        # a WAL store in a read-only folder, with no -wal file (so no writer at work and
        # nothing outside the main file): SQLite cannot make its -shm; read it as is
        return sqlite3.connect(uri + "&immutable=1", uri=True, isolation_level=None)

    def _open(self) -> None:
        """Check the tables and the rows, then (a writer) set WAL and add what is missing.

        A file with tables but not the store's is refused, a damaged store too,
        before anything is written into it; a new (empty) file gets the schema.
        """
        try:
            tables = {name for (name,) in self.db.execute(
                "SELECT name FROM sqlite_master WHERE type = 'table'")}
            missing = [t for t in _TABLES if t not in tables]
            if missing and (tables - _OWN or self.readonly):
                raise StoreError(
                    f"{self.path} is not an eos results store: it has no "
                    f"{', '.join(missing)} table{'s' if len(missing) > 1 else ''}"
                    + (f" (its tables: {', '.join(sorted(tables))})" if tables else "")
                    + "; it is left as it is")
            if not missing:
                self._check_layout()
                self._check_sound()
            if not self.readonly:
                self.db.execute("PRAGMA journal_mode=WAL")
                self.db.execute("PRAGMA synchronous=NORMAL")
                self.db.execute("PRAGMA foreign_keys=ON")
                self.db.execute("BEGIN IMMEDIATE")
                try:
                    for statement in (_SCHEMA + _SIDE_SCHEMA).split(";"):
                        if statement.strip():
                            self.db.execute(statement)
                    self.db.execute("INSERT OR IGNORE INTO meta VALUES ('schema', ?)",
                                    (_SCHEMA_VERSION,))
                    self.db.execute("COMMIT")
                except BaseException:
                    if self.db.in_transaction:
                        self.db.execute("ROLLBACK")
                    raise
                if missing:
                    self._check_layout()
        except sqlite3.Error as error:
            raise _opening_error(self.path, error) from None
        self._tables = tables if self.readonly else tables | {*_TABLES, "claims", "sweeps"}

    def _check_layout(self) -> None:
        columns = {row[1] for row in self.db.execute("PRAGMA table_info(episodes)")}
        lacking = [c for c in COLUMNS if c not in columns]
        if lacking:
            raise StoreError(f"{self.path} is not an eos results store: its episodes table "
                             f"has no column {', '.join(lacking)}")
        got = self.db.execute("SELECT value FROM meta WHERE name = 'schema'").fetchone()
        if got is None:
            raise StoreError(f"{self.path} is not an eos results store: its meta table has no "
                             "schema version")
        if got[0] != _SCHEMA_VERSION:
            raise StoreError(f"{self.path} has store schema {got[0]}, this eos reads "
                             f"{_SCHEMA_VERSION}")

    def _check_sound(self) -> None:
        """``PRAGMA quick_check`` and a scan of the rows; :class:`StoreDamaged` if either fails."""
        try:
            problems = [line for (line,) in self.db.execute("PRAGMA quick_check(3)")]
        except sqlite3.DatabaseError as error:
            problems = [str(error)]
        if problems == ["ok"]:
            try:
                total, bad, first = self.db.execute(
                    f"SELECT COUNT(*), COALESCE(SUM(NOT {_ROW_OK}), 0), "
                    f"MIN(CASE WHEN NOT {_ROW_OK} THEN rowid END) FROM episodes").fetchone()
            except sqlite3.DatabaseError as error:
                problems = [str(error)]
            else:
                if not bad:
                    return
                raise StoreDamaged(
                    f"{self.path} is damaged: {bad} of its {total} episode rows do not read "
                    f"whole (the first is row {first}); the other {total - bad} are still "
                    "readable")
        readable, total, whole = self._readable()
        lines = [line.strip() for p in problems for line in p.splitlines()
                 if line.strip() and "*** in database" not in line]
        problem = (lines or ["quick_check failed"])[0]
        if len(problem) > 120:
            problem = problem[:117] + "..."
        raise StoreDamaged(
            f"{self.path} is damaged (SQLite: {problem}); {readable} of its {total} episode rows "
            "are still readable" + ("" if whole else " (as its key index lists them)"))

    def _readable(self) -> tuple:
        """``(rows that read whole, rows, whether the whole table could be scanned)``.

        If the table's scan stops at a damaged page, each row the key's index still
        lists is read by its rowid, so the count is of every row that can be reached.
        """
        readable = total = 0
        try:
            for (ok,) in self.db.execute(f"SELECT {_ROW_OK} FROM episodes"):
                readable += bool(ok)
                total += 1
            return readable, total, True
        except sqlite3.DatabaseError:
            pass
        try:
            rowids = [r for (r,) in self.db.execute(
                "SELECT rowid FROM episodes INDEXED BY sqlite_autoindex_episodes_1")]
        except sqlite3.DatabaseError:
            return 0, "unknown number of", False
        readable = 0
        for rowid in rowids:
            try:
                got = self.db.execute(f"SELECT {_ROW_OK} FROM episodes WHERE rowid = ?",
                                      (rowid,)).fetchone()
            except sqlite3.DatabaseError:
                continue
            readable += bool(got and got[0])
        return readable, len(rowids), False

    def close(self) -> None:
        """Close; the last writer to close leaves the file in rollback-journal mode.

        A store at rest is then one file, which a reader opens read-only without
        making SQLite's ``-wal`` and ``-shm`` files beside it.  While another
        connection is open the switch fails at once and the file stays in WAL mode.
        """
        if not self.readonly:
            try:
                self.db.execute("PRAGMA busy_timeout = 0")
                self.db.execute("PRAGMA journal_mode=DELETE").fetchall()
            except sqlite3.Error:
                pass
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
            self.db.execute("DELETE FROM claims WHERE key = ?", (key,))
            self.db.execute("COMMIT")
        except BaseException as error:
            self._rollback(error)
            raise

    def _rollback(self, error: BaseException) -> None:
        """Roll back what is open (SQLite has rolled back itself on a full disk) and raise
        :class:`StoreFull` for a full disk; the caller re-raises anything else."""
        if self.db.in_transaction:
            try:
                self.db.execute("ROLLBACK")
            except sqlite3.Error:
                pass
        if _full(error):
            raise StoreFull(self.path) from None

    def _write(self, statements: list) -> None:
        """Run ``[(sql, args)]`` in one write transaction."""
        try:
            self.db.execute("BEGIN IMMEDIATE")
            for sql, args in statements:
                if isinstance(args, list):
                    self.db.executemany(sql, args)
                else:
                    self.db.execute(sql, args)
            self.db.execute("COMMIT")
        except BaseException as error:
            self._rollback(error)
            raise

    def join(self, pairs: Iterable[tuple]) -> None:
        """Record that each ``(key, sweep)`` asked for that episode (``sweeps``)."""
        self._write([("INSERT OR IGNORE INTO sweeps VALUES (?, ?)", list(pairs))])

    def claim(self, key: str) -> Optional[str]:
        """Claim ``key`` for this process before running it.

        Returns
        -------
        None if the claim is this process's now; else who holds it (``"pid P on
        HOST"``): a live process of this host, or any process of another.  The claim
        of a process that has ended is taken over.
        """
        try:
            self.db.execute("BEGIN IMMEDIATE")
            got = self.db.execute("SELECT host, pid, token FROM claims WHERE key = ?",
                                  (key,)).fetchone()
            if got is not None and tuple(got) != self._me and _live(*got):
                self.db.execute("COMMIT")
                return f"pid {got[1]} on {got[0]}"
            self.db.execute("INSERT OR REPLACE INTO claims VALUES (?, ?, ?, ?, ?)",
                            (key, *self._me, time.time()))
            self.db.execute("COMMIT")
        except BaseException as error:
            self._rollback(error)
            raise
        return None

    def release(self) -> None:
        """Drop this process's claims (of episodes it did not finish)."""
        self._write([("DELETE FROM claims WHERE host = ? AND pid = ? AND token = ?", self._me)])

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
            ``seed``, ``kind``, ``model``, ``host``), a parameter (``radius``) or a
            constant (``params.NAME``), all of which must equal.  Numbers compare
            as numbers, ``True`` only with ``True``; ``sweep`` matches every sweep
            that asked for the episode (``sweeps``).  A name that no row has is a
            ``ValueError``.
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
            try:
                cursor = self.db.execute(q + " ORDER BY key", a)
                names = [d[0] for d in cursor.description]
                rows.extend(_parse(dict(zip(names, values))) for values in cursor)
            except (sqlite3.DatabaseError, ValueError) as error:  # damaged since it was opened
                raise StoreDamaged(f"{self.path} is damaged ({error})") from None
        members = self._members()
        for r in rows:
            r["sweeps"] = sorted({r["sweep"], *members.get(r["key"], ())})
        return select(rows, where) if where else rows

    def _members(self) -> dict:
        """``{key: {sweep, ...}}`` from ``sweeps`` (empty in a store made before it)."""
        if "sweeps" not in self._tables:
            return {}
        members: dict = {}
        for key, sweep in self.db.execute("SELECT key, sweep FROM sweeps"):
            members.setdefault(key, set()).add(sweep)
        return members

    def trace(self, key: str) -> Optional[list]:
        """The stored trace of one episode, or None."""
        try:
            got = self.db.execute("SELECT trace FROM traces WHERE key = ?", (key,)).fetchone()
            if got is None:
                return None
            text = zlib.decompress(got[0]).decode()
            return [json.loads(line) for line in text.splitlines() if line]
        except (sqlite3.DatabaseError, zlib.error, ValueError, TypeError) as error:
            raise StoreDamaged(f"{self.path} is damaged: the trace of {key} does not read "
                               f"({error})") from None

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


def _live(host: str, pid: int, token: str) -> bool:
    """Whether a claim's process may still be running (one of another host is assumed to)."""
    if host != socket.gethostname():
        return True
    return _start_token(int(pid)) == token


_MISSING = object()


def _value(row: dict, name: str):
    if name in _COLUMN_FILTERS:
        return row.get(name)
    if name.startswith("params."):
        return (row["params"].get("params") or {}).get(name[len("params."):], _MISSING)
    return row["params"].get(name, _MISSING)


def _kind(value) -> str:
    if isinstance(value, bool):
        return "true or false"
    if isinstance(value, (int, float)):
        return "a number"
    if isinstance(value, str):
        return "a string"
    if isinstance(value, (list, tuple)):
        return "a list"
    if value is None:
        return "null"
    return "a table"


def _names(rows: list) -> dict:
    """``{name: {kind, ...}}`` of what ``where`` may name in ``rows``."""
    names = {name: {"a number"} if name == "seed" else {"a string"} for name in _COLUMN_FILTERS}
    for r in rows:
        for name, value in r["params"].items():
            if name == "params" and isinstance(value, dict):
                for constant, v in value.items():
                    names.setdefault(f"params.{constant}", set()).add(_kind(v))
            else:
                names.setdefault(name, set()).add(_kind(value))
    return names


def _check_names(rows: list, where: dict) -> None:
    known = _names(rows)
    for name, value in where.items():
        if name not in known:
            others = sorted(n for n in known if n not in _COLUMN_FILTERS)
            raise ValueError(f"{name!r} is neither a column ({', '.join(_COLUMN_FILTERS)}) nor "
                             "a parameter of the store's episodes"
                             + (f" ({', '.join(others)})" if others else " (it has none)"))
        if _kind(value) not in known[name]:
            raise ValueError(f"{name} is {' or '.join(sorted(known[name]))} in the store, "
                             f"got {_kind(value)} ({json.dumps(value)[:40]})")


def parse_where(rows: list, items: dict) -> dict:
    """``{name: text}`` of ``--where NAME=TEXT`` as values of the kinds the store has.

    A name must be a column or a parameter of ``rows`` (``params.NAME`` for a
    constant); ``TEXT`` is read as JSON where that gives the stored kind, and stays
    text where the stored value is text (``position=1`` is ``"1"``).  ``seed=true``
    is refused: a seed is a number.

    Raises
    ------
    ValueError
        Naming the name and what it takes.
    """
    known = _names(rows)
    where = {}
    for name, text in items.items():
        if name not in known:
            _check_names(rows, {name: text})
        try:
            value = json.loads(text)
        except json.JSONDecodeError:
            value = text.strip()
        if _kind(value) not in known[name] and "a string" in known[name]:
            value = text.strip()
        _check_names(rows, {name: value})
        where[name] = value
    return where


def select(rows: list, where: Optional[dict]) -> list:
    """The rows (of :meth:`Store.rows`) that match ``where`` (as :meth:`Store.rows` has it).

    Raises
    ------
    ValueError
        If ``where`` names what no row has, or a value of another kind.
    """
    if not where:
        return rows
    _check_names(rows, where)
    return [r for r in rows if _matches(r, where)]


def _matches(row: dict, where: dict) -> bool:
    for name, value in where.items():
        if name == "sweep":
            if value not in row.get("sweeps", [row["sweep"]]):
                return False
            continue
        got = _value(row, name)
        if got is _MISSING or _kind(got) != _kind(value):
            return False
        if isinstance(got, list):
            got, value = _numbers(got), _numbers(value)
        elif isinstance(got, (int, float)) and not isinstance(got, bool):
            got, value = float(got), float(value)
        if got != value:
            return False
    return True


def _numbers(values) -> list:
    return [float(v) if isinstance(v, (int, float)) and not isinstance(v, bool) else v
            for v in values]


def iter_export(rows: list) -> Iterator[dict]:
    """Flat records for CSV/Parquet: the scalar columns and one ``p_NAME`` per parameter."""
    names = sorted({k for r in rows for k in r["params"]})
    for r in rows:
        flat = {k: r[k] for k in COLUMNS if k not in ("params", "result", "quality")}
        flat["sweeps"] = _canonical(r.get("sweeps", [r["sweep"]]))
        for name in names:
            value = r["params"].get(name)
            flat[f"p_{name}"] = _canonical(value) if isinstance(value, (list, dict)) else value
        flat["params"] = _canonical(r["params"])
        flat["quality"] = None if r.get("quality") is None else _canonical(r["quality"])
        yield flat
