"""A scheduler's address: checked before anything runs, reached within a few seconds."""

from __future__ import annotations

import re

__all__ = ["CONNECT_TIMEOUT", "ClusterError", "check_address", "connect"]

#: Seconds to wait for a scheduler given by its address (Dask's own default is 30).
CONNECT_TIMEOUT = 5.0

#: The protocols a scheduler's address may name.
PROTOCOLS = ("tcp", "tls")

_TLS_KEYS = ("distributed.comm.tls.ca-file", "distributed.comm.tls.client.cert")


class ClusterError(Exception):
    """A cluster that cannot be used: a bad address, or one that does not answer."""


def check_address(text: str) -> str:
    """``text`` as a scheduler address (``tcp://`` added to a bare ``HOST:PORT``).

    Raises
    ------
    ClusterError
        For a protocol other than tcp and tls, a missing host or a port out of
        1..65535, or ``tls://`` without Dask's TLS settings for the client.
    """
    shown = text if len(text) <= 60 else text[:57] + "..."
    address = text.strip()
    protocol, sep, rest = address.partition("://")
    if not sep:
        protocol, rest = "tcp", address
    if protocol not in PROTOCOLS:
        raise ClusterError(f"--scheduler: unknown protocol {protocol!r} in {shown!r}; give "
                           "local:N, tcp://HOST:PORT or tls://HOST:PORT")
    match = re.fullmatch(r"(\[[0-9a-fA-F:.]+\]|[A-Za-z0-9_.-]+):([0-9]{1,5})", rest)
    if match is None or not 1 <= int(match.group(2)) <= 65535:
        raise ClusterError(f"--scheduler must be local:N or {protocol}://HOST:PORT with a port "
                           f"from 1 to 65535, got {shown!r}")
    if protocol == "tls":
        import dask

        missing = [key for key in _TLS_KEYS if not dask.config.get(key, None)]
        if missing:
            raise ClusterError(f"--scheduler {shown}: a tls:// scheduler needs Dask's TLS "
                               f"settings for the client ({', '.join(missing)} unset; see "
                               "docs/sweeps.md)")
    return f"{protocol}://{rest}"


def connect(address: str, timeout: float = CONNECT_TIMEOUT):
    """A ``distributed.Client`` of the scheduler at ``address`` (checked first).

    Raises
    ------
    ClusterError
        If the address is bad or no scheduler answers within ``timeout`` seconds.
    """
    from distributed import Client

    address = check_address(address)
    try:
        return Client(address, timeout=timeout)
    except (OSError, ValueError, TypeError) as error:  # TimeoutError is an OSError
        reason = " ".join(str(error).split()) or type(error).__name__
        if len(reason) > 160:
            reason = reason[:157] + "..."
        raise ClusterError(f"--scheduler {address}: no Dask scheduler answered within "
                           f"{timeout:g} s ({reason})") from None
