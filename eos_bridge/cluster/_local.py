"""``--scheduler local:N``: a cluster on this machine that admits the sweep alone."""

from __future__ import annotations

import logging

from distributed import Client, Nanny, Scheduler, SpecCluster, Worker
from distributed.security import Security
from distributed.worker_memory import parse_memory_limit

__all__ = ["local_cluster"]


def _no_http(node, routes) -> None:
    # Dask's nodes always listen for HTTP (the dashboard's port 8787 on the scheduler,
    # a random one on each worker: /info, /json, metrics, a proxy), even with
    # dashboard_address=None and a TLS comm; nothing in their configuration turns it
    # off.  The routes are kept (a node may add to them) but never served.
    from distributed.http.routing import RoutingApplication

    node.http_application = RoutingApplication(routes)


class QuietScheduler(Scheduler):
    """A Dask scheduler that opens no HTTP port (see :func:`local_cluster`)."""

    def start_http_server(self, routes, dashboard_address, default_port=0, ssl_options=None):
        _no_http(self, routes)


class QuietWorker(Worker):
    """A Dask worker that opens no HTTP port (see :func:`local_cluster`)."""

    def start_http_server(self, routes, dashboard_address, default_port=0, ssl_options=None):
        _no_http(self, routes)


def local_cluster(n_workers: int):
    """``(client, cluster)``: ``n_workers`` one-thread worker processes on 127.0.0.1.

    Dask's ``LocalCluster`` as a ``SpecCluster`` spelled out (``LocalCluster``
    cannot take another scheduler class), with two changes that make it admit no
    one but this process: every connection is TLS with a certificate made for this
    run (``Security.temporary()``: the key stays in this process and its workers,
    and the scheduler requires the client's certificate, so another user of the
    machine who finds the port is refused), and neither the scheduler nor the
    workers open an HTTP port (:class:`QuietScheduler`, :class:`QuietWorker`).
    """
    security = Security.temporary()
    common = {"host": "127.0.0.1", "protocol": "tls", "security": security,
              "dashboard": False, "dashboard_address": None}
    scheduler = {"cls": QuietScheduler, "options": dict(common, port=0)}
    worker = {"cls": Nanny, "options": dict(
        common, nthreads=1, worker_class=QuietWorker, silence_logs=logging.ERROR,
        memory_limit=parse_memory_limit("auto", 1, n_workers,
                                        logger=logging.getLogger("distributed")))}
    cluster = SpecCluster(scheduler=scheduler, workers={i: worker for i in range(n_workers)},
                          worker=worker, security=security, silence_logs=logging.ERROR,
                          name="eos-sweep")
    try:
        return Client(cluster, security=security), cluster
    except BaseException:
        cluster.close()
        raise
