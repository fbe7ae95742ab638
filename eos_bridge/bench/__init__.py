"""``eos bench``: what an episode, a foreign call and a sweep cost.

:mod:`.calls` times the bridge's calls and an episode; :mod:`.instructions` counts the
instructions of a cycle under callgrind (repeatable where times swing); :mod:`.sweep`
measures the local pools and a Dask cluster on the same tasks.
"""

from .calls import bench, memory
from .instructions import report as instructions_report
from .sweep import bench_sweep

__all__ = ["bench", "memory", "instructions_report", "bench_sweep"]
