"""The control basis of seed 002 (Coelho, Grupen et al.) beside the EOS.

A grasp forms as a closed-loop response to contact feedback: Φ1 moves the contacts
downhill on the squared wrench residual ε_w, and the trace of (ε_w, ε̇_w), its
*haptic model*, tells objects apart and predicts the grasp's friction need μ0.  The
supervisor composing the controllers is Prolog (``prolog/haptic/supervisor.pl``),
its constants ``prolog/haptic/params.pl``; this room holds the numbers
(``_core``: planar objects, ε_w, Φ1, μ0), the trials, the models, their store, the
figures and the reproduction of the seed's Tables 5-7 (``eos haptic``).
See docs/haptic.md.
"""

from ._api import (build_model, build_models, compensation_study, figure20_lines, figure20_run,
                   grasp_trial, initial_contacts, recognise, trials_per_second)
from ._beside import beside_eos
from ._core import (Arc, Contact, Line, Shape, circle, force_closure, leaf, mu0, polygon,
                    regular_polygon, rounded_polygon, two_lobes)
from ._model import Grid, Model, Recogniser, equilibrium_clusters, similarity
from ._objects import CANDIDATES, FIGURE11, OBJECTS, PRISMS, describe, shape
from ._plot import phase_plane, phase_planes
from ._reproduce import reproduce
from ._store import HapticStore
from ._trial import TrialResult, params

__all__ = [
    "grasp_trial", "build_model", "build_models", "recognise", "figure20_run",
    "figure20_lines", "compensation_study", "beside_eos", "reproduce",
    "trials_per_second", "initial_contacts",
    "Arc", "Contact", "Line", "Shape", "force_closure", "mu0", "polygon", "regular_polygon",
    "rounded_polygon", "circle", "two_lobes", "leaf",
    "Grid", "Model", "Recogniser", "equilibrium_clusters", "similarity",
    "CANDIDATES", "FIGURE11", "OBJECTS", "PRISMS", "shape", "describe",
    "phase_plane", "phase_planes", "HapticStore", "TrialResult", "params",
]
