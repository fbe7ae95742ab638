"""The one seam on which sweeps, the learner's evaluation and the physics checks run.

Work goes to a :class:`concurrent.futures.Executor`:

* locally, a :class:`~concurrent.futures.ProcessPoolExecutor` of eos workers
  (:func:`local_pool`): each a fresh interpreter (multiprocessing's ``spawn``), shown
  as ``python -m eos_bridge._worker``, started by :func:`eos_bridge._worker.start`
  (it dies with this process, ``PR_SET_PDEATHSIG``; it ignores SIGINT, which is this
  process's to handle; its standard output goes to standard error; its embedded
  engine is started before its first task);
* on a Dask cluster, the executor of a ``distributed.Client``
  (``client.get_executor(pure=False)``, :mod:`eos_bridge.cluster`).

:func:`stream` runs a list of tasks on one: a window of them in flight (each claimed,
``take``, just before it is sent), the replies handed on as they come, the further
tasks a reply asks for sent before those still queued.  A local worker that dies
breaks its pool (``BrokenProcessPool`` for every task in flight): the pool is
renewed and the tasks that were in flight run again one at a time, so that one that
kills its worker again, alone, is known to be the one (an error reply) and the
others are not charged for it.
"""

from __future__ import annotations

import collections
import concurrent.futures as cf
import io
import os
import signal
from multiprocessing import popen_spawn_posix, reduction, spawn, util
from multiprocessing.context import SpawnContext, SpawnProcess, set_spawning_popen
from typing import Callable, Optional

from .._worker import start as _start_worker

__all__ = ["PREFETCH", "WORKER_MODULE", "kill_pool", "local_pool", "run_local", "stream"]

#: The module a local worker runs as (its command line names it).
WORKER_MODULE = "eos_bridge._worker"

#: Tasks in flight per local worker (the one running and the next, so that a worker
#: starts its next task while this process handles the last reply).
PREFETCH = 2


class _Popen(popen_spawn_posix.Popen):
    """multiprocessing's ``spawn`` launch (CPython's ``popen_spawn_posix.Popen._launch``)
    with one change: the worker runs ``python -m eos_bridge._worker`` (which hands over
    to ``multiprocessing.spawn``), so that ``ps`` and /proc name what it is."""

    def _launch(self, process_obj):
        from multiprocessing import resource_tracker

        tracker_fd = resource_tracker.getfd()
        self._fds.append(tracker_fd)
        prep_data = spawn.get_preparation_data(process_obj._name)
        fp = io.BytesIO()
        set_spawning_popen(self)
        try:
            reduction.dump(prep_data, fp)
            reduction.dump(process_obj, fp)
        finally:
            set_spawning_popen(None)
        parent_r = child_w = child_r = parent_w = None
        try:
            parent_r, child_w = os.pipe()
            child_r, parent_w = os.pipe()
            exe = spawn.get_executable()
            cmd = [exe, *util._args_from_interpreter_flags(), "-m", WORKER_MODULE,
                   "--multiprocessing-fork", f"tracker_fd={tracker_fd}",
                   f"pipe_handle={child_r}"]
            self._fds.extend([child_r, child_w])
            # the worker starts with SIGINT blocked (the mask survives exec) until it
            # ignores it: a Ctrl-C to the process group while it starts is the parent's
            # alone (a traceback from a half-started interpreter otherwise)
            mask = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
            try:
                self.pid = util.spawnv_passfds(exe, cmd, self._fds)
            finally:
                signal.pthread_sigmask(signal.SIG_SETMASK, mask)
            self.sentinel = parent_r
            with open(parent_w, "wb", closefd=False) as f:
                f.write(fp.getbuffer())
        finally:
            self.finalizer = util.Finalize(self, util.close_fds,
                                           [fd for fd in (parent_r, parent_w) if fd is not None])
            for fd in (child_r, child_w):
                if fd is not None:
                    os.close(fd)


class _Process(SpawnProcess):
    @staticmethod
    def _Popen(process_obj):
        return _Popen(process_obj)


class _Context(SpawnContext):
    Process = _Process


def local_pool(workers: int, engine: bool = True) -> cf.ProcessPoolExecutor:
    """A pool of ``workers`` eos worker processes (see the module docstring).

    ``engine``: start each worker's embedded engine before its first task (False for
    work without Prolog, such as the physics checks).
    """
    return cf.ProcessPoolExecutor(max_workers=max(1, workers), mp_context=_Context(),
                                  initializer=_start_worker, initargs=(os.getpid(), engine))


def kill_pool(pool: cf.Executor) -> None:
    """End a pool now: its queued tasks cancelled and, for a local pool, its workers
    SIGKILLed (a running episode is not waited for); a Dask executor's tasks are
    cancelled (its cluster is the caller's to close)."""
    processes = getattr(pool, "_processes", None)  # CPython's ProcessPoolExecutor: no public
    for process in list((processes or {}).values()):  # way to stop a running task
        try:
            process.kill()
        except (OSError, ValueError, AttributeError):
            pass
    if isinstance(pool, cf.ProcessPoolExecutor):
        pool.shutdown(wait=True, cancel_futures=True)
    else:
        pool.shutdown(wait=False)


