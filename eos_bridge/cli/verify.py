"""``eos verify`` and ``eos run --verify``: the physics check on the command line.

``eos verify FILE`` (or ``-`` / no argument: standard input) reads a run's JSON
(the object ``eos run --json`` prints), simulates its final grasp in MuJoCo
(:func:`eos_bridge.quality.physics.verify_final`) and prints a summary line, or with
``--json`` the run's object with ``verify`` added.  Bad input is one line on
standard error and exit status 2.
"""

from __future__ import annotations

import json
import math
import sys

from ..checks.limits import CENTER_MAX, LENGTH_MAX, LENGTH_MIN, RADIUS_MAX, RADIUS_MIN, check_real
from ..episode.overrides import RANGES
from ..plot.grasp import plot_grasp
from ..quality.measures import final_grasp
from ..quality.physics import DENSITY, GRIP, verify_final

__all__ = ["add_options", "check_options", "check_result", "verify_result", "summary_line",
           "main_verify", "CONTACT_TOLERANCE", "MAX_CONTACTS", "MAX_OBJECTS"]


def add_options(parser, *, with_flag: bool) -> None:
    """Add ``--grip`` and ``--density`` (and ``--verify`` to ``eos run``)."""
    if with_flag:
        parser.add_argument("--verify", action="store_true",
                            help="simulate the final grasp in MuJoCo under its weight in 14 "
                                 "directions (adds 'verify' to the JSON)")
    parser.add_argument("--grip", metavar="N",
                        help="squeeze per finger in newtons for the physics check (default 5)")
    parser.add_argument("--density", metavar="KG_M3",
                        help="the object's density in kg/m^3, lengths read as mm "
                             "(default 1000, water)")


def check_options(args) -> tuple:
    """``(grip, density)`` from the options, or ValueError with the flag's message."""
    out = []
    for flag, text, default in (("--grip", args.grip, GRIP), ("--density", args.density, DENSITY)):
        if text is None:
            out.append(default)
            continue
        try:
            value = float(text)
        except ValueError:
            value = math.nan
        if not (math.isfinite(value) and value > 0):
            raise ValueError(f"{flag} must be a number > 0, got {text}")
        out.append(value)
    return tuple(out)


#: At most this many objects in a result's scene, and contacts (3 fingers x 3 links).
MAX_OBJECTS, MAX_CONTACTS = 16, 9
#: How far (units) the fingertip contacts may lie from the grasped object's surface:
#: the fingertip's radius.  A run's own contacts lie on it to about 1e-14.
CONTACT_TOLERANCE = 1.0


def _real(value, where: str, low: float, high: float) -> float:
    return check_real(value, where, low, high)


def _check_object(obj, where: str) -> None:
    if not isinstance(obj, (list, tuple)) or len(obj) not in (2, 3) \
            or obj[0] not in ("sphere", "cyl") or not isinstance(obj[1], (list, tuple)) \
            or len(obj[1]) != (4 if obj[0] == "sphere" else 6) \
            or (obj[0] == "cyl") != (len(obj) == 3) \
            or (obj[0] == "cyl" and obj[2] not in ("x", "y", "z")):
        raise ValueError(f"{where} must be [\"sphere\", [X, Y, Z, R]] or "
                         f"[\"cyl\", [X, Y, Z, R, MIN, MAX], AXIS]: is it eos run --json's?")
    params = obj[1]
    for i, name in enumerate("xyz"):
        _real(params[i], f"{where} {name}", -CENTER_MAX, CENTER_MAX)
    _real(params[3], f"{where} radius", RADIUS_MIN, RADIUS_MAX)
    if obj[0] == "cyl":
        low = _real(params[4], f"{where} min", -CENTER_MAX, CENTER_MAX)
        high = _real(params[5], f"{where} max", -CENTER_MAX, CENTER_MAX)
        _real(high - low, f"{where} length (max - min)", LENGTH_MIN, LENGTH_MAX)


