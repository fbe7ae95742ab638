"""Agents from outside the package: ``run_episode(agents_dir=...)``, ``eos run --agents-dir``.

A directory of Prolog files, each an agent (or a group) in the form of Listing 1 with
its sub-ratings declared by ``agents:extra_agent(Agent, Default, Opportunistic)``
(``prolog/extensions.pl``; ``examples/new_agent/`` holds one).
:func:`load_agents_dir` loads them into the process's engine and names the agents;
the episode then puts them after the thesis's agents on the IB's ``agents`` list, for
that run only.  A file that does not load, a directory without a declared agent and
an agent without ``pre/0``, ``rating/1`` or ``body/0`` are an
:class:`~eos_bridge.episode.scene.ArgumentError` naming ``agents_dir`` and the agent.
"""

from __future__ import annotations

import os
from pathlib import Path

from ..bridge import PrologError, Var, engine
from .scene import ArgumentError

__all__ = ["agents_dirs", "load_agents_dir", "load_agents_dirs"]


def agents_dirs(value) -> list:
    """``agents_dir`` (a path, or a list of paths, or None) as a list of directories.

    Raises
    ------
    eos_bridge.episode.scene.ArgumentError
        If an item is not a path to an existing directory.
    """
    if value is None:
        return []
    items = [value] if isinstance(value, (str, os.PathLike)) else value
    try:
        items = list(items)
    except TypeError:
        raise ArgumentError("agents_dir", f"must be a directory or a list of directories, "
                                          f"got {value!r}") from None
    out = []
    for item in items:
        if not isinstance(item, (str, os.PathLike)):
            raise ArgumentError("agents_dir", f"must be a directory, got {item!r}")
        path = Path(item)
        if not path.is_dir():
            raise ArgumentError("agents_dir", f"must be an existing directory, got {item} "
                                              f"({'a file' if path.exists() else 'no such path'})")
        out.append(path.resolve())
    return out


def load_agents_dir(directory) -> list:
    """Load every ``.pl`` file of ``directory``; returns the agents they declare.

    Raises
    ------
    eos_bridge.episode.scene.ArgumentError
        Naming ``agents_dir``, with the Prolog side's message (a file that printed
        errors while loading, no file, no declared agent, an agent missing a clause
        of Listing 1).
    """
    (path,) = agents_dirs(directory)
    try:
        (_, agents) = engine().once("extensions", "load_agent_dir", str(path), Var())
    except PrologError as error:
        raise ArgumentError("agents_dir", " ".join(str(error).split())) from None
    return list(agents)


def load_agents_dirs(value) -> list:
    """:func:`load_agents_dir` over ``agents_dir`` (one or a list); the agents in order."""
    agents = []
    for directory in agents_dirs(value):
        for agent in load_agents_dir(directory):
            if agent in agents:
                raise ArgumentError("agents_dir", f"declares the agent {agent} twice")
            agents.append(agent)
    return agents
