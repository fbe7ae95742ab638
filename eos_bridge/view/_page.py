"""The viewer page: one HTML file with plotly.js and the episode's data inside.

The data document (``_data.py``, ``_jaw.py``) is JSON, gzip-compressed and
base64-encoded into the page; the page's script inflates it with the browser's
own ``DecompressionStream`` and draws with plotly.js, which is inlined from the
plotly package (:func:`plotly.offline.get_plotlyjs`).  Nothing is fetched when
the page opens.  A document whose page would grow past ``max_bytes`` keeps
every k-th cycle as a frame (the execution profile keeps them all), and the
page says so.
"""

from __future__ import annotations

import base64
import gzip
import html
import json
import math
import re
from pathlib import Path
from typing import Callable

from ..checks.paths import atomic_write

__all__ = ["MAX_BYTES", "ViewerUnavailable", "plotly_js", "render", "write_page"]

#: The largest page written by default (bytes); past it frames are sampled.
MAX_BYTES = 15_000_000

_TEMPLATE = Path(__file__).with_name("page.html")
_SCRIPT = Path(__file__).with_name("page.js")


class ViewerUnavailable(RuntimeError):
    """plotly is not installed (``pip install 'eos-bridge[view]'``)."""


def plotly_js() -> str:
    """plotly.js, minified, from the plotly package (the one deferred heavy import)."""
    try:
        from plotly.offline import get_plotlyjs
    except ImportError:
        raise ViewerUnavailable("the viewer needs plotly: pip install 'eos-bridge[view]' "
                                "(make setup installs it)") from None
    return get_plotlyjs()


def _encode(document: dict) -> str:
    text = json.dumps(document, separators=(",", ":"), allow_nan=False)
    packed = gzip.compress(text.encode("utf-8"), compresslevel=9, mtime=0)
    return base64.b64encode(packed).decode("ascii")


def render(document: dict, note: str, js: str, data: str | None = None) -> str:
    """The page's HTML for ``document``, with ``note`` shown under the title.

    ``data`` is the document already encoded (:func:`_encode`), if it is.
    """
    values = {"TITLE": html.escape(document.get("title", "EOS episode")),
              "NOTE": html.escape(note), "PLOTLY": js,
              "DATA": _encode(document) if data is None else data,
              "SCRIPT": _SCRIPT.read_text(encoding="utf-8")}
    # one pass over the template: a placeholder inside an inserted text stays as it is
    return re.sub(r"@(TITLE|NOTE|PLOTLY|DATA|SCRIPT)@", lambda m: values[m.group(1)],
                  _TEMPLATE.read_text(encoding="utf-8"))


def _note(document: dict, size: int) -> str:
    total, shown, stride = (document["cycles_total"], document["frames_shown"],
                            document["stride"])
    if stride == 1:
        kept = f"every one of its {total} cycles is a frame"
    else:
        kept = (f"{shown} of its {total} cycles are frames (every {stride}th, and the first "
                f"of each stage), to keep the page under {size / 1e6:.3g} MB; the execution "
                f"profile shows every cycle")
    return f"{kept}; the frames are stored gzip-compressed in this page."


def write_page(path, build: Callable[[int], dict], count: int, *,
               max_bytes: int = MAX_BYTES) -> dict:
    """Write the page of ``build(stride)`` to ``path``, atomically.

    ``build`` makes the data document keeping every ``stride``-th of ``count``
    cycles.  Stride 1 is tried first; if the page would exceed ``max_bytes``,
    the stride grows until it fits.

    Returns
    -------
    dict
        ``path``, ``bytes``, ``cycles``, ``frames``, ``stride``.
    """
    js = plotly_js()
    stride = 1
    while True:
        document = build(stride)
        data = _encode(document)
        page = render(document, _note(document, max_bytes), js, data)
        size = len(page.encode("utf-8"))
        if size <= max_bytes or stride >= count:
            break
        room = max_bytes - (size - len(data))      # what the frames may take
        if room <= 0:                              # not even one frame's worth
            stride = count
        else:                                      # the frames' size goes as 1/stride
            stride = min(count, max(stride + 1, math.ceil(stride * len(data) / room * 1.1)))
    atomic_write(path, page)
    return {"path": Path(path), "bytes": size, "cycles": document["cycles_total"],
            "frames": document["frames_shown"], "stride": document["stride"]}
