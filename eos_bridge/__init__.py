"""eos-bridge: the Enhanced Opportunistic System for grasping (Ordean, 1997).

The agents, their pre-conditions and the controller are SWI-Prolog rules on an
information board (``prolog/``); the numbers (kinematics, contact, EP1, active
closure) are Python (:mod:`eos_bridge.sim`), reached from Prolog through foreign
predicates (:mod:`eos_bridge.foreign`, :mod:`eos_bridge.predicates`).
:func:`eos_bridge.engine.engine` starts the embedded Prolog; :func:`run_episode`
runs one episode (:mod:`eos_bridge.api`) from the initial condition of
:func:`initial_scene` (:mod:`eos_bridge.scene`).
"""

__version__ = "0.1.0"

from .api import Episode, run_episode  # noqa: E402  (after __version__: cli imports it)
from .scene import Scene, initial_scene  # noqa: E402

__all__ = ["__version__", "run_episode", "Episode", "initial_scene", "Scene"]
