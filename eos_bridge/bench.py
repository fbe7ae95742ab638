"""``eos bench``: what a cycle of the baseline costs, beside the cost of a foreign call.

A benchmark, not a test: it measures, it asserts nothing.  Reported:

* ``us_per_cycle``: wall time of the baseline episode's run (engine start-up and the
  reading back of the result excluded) divided by its cycles, the best of
  ``repeats`` runs;
* ``cycles_per_s``: its inverse;
* ``foreign_noop_us``: one Prolog -> Python call of a foreign predicate that does
  nothing, measured from Prolog in a loop of ``calls`` calls (the loop's own cost
  subtracted);
* ``foreign_list9_us``: the same for a foreign predicate that takes a list of 9
  floats and returns one, through the project's conversion (:mod:`eos_bridge.foreign`).
"""

from __future__ import annotations

import json
import platform
import time

__all__ = ["bench", "main_bench"]


def _register_probes() -> None:
    from . import foreign

    if ("bench_noop", 0) not in foreign.registered():
        foreign.register("bench_noop", lambda: None, ())
        foreign.register("bench_list9", lambda xs: xs, ("floats",), ("Ys",))


def _loop_us(eng, goal, calls: int) -> float:
    """Microseconds per call of ``goal`` in a failure-driven loop run by Prolog."""
    from .foreign import Compound, Var

    n = Var()
    loop = Compound(",", (Compound("between", (1, calls, n)), Compound(",", (goal, "fail"))))
    timed = Compound(";", (loop, "true"))
    t0 = time.perf_counter()
    eng.once("user", "call", timed)
    return (time.perf_counter() - t0) / calls * 1e6


def bench(calls: int = 20000, repeats: int = 5) -> dict:
    """Measure the figures above; see the module docstring."""
    from .api import setup_terms
    from .engine import engine
    from .foreign import Compound, Var
    from .scene import initial_scene

    eng = engine()
    _register_probes()
    empty = _loop_us(eng, "true", calls)
    noop = _loop_us(eng, Compound(":", ("foreign", "bench_noop")), calls) - empty
    nine = [float(i) + 0.5 for i in range(9)]
    list9 = _loop_us(eng, Compound(":", ("foreign", Compound("bench_list9", (nine, Var())))), calls) - empty

    setup = setup_terms(initial_scene(), (0.30, 0.70), 0, 5000)
    best = float("inf")
    cycles = 0
    for _ in range(repeats):
        eng.reset()
        t0 = time.perf_counter()
        (_, outcome) = eng.once("eos", "episode", setup, Var())
        best = min(best, time.perf_counter() - t0)
        (cycles,) = eng.once("eos", "bb_get", "cycle", Var())[1:]
    us = best / cycles * 1e6
    return {
        "us_per_cycle": round(us, 1),
        "cycles_per_s": round(1e6 / us, 1),
        "foreign_noop_us": round(noop, 2),
        "foreign_list9_us": round(list9, 2),
        "cycles": cycles,
        "outcome": outcome,
        "machine": f"{platform.machine()}, {platform.python_implementation()} {platform.python_version()}",
    }


def main_bench(as_json: bool) -> int:
    """The ``eos bench`` command."""
    result = bench()
    if as_json:
        keys = ("us_per_cycle", "cycles_per_s", "foreign_noop_us", "foreign_list9_us")
        print(json.dumps({k: result[k] for k in keys}))
    else:
        print(f"baseline: {result['cycles']} cycles ({result['outcome']}), "
              f"{result['us_per_cycle']} us per cycle, {result['cycles_per_s']} cycles/s")
        print(f"foreign call: empty {result['foreign_noop_us']} us, "
              f"9 floats in and out {result['foreign_list9_us']} us")
        ratio = result["us_per_cycle"] / max(result["foreign_noop_us"], 1e-9)
        print(f"a cycle costs {ratio:.0f} empty foreign calls (goal: 20) on {result['machine']}")
    return 0
