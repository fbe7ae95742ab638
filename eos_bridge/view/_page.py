"""The viewer page: one HTML file with plotly.js and the episode's data inside.

The data document (``_data.py``, ``_jaw.py``) is JSON, gzip-compressed and
base64-encoded into the page; the page's script inflates it with the browser's
own ``DecompressionStream`` and draws with plotly.js.  The plotly.js inlined is
its gl3d partial bundle (``plotly-gl3d.min.js`` beside this file, which ``make
setup`` installs from the npm registry at the version and sha512 of
``package-lock.json``): it has the trace types the page draws and is a third of
the full bundle's size, so that the page opens in half the time.  Without it
(or for a profile drawn with ``scattergl``, which it lacks), the page inlines
the plotly package's full bundle (:func:`plotly.offline.get_plotlyjs`).
Nothing is fetched when the page opens.  A document whose page would grow past ``max_bytes`` keeps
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

__all__ = ["MAX_BYTES", "GL_PROFILE", "ViewerUnavailable", "plotly_js", "render", "write_page"]

#: The largest page written by default (bytes); past it frames are sampled.
MAX_BYTES = 15_000_000

#: A profile of more cycles than this is drawn with plotly's ``scattergl`` (page.js
#: says the same number), which only the full bundle has.
GL_PROFILE = 5000

_TEMPLATE = Path(__file__).with_name("page.html")
_SCRIPT = Path(__file__).with_name("page.js")
_BUNDLE = Path(__file__).with_name("plotly-gl3d.min.js")


class ViewerUnavailable(RuntimeError):
    """plotly is not installed (``pip install 'eos-bridge[view]'``)."""


def plotly_js(profile_cycles: int = 0) -> tuple[str, str]:
    """plotly.js, minified, for a page whose profile has ``profile_cycles`` marks.

    Returns ``(script, bundle)``: ``bundle`` is ``"gl3d"`` for the partial
    bundle beside this module, ``"full"`` for the plotly package's, taken when
    the partial one is not installed or the profile needs ``scattergl``.
    """
    try:                                            # the one deferred heavy import
        from plotly.offline import get_plotlyjs
    except ImportError:
        raise ViewerUnavailable("the viewer needs plotly: pip install 'eos-bridge[view]' "
                                "(make setup installs it)") from None
    if profile_cycles <= GL_PROFILE and _BUNDLE.is_file():
        return _BUNDLE.read_text(encoding="utf-8"), "gl3d"
    return get_plotlyjs(), "full"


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


def _note(document: dict, size: int, bundle: str) -> str:
    total, shown, stride = (document["cycles_total"], document["frames_shown"],
                            document["stride"])
    if stride == 1:
        kept = f"every one of its {total} cycles is a frame"
    else:
        kept = (f"{shown} of its {total} cycles are frames (every {stride}th, and the first "
                f"of each stage), to keep the page under {size / 1e6:.3g} MB; the execution "
                f"profile shows every cycle")
    note = f"{kept}; the frames are stored gzip-compressed in this page."
    if bundle == "full" and len(document["profile"]["cycle"]) <= GL_PROFILE:
        note += (" It holds plotly.js's full bundle, as the gl3d one is not installed "
                 "(make setup), and opens slower.")
    return note


def write_page(path, build: Callable[[int], dict], count: int, *,
               max_bytes: int = MAX_BYTES) -> dict:
    """Write the page of ``build(stride)`` to ``path``, atomically.

    ``build`` makes the data document keeping every ``stride``-th of ``count``
    cycles.  Stride 1 is tried first; if the page would exceed ``max_bytes``,
    the stride grows until it fits.

    Returns
    -------
    dict
        ``path``, ``bytes``, ``cycles``, ``frames``, ``stride``, ``plotly`` (the
        bundle inlined, ``"gl3d"`` or ``"full"``).
    """
    stride = 1
    while True:
        document = build(stride)
        js, bundle = plotly_js(len(document["profile"]["cycle"]))
        data = _encode(document)
        page = render(document, _note(document, max_bytes, bundle), js, data)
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
            "frames": document["frames_shown"], "stride": document["stride"], "plotly": bundle}
