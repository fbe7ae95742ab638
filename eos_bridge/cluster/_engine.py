"""One thread per Dask worker process for the embedded engine, and its end.

pyswip's engine belongs to the thread that attached it, and a Dask worker's task
thread is not guaranteed to be the same one run after run, so each worker process
keeps one thread of its own for the engine (:func:`on_engine_thread`).

SWI-Prolog's cleanup at exit (pyswip's, from the main thread) stops every Prolog
thread but the one that started SWI-Prolog; when the engine thread had started it,
or was still attached, the cleanup failed and printed "WARNING: Failed to stop
Prolog threads. Not reclaming memory." (every worker, at the end of every sweep on a
cluster).  So :class:`EngineTeardown`, a worker plugin the sweep's client
registers, starts SWI-Prolog in the worker's main thread when it joins, the engine
thread attaches an engine of its own, and the plugin destroys that engine, in its
thread, when the worker closes.
"""

from __future__ import annotations

import ctypes
from concurrent.futures import ThreadPoolExecutor

from distributed.diagnostics.plugin import WorkerPlugin

from ..bridge import pyswip_module

__all__ = ["EngineTeardown", "on_engine_thread", "stop_engine_thread"]

_THREAD: list = []


def on_engine_thread(fn, *args):
    """``fn(*args)`` on this process's engine thread (started on the first call)."""
    if not _THREAD:
        _THREAD.append(ThreadPoolExecutor(max_workers=1, thread_name_prefix="eos-engine",
                                          initializer=_attach))
    return _THREAD[0].submit(fn, *args).result()


def _attach() -> None:
    pyswip_module().Prolog._init_prolog_thread()  # an engine of this thread's own


def _detach() -> None:
    destroy = pyswip_module().core._lib.PL_thread_destroy_engine
    destroy.argtypes, destroy.restype = [], ctypes.c_int
    destroy()  # FALSE when this thread has no engine: nothing to do


def stop_engine_thread() -> None:
    """Destroy the engine thread's Prolog engine in that thread, then end the thread."""
    if _THREAD:
        pool = _THREAD.pop()
        try:
            pool.submit(_detach).result()
        finally:
            pool.shutdown(wait=True)


class EngineTeardown(WorkerPlugin):
    """Start SWI-Prolog in the worker's main thread when it joins; on its close,
    :func:`stop_engine_thread` (see the module docstring)."""

    name = "eos-engine-teardown"

    def setup(self, worker) -> None:
        pyswip_module()  # SWI-Prolog started in this, the worker's main, thread

    def teardown(self, worker) -> None:
        stop_engine_thread()
