"""eos-bridge: the Enhanced Opportunistic System for grasping (Ordean, 1997).

The agents, their pre-conditions and the controller are SWI-Prolog rules on an
information board (``prolog/``); the numbers (kinematics, contact, EP1, active
closure) are Python (:mod:`eos_bridge.sim`), reached from Prolog through foreign
predicates (:mod:`eos_bridge.foreign`, :mod:`eos_bridge.predicates`).
:func:`eos_bridge.engine.engine` starts the embedded Prolog.
"""

__version__ = "0.1.0"
