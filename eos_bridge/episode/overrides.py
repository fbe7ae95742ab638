"""Overrides of ``prolog/params.pl`` for one run (``params=`` in the API, ``--param``).

Every constant of the EOS lives in ``prolog/params.pl``.  An experiment may change
some of them for one episode, e.g. ``{"ep1_noise": 0}`` for the noise-free ablation,
without editing the file: :func:`validate_overrides` checks each name against the
constants the engine has loaded and each value against the kind of the constant's own
value, and :func:`override_terms` builds the ``params`` entry of ``eos:episode/2``'s
setup, which ``params:set_overrides/1`` puts in force for that run only.

Kinds: a number takes any finite real (not a bool; an integer within 64 bits); an
atom takes a ``str``; a list takes a list of the same length whose items are of the
items' kinds; a list of ``Key-Value`` pairs (``default_sub_rating``) takes a dict with exactly its keys.
"""

from __future__ import annotations

import json
import math
import numbers
from typing import Any, Mapping

from ..bridge import Compound, Var, engine
from ..checks.limits import INT64_MAX, INT64_MIN, ArgumentError

__all__ = ["param_defaults", "setting_values", "validate_overrides", "override_terms",
           "parse_param"]

_DEFAULTS: dict = {}
_SETTINGS: dict = {}

_UNIT = (0.0, 1.0, False)      # a rating, a weight, a factor, a confidence, a fraction
_LENGTH = (0.0, 1000.0, True)  # a length of the hand, in units: above 0, 25 wrists at most
_ANGLE = (0.0, 90.0, True)     # a joint step, in degrees

#: The range of every number a constant of ``params.pl`` holds, ``(low, high, above)``
#: (``above``: strictly above ``low``), checked on every override before anything runs
#: (a list's or a dict's numbers each).  Every number-valued constant has a row (a test
#: checks it); the defaults lie in their ranges.  The ranges are what keeps the model
#: meaningful, not the thesis's values: a rating outside [0, 1] breaks Equation (2),
#: a negative friction or noise makes no sense, a step of 0 never moves.
RANGES = {
    "wrist_radius": _LENGTH, "org_f1": (-1000.0, 1000.0, False),
    "org_f2": (-1000.0, 1000.0, False), "org_f3": (-1000.0, 1000.0, False),
    "f1_links": _LENGTH, "f2_links": _LENGTH, "f3_links": _LENGTH,
    "weight": _UNIT, "learned_unseen": _UNIT, "probe_radius": _LENGTH, "ep1_roll": _LENGTH,
    "ep1_noise": (0.0, 10.0, False), "r_max": (0.0, 1e6, True), "sphere_ratio": (1.0, 100.0, False),
    "default_sub_rating": _UNIT, "initial_opportunistic": _UNIT, "finger_keep_going": _UNIT,
    "finger_decay": _UNIT, "wrist_raise": _UNIT, "wrist_decay": _UNIT, "ep1_decay": _UNIT,
    "ep3_stimulate": _UNIT, "ep3_start": _UNIT, "orientation_start": _UNIT,
    "end_trigger": _UNIT, "joint_step": _ANGLE, "grasp_joint_step": _ANGLE,
    "joint_back_step": _ANGLE, "joint_limit": (0.0, 180.0, True), "wrist_step": _LENGTH,
    "grasp_wrist_step": _LENGTH, "much_more": (0.0, 360.0, False),
    "centre_tolerance": (0.0, 1000.0, False), "ep1_step": _LENGTH,
    "max_overlap": (0.0, 1000.0, False), "centre_offset": (0.0, 1000.0, False),
    "wrist_push": (-1000.0, 1000.0, False), "confidence_contact": _UNIT,
    "confidence_reading": _UNIT, "confidence_goal": _UNIT, "radius_match": _UNIT,
    "foreign_tolerance": _UNIT, "mu": (0.0, 10.0, False), "max_opening": _LENGTH,
    "graspable_margin": _UNIT, "closure_epsilon": (0.0, 1.0, True),
    "closure_physics_checks": (0, 10_000, False), "tip_decay": _UNIT, "tip_start": _UNIT,
    "jaw_pins": (0.0, 360.0, False), "jaw_default_sub_rating": _UNIT, "jaw_weight": _UNIT,
    "jaw_opportunistic_sub_rating": _UNIT, "jaw_rstep": (0.0, 360.0, True),
    "jaw_rotary_max": (0.0, 3600.0, True), "jaw_max_cycles": (1, 10_000_000, False),
    "jaw_goal": (0, 100, False), "jaw_edge_band": (0.0, 10.0, True),
    "jaw_vertical": (0.0, 10.0, True), "stansfield_span": (0.0, 10_000.0, True),
    "stansfield_large_enough": (0.0, 10_000.0, True),
    "stansfield_sense_angle": (0.0, 180.0, False),
    "stansfield_part_elongation": (1.0, 1000.0, False),
}


def _numbers(value):
    if isinstance(value, dict):
        value = list(value.values())
    if isinstance(value, (list, tuple)):
        for item in value:
            yield from _numbers(item)
    elif isinstance(value, numbers.Real) and not isinstance(value, bool):
        yield value


def _in_range(name: str, value) -> None:
    """ArgumentError unless every number of ``value`` lies in ``RANGES[name]``."""
    low, high, above = RANGES.get(name, (None, None, False))
    if low is None:
        return
    for x in _numbers(value):
        if not (low < x <= high if above else low <= x <= high):
            what = f"above {low:g} and at most {high:g}" if above else \
                f"from {low:g} to {high:g}"
            each = "" if isinstance(value, numbers.Real) else "each number of "
            raise ArgumentError("params", f"{name}: {each}the value must be {what}, "
                                          f"got {_show(value)}")


