"""The bridge between SWI-Prolog and Python: the embedded engine and the foreign predicates.

Everything that crosses between the Prolog rules and the Python numeric core goes
through this room: :func:`engine` starts the process's one SWI-Prolog with the whole
EOS loaded, :meth:`Engine.call` runs a goal from Python, and the foreign predicates
(one table, ``_predicates.py``; :func:`register` adds one) run Python from Prolog.
"""

from ._engine import Engine, engine, prolog_dir
from ._foreign import Compound, PlString, PrologError, Var, register, registered
from ._swipl import pyswip_module

__all__ = ["Engine", "engine", "prolog_dir", "Var", "Compound", "PlString", "PrologError",
           "pyswip_module", "register", "registered"]
