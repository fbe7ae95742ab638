"""``eos stansfield FILE``: Stansfield's grasp set (seed 001) of an aspect polyhedron."""

from __future__ import annotations

import json
import sys

from ..stansfield import file_grasp_set, format_grasps

__all__ = ["stansfield_command"]


def stansfield_command(args) -> int:
    """``eos stansfield FILE [--support table|none] [--span S] [--json]``."""
    span = None
    if args.span is not None:
        try:
            span = float(args.span)
        except ValueError:
            print(f"eos: error: --span must be a finite number > 0, got {args.span}",
                  file=sys.stderr)
            return 2
    try:
        result = file_grasp_set(args.file, support=args.support, span=span)
    except ValueError as error:
        print(f"eos: error: {error}", file=sys.stderr)
        return 2
    if args.json:
        print(json.dumps(result))
    else:
        print(format_grasps(result["grasps"]))
    return 0