def param_defaults() -> dict:
    """Every constant of ``params.pl`` as ``{name: value}`` (pairs as dicts); starts the engine."""
    if not _DEFAULTS:
        (pairs,) = engine().once("params", "param_defaults", Var())
        for pair in pairs:
            name, value = pair.args
            _DEFAULTS[name] = _plain(value)
    return _DEFAULTS


def setting_values() -> dict:
    """The named settings of ``params.pl`` as ``{name: (default, *others)}``; starts the engine.

    A named setting is a constant that chooses between readings of the thesis
    (``params:setting_values/2``); an override must give one of its values.
    """
    if not _SETTINGS:
        (pairs,) = engine().once("params", "setting_pairs", Var())
        for pair in pairs:
            name, values = pair.args
            _SETTINGS[str(name)] = tuple(str(v) for v in values)
    return _SETTINGS


def _is_pair(value) -> bool:
    return isinstance(value, Compound) and value.name == "-" and len(value.args) == 2


def _plain(value):
    """A Prolog value as Python: a non-empty list of pairs becomes a dict."""
    if isinstance(value, list) and value and all(_is_pair(v) for v in value):
        return {str(v.args[0]): _plain(v.args[1]) for v in value}
    if isinstance(value, list):
        return [_plain(v) for v in value]
    return value


def _show(value) -> str:
    text = json.dumps(value) if not isinstance(value, str) else value
    return text if len(text) <= 60 else text[:57] + "..."


def _check(name: str, default, value, where: str):
    """``value`` converted to the kind of ``default``; ArgumentError otherwise."""
    bad = ArgumentError("params", f"{where} must be like {_show(default)}, got {_show(value)}")
    if isinstance(default, bool):  # never in params.pl, but keep bools out of numbers
        raise bad
    if isinstance(default, numbers.Real):
        if isinstance(value, bool) or not isinstance(value, numbers.Real):
            raise bad
        try:
            finite = math.isfinite(float(value))
        except OverflowError:  # an int beyond the doubles
            finite = False
        if not finite or (isinstance(value, numbers.Integral)
                          and not INT64_MIN <= int(value) <= INT64_MAX):
            raise ArgumentError("params", f"{where} must be a finite number (an integer within "
                                          f"64 bits), got {_show(value)}")
        return float(value) if isinstance(default, float) else value
    if isinstance(default, str):
        if not isinstance(value, str) or not value:
            raise bad
        return value
    if isinstance(default, dict):
        if not isinstance(value, Mapping) or set(value) != set(default):
            raise bad
        return {k: _check(name, default[k], value[k], f"{where}[{k}]") for k in default}
    if isinstance(default, list):
        if not isinstance(value, (list, tuple)) or len(value) != len(default):
            raise bad
        return [_check(name, d, v, f"{where}[{i}]")
                for i, (d, v) in enumerate(zip(default, value))]
    raise bad


def validate_overrides(params: Mapping[str, Any] | None) -> dict:
    """Check ``params`` against the loaded constants; returns them in canonical form.

    Parameters
    ----------
    params : mapping of str to value, or None
        Constant names of ``params.pl`` and their values for one run.

    Returns
    -------
    dict
        The overrides, sorted by name, each value of its constant's kind
        (floats where the constant is a float).

    Raises
    ------
    eos_bridge.episode.scene.ArgumentError
        (a ``ValueError``) naming ``params`` and the first bad name or value.
    """
    if params is None:
        return {}
    if not isinstance(params, Mapping):
        raise ArgumentError("params", f"must be a mapping of constant names to values, "
                                      f"got {type(params).__name__}")
    defaults = param_defaults()
    checked = {}
    for name in sorted(params, key=str):
        if not isinstance(name, str) or name not in defaults:
            raise ArgumentError("params", f"has no constant {_show(name)} "
                                          "(see prolog/params.pl for the names)")
        checked[name] = _check(name, defaults[name], params[name], name)
        _in_range(name, checked[name])
        allowed = setting_values().get(name)
        if allowed is not None and checked[name] not in allowed:
            raise ArgumentError("params", f"{name} must be one of {', '.join(allowed)}, "
                                          f"got {_show(checked[name])}")
    return checked


def _term(value):
    if isinstance(value, dict):
        return [Compound("-", (k, _term(v))) for k, v in value.items()]
    if isinstance(value, list):
        return [_term(v) for v in value]
    return value


def override_terms(overrides: Mapping[str, Any]) -> list:
    """The ``params`` value of ``eos:episode/2``'s setup: a list of ``Name-Value``."""
    return [Compound("-", (name, _term(value))) for name, value in overrides.items()]


def parse_param(text: str) -> tuple:
    """``"name=value"`` from the command line as ``(name, value)``.

    The value is read as JSON (``0``, ``[1, 2]``, ``{"wrist": 0.5}``), or else
    taken as a plain word (an atom).

    Raises
    ------
    ValueError
        If ``text`` has no ``=`` or no name, or its JSON nests too deep to read.
    """
    name, sep, raw = text.partition("=")
    name = name.strip()
    if not sep or not name:
        raise ValueError(f"must be NAME=VALUE, got {_show(text)}")
    try:
        value = json.loads(raw)
    except json.JSONDecodeError:
        value = raw.strip()
    except RecursionError:  # Python's decoder recurses once per level
        raise ValueError(f"{name}: the value nests too deep") from None
    return name, value
