"""The Dask side of ``eos sweep --scheduler``: whom a cluster admits, and how it is reached.

A Dask cluster runs whatever code its clients send, so the local cluster of
``--scheduler local:N`` (:func:`local_cluster`) admits no one but the sweep that
started it: its scheduler, nannies and workers listen on 127.0.0.1 with Dask's TLS
and a certificate made for the run (``Security.temporary()``, which requires the
client's certificate too), and none of them opens an HTTP port (no dashboard, no
``/info`` or metrics).  A running cluster given by its address (:func:`connect`)
is checked first (:func:`check_address`: ``tcp://``, ``tls://`` with Dask's TLS
settings, or ``HOST:PORT``) and reached within :data:`CONNECT_TIMEOUT` seconds; any
failure is a :class:`ClusterError` of one line.  On each worker the engine runs on
one thread of its own (:func:`on_engine_thread`), detached from Prolog when the
worker closes (:class:`EngineTeardown`).  ``distributed`` is imported here alone,
when a cluster is asked for (:data:`_DEFERRED`).
"""

from ._connect import CONNECT_TIMEOUT, ClusterError, check_address, connect

#: The names that need ``distributed`` (about 0.8 s to import), by their module: loaded
#: on first use, so that a sweep on local worker processes never imports it.
_DEFERRED = {"EngineTeardown": "_engine", "on_engine_thread": "_engine",
             "stop_engine_thread": "_engine", "local_cluster": "_local"}


def __getattr__(name):
    if name in _DEFERRED:
        import importlib

        return getattr(importlib.import_module(f"{__name__}.{_DEFERRED[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")

__all__ = ["CONNECT_TIMEOUT", "ClusterError", "EngineTeardown", "check_address", "connect",
           "local_cluster", "on_engine_thread", "stop_engine_thread"]
