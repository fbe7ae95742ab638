"""The open constants of ``prolog/params.pl``: which one decides which finding.

The thesis leaves many constants open (design.md §8): each "assumed" entry of
``prolog/params.pl`` that a run of the multi-fingered hand reaches, Table 7's lost
default sub-ratings among them.  This room holds what measures and fits them:

* :data:`OPEN_CONSTANTS`, each open constant with the range its text allows;
* ``eos sensitivity SPEC.toml`` (:func:`run_sensitivity`): Morris screening (SALib)
  of the open constants a spec names against every finding's score (the share of
  seeds at which it holds), the episodes run on the sweep store and its workers (or a
  Dask cluster), written as a table and a figure.

* ``eos calibrate SPEC.toml`` (:func:`run_calibration`): an Optuna fit of the open
  constants a spec names to the training findings (:data:`eos_bridge.experiments.findings.TRAINING`)
  only, never a held-out one, its study on SQLite (an interrupted fit resumes), its
  episodes on the sweep store and its workers; it writes a named calibration;
* named calibrations (:func:`load_calibration`): a params file of overrides, selected
  by ``--calibration NAME|FILE`` in ``eos run``, ``eos sweep`` and ``eos reproduce``.
"""

from ..episode.calibrations import (apply_to_spec, load_calibration, named_calibrations,
                                    with_calibration)
from ._calibrate import (TRAINING_EXPERIMENTS, CalibrationSpec, StudyMismatch,
                         check_calibration, check_study, load_calibration_spec, objective,
                         parse_calibration_spec, run_calibration, shipped_specs,
                         training_scores)
from ._morris import check_sensitivity, run_sensitivity
from ._open import OPEN_CONSTANTS, open_overrides
from ._spec import SensitivitySpec, check_workers, load_sensitivity_spec

__all__ = ["OPEN_CONSTANTS", "open_overrides", "SensitivitySpec", "load_sensitivity_spec",
           "run_sensitivity", "check_sensitivity", "check_workers", "load_calibration",
           "with_calibration", "apply_to_spec", "named_calibrations", "CalibrationSpec",
           "TRAINING_EXPERIMENTS", "load_calibration_spec", "parse_calibration_spec",
           "shipped_specs", "training_scores", "objective", "run_calibration", "check_calibration",
           "check_study", "StudyMismatch"]
