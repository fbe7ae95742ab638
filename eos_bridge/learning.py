"""The learned sub-rating of Equation (24): credit assignment over finished episodes.

Section 7.2 of the thesis (seed lines 4587-4597) proposes a third sub-rating, learned
from grasping experience.  The Prolog side (``prolog/learned.pl``) rates an agent by
``Wd*default + Wo*opportunistic + Wl*learned`` and reads ``learned`` from a table of
facts ``learned(Agent, Context, Value)``; this module makes that table from finished
episodes (docs/learning.md gives the equations and the reasons).

The interface is small: an iterable of :class:`EpisodeRecord` (``params``, ``seed``,
``result``, ``trace``), each trace entry carrying ``cycle``, ``agent`` and ``context``
(``run_episode(..., context=True)`` records it).  :func:`credit` turns episodes into
:class:`Row` s, :func:`write_table` writes them as Prolog facts, :func:`check_table`
reads a table back through the Prolog reader that runs use.  Episodes come from a
JSON-lines file (:func:`write_episodes`, :func:`read_episodes`, gzip if the name ends
in ``.gz``) or from a results store of ``eos sweep`` (:func:`episodes_from_store`);
:func:`open_episodes` picks by the file's content.
"""

from __future__ import annotations

import gzip
import json
import math
import sqlite3
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Iterable, Iterator, Optional

from .paths import atomic_open, atomic_write, check_writable_file

__all__ = [
    "Context",
    "EpisodeRecord",
    "Row",
    "SCALE",
    "MIN_VISITS",
    "STAGES",
    "SHAPES",
    "TOUCHES",
    "credit",
    "auto_scale",
    "goal_cycle",
    "table_text",
    "write_table",
    "check_table",
    "read_episodes",
    "write_episodes",
    "episodes_from_store",
    "open_episodes",
    "main_learn",
]

#: tau of the squashing ``value = 1 / (1 + exp(-A / tau))``, in cycles.  ``"auto"``: the
#: median of ``|A|`` over the table's rows, so that half the rows lie within
#: ``1 / (1 + e^-1)`` = 0.27 ... 0.73 whatever the size of the advantages.
SCALE = "auto"

#: Rows seen fewer times than this are left out of the table (the run then uses
#: ``learned_unseen``, 0.5, params.pl).
MIN_VISITS = 5

#: The values of a context's parts (prolog/learned.pl: context_term/1).
STAGES = ("info", "grasp")
SHAPES = ("none", "sphere", "cylinder", "paraboloid", "flat", "hyperboloid")
TOUCHES = ("none", "link", "tip")


class LearnError(ValueError):
    """Bad learning input: ``where`` (a file, a record) and what is wrong."""


@dataclass(frozen=True, order=True)
class Context:
    """The small discrete context of the learned sub-rating (prolog/learned.pl).

    Attributes
    ----------
    stage : str
        ``"info"`` or ``"grasp"``.
    shape : str
        The best estimated shape's class, ``"none"`` before the first.
    contacts : tuple of str
        Fingers 1-3: ``"none"``, ``"link"`` or ``"tip"``.
    verified : bool
        The IB's ``shape_verify``.
    """

    stage: str
    shape: str
    contacts: tuple
    verified: bool

    def __post_init__(self):
        if self.stage not in STAGES or self.shape not in SHAPES \
                or not isinstance(self.contacts, tuple) or len(self.contacts) != 3 \
                or any(c not in TOUCHES for c in self.contacts) \
                or not isinstance(self.verified, bool):
            raise LearnError(f"not a context: {self!r}")

    @classmethod
    def from_json(cls, doc) -> "Context":
        """The context of a trace entry's ``context`` object."""
        try:
            return cls(doc["stage"], doc["shape"], tuple(doc["contacts"]), doc["verified"])
        except (KeyError, TypeError) as error:
            raise LearnError(f"not a context: {doc!r}") from error

    def to_prolog(self) -> str:
        """The Prolog term, e.g. ``context(info, sphere, [tip, none, link], unverified)``."""
        verified = "verified" if self.verified else "unverified"
        return f"context({self.stage}, {self.shape}, [{', '.join(self.contacts)}], {verified})"


