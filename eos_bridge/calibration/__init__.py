"""The open constants of ``prolog/params.pl``: which one decides which finding.

The thesis leaves many constants open (design.md §8): each "assumed" entry of
``prolog/params.pl`` that a run of the multi-fingered hand reaches, Table 7's lost
default sub-ratings among them.  This room holds what measures and fits them:

* :data:`OPEN_CONSTANTS`, each open constant with the range its text allows;
* ``eos sensitivity SPEC.toml`` (:func:`run_sensitivity`): Morris screening (SALib)
  of the open constants a spec names against every finding's score (the share of
  seeds at which it holds), the episodes run on the sweep store and its workers (or a
  Dask cluster), written as a table and a figure.

A fit (``eos calibrate``, Optuna) belongs here too; it fits the training findings
(:data:`eos_bridge.findings.TRAINING`) only, never a held-out one.
"""

from ._open import OPEN_CONSTANTS, open_overrides
from ._spec import SensitivitySpec, load_sensitivity_spec
from ._morris import add_commands, main_sensitivity, run_sensitivity

__all__ = ["OPEN_CONSTANTS", "open_overrides", "SensitivitySpec", "load_sensitivity_spec",
           "run_sensitivity", "main_sensitivity", "add_commands"]
