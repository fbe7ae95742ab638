"""``eos bench --sweep``: what sweeps cost, and how they scale (issue 11).

A benchmark, not a test: it measures, it asserts nothing.  One grid (the baseline
sphere at ``episodes`` seeds, ``max_cycles`` cycles at most) is run:

* ``bare``: a plain loop of :func:`eos_bridge.episode.api.run_episode` in this process
  (engine start-up excluded): the cost of an episode and nothing else;
* ``local_1``, ``local_2``: ``eos sweep``'s run (:func:`eos_bridge.experiments.sweep.run_tasks`)
  on a local pool of 1 and 2 worker processes (:func:`eos_bridge.experiments._executor.local_pool`)
  into a fresh SQLite store;
* ``dask_1``, ``dask_2``: the same on a ``LocalCluster`` of 1 and 2 workers.

Start-up (the pool's or the cluster's, each worker's engine started) is excluded from
both and reported apart (``local_startup_s``, ``dask_startup_s``); what a user of
``eos sweep`` waits for is the sum (``speedup_local_2_over_1_with_startup``).

Reported per setting: episodes per second and seconds per episode; the speed-up of
2 workers over 1; the overhead per episode of the store and the local workers
(``local_1`` against ``bare``) and of Dask (``dask_1`` against ``bare``), in ms and
as a share of an episode; and, from each local run alone (so less at the mercy of a
machine whose load changes between runs), the time per episode that its workers were
not running an episode (``local_N_worker_idle``: N times the sweep's wall time less
the episodes' own ``wall_s`` in the store) and the share they were
(``local_busy_share``).  On a loaded machine the episodes themselves slow down and
the speed-up falls short of 2 with busy workers; idle workers are the pool's doing.
"""

from __future__ import annotations

import os
import platform
import tempfile
import time
from pathlib import Path

from ..episode.api import run_episode
from ..experiments import local_pool
from ..experiments.store import Store
from ..experiments.sweep import cluster_client, dask_execute, parse_spec, run_tasks, spec_tasks

__all__ = ["bench_sweep"]


def _spec(episodes: int, max_cycles: int):
    return parse_spec({"name": "bench", "seeds": list(range(episodes)),
                       "fixed": {"shape": "sphere", "radius": 30.0, "finger": 3,
                                 "max_cycles": max_cycles}}, "bench")


def _warm():
    return dask_execute({"key": "warm", "kind": "episode", "kwargs": {"max_cycles": 10}})


def _warm_local() -> int:
    """In a local worker: a short episode (the engine is started by then), a pause so
    that each of the pool's workers gets one, and its pid."""
    run_episode(max_cycles=10)
    time.sleep(0.3)
    return os.getpid()


def _started(workers: int):
    """A local pool of ``workers`` with every worker's engine started."""
    pool = local_pool(workers)
    seen: set = set()
    for _ in range(10):
        seen.update(f.result() for f in [pool.submit(_warm_local) for _ in range(workers)])
        if len(seen) >= workers:
            break
    return pool


def bench_sweep(episodes: int = 16, max_cycles: int = 2000) -> dict:
    """Measure the figures above; see the module docstring."""
    spec = _spec(episodes, max_cycles)
    tasks = spec_tasks(spec)  # once, outside the timing (the model version is hashed here)
    out = {"episodes": episodes, "max_cycles": max_cycles}
    run_episode(max_cycles=10)  # the engine, started outside the timing
    t0 = time.perf_counter()
    for seed in spec.seeds:
        run_episode(shape="sphere", radius=30.0, finger=3, seed=seed, max_cycles=max_cycles)
    out["bare"] = time.perf_counter() - t0
    with tempfile.TemporaryDirectory() as tmp:
        for jobs in (1, 2):
            t0 = time.perf_counter()
            pool = _started(jobs)
            out[f"local_{jobs}_startup"] = time.perf_counter() - t0
            try:
                with Store(Path(tmp) / f"local{jobs}.sqlite") as store:
                    t0 = time.perf_counter()
                    run_tasks(tasks, store, jobs=jobs, pool=pool)
                    out[f"local_{jobs}"] = time.perf_counter() - t0
                    out[f"local_{jobs}_in_episodes"] = sum(r["wall_s"] for r in store.rows())
            finally:
                pool.shutdown()
        for workers in (1, 2):
            t0 = time.perf_counter()
            client, cluster = cluster_client(f"local:{workers}")  # TLS: run_tasks gets the client
            try:
                client.wait_for_workers(workers)
                client.run(_warm)  # each worker's engine, started outside the timing
                out[f"dask_{workers}_startup"] = time.perf_counter() - t0
                with Store(Path(tmp) / f"dask{workers}.sqlite") as store:
                    t0 = time.perf_counter()
                    run_tasks(tasks, store, scheduler=client)
                    out[f"dask_{workers}"] = time.perf_counter() - t0
            finally:
                client.close()
                cluster.close()
    per = {k: out[k] / episodes for k in ("bare", "local_1", "local_2", "dask_1", "dask_2")}
    result = {
        "episodes": episodes, "max_cycles": max_cycles,
        "episodes_per_s": {k: round(episodes / out[k], 2) for k in per},
        "s_per_episode": {k: round(v, 3) for k, v in per.items()},
        "speedup_local_2_over_1": round(out["local_1"] / out["local_2"], 2),
        "speedup_dask_2_over_1": round(out["dask_1"] / out["dask_2"], 2),
        "speedup_local_2_over_1_with_startup": round(
            (out["local_1_startup"] + out["local_1"]) / (out["local_2_startup"] + out["local_2"]),
            2),
        "overhead_ms_per_episode": {
            "store_and_local_worker": round(1000 * (per["local_1"] - per["bare"]), 1),
            "dask": round(1000 * (per["dask_1"] - per["bare"]), 1),
            **{f"local_{n}_worker_idle": round(
                1000 * (n * out[f"local_{n}"] - out[f"local_{n}_in_episodes"]) / episodes, 1)
               for n in (1, 2)}},
        "local_busy_share": {n: round(out[f"local_{n}_in_episodes"] / (n * out[f"local_{n}"]), 3)
                             for n in (1, 2)},
        "overhead_share": {
            "store_and_local_worker": round((per["local_1"] - per["bare"]) / per["bare"], 3),
            "dask": round((per["dask_1"] - per["bare"]) / per["bare"], 3)},
        "local_startup_s": {k: round(out[f"local_{k}_startup"], 2) for k in (1, 2)},
        "dask_startup_s": {k: round(out[f"dask_{k}_startup"], 1) for k in (1, 2)},
        "machine": f"{platform.machine()}, {os.cpu_count()} cores, "
                   f"{platform.python_implementation()} {platform.python_version()}",
        "load_average": [round(x, 2) for x in os.getloadavg()],
    }
    return result