@dataclass
class EpisodeRecord:
    """One finished episode, as the learner needs it.

    Attributes
    ----------
    params : dict
        The run's options (``eos run``'s names: shape, radius, finger, position,
        weights, max_cycles, ...).
    seed : int
    result : dict
        The ``eos run --json`` object (at least ``outcome`` and ``cycles``).
    trace : list of dict
        One entry per cycle with ``cycle``, ``agent`` and ``context``.
    """

    params: dict
    seed: int
    result: dict
    trace: list = field(repr=False)

    @classmethod
    def from_episode(cls, episode, params: Optional[dict] = None) -> "EpisodeRecord":
        """A record of an :class:`eos_bridge.api.Episode` run with ``context=True``."""
        return cls(dict(params if params is not None else episode.config), int(episode.seed),
                   {"outcome": episode.outcome, "cycles": dict(episode.cycles),
                    "final": episode.final},
                   slim_trace(episode.trace))

    def to_json(self) -> dict:
        return {"params": self.params, "seed": self.seed, "result": self.result,
                "trace": self.trace}


def slim_trace(trace: list) -> list:
    """The trace entries cut to what the learner reads: cycle, stage, agent, context."""
    return [{"cycle": e["cycle"], "stage": e.get("stage"), "agent": e["agent"],
             "context": e["context"]} for e in trace if "context" in e]


@dataclass(frozen=True)
class Row:
    """One row of the learned table.

    Attributes
    ----------
    agent : str
    context : Context
    value : float
        The learned sub-rating, ``1 / (1 + exp(-advantage / scale))``.
    visits : int
        How often ``agent`` acted in ``context`` in the episodes.
    advantage : float
        Its mean reduction of the cycles still to go, less the mean over every
        agent that acted in the context (cycles).
    """

    agent: str
    context: Context
    value: float
    visits: int
    advantage: float


def goal_cycle(record: EpisodeRecord) -> int:
    """``T``: the goal's cycle, or the cycle limit for a run that did not grasp.

    A run that ends without the goal (``ended``, ``cycle_limit``) counts as if the
    goal came at its cycle limit (``params["max_cycles"]``, at least the cycles run).
    """
    n = len(record.trace)
    if record.result.get("outcome") == "tip_grasp":
        return n
    limit = record.params.get("max_cycles") or record.result.get("config", {}).get("max_cycles")
    return max(n, int(limit) if limit else n)


def _steps(record: EpisodeRecord, where: str) -> list:
    """``[(agent, context)]`` per cycle, checked."""
    steps = []
    for i, entry in enumerate(record.trace, 1):
        if not isinstance(entry, dict) or "context" not in entry or "agent" not in entry:
            raise LearnError(f"{where}: trace entry {i} has no agent and context "
                             "(run the episodes with context=True / --context)")
        if entry.get("cycle", i) != i:
            raise LearnError(f"{where}: trace entry {i} is cycle {entry.get('cycle')}, "
                             "expected the cycles 1, 2, ... in order")
        steps.append((entry["agent"], Context.from_json(entry["context"])))
    return steps


def credit(episodes: Iterable[EpisodeRecord], scale: float = SCALE,
           min_visits: int = MIN_VISITS) -> list:
    """Monte Carlo credit assignment: the learned table's rows (docs/learning.md).

    For an episode with goal cycle ``T`` (:func:`goal_cycle`) and contexts
    ``c_1 ... c_n``, the cycles still to go when cycle ``t`` is decided are
    ``g_t = T - t + 1``, and ``g_{n+1} = T - n`` after the last (0 for a grasp).

    * ``V(c)``: the mean of ``g_t`` over every cycle decided in context ``c``;
    * ``r_t = V(c_t) - V(c_{t+1})``, with ``V(c_{n+1})`` read as ``g_{n+1}``: how many
      cycles still to go the agent's action took away;
    * ``A(a, c)``: the mean of ``r_t`` over the cycles where ``a`` acted in ``c``, less
      the mean of ``r_t`` over every cycle decided in ``c`` (cycles with no agent,
      ``none``, count in ``V`` and in the context's mean, but get no row);
    * ``value = 1 / (1 + exp(-A / scale))``.

    Parameters
    ----------
    episodes : iterable of EpisodeRecord
    scale : float or "auto", optional
        ``tau``, in cycles, or ``"auto"`` (default, :data:`SCALE`): the median of
        ``|A|`` over the rows kept (1 if that is 0).
    min_visits : int, optional
        Leave out rows with fewer visits (default :data:`MIN_VISITS`).

    Returns
    -------
    list of Row
        Sorted by agent, then context.

    Raises
    ------
    LearnError
        If an episode's trace lacks the contexts, or there are no episodes.
    """
    if scale != "auto" and not (isinstance(scale, (int, float)) and not isinstance(scale, bool)
                                and math.isfinite(scale) and scale > 0):
        raise LearnError(f"scale must be a number > 0 or auto, got {scale!r}")
    if not (isinstance(min_visits, int) and min_visits >= 1):
        raise LearnError(f"min_visits must be an integer >= 1, got {min_visits!r}")
    runs = []
    for k, record in enumerate(episodes):
        where = f"episode {k + 1} (seed {record.seed})"
        steps = _steps(record, where)
        if steps:
            runs.append((steps, goal_cycle(record)))
    if not runs:
        raise LearnError("no episodes with a trace to learn from")
    # V(c): mean cycles still to go when a cycle is decided in c
    total, count = defaultdict(float), defaultdict(int)
    for steps, goal in runs:
        for t, (_, c) in enumerate(steps, 1):
            total[c] += goal - t + 1
            count[c] += 1
    value = {c: total[c] / count[c] for c in total}
    # r_t, summed per (agent, context) and per context
    agent_sum, agent_n = defaultdict(float), defaultdict(int)
    context_sum = defaultdict(float)
    for steps, goal in runs:
        n = len(steps)
        for t, (a, c) in enumerate(steps, 1):
            after = value[steps[t][1]] if t < n else goal - n
            r = value[c] - after
            context_sum[c] += r
            agent_sum[(a, c)] += r
            agent_n[(a, c)] += 1
    kept = [((a, c), n, agent_sum[(a, c)] / n - context_sum[c] / count[c])
            for (a, c), n in agent_n.items() if a != "none" and n >= min_visits]
    tau = auto_scale([adv for _, _, adv in kept]) if scale == "auto" else float(scale)
    rows = [Row(a, c, _squash(adv, tau), n, adv) for (a, c), n, adv in kept]
    return sorted(rows, key=lambda row: (row.agent, row.context))