def stream(pool: cf.Executor, call: Callable, tasks: list, on_reply: Callable, *,
           fail: Callable, take: Optional[Callable] = None, window: Optional[int] = None,
           renew: Optional[Callable] = None) -> cf.Executor:
    """Run ``call(task)`` for each of ``tasks`` on ``pool``; ``on_reply(reply)`` each reply.

    Parameters
    ----------
    pool : concurrent.futures.Executor
    call : callable
        Picklable; runs one task in a worker and returns its reply.
    tasks : list
    on_reply : callable
        Called with each reply, in this thread; it may return a list of further tasks,
        which are sent before the tasks still queued (their replies come here too).
    fail : callable
        ``fail(task, message)`` -> the reply of a task whose call raised in the pool
        (a Dask ``KilledWorker``, a local worker that died twice running it).
    take : callable, optional
        Asked just before a task is sent: a task it refuses is dropped, no reply.
    window : int, optional
        Tasks in flight at most (None: all at once).
    renew : callable, optional
        A new pool for a broken one (local pools); without it a broken pool's tasks
        are failed.

    Returns
    -------
    The pool in use at the end (``pool``, or its last renewal): the caller shuts it.
    If anything raises meanwhile (KeyboardInterrupt, say), the pool in use is ended
    first (:func:`kill_pool`).
    """
    queue = collections.deque(tasks)
    suspects: collections.deque = collections.deque()  # in flight when a pool broke
    attempts: dict = collections.Counter()  # by id(task): pool breaks while in flight
    inflight: dict = {}  # future -> (task, alone)

    def send(task, alone: bool) -> bool:
        try:
            inflight[pool.submit(call, task)] = (task, alone)
            return True
        except cf.BrokenExecutor:
            if renew is None:
                raise
            return False

    def fill() -> bool:
        """Send what the window admits; False if the pool is broken."""
        if suspects:  # one at a time, alone, until none is left
            if not inflight:
                task = suspects.popleft()
                if not send(task, True):
                    suspects.appendleft(task)
                    return False
            return True
        while queue and (window is None or len(inflight) < window):
            task = queue.popleft()
            if take is not None and not take(task):
                continue
            if not send(task, False):
                suspects.append(task)  # claimed, never run: it runs first on the new pool
                return False
        return True

    def handle(task, future) -> Optional[tuple]:
        """Hand on the reply of a finished future; the task if its pool broke."""
        try:
            reply = future.result()
        except cf.BrokenExecutor as error:
            if renew is not None:
                return task
            reply = fail(task, _message(error))
        except Exception as error:  # noqa: BLE001 - e.g. KilledWorker: an error reply
            reply = fail(task, _message(error))
        queue.extendleft(reversed(on_reply(reply) or ()))  # follow-ups first, in order
        return None

    try:
        intact = fill()
        while inflight or not intact:
            if intact:
                done, _ = cf.wait(inflight, return_when=cf.FIRST_COMPLETED)
            else:  # the pool is broken: every future of it ends now
                done, _ = cf.wait(inflight)
            lost = []
            for future in done:
                task, alone = inflight.pop(future)
                if handle(task, future) is not None:
                    lost.append((task, alone))
            if lost or not intact:
                for future in cf.wait(inflight)[0]:  # the rest of the broken pool's
                    task, alone = inflight.pop(future)
                    if handle(task, future) is not None:
                        lost.append((task, alone))
                for task, alone in lost:
                    attempts[id(task)] += 1
                    if alone and attempts[id(task)] >= 2:
                        reply = fail(task, "the worker died twice running it")
                        queue.extendleft(reversed(on_reply(reply) or ()))
                    else:
                        suspects.append(task)
                pool.shutdown(wait=True)
                pool = renew()
            intact = fill()
    except BaseException:  # a Ctrl-C, a full disk: stop what runs, queue nothing more
        kill_pool(pool)
        raise
    return pool


def run_local(call: Callable, tasks: list, jobs: int, on_reply: Callable, *, fail: Callable,
              take: Optional[Callable] = None, engine: bool = True, pool=None) -> None:
    """:func:`stream` on a local pool of ``min(jobs, len(tasks))`` workers
    (:func:`local_pool`, renewed if a worker dies; or ``pool``, the caller's, left
    open), :data:`PREFETCH` tasks in flight per worker; the pool is shut at the end."""
    workers = max(1, min(jobs, len(tasks)))
    first = pool if pool is not None else local_pool(workers, engine)
    last = stream(first, call, tasks, on_reply, fail=fail, take=take,
                  window=PREFETCH * workers, renew=lambda: local_pool(workers, engine))
    if last is not pool:
        last.shutdown(wait=True)


def _message(error: BaseException) -> str:
    return " ".join(f"{type(error).__name__}: {error}".split())[:2000]
