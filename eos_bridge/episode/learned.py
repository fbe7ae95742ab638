"""The learned sub-rating's table as an episode reads it (``--learned FILE``).

The table is Prolog facts ``learned(Agent, Context, Value)`` (prolog/learned.pl);
:class:`Context` is its small discrete context and :func:`check_table` reads a table
through the same Prolog reader that a run uses, so that a bad table is one line naming
``learned`` before the run.  The table is made from finished episodes by
:mod:`eos_bridge.learning`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from ..bridge import Var, engine
from .scene import ArgumentError

__all__ = ["STAGES", "SHAPES", "TOUCHES", "Context", "LearnError", "check_table"]


class LearnError(ValueError):
    """Bad learning input: ``where`` (a file, a record) and what is wrong."""


#: The values of a context's parts (prolog/learned.pl: context_term/1).
STAGES = ("info", "grasp")
SHAPES = ("none", "sphere", "cylinder", "paraboloid", "flat", "hyperboloid")
TOUCHES = ("none", "link", "tip")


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


def check_table(path) -> list:
    """Read a table file through Prolog's reader (``learned:check_table/2``).

    Returns
    -------
    list of (str, Context, float)

    Raises
    ------
    eos_bridge.episode.scene.ArgumentError
        ``learned`` with ``FILE:LINE: what is wrong``.
    """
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
