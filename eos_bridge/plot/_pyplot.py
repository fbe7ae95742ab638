"""matplotlib, imported here and nowhere else: on first use, with the Agg backend.

matplotlib is a heavy import (about half a second); every figure of the package asks
:func:`pyplot` for it when it draws, so that a command that draws nothing never loads it.
"""

from __future__ import annotations

__all__ = ["pyplot"]


def pyplot():
    """``matplotlib.pyplot``, with the Agg backend (no display needed)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt
