"""Haptic models: the phase plane of ε_w, its cells, similarity and recognition.

A trial's trace is a sequence of states ``(ε_w, ε̇_w)`` (ε̇_w per probe; ``None`` at
the first probe of a contact set).  The phase plane is ``x = log10 ε_w`` against
``y = sign(ε̇_w) (log10 |ε̇_w| - r0)``: the upper half plane is ε̇_w > 0, the lower
ε̇_w < 0, and |y| grows with |ε̇_w| (r0 the grid's lowest decade).  A *cell* is one
tenth of a decade on each axis (the constants grid_eps, grid_rate).

A :class:`Model` holds, per visited cell, the visits, the μ0 of the trials that
visited it (each trial's state labelled with its equilibrium's μ0, Section 3.1.3)
and the summed direction of the trace leaving the cell (the normalised control
gradient in the phase plane); and the trials' equilibria.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Iterable, Optional, Sequence

__all__ = ["Grid", "Model", "CellStats", "similarity", "equilibrium_clusters", "Recogniser"]


@dataclass(frozen=True)
class Grid:
    """The phase plane's cells: ``eps = (lo, hi, width)`` in log10 ε_w,
    ``rate = (lo, hi, width)`` in log10 |ε̇_w|."""

    eps: tuple = (-6.0, 1.0, 0.1)
    rate: tuple = (-7.0, 0.0, 0.1)

    @property
    def columns(self) -> int:
        return int(round((self.eps[1] - self.eps[0]) / self.eps[2]))

    @property
    def rows(self) -> int:
        return int(round((self.rate[1] - self.rate[0]) / self.rate[2]))

    def x(self, eps: float) -> float:
        return math.log10(max(eps, 10.0 ** self.eps[0]))

    def y(self, rate: float) -> float:
        """The signed phase-plane ordinate of ε̇_w."""
        magnitude = max(abs(rate), 10.0 ** self.rate[0])
        level = math.log10(magnitude) - self.rate[0]
        return level if rate > 0 else -level

    def cell(self, eps: float, rate: Optional[float]):
        """``(column, sign, row)``, or ``(column, None, None)`` without a rate."""
        col = int((self.x(eps) - self.eps[0]) / self.eps[2])
        col = min(max(col, 0), self.columns - 1)
        if rate is None:
            return col, None, None
        level = abs(self.y(rate))
        row = min(int(level / self.rate[2]), self.rows - 1)
        return col, (1 if rate > 0 else -1), row


@dataclass
class CellStats:
    visits: int = 0
    mu_sum: float = 0.0
    mu_count: int = 0
    mu_inf: int = 0
    flow: list = field(default_factory=lambda: [0.0, 0.0])
    gradient: Optional[list] = None

    def control_direction(self):
        """The mean of Φ1's normalised gradients at the visits, normalised."""
        if self.gradient is None:
            return None
        norm = math.sqrt(sum(g * g for g in self.gradient))
        return None if norm == 0 else [g / norm for g in self.gradient]

    @property
    def mu(self) -> float:
        """The mean finite μ0 of the visits (``inf`` when every visit's was infinite)."""
        if self.mu_count == 0:
            return math.inf
        return self.mu_sum / self.mu_count

    def direction(self):
        norm = math.hypot(*self.flow)
        return None if norm == 0 else (self.flow[0] / norm, self.flow[1] / norm)


