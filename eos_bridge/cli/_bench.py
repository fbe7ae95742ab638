"""``eos bench``: the cost of a cycle, of the foreign calls and of a long run."""

from __future__ import annotations

import json
import sys

from ..bench.calls import RARE_LOOPS, bench, memory
from ..bench.instructions import instructions as count, report

__all__ = ["main_bench"]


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
