"""One episode of the EOS: its scene, its overrides, its run and its result.

:func:`run_episode` starts (or reuses) the embedded Prolog, asserts the initial
condition that :func:`initial_scene` builds (Section 5.1 and the scenes of Chapter 5),
applies the named settings and constants a user overrides (checked by
:func:`validate_overrides` before anything runs), runs the controller to its end and
returns an :class:`Episode`: the outcome, the stages' cycles, the trace and the final
grasp.  :func:`load_agents_dir` adds agents of a user's own; :func:`run_script` runs a
Prolog script against the same engine.
"""

from .api import AGENTS, JSON_KEYS, OUTCOMES, Episode, run_episode, validate_run
from .calibrations import load_calibration, named_calibrations, with_calibration
from .extensions import agents_dirs, load_agents_dir, load_agents_dirs
from .learned import Context, check_table
from .overrides import param_defaults, parse_param, setting_values, validate_overrides
from .scene import CASES, SHAPES, Scene, initial_scene, object_term, positions
from .script import interactive, run_script

__all__ = ["run_episode", "Episode", "validate_run", "OUTCOMES", "AGENTS", "JSON_KEYS",
           "agents_dirs", "load_agents_dir", "load_agents_dirs",
           "param_defaults", "setting_values", "validate_overrides", "parse_param",
           "Scene", "initial_scene", "positions", "object_term", "CASES", "SHAPES",
           "run_script", "interactive", "load_calibration", "named_calibrations",
           "with_calibration", "Context", "check_table"]
