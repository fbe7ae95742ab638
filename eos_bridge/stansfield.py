"""Stansfield's knowledge-based preshape rules beside the EOS (issue 15).

Seed 001 (S. Stansfield, *Robotic Grasping of Unknown Objects: A Knowledge-Based
Approach*) gives every valid grasp of a perceived object from Prolog rules over an
*aspect polyhedron*.  The rules are Prolog (``prolog/stansfield/``); this module is
their Python side:

* :func:`episode_stansfield` reads, after an episode, the grasp sets her rules give for
  the object as the EOS sensed it and as modelled (every view sensed), beside the grasp
  the EOS reached (``eos run --stansfield``);
* :func:`file_grasp_set` reads an aspect polyhedron from a file (JSON or a Prolog term,
  read by ``read_term/3`` in Prolog) and gives its grasp set (``eos stansfield FILE``);
* :func:`format_grasps` writes a grasp set in the paper's words (Figure 14);
* :func:`stansfield_section` is the reproduction's section: over the Chapter 5
  objects, what her rules offer against what the EOS grasped.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Iterable, Optional

__all__ = [
    "episode_stansfield",
    "run_with_stansfield",
    "file_grasp_set",
    "format_grasps",
    "stansfield_section",
    "stansfield_command",
    "summary_lines",
    "SECTION_OBJECTS",
]

#: The Chapter 5 objects of the section: the simple sphere and cylinder of the
#: baseline (radius 30) and the composite objects of Figures 33 and 36.
SECTION_OBJECTS = ("sphere-I", "sphere-II", "sphere-III", "sphere-IV", "sphere-V",
                   "cylinder-I", "cylinder-II", "cylinder-III", "cylinder-IV", "cylinder-V")


def _engine():
    from .engine import engine

    return engine()


def episode_stansfield() -> dict:
    """Stansfield's grasp sets for the object of the engine's last episode.

    Call it right after :func:`eos_bridge.run_episode` in the same process: it reads
    what the EOS perceived (``est_shape``, the contacts of the last info-stage cycle,
    ``foreign_pts``), never the true objects.

    Returns
    -------
    dict
        ``span`` (the EOS hand's, 76), ``support``, ``sensed`` and ``modelled`` (each
        ``views``, ``preshapes``, ``grasps``, ``aspect_polyhedron`` as a Prolog term
        string) and ``eos`` (the EOS's own grasp: outcome, preshape, approach,
        oppositions).
    """
    from .foreign import Var

    (text,) = _engine().once("stansfield_eos", "eos_stansfield_json", Var())
    return json.loads(text)


def run_with_stansfield(**kwargs):
    """Run one episode (the keywords of :func:`eos_bridge.run_episode`) and ask Stansfield.

    Returns
    -------
    (Episode, dict)
        The episode and :func:`episode_stansfield`'s dict.
    """
    from .api import run_episode

    episode = run_episode(**kwargs)
    return episode, episode_stansfield()


def file_grasp_set(path, support: Optional[str] = None, span: Optional[float] = None) -> dict:
    """The grasp set of the aspect polyhedron in ``path`` (``.json`` or a Prolog term).

    Parameters
    ----------
    path : str or Path
        A JSON file (the form of ``stansfield_files:polyhedron_dict/2``) or a Prolog
        file holding an ``aspect_polyhedron/4`` term.
    support : {"table", "none"}, optional
        Default ``stansfield_support`` of params.pl (``table``).
    span : float, optional
        The hand's span; default ``stansfield_span`` (185).

    Returns
    -------
    dict
        ``aspect_polyhedron`` (its JSON form) and ``grasps``.

    Raises
    ------
    ValueError
        For a missing file, a bad option, or a file that is not an aspect polyhedron
        (the message is SWI-Prolog's).
    """
    from .foreign import Compound, Var

    path = Path(path)
    if not path.is_file():
        raise ValueError(f"no such file: {path}")
    options = []
    if support is not None:
        if support not in ("table", "none"):
            raise ValueError(f"--support must be table or none, got {support}")
        options.append(Compound("support", (support,)))
    if span is not None:
        if not span > 0:
            raise ValueError(f"--span must be a number > 0, got {span}")
        options.append(Compound("span", (float(span),)))
    (_, _, result) = _engine().once("stansfield_files", "file_grasp_set_result",
                                    str(path), options, Var())
    if result.name == "error":
        raise ValueError(f"{path}: {' '.join(str(result.args[0]).split())}")
    return json.loads(result.args[0])


_PRESHAPE = {"wrap": "Wrap", "grip": "Grip", "pinch": "Pinch"}


def _words(term: str) -> str:
    """``from(contour,front)`` -> ``contour from front``; ``center_of(part)`` -> ..."""
    t = term.replace("_", " ")
    if t.startswith("from(") and t.endswith(")"):
        feature, view = t[5:-1].split(",")
        return f"{feature} from {view}"
    if t.startswith("center of(") and t.endswith(")"):
        return f"the center of the {t[10:-1]}"
    for key in ("point on", "point inside", "point outside"):
        if t.startswith(key + "(") and t.endswith(")"):
            return f"{key} {t[len(key) + 1:-1]}"
    return t


def format_grasps(grasps: Iterable[dict]) -> str:
    """A grasp set in the words of the paper's Figure 14, one paragraph per grasp."""
    blocks = []
    for g in grasps:
        blocks.append("\n".join([
            f"Use hand preshape {_PRESHAPE.get(g['preshape'], g['preshape'])} "
            f"for component {g['component'].capitalize()}",
            f"Approach target is {_words(g['target'])} from {g['approach']}",
            f"Opposition 1: {_words(g['oppositions'][0])}",
            f"Opposition 2: {_words(g['oppositions'][1])}",
        ]))
    return "\n\n".join(blocks) if blocks else "(no grasp)"


def stansfield_command(args) -> int:
    """``eos stansfield FILE [--support table|none] [--span S] [--json]``."""
    import sys

    span = None
    if args.span is not None:
        try:
            span = float(args.span)
        except ValueError:
            print(f"eos: error: --span must be a number > 0, got {args.span}", file=sys.stderr)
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


def summary_lines(st: dict) -> list:
    """``eos run --stansfield``'s lines beside the summary."""
    eos = st["eos"]
    lines = [f"EOS grasp: {eos['preshape'].replace('_', ' ')} from {eos['approach']}, "
             f"opposed {'/'.join(eos['oppositions']) or '-'}"]
    for side in ("sensed", "modelled"):
        s = st[side]
        grasps = "; ".join(_grasp_words(g) for g in s["grasps"]) or "none"
        lines.append(f"Stansfield ({side}; views {', '.join(s['views']) or '-'}): {grasps}")
    return lines


# ---------------------------------------------------------------------------
# The reproduction's section
# ---------------------------------------------------------------------------


def _grasp_words(g: dict) -> str:
    opp = "/".join(o.split(",")[-1].rstrip(")")[:1].upper() for o in g["oppositions"])
    return f"{g['preshape']} {g['component']} from {g['approach']} ({opp})"


def _records_by_case(records) -> dict:
    """The ``complex`` records by case name, if the records hold them."""
    found = {}
    for r in records or []:
        if r.get("experiment") == "complex":
            case = (r.get("params") or {}).get("case")
            if case:
                found[case] = r.get("result") or {}
    return found


def compare_objects(objects: Iterable[str] = SECTION_OBJECTS, records=None) -> list:
    """For each Chapter 5 object, the EOS's outcome and Stansfield's grasp sets.

    Each object is run once (the baseline's finger, position, weights and seed, as the
    ``complex`` experiment runs it) in this process, since only a live engine holds
    what the EOS perceived; where ``records`` hold a ``complex`` record for it, the
    row also says whether the rerun reached the same outcome and cycles.

    Returns
    -------
    list of dict
        ``case``, ``outcome``, ``cycles``, ``stansfield`` (of
        :func:`episode_stansfield`), ``matches_record`` (True, False or None).
    """
    recorded = _records_by_case(records)
    rows = []
    for case in objects:
        episode, st = run_with_stansfield(case=case)
        rec = recorded.get(case)
        same = None
        if rec:
            same = rec.get("outcome") == episode.outcome and rec.get("cycles") == episode.cycles
        rows.append({"case": case, "outcome": episode.outcome, "cycles": episode.cycles,
                     "stansfield": st, "matches_record": same})
    return rows


def stansfield_section(records, out, rows: Optional[list] = None) -> list:
    """The reproduction's section: Stansfield's rules against the EOS, as Markdown lines.

    Parameters
    ----------
    records : list of dict
        The reproduction's records (``{"experiment", "params", "result"}``); used to
        check the reruns against the ``complex`` runs.
    out : Path
        The reproduction's directory; ``stansfield.json`` (the rows) is written there.
    rows : list, optional
        :func:`compare_objects`'s rows, if already computed.

    Returns
    -------
    list of str
    """
    if rows is None:
        rows = compare_objects(records=records)
    out = Path(out)
    out.mkdir(parents=True, exist_ok=True)
    (out / "stansfield.json").write_text(json.dumps(rows, indent=1))
    lines = [
        "## Stansfield's rules beside the EOS (seed 001, issue 15)",
        "",
        "Stansfield's knowledge-based rules (prolog/stansfield/) asked about each Chapter 5 "
        "object as the EOS perceived it at the end of its info stage: the best estimated "
        "shape is the body, the others parts; a view counts as sensed only where a contact's "
        "outward normal lies within 45 degrees of it (*sensed*), or every view (*modelled*). "
        "Span: the EOS hand's 76 units (80 less 5%, Section 5.5); support: "
        f"{rows[0]['stansfield']['support'] if rows else 'table'}.",
        "",
        "| object | EOS | EOS grasp | views sensed | Stansfield, sensed | Stansfield, modelled |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for row in rows:
        st = row["stansfield"]
        eos = st["eos"]
        eos_grasp = (f"{eos['preshape'].replace('_', ' ')} from {eos['approach']} "
                     f"({'/'.join(v[0].upper() for v in eos['oppositions'])})"
                     if eos["preshape"] != "none" else "none")
        sensed = "; ".join(_grasp_words(g) for g in st["sensed"]["grasps"]) or "none"
        modelled = "; ".join(_grasp_words(g) for g in st["modelled"]["grasps"]) or "none"
        c = row["cycles"]
        lines.append(f"| {row['case']} | {row['outcome']} {c.get('info')}+{c.get('grasp')} | "
                     f"{eos_grasp} | {', '.join(st['sensed']['views'])} | {sensed} | "
                     f"{modelled} |")
    n_tip = sum(r["stansfield"]["eos"]["preshape"] == "tip_prehension" for r in rows)
    spheres = [r for r in rows if r["case"].startswith("sphere")]
    sphere_grips = sum(any(g["preshape"] == "grip" for g in r["stansfield"]["modelled"]["grasps"])
                       for r in spheres)
    sensed_any = sum(bool(r["stansfield"]["sensed"]["grasps"]) for r in rows)
    tb = sum(any(g["oppositions"][0].endswith("top)") for g in
                 r["stansfield"]["modelled"]["grasps"]) for r in rows)
    mismatched = [r["case"] for r in rows if r["matches_record"] is False]
    lines += [
        "",
        f"The basic difference: the EOS ends in tip prehension on {n_tip} of {len(rows)} "
        "objects, fingertips 1 and 2 above against finger 3 below, approached from the "
        "front. Stansfield's grip needs a rim contour or a planar surface (Figure 11), so "
        f"for a sphere her rules only wrap: {sphere_grips} of {len(spheres)} sphere objects "
        "get a grip even as modelled. A cylinder, turned by orientation to lie across the "
        "hand, shows its flat caps left and right, and gets grips from there as modelled. "
        f"Her table support excludes the EOS's top/bottom opposition ({tb} objects get one "
        "with support table; `--param stansfield_support=none` admits it). As the EOS "
        f"sensed them, {sensed_any} of {len(rows)} objects get any grasp at all: the EOS "
        "touches the front (the first contact and EP1's probes) and the top (fingers 1 and 2 "
        "in the wrap), never both views of a pair beside the approach, and her rules place "
        "no fingers on unsensed parts (seed 001, 188, 457).",
    ]
    if mismatched:
        lines.append("")
        lines.append("Reruns that differ from the records: " + ", ".join(mismatched) + ".")
    lines.append("")
    return lines
