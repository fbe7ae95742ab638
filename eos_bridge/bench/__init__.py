"""``eos bench``: what an episode, a foreign call and a sweep cost.

:mod:`.calls` times the bridge's calls and an episode; :mod:`.instructions` counts the
instructions of a cycle under callgrind (repeatable where times swing); :mod:`.sweep`
measures the local pools and a Dask cluster on the same tasks.
"""

from .calls import bench, main_bench
from .sweep import bench_sweep, main_bench_sweep

__all__ = ["bench", "main_bench", "bench_sweep", "main_bench_sweep"]
