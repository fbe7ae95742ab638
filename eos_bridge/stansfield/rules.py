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
import math
from pathlib import Path
from typing import Iterable, Optional

from ..bridge import Compound, Var, engine
from ..checks.limits import clip
from ..episode.api import run_episode
from ..episode.scene import ArgumentError

__all__ = [
    "episode_stansfield",
    "run_with_stansfield",
    "file_grasp_set",
    "format_grasps",
    "stansfield_section",
    "summary_lines",
    "check_overrides",
    "SECTION_OBJECTS",
]

#: The Chapter 5 objects of the section: the simple sphere and cylinder of the
#: baseline (radius 30) and the composite objects of Figures 33 and 36.
SECTION_OBJECTS = ("sphere-I", "sphere-II", "sphere-III", "sphere-IV", "sphere-V",
                   "cylinder-I", "cylinder-II", "cylinder-III", "cylinder-IV", "cylinder-V")


#: The named settings of params.pl that Stansfield's rules read, and their values.
_CHOICES = {"stansfield_support": ("table", "none"), "stansfield_views": ("sensed", "all"),
            "stansfield_extent": ("component", "object")}
_POSITIVE = ("stansfield_span", "stansfield_large_enough", "stansfield_sense_angle",
             "stansfield_part_elongation")


def check_overrides(params) -> None:
    """Reject a bad value of one of Stansfield's constants before anything runs.

    :func:`eos_bridge.episode.overrides.validate_overrides` checks kinds (an atom takes any
    word); this checks the values the rules accept.

    Raises
    ------
    eos_bridge.episode.scene.ArgumentError
        (``argument`` ``"params"``) naming the constant and its values.
    """
    for name, value in (params or {}).items():
        if name in _CHOICES and value not in _CHOICES[name]:
            raise ArgumentError("params", f"{name} must be {' or '.join(_CHOICES[name])}, "
                                          f"got {value}")
        if name in _POSITIVE and not (isinstance(value, (int, float)) and math.isfinite(value)
                                      and value > 0):
            raise ArgumentError("params", f"{name} must be a finite number > 0, got {value}")


def _engine():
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
    (text,) = _engine().once("stansfield_eos", "eos_stansfield_json", Var())
    return json.loads(text)


def run_with_stansfield(**kwargs):
    """Run one episode (the keywords of :func:`eos_bridge.run_episode`) and ask Stansfield.

    Returns
    -------
    (Episode, dict)
        The episode and :func:`episode_stansfield`'s dict.
    """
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
    path = Path(path)
    if not path.is_file():
        raise ValueError(f"no such file: {path}")
    options = []
    if support is not None:
        if support not in ("table", "none"):
            raise ValueError(f"--support must be table or none, got {support}")
        options.append(Compound("support", (support,)))
    if span is not None:
        if not (math.isfinite(span) and span > 0):
            raise ValueError(f"--span must be a finite number > 0, got {span}")
        options.append(Compound("span", (float(span),)))
    (_, _, result) = _engine().once("stansfield_files", "file_grasp_set_result",
                                    str(path), options, Var())
    if result.name == "error":
        raise ValueError(f"{path}: {clip(' '.join(str(result.args[0]).split()), 300)}")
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
    """The ``complex`` records' results by case name."""
    found = {}
    for r in records or []:
        if r.get("experiment") == "complex":
            case = (r.get("params") or {}).get("case")
            if case:
                found[case] = r.get("result") or {}
    return found


def compare_objects(objects: Iterable[str] = SECTION_OBJECTS) -> list:
    """Run each Chapter 5 object here and ask Stansfield: records like the reproduction's.

    Each object is run as the ``complex`` experiment runs it (the baseline's finger
    2 at position 1, weights and seed); only a live engine holds what the EOS
    perceived, so :func:`episode_stansfield` is called right after each run.

    Returns
    -------
    list of dict
        ``{"experiment": "complex", "params": {"case": ...}, "result": ...}`` with the
        ``eos run --stansfield --json`` object as ``result``.
    """
    records = []
    for case in objects:
        episode, st = run_with_stansfield(case=case)
        result = episode.to_json()
        result["stansfield"] = st
        records.append({"experiment": "complex", "params": {"case": case}, "result": result})
    return records


def _eos_words(eos: dict) -> str:
    if eos.get("preshape", "none") == "none":
        return "none"
    opp = "/".join(v[0].upper() for v in eos.get("oppositions", []))
    return f"{eos['preshape'].replace('_', ' ')} from {eos['approach']} ({opp or '-'})"


