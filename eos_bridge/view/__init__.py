"""The episode viewer: one self-contained HTML page to scrub through a run.

:func:`write_view` writes the page of a hand episode (from an
:class:`eos_bridge.episode.api.Episode` or a trace's entries, ``eos view TRACE.jsonl``,
``eos run --view``), :func:`write_jaw_view` that of a jaw-gripper run
(``eos jaw --view``).  The page shows the scene at the current cycle (the
hand's links, the wrist, the true and the estimated objects, the contacts, the
grasp triangle; or the disc, its pins and the face), a cycle slider with
play/pause, steps and the arrow keys, the execution profile of Figure 26 with
a cursor (a click on a mark jumps to its cycle), and every agent's ratings at
that cycle.  plotly.js is inlined, so the page opens offline: its gl3d
partial bundle, which ``make setup`` installs from the npm registry, or else
the full bundle of the plotly package (the ``view`` extra); the data is stored
compressed, and a run whose page would pass :data:`MAX_BYTES` is sampled, as
the page says.
"""

from ._data import TraceError, check_entries, hand_document
from ._jaw import jaw_document
from ._page import MAX_BYTES, ViewerUnavailable
from ._write import read_trace_file, write_jaw_view, write_view

__all__ = ["write_view", "write_jaw_view", "read_trace_file", "hand_document", "jaw_document",
           "check_entries", "TraceError", "ViewerUnavailable", "MAX_BYTES"]
