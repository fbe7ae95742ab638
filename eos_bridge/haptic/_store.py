"""The haptic trials' store: a table of its own (``haptic_trials``) in an SQLite file
of the results store's kind (``eos_bridge/experiments/store.py``: WAL mode, one short
transaction per finished trial, keyed by a digest of what decides the trial and of
the control basis's source), so it may share a file with ``eos sweep`` 's episodes.

Columns: ``key``, ``object``, ``contacts``, ``seed``, ``noise`` (0/1), ``model`` (the
version digest), ``outcome``, ``probes``, ``mu0`` (NULL when infinite), ``final_eps``,
``record`` (the trial's JSON: states, interpolated states, events), ``finished``.
"""

from __future__ import annotations

import hashlib
import json
import math
import sqlite3
import time
from pathlib import Path
from typing import Optional

from ..bridge import prolog_dir

__all__ = ["HapticStore", "trial_key", "haptic_version"]

_SCHEMA = """
CREATE TABLE IF NOT EXISTS haptic_trials (
    key       TEXT PRIMARY KEY,
    object    TEXT NOT NULL,
    contacts  INTEGER NOT NULL,
    seed      INTEGER NOT NULL,
    noise     INTEGER NOT NULL,
    model     TEXT NOT NULL,
    outcome   TEXT NOT NULL,
    probes    INTEGER NOT NULL,
    mu0       REAL,
    final_eps REAL NOT NULL,
    record    TEXT NOT NULL,
    finished  REAL NOT NULL
);
CREATE INDEX IF NOT EXISTS haptic_trials_object ON haptic_trials (object, contacts);
"""

_VERSION: list = []


def haptic_version() -> str:
    """A digest of the control basis's source (``eos_bridge/haptic/*.py`` and
    ``prolog/haptic/*.pl``): a change gives new keys."""
    if not _VERSION:
        digest = hashlib.sha256()
        here = Path(__file__).resolve().parent
        files = sorted(here.glob("*.py")) + sorted((prolog_dir() / "haptic").glob("*.pl"))
        for path in files:
            digest.update(path.name.encode() + b"\0" + path.read_bytes() + b"\0")
        _VERSION.append(digest.hexdigest()[:12])
    return _VERSION[0]


def trial_key(shape, contacts: int, seed: int, noise: bool) -> str:
    """The key of one trial: a digest of the object (its name and its geometry), the
    contacts, the seed, the noise and :func:`haptic_version`."""
    text = json.dumps({"object": shape.name, "geometry": repr(shape.pieces),
                       "contacts": contacts, "seed": seed, "noise": bool(noise),
                       "model": haptic_version()}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:32]


class HapticStore:
    """One SQLite file holding haptic trials (created if missing; its folder must
    exist)."""

    def __init__(self, path, timeout: float = 60.0):
        self.path = Path(path)
        if self.path.is_dir():
            raise ValueError(f"{self.path} is a directory, not a store")
        if not self.path.parent.is_dir():
            raise ValueError(f"the folder of {self.path} does not exist")
        try:
            self.db = sqlite3.connect(str(self.path), timeout=timeout, isolation_level=None)
            self.db.execute("PRAGMA journal_mode=WAL")
            self.db.executescript(_SCHEMA)
        except sqlite3.DatabaseError as error:
            raise ValueError(f"{self.path} is not an SQLite store: {error}") from None

    def close(self) -> None:
        self.db.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def get(self, key: str) -> Optional[dict]:
        row = self.db.execute("SELECT record FROM haptic_trials WHERE key = ?", (key,)).fetchone()
        return None if row is None else json.loads(row[0])

    def put(self, key: str, record: dict, noise: bool) -> None:
        mu = record.get("mu0")
        self.db.execute(
            "INSERT OR REPLACE INTO haptic_trials VALUES (?,?,?,?,?,?,?,?,?,?,?,?)",
            (key, record["object"], record["contacts"], record["seed"], int(bool(noise)),
             haptic_version(), record["outcome"], record["probes"],
             mu if mu is not None and math.isfinite(mu) else None,
             record["final_eps"], json.dumps(record, separators=(",", ":")), time.time()))

    def count(self, obj: Optional[str] = None, contacts: Optional[int] = None) -> int:
        sql, args = "SELECT COUNT(*) FROM haptic_trials WHERE model = ?", [haptic_version()]
        if obj is not None:
            sql += " AND object = ?"
            args.append(obj)
        if contacts is not None:
            sql += " AND contacts = ?"
            args.append(contacts)
        return self.db.execute(sql, args).fetchone()[0]