def auto_scale(advantages: list) -> float:
    """The ``"auto"`` tau: the median of ``|A|`` (1 when there is none, or it is 0)."""
    import statistics

    magnitudes = [abs(a) for a in advantages]
    tau = statistics.median(magnitudes) if magnitudes else 0.0
    return tau if tau > 0 else 1.0


def _squash(advantage: float, scale: float) -> float:
    z = advantage / scale
    if z >= 0:
        return 1.0 / (1.0 + math.exp(-z))
    e = math.exp(z)
    return e / (1.0 + e)


# ---------------------------------------------------------------------------
# The table as Prolog data
# ---------------------------------------------------------------------------


def table_text(rows: list, header: Iterable[str] = ()) -> str:
    """The table as Prolog facts, one ``learned(Agent, Context, Value).`` per row.

    Each fact has a comment with its visits and advantage; ``header`` lines become
    comments at the top.
    """
    lines = [f"% {line}" for line in header]
    lines += ["% learned(Agent, context(Stage, BestShape, [Finger1, Finger2, Finger3], "
              "Verified), Value).",
              "% Value in [0, 1]; a context not listed gets learned_unseen (params.pl).",
              ""]
    for row in rows:
        lines.append(f"learned({row.agent}, {row.context.to_prolog()}, {row.value:.4f}).  "
                     f"% n={row.visits} A={row.advantage:+.3f}")
    return "\n".join(lines) + "\n"


def write_table(rows: list, path, header: Iterable[str] = ()) -> Path:
    """Write :func:`table_text` to ``path`` (whole, or not at all); returns the path."""
    return atomic_write(path, table_text(rows, header))


def check_table(path) -> list:
    """Read a table file through Prolog's reader (``learned:check_table/2``).

    Returns
    -------
    list of (str, Context, float)

    Raises
    ------
    eos_bridge.scene.ArgumentError
        ``learned`` with ``FILE:LINE: what is wrong``.
    """
    from .bridge import engine
    from .bridge import Var
    from .scene import ArgumentError

    path = Path(path)
    if path.is_dir():
        raise ArgumentError("learned", f"{path}: is a directory, not a table file")
    if not path.is_file():
        raise ArgumentError("learned", f"{path}: no such file")
    (_, status) = engine().once("learned", "check_table", str(path), Var())
    if status.name == "error":
        line, reason = status.args
        raise ArgumentError("learned", f"{path}:{line}: {reason}")
    entries = []
    for term in status.args[0]:
        agent, ctx, value = term.args
        stage, shape, contacts, verified = ctx.args
        entries.append((agent, Context(stage, shape, tuple(contacts), verified == "verified"),
                        float(value)))
    return entries


# ---------------------------------------------------------------------------
# Where episodes come from
# ---------------------------------------------------------------------------


