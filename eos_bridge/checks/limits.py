"""The documented range of every number a user gives, and the error that names it.

A run's inputs are checked here, in Python, before Prolog sees them (issue 9):
an integer that does not fit is refused rather than wrapped on its way through the
64-bit conversion, and a geometric value is bounded to what the hand can meet, so
that no NaN, overflow or loss of precision happens later.

=============  ======================================  ==============================
argument       range                                   why
=============  ======================================  ==============================
seed           0 .. 4294967295 (2**32 - 1)             numpy's customary seed range;
                                                       ``Seed * 100003 + Index`` of
                                                       ``sim:ep1_measure/3`` stays
                                                       far inside 64 bits
max_cycles     1 .. 10000000                           ten million cycles is hours of
                                                       CPU; far beyond any experiment
radius         0.01 .. 1000                            below 0.01 the fingertip's
                                                       contact is not detected (the
                                                       fingertip's own radius is 1);
                                                       1000 is 25 wrists
length         0.01 .. 10000                           a cylinder's length, likewise
center         each coordinate within +-10000          the hand's workspace around the
                                                       origin, where the wrist starts
weights        each in [0, 1], summing to 1            Equation (2)
finger         1, 2 or 3                               the three fingers
sweep size     at most 100000 episodes (a spec's       a day of one core at about a
               grid times its seeds, --seeds); more    second an episode; a grid is
               with eos sweep --force                  counted before it is built
closure        thesis, physics or epsilon:E with       epsilon (the Ferrari-Canny
               0 < E <= 1                              measure, sum of normal forces
                                                       <= 1) never exceeds 1; E = 0
                                                       would accept what no closure is
=============  ======================================  ==============================

Nothing here imports numpy or starts Prolog; :class:`ArgumentError` lives here so
that light modules (``paths``) can raise it, and :mod:`eos_bridge.episode.scene` re-exports it.
"""

from __future__ import annotations

import math
import numbers

__all__ = [
    "ArgumentError", "clip", "shown", "check_int", "check_real",
    "SEED_MAX", "MAX_CYCLES_MAX", "RADIUS_MIN", "RADIUS_MAX",
    "LENGTH_MIN", "LENGTH_MAX", "CENTER_MAX", "INT64_MIN", "INT64_MAX", "EPSILON_MAX",
    "MAX_EPISODES",
]

#: The largest seed (numpy's customary ``2**32 - 1``).
SEED_MAX = 2**32 - 1
#: The largest cycle limit.
MAX_CYCLES_MAX = 10_000_000
#: A radius's range, [RADIUS_MIN, RADIUS_MAX].
RADIUS_MIN, RADIUS_MAX = 0.01, 1000.0
#: A cylinder length's range, [LENGTH_MIN, LENGTH_MAX].
LENGTH_MIN, LENGTH_MAX = 0.01, 10000.0
#: The largest absolute value of a centre coordinate.
CENTER_MAX = 10000.0
#: The largest epsilon goal of ``closure="epsilon:E"`` (0 < E <= EPSILON_MAX): the
#: Ferrari-Canny epsilon of unit-normal pyramids is below 1.
EPSILON_MAX = 1.0
#: What a Prolog integer can be on its way through the bridge (C ``int64_t``).
INT64_MIN, INT64_MAX = -2**63, 2**63 - 1

#: The most episodes of one sweep (its grid times its seeds) without ``--force``.
MAX_EPISODES = 100_000

#: How much of a bad value a message echoes.
CLIP = 60


class ArgumentError(ValueError):
    """A bad argument: a ``ValueError`` that knows which argument it names.

    ``str(error)`` is ``"<argument> <reason>"``; :attr:`argument` and
    :attr:`reason` hold the two parts, so a command line can name its own flag.
    """

    def __init__(self, argument: str, reason: str):
        super().__init__(f"{argument} {reason}")
        self.argument = argument
        self.reason = reason


def shown(value) -> str:
    """A value for a message: numbers plainly (-3, 2.5), anything else by repr.

    >>> shown(-3), shown(2.5), shown(True), shown("x")
    ('-3', '2.5', 'True', "'x'")
    """
    if isinstance(value, numbers.Integral) and not isinstance(value, bool):
        return clip(int(value))
    if isinstance(value, numbers.Real) and not isinstance(value, bool):
        return f"{float(value):g}"
    if isinstance(value, str) and len(value) > 60:
        return f"{value[:60]!r}... ({len(value)} characters)"
    return clip(repr(value))


def clip(text, limit: int = CLIP) -> str:
    """``text`` on one line and at most about ``limit`` characters, for a message.

    >>> clip("x" * 1000, 10)
    'xxxxxxxxxx... (1000 characters)'
    """
    text = str(text)
    if "\n" in text or "\r" in text:
        text = text.replace("\r", "\\r").replace("\n", "\\n")
    if len(text) <= limit:
        return text
    return f"{text[:limit]}... ({len(text)} characters)"


def _is_int(value) -> bool:
    return isinstance(value, numbers.Integral) and not isinstance(value, bool) \
        and type(value).__name__ != "bool_"


def check_int(value, name: str, low: int, high: int) -> int:
    """``value`` as an ``int`` in ``[low, high]``, else an :class:`ArgumentError` naming ``name``."""
    if not _is_int(value) or not low <= int(value) <= high:
        shown = clip(int(value)) if _is_int(value) else clip(repr(value))
        raise ArgumentError(name, f"must be an integer from {low} to {high}, got {shown}")
    return int(value)


def check_real(value, name: str, low: float, high: float) -> float:
    """``value`` as a finite ``float`` in ``[low, high]``, else an :class:`ArgumentError`."""
    real = isinstance(value, numbers.Real) and not isinstance(value, bool) \
        and type(value).__name__ != "bool_"
    x = math.nan
    if real:
        try:
            x = float(value)
        except OverflowError:  # an int beyond the doubles
            x = math.inf
    if not (math.isfinite(x) and low <= x <= high):
        shown = f"{x:g}" if real and not _is_int(value) else clip(repr(value))
        raise ArgumentError(name, f"must be a number from {low:g} to {high:g}, got {shown}")
    return x
