"""Reading a trace file and writing the pages (atomically, checked first)."""

from __future__ import annotations

import json
import os
from pathlib import Path

from ..checks.limits import clip
from ._data import TraceError, check_entries, hand_document
from ._jaw import jaw_document
from ._page import MAX_BYTES, write_page

__all__ = ["read_trace_file", "write_view", "write_jaw_view"]


def read_trace_file(path) -> list:
    """The entries of a JSON-lines trace (``eos run --trace``), checked.

    Raises
    ------
    TraceError
        If the file is missing, unreadable, not JSON lines, or not a trace of
        hand episodes; the message names the file and the line.
    """
    name = clip(os.fspath(path))
    target = Path(path)
    if not target.exists():
        raise TraceError(f"{name} does not exist")
    if target.is_dir():
        raise TraceError(f"{name} is a directory, not a trace file")
    entries = []
    try:
        with open(target, encoding="utf-8") as lines:
            for number, line in enumerate(lines, start=1):
                if not line.strip():
                    continue
                try:
                    entries.append(json.loads(line))
                except json.JSONDecodeError:
                    raise TraceError(f"{name} is not a trace: line {number} is not JSON") \
                        from None
    except UnicodeDecodeError:
        raise TraceError(f"{name} is not a trace: it is not UTF-8 text") from None
    except OSError as error:
        raise TraceError(f"{name} cannot be read: {error.strerror or error}") from None
    if not entries:
        raise TraceError(f"{name} is not a trace: it is empty")
    try:
        return check_entries(entries, where=name)
    except TraceError as error:
        raise TraceError(f"{error} (not a trace of eos run)") from None


def _title(episode) -> str:
    cfg = getattr(episode, "config", None) or {}
    scene = cfg.get("case") or cfg.get("shape") or "episode"
    radius = cfg.get("radius")
    what = f"{scene} r={radius:g}" if isinstance(radius, (int, float)) else str(scene)
    outcome = getattr(episode, "outcome", "")
    total = (getattr(episode, "cycles", None) or {}).get("total")
    return f"EOS: {what}, seed {cfg.get('seed')}: {outcome} after {total} cycles"


def write_view(source, path, *, title=None, max_bytes: int = MAX_BYTES) -> dict:
    """Write the viewer page of a hand episode to ``path`` (one HTML file, atomically).

    Parameters
    ----------
    source : Episode or list of dict
        An :class:`eos_bridge.episode.api.Episode` with its trace, or trace entries.
    path : str or Path
        The HTML file.
    title : str, optional
    max_bytes : int
        The page's largest size; past it, frames are sampled (every k-th cycle).

    Returns
    -------
    dict
        ``path``, ``bytes``, ``cycles``, ``frames``, ``stride``.
    """
    if isinstance(source, list):
        entries, config, objects = source, None, None
        title = title or f"EOS episode: {len(entries)} cycles"
    else:
        entries = getattr(source, "trace", None)
        if not entries:
            raise ValueError("the episode kept no trace to view: run it with trace=True "
                             "(and detail=True for the sub-ratings)")
        config, objects = source.config, source.objects
        title = title or _title(source)
    entries = check_entries(entries)
    return write_page(path, lambda stride: hand_document(
        entries, title=title, config=config, objects=objects, stride=stride),
        len(entries), max_bytes=max_bytes)


def write_jaw_view(run, path, *, title=None, max_bytes: int = MAX_BYTES) -> dict:
    """Write the viewer page of a jaw-gripper run (:class:`eos_bridge.jaw.gripper.JawRun`)."""
    if not run.trace:
        raise ValueError("the run kept no trace to view")
    return write_page(path, lambda stride: jaw_document(run, stride=stride, title=title or ""),
                      len(run.trace), max_bytes=max_bytes)
