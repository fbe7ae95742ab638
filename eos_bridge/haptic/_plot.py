"""The phase-plane figure of a haptic model (the seed's Figures 11, 13-15).

matplotlib is imported inside the drawing function, with the Agg backend.
"""

from __future__ import annotations

import math
from pathlib import Path
from typing import Sequence

from ._model import Model
from ..plot import pyplot

__all__ = ["phase_plane", "phase_planes"]

#: μ0 above this is drawn in the colour map's top colour.
MU_TOP = 1.5


def _draw(ax, model: Model, title: str):
    import numpy as np

    grid = model.grid
    rows = grid.rows
    image = np.full((2 * rows, grid.columns), np.nan)
    for (col, sign, row), stats in model.cells.items():
        y = rows + row if sign == 1 else rows - 1 - row
        mu = stats.mu
        image[y, col] = MU_TOP if not math.isfinite(mu) else min(mu, MU_TOP)
    extent = (grid.eps[0], grid.eps[1], -rows * grid.rate[2], rows * grid.rate[2])
    shown = ax.imshow(image, origin="lower", extent=extent, aspect="auto", cmap="viridis",
                      vmin=0.0, vmax=MU_TOP, interpolation="nearest")
    xs = [grid.x(e[0]) for e in model.equilibria if e[1] is not None]
    ys = [grid.y(e[1]) for e in model.equilibria if e[1] is not None]
    ax.scatter(xs, ys, s=14, c="black", marker="o", label="equilibria")
    ax.axhline(0.0, color="grey", linewidth=0.6)
    ticks = list(range(0, int(rows * grid.rate[2]) + 1, 2))
    ax.set_yticks([-t for t in ticks[:0:-1]] + ticks)
    ax.set_yticklabels([f"-1e{grid.rate[0] + t:g}" for t in ticks[:0:-1]]
                       + [f"\u00b11e{grid.rate[0]:g}"]
                       + [f"1e{grid.rate[0] + t:g}" for t in ticks[1:]])
    ax.set_xlabel("log10 eps_w")
    ax.set_ylabel("d eps_w/dt per probe (log |.|, by sign)", fontsize=8)
    ax.set_title(title, fontsize=9)
    return shown


def phase_plane(model: Model, path, title: str = "") -> Path:
    """Draw one model: cells coloured by μ0 (inf at the top colour), equilibria as
    black dots, the upper half plane ε̇_w > 0.  Returns the PNG's path."""
    return phase_planes([model], path, [title or f"{model.name}, {model.contacts} contacts"])


def phase_planes(models: Sequence[Model], path, titles: Sequence[str], columns: int = 2) -> Path:
    """Several models side by side in one PNG."""
    plt = pyplot()

    path = Path(path)
    count = len(models)
    cols = min(columns, count)
    rows = (count + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5.6 * cols, 4.4 * rows), squeeze=False,
                             layout="constrained")
    shown = None
    for ax, model, title in zip(axes.flat, models, titles):
        shown = _draw(ax, model, title)
    for ax in list(axes.flat)[count:]:
        ax.axis("off")
    if shown is not None:
        fig.colorbar(shown, ax=axes.ravel().tolist(), label=f"mu0 (>= {MU_TOP:g}: top colour)")
    tmp = path.with_suffix(".tmp.png")
    fig.savefig(tmp, dpi=90)
    plt.close(fig)
    tmp.replace(path)
    return path
