"""``eos jaw``: one face of the jaw gripper, single or dual EOS (Chapter 6)."""

from __future__ import annotations

import json
import sys
from pathlib import Path

from ..bridge import PrologError
from ..checks.limits import ArgumentError
from ..checks.paths import check_writable_dir
from ..jaw.gripper import DualJawRun, JawRun, check_face, run_jaw
from ._view import check_view_option

__all__ = ["jaw_command"]


def _summary(run: JawRun) -> str:
    names = {0: "irregular", 1: "semi-regular", 2: "regular"}
    lines = [f"face: {run.face} ({names.get(run.shape[0], run.shape[0])}, {run.shape[1]}), "
             f"{run.side} disc",
             f"outcome: {run.outcome}" + (" (success)" if run.success else "")
             + f" after {run.cycles} cycles",
             f"discs tried: {', '.join(run.discs_tried)}"]
    if run.thesis:
        t = run.thesis
        lines.append(f"thesis (Table {t['table']}): {'yes' if t['success'] else 'no'}, "
                     f"{t['cycles']} cycles, discs {', '.join(t['discs_tried'])}")
    if run.disc:
        lines.append(f"last: disc {run.disc} at {run.rotary_angle:.1f} deg, "
                     f"{run.edge_contacts} edge contacts on {run.distinct_edges} distinct "
                     f"edges, {run.face_contacts} face contacts")
    for disc in run.discs:
        s = disc["snapshot"]
        lines.append(f"  disc {disc['disc']}: cycles {disc['first_cycle']}-{disc['last_cycle']}, "
                     f"{disc['end']}; closest at cycle {s['cycle']} ({s['edge_contacts']} edge, "
                     f"{s['face_contacts']} face)")
    lines.append(f"wall: {run.wall_s:.2f} s")
    return "\n".join(lines)


def _dual_summary(run: DualJawRun) -> str:
    lines = [f"dual EOS on {run.face}: {run.outcome}"
             + (" (verified)" if run.verified else " (not verified)")
             + f", edges touched together {run.combined_edges}"]
    for side in (run.left, run.right):
        lines.append(f"  {side.side}: {side.outcome}, disc {side.disc} at "
                     f"{side.rotary_angle:.1f} deg after {side.cycles} cycles "
                     f"({side.edge_contacts} edge, {side.face_contacts} face)")
    if run.shortcut:
        s = run.shortcut
        lines.append(f"  single EOS's shortcut for the right disc: disc {s['disc']} at "
                     f"{s['rotary_angle']:.1f} deg: {s['edge_contacts']} edge, "
                     f"{s['face_contacts']} face, goal {'met' if s['goal_met'] else 'not met'}")
    return "\n".join(lines)


def jaw_command(args) -> int:
    """``eos jaw``: one face, single or dual EOS; see ``eos jaw --help``."""
    try:
        face = check_face(args.face)
        if args.plot is not None:
            check_writable_dir("--plot", args.plot)
        view = getattr(args, "view", None)
        if view is not None:
            if args.dual:
                raise ArgumentError("view", "shows one EOS run; the dual EOS (--dual) has "
                                            "two, drawn by --plot")
            check_view_option("--view", view)
            if args.plot is not None and Path(args.plot).resolve() == Path(view).resolve():
                raise ArgumentError("view", f"names the same path as --plot, {view}")
    except ArgumentError as error:
        print(f"eos: error: --{error.argument.replace('_', '-')} {error.reason}", file=sys.stderr)
        return 2

    try:
        run = run_jaw(face, dual=args.dual)
    except PrologError as error:
        message = " ".join(str(error).split())
        print(f"eos: error: the Prolog side failed: {message}", file=sys.stderr)
        return 1
    figures = run.plot(args.plot) if args.plot else []
    if view is not None:
        run.view(view)
    if args.json:
        print(json.dumps(run.to_json()))
    else:
        print(_dual_summary(run) if args.dual else _summary(run))
        for path in figures:
            print(f"figure: {path}")
        if view is not None:
            print(f"view: {view}")
    return 0
