"""``eos bench``: what a cycle of the baseline costs, beside the cost of a foreign call.

A benchmark, not a test: it measures, it asserts nothing.  Reported (besides
``--instructions``, :mod:`eos_bridge.bench.instructions`, and ``--memory``, :func:`memory`):

* ``us_per_cycle``: wall time of the baseline episode's run (engine start-up and the
  reading back of the result excluded) divided by its cycles, the best of
  ``repeats`` runs;
* ``cycles_per_s``: its inverse;
* ``foreign_noop_us``: one Prolog -> Python call of a foreign predicate that does
  nothing, measured from Prolog in a loop of ``calls`` calls (the loop's own cost
  subtracted);
* ``foreign_list9_us``: the same for a foreign predicate that takes a list of 9
  floats and returns one, through the project's conversion (:mod:`eos_bridge.bridge`);
* ``rare_calls_us`` and ``rare_calls_median_us``: each rare foreign call
  (:func:`_rare_goals`, with arguments of the baseline episode), from Prolog, the best and
  the median of :data:`RARE_LOOPS` loops (the loop's own cost subtracted).
"""

from __future__ import annotations

import platform
import time

from ..bridge import Compound, Var, engine, register, registered
from ..episode.api import run_episode, setup_terms
from ..episode.scene import initial_scene

__all__ = ["bench", "memory", "RARE_LOOPS"]


def _register_probes() -> None:
    if ("bench_noop", 0) not in registered():
        register("bench_noop", (), (), lambda: None)
        register("bench_list9", ("floats",), ("floats",), lambda xs: xs)


def _loop_us(eng, goal, calls: int) -> float:
    """Microseconds per call of ``goal`` in a failure-driven loop run by Prolog."""
    n = Var()
    loop = Compound(",", (Compound("between", (1, calls, n)), Compound(",", (goal, "fail"))))
    timed = Compound(";", (loop, "true"))
    t0 = time.perf_counter()
    eng.once("user", "call", timed)
    return (time.perf_counter() - t0) / calls * 1e6


#: loops of the rare calls' measurement: their best and their median are reported
RARE_LOOPS = 15


def _rare_calls_us(eng, calls: int, empty: float) -> tuple:
    """Microseconds per call, from Prolog, of the calls made now and then: the best and
    the median of :data:`RARE_LOOPS` loops of ``calls`` calls each (two dicts)."""
    best, median = {}, {}
    for name, goal in _rare_goals(eng).items():
        times = sorted(_loop_us(eng, goal, calls) - empty for _ in range(RARE_LOOPS))
        best[name] = round(times[0], 1)
        median[name] = round(times[len(times) // 2], 1)
    return best, median


def _rare_goals(eng) -> dict:
    """The rare foreign calls, each as a goal ``foreign:Goal`` with typical arguments.

    The points, contacts and centre are values the baseline episode (seed 0) passes:
    full mantissas, as every contact of a run has.  (Integer-valued arguments would
    take the kernels' cheaper short-mantissa paths of the exact fused multiply-adds,
    eos_bridge/sim.py, and flatter the figures.)
    """
    env = [["sphere", [150.0, 0.0, -40.0, 30.0]]]
    point = [120.4068134667929, 4.923749669795451, -40.0]          # ep1's second probe
    triangle = ([200.30757792209195, -1.381308985318615, 12.44678273361663],
                [196.9690945471661, 28.618691014681385, 4.386970892113567],
                [202.93089847240793, 13.618691014681385, -7.469298423564421])
    contacts = [[148.76254684914258, -1.381308985318615, 32.730135868754815],
                [146.24356383575503, 28.618691014681385, 27.185707165558824],
                [146.84386530319256, 13.618691014681385, -24.3081033219142]]
    centre = [153.71068427912266, 9.106750941530331, 4.716685831469601]   # the estimate
    goals = {
        "ep1_reading": Compound("ep1_reading", (point, env, 2, 0.5, 0.001, Var())),
        "grasp_triangle": Compound("grasp_triangle", (*triangle, Var())),
        "next_contact": Compound("next_contact", (point, env, [0.0, 1.0, 0.0], 5.0, Var())),
        "active_closure": Compound("active_closure", (
            contacts, centre, 31.269472378084583, 0.5, "none", Var())),
        "wrist_touching": Compound("wrist_touching", ([0.0, 0.0, 0.0], 40.0, env, Var())),
    }
    (_, ident) = eng.once("foreign", "env_id", env, Var())
    goals["wrist_cycle"] = Compound("wrist_cycle", (0.0, 0.0, 0.0, 40.0, ident, Var()))
    return {name: Compound(":", ("foreign", goal)) for name, goal in goals.items()}


def memory(cycles: int = 50000, early: int = 5000) -> dict:
    """Resident memory over a long weights-1,0 run with its trace streamed to a file.

    Two runs in this process, ``early`` then ``cycles`` cycles; after each, the
    process's peak resident set (VmHWM) in kB.  Flat memory means the long run
    ends at about the short run's peak.
    """
    import os
    import tempfile


    def peak_kb() -> int:
        with open("/proc/self/status", encoding="ascii") as status:
            for line in status:
                if line.startswith("VmHWM:"):
                    return int(line.split()[1])
        return -1

    out = {}
    with tempfile.TemporaryDirectory(prefix="eos-bench-") as folder:
        trace = os.path.join(folder, "trace.jsonl")
        for n in (early, cycles):
            t0 = time.perf_counter()
            ep = run_episode(weights=(1.0, 0.0), max_cycles=n, trace_file=trace)
            out[f"cycles_{n}"] = {"peak_rss_kb": peak_kb(), "cycles": ep.cycles["total"],
                                  "seconds": round(time.perf_counter() - t0, 1),
                                  "trace_bytes": os.path.getsize(trace)}
    return out


def bench(calls: int = 20000, repeats: int = 5) -> dict:
    """Measure the figures above; see the module docstring."""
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
    rare, rare_median = _rare_calls_us(eng, calls // 10, empty)
    return {
        "us_per_cycle": round(us, 1),
        "cycles_per_s": round(1e6 / us, 1),
        "foreign_noop_us": round(noop, 2),
        "foreign_list9_us": round(list9, 2),
        "rare_calls_us": rare,
        "rare_calls_median_us": rare_median,
        "cycles": cycles,
        "outcome": outcome,
        "machine": f"{platform.machine()}, {platform.python_implementation()} {platform.python_version()}",
    }