def stansfield_section(records, out=None) -> list:
    """The reproduction's section: Stansfield's rules against the EOS, as Markdown lines.

    A pure function of the records: the ``complex`` runs (the Chapter 5 objects,
    Figures 33 and 36, cases I the simple sphere and cylinder) carry, under
    ``result["stansfield"]``, what :func:`episode_stansfield` read in the worker right
    after the run.

    Parameters
    ----------
    records : list of dict
        The reproduction's records (``{"experiment", "params", "result"}``).
    out : Path, optional
        The reproduction's directory (unused: the section has no figure).

    Returns
    -------
    list of str
    """
    lines = ["## Stansfield's rules beside the EOS (seed 001)", ""]
    by_case = _records_by_case(records)
    if not by_case:
        return lines + ["Not run (`--only`): the `complex` runs carry the comparison.", ""]
    rows = [(case, by_case[case]) for case in SECTION_OBJECTS if case in by_case]
    with_data = [(case, res) for case, res in rows if "stansfield" in res]
    support = with_data[0][1]["stansfield"]["support"] if with_data else "table"
    lines += [
        "Stansfield's knowledge-based rules (`prolog/stansfield/`, seed 001) asked about each "
        "Chapter 5 object as the EOS perceived it at the end of its info stage "
        "(`aspects_from_eos/3`): the best estimated shape is the body, the other estimated "
        "shapes parts, related by Table 5's location classes. *Sensed*: a view counts only "
        "where some contact's outward normal lies within 45 degrees of it (her system places "
        "no fingers on unsensed parts, seed 001 lines 188, 457); *modelled*: every view "
        "sensed. Span: the EOS hand's, 76 units (80 less 5%, Section 5.5); support: "
        f"{support}. Each grasp is preshape, component, approach and (opposition pair).",
        "",
        "| object | EOS | EOS grasp | views sensed | Stansfield, sensed | Stansfield, modelled |",
        "| --- | --- | --- | --- | --- | --- |",
    ]
    for case, res in rows:
        c = res.get("cycles") or {}
        head = f"| {case} | {res.get('outcome')} {c.get('info')}+{c.get('grasp')} | "
        st = res.get("stansfield")
        if st is None:
            lines.append(head + "no data | | | |")
            continue
        sensed = "; ".join(_grasp_words(g) for g in st["sensed"]["grasps"]) or "none"
        modelled = "; ".join(_grasp_words(g) for g in st["modelled"]["grasps"]) or "none"
        lines.append(head + f"{_eos_words(st['eos'])} | {', '.join(st['sensed']['views'])} | "
                     f"{sensed} | {modelled} |")
    sts = [res["stansfield"] for _, res in with_data]
    n_tip = sum(st["eos"]["preshape"] == "tip_prehension" for st in sts)
    spheres = [res["stansfield"] for case, res in with_data if case.startswith("sphere")]
    cylinders = [res["stansfield"] for case, res in with_data if case.startswith("cylinder")]
    sphere_grips = sum(any(g["preshape"] == "grip" for g in st["modelled"]["grasps"])
                       for st in spheres)
    sphere_wraps = sum(st["modelled"]["preshapes"] == ["wrap"] for st in spheres)
    sphere_none = sum(not st["modelled"]["grasps"] for st in spheres)
    cap_grips = sum(any(g["preshape"] == "grip" and g["approach"] in ("left", "right")
                        for g in st["modelled"]["grasps"]) for st in cylinders)
    sensed_any = sum(bool(st["sensed"]["grasps"]) for st in sts)
    most_views = max((len(st["sensed"]["views"]) for st in sts), default=0)
    tb = sum(any(g["oppositions"][0].endswith("top)") for g in st["modelled"]["grasps"])
             for st in sts)
    lines += [
        "",
        f"The basic difference. The EOS ends in tip prehension on {n_tip} of {len(sts)} "
        "objects: fingertips 1 and 2 above against finger 3 below, the wrist facing the "
        "object's front. Stansfield's grip needs a rim contour or a planar surface (Figure 11), "
        f"so for a sphere her rules only wrap: as modelled, {sphere_wraps} of {len(spheres)} "
        f"sphere objects get only wraps, {sphere_grips} a grip, and {sphere_none} nothing (a "
        "part shows in every view the wrap would come from, and her wrap wants the approach "
        f"view clear, Figure 12). {cap_grips} of {len(cylinders)} cylinder objects, turned by "
        "orientation to lie across the hand, show their flat caps left and right and get grips "
        "from there. Her objects stand on a table, so she never opposes top to bottom, the EOS "
        f"hand's opposition ({tb} of {len(sts)} objects get such a pair with support "
        f"{support}; `--param stansfield_support=none` admits it). As the EOS sensed them, "
        f"{sensed_any} of {len(sts)} objects get any grasp: at most {most_views} views are "
        "sensed (the front, from the first contact and EP1's probes, and one more from the "
        "wrap), never an approach view together with both views of its pair, which every wrap "
        "and grip of hers needs (seed 001, 188, 457: no fingers on unsensed parts).",
        "",
    ]
    return lines