@dataclass
class Model:
    """The haptic model of one object for one number of contacts."""

    name: str
    contacts: int
    grid: Grid = field(default_factory=Grid)
    cells: dict = field(default_factory=dict)
    equilibria: list = field(default_factory=list)      # (eps, rate, mu0) per trial
    trials: int = 0
    probes: int = 0

    def add_trial(self, states: Sequence, mu0: float, final: Optional[tuple] = None,
                  probes: Optional[int] = None, gradients: Optional[Sequence] = None) -> None:
        """Add one trial: its ``(eps, rate[, probe])`` states in order (interpolated
        ones included), labelled with the trial's μ0; ``gradients[probe]`` is Φ1's
        normalised gradient (sorted components) at that probe."""
        self.trials += 1
        self.probes += probes if probes is not None else len(states)
        points = [(s[0], s[1], s[2] if len(s) > 2 else None) for s in states if s[1] is not None]
        for i, (eps, rate, probe) in enumerate(points):
            key = self.grid.cell(eps, rate)
            stats = self.cells.get(key)
            if stats is None:
                stats = self.cells[key] = CellStats()
            stats.visits += 1
            if math.isfinite(mu0):
                stats.mu_sum += mu0
                stats.mu_count += 1
            else:
                stats.mu_inf += 1
            g = gradients[probe] if gradients is not None and probe is not None else None
            if g is not None:
                if stats.gradient is None:
                    stats.gradient = [0.0] * len(g)
                stats.gradient = [a + b for a, b in zip(stats.gradient, g)]
            if i + 1 < len(points):
                nxt = points[i + 1]
                dx = self.grid.x(nxt[0]) - self.grid.x(eps)
                dy = self.grid.y(nxt[1]) - self.grid.y(rate)
                norm = math.hypot(dx, dy)
                if norm > 0:
                    stats.flow[0] += dx / norm
                    stats.flow[1] += dy / norm
        if final is not None:
            self.equilibria.append((final[0], final[1], mu0))

    @property
    def visited(self) -> int:
        return len(self.cells)

    def occupied(self, eps: float, rate: Optional[float], radius: int = 1) -> list:
        """The occupied cells within ``radius`` cells of the state (of its column
        when ``rate`` is None)."""
        col, sign, row = self.grid.cell(eps, rate)
        found = []
        for key, stats in self.cells.items():
            if abs(key[0] - col) > radius:
                continue
            if sign is not None and (key[1] != sign or abs(key[2] - row) > radius):
                continue
            found.append(stats)
        return found

    def predict(self, eps: float, rate: Optional[float], radius: int = 1) -> Optional[float]:
        """The μ0 the model predicts from this state: the visit-weighted mean of the
        finite μ0 of the cells near it (``inf`` if they all needed infinite friction),
        ``None`` if the model never visited it."""
        near = self.occupied(eps, rate, radius)
        if not near:
            return None
        count = sum(s.mu_count for s in near)
        if count == 0:
            return math.inf
        return sum(s.mu_sum for s in near) / count

    def upper_half(self) -> int:
        """Visits of cells with ε̇_w > 0."""
        return sum(s.visits for key, s in self.cells.items() if key[1] == 1)


def similarity(a: Model, b: Model, dot: float = 0.99, gradient: str = "control") -> tuple:
    """(matches, percentage of ``a`` 's cells): cells occupied in both whose normalised
    gradients have an inner product above ``dot`` (Tables 6, 7).  ``gradient``:
    ``"control"``, Φ1's gradient in contact space (its components sorted), or
    ``"phase"``, the trace's direction in the phase plane."""
    if gradient not in ("control", "phase"):
        raise ValueError(f"gradient must be control or phase, got {gradient!r}")
    matches = 0
    for key, stats in a.cells.items():
        other = b.cells.get(key)
        if other is None:
            continue
        if gradient == "phase":
            da, db = stats.direction(), other.direction()
        else:
            da, db = stats.control_direction(), other.control_direction()
        if a is b or (da is not None and db is not None and len(da) == len(db)
                      and sum(x * y for x, y in zip(da, db)) > dot):
            matches += 1
    return matches, (100.0 * matches / a.visited if a.visited else 0.0)


def equilibrium_clusters(model: Model, gap: float = 0.25, share: float = 0.05) -> list:
    """The clusters of the trials' equilibria along log10 ε_w: runs separated by more
    than ``gap`` decades; only clusters holding at least ``share`` of the trials.
    Each cluster: (low, high, count) in log10 ε_w."""
    xs = sorted(model.grid.x(e[0]) for e in model.equilibria)
    if not xs:
        return []
    groups = [[xs[0]]]
    for x in xs[1:]:
        if x - groups[-1][-1] > gap:
            groups.append([x])
        else:
            groups[-1].append(x)
    return [(g[0], g[-1], len(g)) for g in groups if len(g) >= share * len(xs)]


class Recogniser:
    """Candidates still consistent with an unfolding trace (Section 3.2's membership
    query on the path-based models): a candidate is dropped once more than
    ``allowance`` of the trace's states missed its model for that contact count."""

    def __init__(self, models: dict, radius: int = 1, allowance: int = 2):
        self.models = models                     # name -> {contacts: Model}
        self.radius = radius
        self.allowance = allowance
        self.misses = {name: 0 for name in models}

    @property
    def candidates(self) -> list:
        return [name for name, miss in self.misses.items() if miss <= self.allowance]

    def observe(self, contacts: int, eps: float, rate: Optional[float]) -> None:
        for name in self.candidates:
            model = self.models[name].get(contacts)
            if model is None or not model.occupied(eps, rate, self.radius):
                self.misses[name] += 1

    def would_miss(self, names: Iterable, contacts: int, eps: float) -> list:
        """Those of ``names`` whose model for ``contacts`` never visited the column
        of ``eps`` (a removal leading there would eliminate them)."""
        out = []
        for name in names:
            model = self.models[name].get(contacts)
            if model is None or not model.occupied(eps, None, self.radius):
                out.append(name)
        return out

    def predict(self, names: Iterable, contacts: int, eps: float,
                rate: Optional[float]) -> list:
        """``(name, μ0)`` for each of ``names`` whose model visited the state."""
        out = []
        for name in names:
            model = self.models[name].get(contacts)
            if model is None:
                continue
            mu = model.predict(eps, rate, self.radius)
            if mu is not None:
                out.append((name, mu))
        return out
