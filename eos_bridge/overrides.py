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

from .limits import INT64_MAX, INT64_MIN, ArgumentError

__all__ = ["param_defaults", "setting_values", "validate_overrides", "override_terms",
           "parse_param"]

_DEFAULTS: dict = {}
_SETTINGS: dict = {}


def param_defaults() -> dict:
    """Every constant of ``params.pl`` as ``{name: value}`` (pairs as dicts); starts the engine."""
    if not _DEFAULTS:
        from .engine import engine
        from .foreign import Var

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
        from .engine import engine
        from .foreign import Var

        (pairs,) = engine().once("params", "setting_pairs", Var())
        for pair in pairs:
            name, values = pair.args
            _SETTINGS[str(name)] = tuple(str(v) for v in values)
    return _SETTINGS


def _is_pair(value) -> bool:
    from .foreign import Compound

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
    eos_bridge.scene.ArgumentError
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
        allowed = setting_values().get(name)
        if allowed is not None and checked[name] not in allowed:
            raise ArgumentError("params", f"{name} must be one of {', '.join(allowed)}, "
                                          f"got {_show(checked[name])}")
    return checked


def _term(value):
    from .foreign import Compound

    if isinstance(value, dict):
        return [Compound("-", (k, _term(v))) for k, v in value.items()]
    if isinstance(value, list):
        return [_term(v) for v in value]
    return value


def override_terms(overrides: Mapping[str, Any]) -> list:
    """The ``params`` value of ``eos:episode/2``'s setup: a list of ``Name-Value``."""
    from .foreign import Compound

    return [Compound("-", (name, _term(value))) for name, value in overrides.items()]


def parse_param(text: str) -> tuple:
    """``"name=value"`` from the command line as ``(name, value)``.

    The value is read as JSON (``0``, ``[1, 2]``, ``{"wrist": 0.5}``), or else
    taken as a plain word (an atom).

    Raises
    ------
    ValueError
        If ``text`` has no ``=`` or no name.
    """
    name, sep, raw = text.partition("=")
    name = name.strip()
    if not sep or not name:
        raise ValueError(f"must be NAME=VALUE, got {_show(text)}")
    try:
        value = json.loads(raw)
    except json.JSONDecodeError:
        value = raw.strip()
    return name, value
