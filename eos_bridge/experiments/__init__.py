"""Many episodes: sweeps into the results store, and the reproduction of the thesis.

A sweep (:mod:`.sweep`) expands a spec (``specs/*.toml``) into episodes, runs the ones
the store (:mod:`.store`, SQLite) does not hold yet on local worker processes or a Dask
cluster (the one executor seam, ``_executor``), and records each result under a key of
its parameters, seed and model version.  :mod:`.reproduce` runs the thesis's
experiments that way, :mod:`.findings` judges each of the thesis's findings against
them, and :mod:`.report` (with the sections on the named readings, :mod:`.readings`, on
grasp quality, :mod:`.quality_report`, and on closure acceptance, :mod:`.closure_report`)
writes the report beside the thesis's tables.
"""

from .quality_report import PHYSICS_SCOPES
from .reproduce import ABLATIONS, DEFAULT_SEEDS, EXPERIMENTS, OPTIONAL_EXPERIMENTS
from .store import Store, StoreError, StoreFull, episode_key, model_version
from .sweep import Spec, SpecError, SweepInterrupted, load_spec, run_sweep, shipped_specs

__all__ = ["run_sweep", "load_spec", "shipped_specs", "Spec", "SpecError", "SweepInterrupted",
           "Store", "StoreError", "StoreFull", "episode_key", "model_version",
           "EXPERIMENTS", "OPTIONAL_EXPERIMENTS", "ABLATIONS", "DEFAULT_SEEDS",
           "PHYSICS_SCOPES"]