def _open_text(path: Path, mode: str, gz: Optional[bool] = None):
    if path.name.endswith(".gz") if gz is None else gz:
        return gzip.open(path, mode + "t", encoding="utf-8")
    return path.open(mode, encoding="utf-8")


def write_episodes(records: Iterable[EpisodeRecord], path) -> Path:
    """Write records as JSON lines (gzip if the name ends in ``.gz``)."""
    path = Path(path)
    lines = (json.dumps(record.to_json(), separators=(",", ":")) + "\n" for record in records)
    if not path.name.endswith(".gz"):
        with atomic_open(path) as out:
            out.writelines(lines)
        return path
    with atomic_open(path, "wb") as raw, gzip.open(raw, "wt", encoding="utf-8") as out:
        out.writelines(lines)  # closing the gzip stream ends it; atomic_open closes raw
    return path


def read_episodes(path) -> Iterator[EpisodeRecord]:
    """The records of a JSON-lines file of :func:`write_episodes`."""
    path = Path(path)
    with _open_text(path, "r") as lines:
        for number, line in enumerate(lines, 1):
            if not line.strip():
                continue
            try:
                doc = json.loads(line)
                yield EpisodeRecord(dict(doc["params"]), int(doc["seed"]), dict(doc["result"]),
                                    list(doc["trace"]))
            except (json.JSONDecodeError, KeyError, TypeError, ValueError) as error:
                raise LearnError(f"{path}:{number}: not an episode record ({error})") from None


def episodes_from_store(path) -> Iterator[EpisodeRecord]:
    """The finished episodes of an ``eos sweep`` results store (SQLite) with traces.

    Reads the episode rows and their traces; an episode without a trace, or whose
    trace has no contexts, is an error that says how to sweep with them.
    """
    from . import learn_store

    return learn_store.episodes(Path(path))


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


# ---------------------------------------------------------------------------
# eos learn
# ---------------------------------------------------------------------------


def learn_table(episodes: Iterable[EpisodeRecord], out, scale=SCALE,
                min_visits: int = MIN_VISITS, source: str = "") -> tuple:
    """Credit-assign ``episodes`` and write the table to ``out``.

    Returns
    -------
    (list of Row, int, float)
        The rows, how many episodes they came from, and tau.
    """
    records = list(episodes)
    rows = credit(records, scale, min_visits)
    tau = auto_scale([r.advantage for r in rows]) if scale == "auto" else float(scale)
    grasped = sum(1 for r in records if r.result.get("outcome") == "tip_grasp")
    header = [
        "Learned sub-ratings of Equation (24), written by eos learn (docs/learning.md).",
        f"From {len(records)} episodes{' of ' + source if source else ''} "
        f"({grasped} grasped); scale tau = {tau:.4g} cycles"
        f"{' (auto: the median |A|)' if scale == 'auto' else ''}; rows with fewer than "
        f"{min_visits} visits left out.",
        "n: how often the agent acted in the context; A: its mean reduction of the cycles "
        "still to go, less the context's mean (cycles).",
    ]
    write_table(rows, out, header)
    return rows, len(records), tau


def main_learn(args) -> int:
    """``eos learn``: write a table from a store, or ``--evaluate`` (learn_eval)."""
    import sys

    from .scene import ArgumentError

    if args.evaluate:
        from .learn_eval import main_evaluate

        return main_evaluate(args)
    if not args.store:
        print("eos: error: eos learn needs STORE (or --evaluate)", file=sys.stderr)
        return 2
    if not args.out:
        print("eos: error: --out TABLE.pl is needed", file=sys.stderr)
        return 2
    try:  # a new or regular file in a folder that can be written: never a device or pipe
        out = check_writable_file("--out", args.out)
    except ArgumentError as error:
        print(f"eos: error: --out {error.reason}", file=sys.stderr)
        return 2
    try:
        scale = "auto" if args.scale == "auto" else float(args.scale)
        min_visits = int(args.min_visits)
        rows, n, tau = learn_table(open_episodes(args.store), out, scale, min_visits,
                                   source=str(args.store))
    except (LearnError, sqlite3.Error, OSError) as error:
        print(f"eos: error: {error}", file=sys.stderr)
        return 2
    except ValueError as error:
        print(f"eos: error: --scale or --min-visits: {error}", file=sys.stderr)
        return 2
    try:
        check_table(out)
    except ArgumentError as error:  # pragma: no cover - the writer and reader disagree
        print(f"eos: error: the table written does not read back: {error.reason}",
              file=sys.stderr)
        return 1
    print(f"{out}: {len(rows)} rows from {n} episodes (tau {tau:.4g} cycles)")
    return 0
