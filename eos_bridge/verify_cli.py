"""``eos verify`` and ``eos run --verify``: the physics check on the command line.

``eos verify FILE`` (or ``-`` / no argument: standard input) reads a run's JSON
(the object ``eos run --json`` prints), simulates its final grasp in MuJoCo
(:func:`eos_bridge.physics.verify_final`) and prints a summary line, or with
``--json`` the run's object with ``verify`` added.  Bad input is one line on
standard error and exit status 2.
"""

from __future__ import annotations

import json
import math
import sys

__all__ = ["add_options", "check_options", "verify_result", "summary_line", "main_verify"]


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
    from .physics import DENSITY, GRIP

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


def verify_result(result: dict, grip: float, density: float) -> dict | None:
    """The ``verify`` block of a run's JSON object (None without a tip grasp)."""
    from .physics import verify_final

    final = result.get("final")
    mu = (result.get("config") or {}).get("mu")
    if not isinstance(final, dict) or not isinstance(mu, (int, float)):
        raise ValueError("the JSON lacks final or config.mu: is it the output of eos run --json?")
    return verify_final(final, mu, grip=grip, density=density)


def summary_line(verify: dict | None) -> str:
    """One line: held or dropped, directions held, worst shift, the grip needed."""
    if verify is None:
        return "verify: no tip grasp to check"
    needed = verify.get("grip_needed_n")
    need = "no grip up to 100 N holds" if needed is None else f"grip needed {needed:.2g} N"
    return (f"verify: {'held' if verify['held'] else 'DROPPED'} in "
            f"{verify['directions_held']}/14 directions at {verify['grip_n']:g} N per finger "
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
        if not isinstance(result, dict):
            raise ValueError(f"{where} is not a JSON object (the output of eos run --json)")
        verify = verify_result(result, grip, density)
    except ValueError as error:
        print(f"eos: error: {error}", file=sys.stderr)
        return 2
    result["verify"] = verify
    if args.plot and verify is not None:
        from .grasp_plot import plot_grasp

        plot_grasp(result["final"], verify, args.plot, mu=result["config"]["mu"])
    if args.json:
        print(json.dumps(result))
    else:
        print(summary_line(verify))
        if args.plot and verify is not None:
            print(f"figure: {args.plot}")
    return 0
