"""Named calibrations: a params file of overrides, selected by ``--calibration NAME|FILE``.

A calibration is a TOML file whose ``[params]`` table is a list of ``NAME = VALUE``
overrides of ``prolog/params.pl``, each exactly what ``eos run --param NAME=VALUE`` takes
(Table 7's defaults as the whole inline table of ``default_sub_rating``).  ``eos
calibrate`` writes one; a name is a file shipped in ``eos_bridge/calibration/named/``.
No calibration is the default: the model of ``prolog/params.pl`` as it stands
(docs/calibration.md says why).  The overrides become part of every episode's
``params`` (so of its key in the results store); an explicit ``--param`` (or a spec's
own ``[params]``, or a ``params.NAME`` axis) wins over the calibration's.
"""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Optional

from ..checks.limits import ArgumentError
from .overrides import validate_overrides

#: Where the named calibrations are shipped (``NAME.toml``).
NAMED_DIR = Path(__file__).resolve().parents[1] / "calibration" / "named"

_NAME = re.compile(r"^[A-Za-z0-9][A-Za-z0-9_.-]*$")


def named_calibrations() -> list:
    """The names of the shipped calibrations."""
    return sorted(p.stem for p in NAMED_DIR.glob("*.toml")) if NAMED_DIR.is_dir() else []


def _path(text: str) -> Path:
    p = Path(text)
    if p.suffix == ".toml" or p.exists() or "/" in text:
        if not p.is_file():
            raise ArgumentError("calibration", f"{text}: no such file")
        return p
    if _NAME.match(text) and (NAMED_DIR / f"{text}.toml").is_file():
        return NAMED_DIR / f"{text}.toml"
    names = named_calibrations()
    raise ArgumentError("calibration", f"{text!r} is neither a calibration file (.toml) nor a "
                                       f"named calibration ({', '.join(names) or 'none shipped'})")


def load_calibration(calibration) -> dict:
    """The overrides of a calibration (a name, a path or already a dict), checked.

    Raises
    ------
    eos_bridge.checks.limits.ArgumentError
        Naming ``calibration`` and what is wrong (no such name or file, not TOML,
        no ``[params]``, a constant or value ``params.pl`` refuses).
    """
    import tomllib


    if calibration is None:
        return {}
    if isinstance(calibration, dict):
        data, where = {"params": calibration}, "calibration"
    else:
        if not isinstance(calibration, (str, Path)) or not str(calibration).strip():
            raise ArgumentError("calibration", f"must be a name or a file, got {calibration!r}")
        path = _path(str(calibration).strip())
        where = str(calibration)
        try:
            data = tomllib.loads(path.read_text(encoding="utf-8"))
        except (OSError, UnicodeDecodeError) as exc:
            raise ArgumentError("calibration", f"{where}: cannot be read ({exc})") from None
        except tomllib.TOMLDecodeError as exc:
            raise ArgumentError("calibration", f"{where}: not TOML ({exc})") from None
    params = data.get("params")
    if not isinstance(params, dict) or not params:
        raise ArgumentError("calibration", f"{where}: needs a [params] table of NAME = VALUE "
                                           "overrides")
    try:
        return validate_overrides(params)
    except ArgumentError as error:
        raise ArgumentError("calibration", f"{where}: {error}") from None


def with_calibration(calibration, params: Optional[dict]) -> Optional[dict]:
    """``params`` over the calibration's overrides (``params`` wins); None if both empty."""
    merged = {**load_calibration(calibration), **(params or {})}
    return merged or None


def apply_to_spec(spec, calibration) -> None:
    """Put a calibration's overrides beneath a sweep spec's ``[params]``, in place: the
    spec's own constants and its ``params.NAME`` axes win."""
    overrides = load_calibration(calibration)
    axes = {n[len("params."):] for n in spec.axes if n.startswith("params.")}
    spec.params = dict({k: v for k, v in overrides.items() if k not in axes}, **spec.params)


def _toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, (int, float)):
        return repr(value)
    if isinstance(value, str):
        return json.dumps(value)
    if isinstance(value, dict):
        return "{ " + ", ".join(f"{_toml_key(k)} = {_toml_value(v)}"
                                for k, v in value.items()) + " }"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    raise TypeError(f"no TOML for {value!r}")


def _toml_key(key: str) -> str:
    return key if re.match(r"^[A-Za-z0-9_-]+$", key) else json.dumps(key)


def calibration_text(name: str, params: dict, header: list, meta: dict) -> str:
    """A calibration file: ``header`` comment lines, ``meta`` keys, then ``[params]``."""
    lines = [f"# {line}" if line else "#" for line in header]
    lines += [f"name = {_toml_value(name)}"]
    lines += [f"{_toml_key(k)} = {_toml_value(v)}" for k, v in meta.items()]
    lines += ["", "# the overrides, each as eos run --param NAME=VALUE takes it", "[params]"]
    lines += [f"{_toml_key(k)} = {_toml_value(v)}" for k, v in sorted(params.items())]
    return "\n".join(lines) + "\n"
