"""eos-bridge: the Enhanced Opportunistic System for grasping (Ordean, 1997).

The agents, their pre-conditions and the controller are SWI-Prolog rules on an
information board (``prolog/``); the numbers (kinematics, contact, EP1, active
closure) are Python (:mod:`eos_bridge.sim`), reached from Prolog through foreign
predicates (:mod:`eos_bridge.bridge`).
:func:`eos_bridge.bridge.engine` starts the embedded Prolog; :func:`run_episode`
runs one episode (:mod:`eos_bridge.episode.api`) from the initial condition of
:func:`initial_scene` (:mod:`eos_bridge.episode.scene`).  Each subpackage is a room
with one concern (episode, experiments, quality, plot, view, cli, ...); each imports only
the rooms below it (docs/architecture.md draws them; tests/test_layout.py checks it).
"""

__version__ = "0.1.0"

__all__ = ["__version__", "run_episode", "Episode", "initial_scene", "Scene"]

_LAZY = {"run_episode": "episode", "Episode": "episode", "initial_scene": "episode", "Scene": "episode"}


def __getattr__(name: str):
    """``eos_bridge.run_episode`` and friends, imported on first use (PEP 562).

    Importing the package stays light (no numpy, no Prolog), so that the ``eos``
    command is inside its own Ctrl-C handling before anything heavy loads.
    """
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f"module 'eos_bridge' has no attribute {name!r}")
    from importlib import import_module

    value = getattr(import_module(f".{module}", __name__), name)
    globals()[name] = value
    return value


def __dir__() -> list:
    return sorted(set(globals()) | set(__all__))
