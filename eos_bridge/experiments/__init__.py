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

from ._executor import local_pool, run_local
from .quality_report import PHYSICS_SCOPES
from .reproduce import ABLATIONS, DEFAULT_SEEDS, EXPERIMENTS, OPTIONAL_EXPERIMENTS
from .store import (Store, StoreError, StoreFull, episode_key, iter_export, model_version,
                    parse_where, select)
from .sweep import (Spec, SpecError, SweepInterrupted, cluster_client, load_spec,
                    load_spec_table, parse_spec, run_sweep, run_tasks, shipped_specs,
                    spec_tasks)

__all__ = ["run_sweep", "run_tasks", "load_spec", "load_spec_table", "parse_spec",
           "shipped_specs", "spec_tasks", "cluster_client", "Spec", "SpecError",
           "SweepInterrupted", "Store", "StoreError", "StoreFull", "episode_key",
           "model_version", "parse_where", "select", "iter_export",
           "EXPERIMENTS", "OPTIONAL_EXPERIMENTS", "ABLATIONS", "DEFAULT_SEEDS",
           "PHYSICS_SCOPES", "local_pool", "run_local"]