def check_result(result: dict) -> None:
    """Apply ``eos run``'s ranges to a result before it is simulated; ValueError if bad.

    The friction (``config.mu``, its range in :data:`eos_bridge.episode.overrides.RANGES`),
    the final objects (at most :data:`MAX_OBJECTS`; centres, radii and lengths as
    :mod:`eos_bridge.checks.limits`), the contacts (at most :data:`MAX_CONTACTS`, fingers and
    links 1 to 3, points within the workspace), and that the fingertip contacts lie
    on the grasped object within :data:`CONTACT_TOLERANCE`.
    """
    final = result.get("final")
    mu = (result.get("config") or {}).get("mu") if isinstance(result.get("config"), dict) \
        else None
    if not isinstance(final, dict) or mu is None:
        raise ValueError("the JSON lacks final or config.mu: is it the output of eos run --json?")
    low, high, _ = RANGES["mu"]
    _real(mu, "config.mu", low, high)
    objects = final.get("objects")
    if not isinstance(objects, list) or not 1 <= len(objects) <= MAX_OBJECTS:
        raise ValueError(f"final.objects must be a list of 1 to {MAX_OBJECTS} objects")
    for k, obj in enumerate(objects):
        _check_object(obj, f"final.objects[{k}]")
    contacts = final.get("contacts")
    if not isinstance(contacts, list) or len(contacts) > MAX_CONTACTS:
        raise ValueError(f"final.contacts must be a list of at most {MAX_CONTACTS} contacts "
                         f"(3 fingers x 3 links), got "
                         f"{len(contacts) if isinstance(contacts, list) else type(contacts).__name__}")
    for k, c in enumerate(contacts):
        where = f"final.contacts[{k}]"
        if not isinstance(c, dict) or c.get("finger") not in (1, 2, 3) \
                or c.get("link") not in (1, 2, 3) or not isinstance(c.get("point"), list) \
                or len(c["point"]) != 3:
            raise ValueError(f"{where} must have finger and link (1 to 3) and a point [x, y, z]")
        for i, name in enumerate("xyz"):
            _real(c["point"][i], f"{where} point {name}", -CENTER_MAX, CENTER_MAX)
    grasp = final_grasp(final)
    if grasp is not None and not grasp[3] <= CONTACT_TOLERANCE:
        raise ValueError(f"the fingertip contacts lie {grasp[3]:.3g} units off the nearest "
                         f"object's surface (at most {CONTACT_TOLERANCE:g}): not a grasp "
                         "of that object")


def verify_result(result: dict, grip: float, density: float) -> dict | None:
    """The ``verify`` block of a run's JSON object (None without a tip grasp).

    The result is checked first (:func:`check_result`); ValueError if it is bad.
    """
    check_result(result)
    return verify_final(result["final"], result["config"]["mu"], grip=grip, density=density)


def summary_line(verify: dict | None) -> str:
    """One line: held or dropped, directions held, worst shift, the grip needed."""
    if verify is None:
        return "verify: no tip grasp to check"
    needed = verify.get("grip_needed_n")
    need = "no grip up to 100 N holds" if needed is None else f"grip needed {needed:.2g} N"
    return (f"verify: {'' if verify['held'] else 'DROPPED, '}held in "
            f"{verify['directions_held']} of 14 directions at {verify['grip_n']:g} N per finger "
            f"(weight {verify['weight_n']:.3g} N); worst shift {verify['worst_shift_mm']:.3g} mm, "
            f"turn {verify['worst_turn_deg']:.3g} deg; {need}; {verify['wall_s']:.2f} s")


def main_verify(args) -> int:
    """``eos verify``."""
    try:
        grip, density = check_options(args)
        if args.plot is not None:
            from pathlib import Path

            target = Path(args.plot)
            if target.suffix.lower() != ".png" or not target.parent.is_dir() or target.is_dir():
                raise ValueError(f"--plot must name a .png file in an existing directory, "
                                 f"got {args.plot}")
        if args.file in (None, "-"):
            text = sys.stdin.read()
            where = "standard input"
        else:
            where = args.file
            try:
                with open(args.file, encoding="utf-8") as handle:
                    text = handle.read()
            except OSError as error:
                raise ValueError(f"cannot read {args.file}: {error.strerror}") from None
        try:
            result = json.loads(text)
        except json.JSONDecodeError as error:
            raise ValueError(f"{where} is not JSON: {error}") from None
        except RecursionError:  # Python's decoder recurses once per level
            raise ValueError(f"{where} nests too deep to be a result of eos run --json") \
                from None
        if not isinstance(result, dict):
            raise ValueError(f"{where} is not a JSON object (the output of eos run --json)")
        verify = verify_result(result, grip, density)
    except ValueError as error:
        print(f"eos: error: {error}", file=sys.stderr)
        return 2
    result["verify"] = verify
    if args.plot and verify is not None:
        plot_grasp(result["final"], verify, args.plot, mu=result["config"]["mu"])
    if args.json:
        print(json.dumps(result))
    else:
        print(summary_line(verify))
        if args.plot and verify is not None:
            print(f"figure: {args.plot}")
    return 0
