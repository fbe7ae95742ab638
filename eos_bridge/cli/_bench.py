"""``eos bench``: the cost of a cycle, of the foreign calls and of a long run."""

from __future__ import annotations

import json
import sys

from ..bench.calls import RARE_LOOPS, bench, memory
from ..bench.instructions import instructions as count, report
from ..bench.sweep import bench_sweep

__all__ = ["main_bench", "main_bench_sweep"]


def main_bench(as_json: bool, instructions: bool = False, long_run: bool = False) -> int:
    """The ``eos bench`` command (``--instructions``: :mod:`eos_bridge.bench.instructions`;
    ``--memory``: :func:`memory`)."""
    if long_run:
        result = memory()
        if as_json:
            print(json.dumps(result))
        else:
            for key, figures in result.items():
                print(f"weights 1,0, {figures['cycles']} cycles, trace streamed "
                      f"({figures['trace_bytes']} bytes): peak RSS {figures['peak_rss_kb']} kB, "
                      f"{figures['seconds']} s")
        return 0
    if instructions:
        try:
            counted = count()
        except RuntimeError as error:
            print(f"eos: error: {error}", file=sys.stderr)
            return 1
        print(json.dumps(counted) if as_json else report(counted))
        return 0
    result = bench()
    if as_json:
        keys = ("us_per_cycle", "cycles_per_s", "foreign_noop_us", "foreign_list9_us",
                "rare_calls_us", "rare_calls_median_us")
        print(json.dumps({k: result[k] for k in keys}))
    else:
        print(f"baseline: {result['cycles']} cycles ({result['outcome']}), "
              f"{result['us_per_cycle']} us per cycle, {result['cycles_per_s']} cycles/s")
        print(f"foreign call: empty {result['foreign_noop_us']} us, "
              f"9 floats in and out {result['foreign_list9_us']} us")
        print("rare calls (us, best / median of {} loops): ".format(RARE_LOOPS) + ", ".join(
            f"{k} {v} / {result['rare_calls_median_us'][k]}" for k, v in result["rare_calls_us"].items()))
        ratio = result["us_per_cycle"] / max(result["foreign_noop_us"], 1e-9)
        print(f"a cycle costs {ratio:.0f} empty foreign calls (goal: 20) on {result['machine']}")
    return 0


def main_bench_sweep(as_json: bool) -> int:
    """The ``eos bench --sweep`` command."""
    r = bench_sweep()
    if as_json:
        print(json.dumps(r))
        return 0
    eps, spe = r["episodes_per_s"], r["s_per_episode"]
    print(f"{r['episodes']} baseline episodes (max {r['max_cycles']} cycles) on {r['machine']}, "
          f"load average {r['load_average']}:")
    for key, label in (("bare", "bare loop, one process"), ("local_1", "eos sweep, 1 worker"),
                       ("local_2", "eos sweep, 2 workers"), ("dask_1", "LocalCluster, 1 worker"),
                       ("dask_2", "LocalCluster, 2 workers")):
        print(f"  {label:<26} {eps[key]:7.2f} episodes/s  ({spe[key]:.3f} s each)")
    print(f"speed-up 2 workers / 1: local {r['speedup_local_2_over_1']}x, "
          f"Dask {r['speedup_dask_2_over_1']}x (goal >= 1.8x)")
    o, share = r["overhead_ms_per_episode"], r["overhead_share"]
    print(f"overhead per episode against the bare loop: store + local worker "
          f"{o['store_and_local_worker']} ms ({share['store_and_local_worker']:.1%}), Dask "
          f"{o['dask']} ms ({share['dask']:.1%}) (goal < 5%)")
    print(f"start-up, 1 / 2 workers: local pool {r['local_startup_s'][1]} s / "
          f"{r['local_startup_s'][2]} s, LocalCluster {r['dask_startup_s'][1]} s / "
          f"{r['dask_startup_s'][2]} s; local speed-up with start-up "
          f"{r['speedup_local_2_over_1_with_startup']}x")
    return 0
