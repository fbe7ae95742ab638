"""Issue 8's six readings, each reverted alone: ``eos reproduce --ablations readings``.

Each reading of the thesis that issue 8 changed is a named setting of ``prolog/params.pl``
(docs/fidelity.md, "Named settings"): its default is the thesis's reading, its other value
the first pass's.  :data:`READINGS` are five ablations of :data:`eos_bridge.reproduce.ABLATIONS`,
one per reading that changed the code (at one seed unless ``--seeds`` is fewer), and
:func:`section_readings` is the report's section that says, for each change, which findings
moved: the verdict at the default beside the verdict with that one reading reverted, at the
same seed.  The sixth reading (Table 4's "behind", 0615f18) changed the ledger, not the
motion: the first pass's motion is the default's, so there is nothing to run and no finding
can move (:data:`IDENTICAL`).  ``table4_printed`` (Table 4 as printed, read with Table 5's
"behind") is a further opt-in ablation, not a revert.

None of these is part of the default reproduction (each is ``optional``).
"""

from __future__ import annotations

__all__ = ["READINGS", "IDENTICAL", "EXTRA", "GROUP", "PRE_CALIBRATION", "section_readings"]

#: The name ``--ablations`` expands to the five ablations of :data:`READINGS`.
GROUP = "readings"

_FIRST = "the first pass's reading, everything else at the default; at seed 0."

#: One ablation per reading that changed the code, in issue 8's order.
READINGS = (
    {"name": "revert_centre", "reading": 1, "group": GROUP, "optional": True, "seeds": 1,
     "label": "1 reverted: centre on the estimate", "commit": "7da2935",
     "change": "Listing 11: orientation centres on the object",
     "params": {"orientation_centre": "estimate"}, "requires": "orientation_centre",
     "lines": "1433-1444, 3371-3373",
     "reason": "orientation centres the hand on the EP1 estimate (orientation_centre=estimate), "
               + _FIRST},
    {"name": "revert_table6", "reading": 2, "group": GROUP, "optional": True, "seeds": 1,
     "label": "2 reverted: +90 turn", "commit": "fc64cd3",
     "change": "Table 6: a standing cylinder turns -90 about x (finger 3 meets the left)",
     "params": {"table6_turn": "plus90"}, "requires": "table6_turn",
     "lines": "3201-3202, 3224-3225, 3258-3264, 3286",
     "reason": "a cylinder always turns +90 degrees (table6_turn=plus90), " + _FIRST},
    {"name": "revert_idle", "reading": 3, "group": GROUP, "optional": True, "seeds": 1,
     "label": "3 reverted: no-op agents", "commit": "9b6dc65",
     "change": "Listing 1: no agent acts when it has nothing to do",
     "params": {"idle_agents": "noop"}, "requires": "idle_agents", "lines": "1043-1052",
     "reason": "agents pass their pre-condition on their stage alone and may run a no-op "
               "(idle_agents=noop), " + _FIRST},
    {"name": "revert_clamp", "reading": 4, "group": GROUP, "optional": True, "seeds": 1,
     "label": "4 reverted: unclamped rates", "commit": "b15a81b",
     "change": "Listing 8's rates kept in [0, 1] (Equation II-3)",
     "params": {"rating_clamp": "none"}, "requires": "rating_clamp",
     "lines": "(II-3) 4888-4890, 1612-1614",
     "reason": "Listing 8's rate unbounded, negative above 120 degrees (rating_clamp=none), "
               + _FIRST},
    {"name": "revert_eq16", "reading": 5, "group": GROUP, "optional": True, "seeds": 1,
     "label": "5 reverted: EP1 readings only", "commit": "7fe6d5e",
     "change": "Equation (16): n counts the wrap contacts ep3 matches",
     "params": {"eq16_count": "readings"}, "requires": "eq16_count", "lines": "2379-2381, 2419",
     "reason": "verifying the shape adds nothing to its confidence (eq16_count=readings), "
               + _FIRST},
)

#: The sixth reading: nothing to revert.
IDENTICAL = {"reading": 6, "commit": "0615f18", "setting": "table4_behind",
             "change": "Table 4's \"behind\" read as Table 5's",
             "lines": "1201-1202, 1495",
             "why": "the first pass's motion is the default's (the commit changed the reading "
                    "and the ledger, not the code; `table4_behind` has no first-pass value): "
                    "no finding can move."}

#: The calibration before issue 8 (2e97645's parent): wrist_step 0.85, grasp_wrist_step 2.6.
PRE_CALIBRATION = {"wrist_step": 0.85, "grasp_wrist_step": 2.6}

#: Opt-in, not single reverts: the first pass whole (every reading reverted and the
#: calibration before issue 8: the episodes of main at c1a8163, tests/test_readings.py),
#: the six readings before the recalibration, and Table 4 as printed.
EXTRA = (
    {"name": "first_pass", "label": "the first pass", "optional": True, "seeds": 1,
     "params": dict({k: v for ab in READINGS for k, v in ab["params"].items()},
                    **PRE_CALIBRATION),
     "requires": "eq16_count",
     "reason": "every reading reverted and the constants calibrated before issue 8 "
               "(wrist_step 0.85, grasp_wrist_step 2.6): the first pass's episodes exactly "
               "(main at c1a8163); at seed 0."},
    {"name": "uncalibrated", "label": "before the recalibration", "optional": True,
     "seeds": 1, "params": dict(PRE_CALIBRATION), "requires": "wrist_step",
     "reason": "the six readings with the constants calibrated before them (wrist_step 0.85, "
               "grasp_wrist_step 2.6, 2e97645's parent): what the recalibration moved; at "
               "seed 0."},
    {"name": "table4_printed", "label": "Table 4 as printed", "optional": True, "seeds": 1,
     "params": {"table4_behind": "printed"}, "requires": "table4_behind",
     "reason": "the wrist moves forward when the grasp plane is behind the centre, as Table 4 "
               "prints it read with Table 5's \"behind\" (seed lines 1201-1202, 1495); not the "
               "first pass's reading (its motion is the default's); at seed 0."},
)


def _moves(entry: dict, skip) -> list:
    """``[(finding, default verdict, reverted verdict)]`` whose verdict differs."""
    other = {f["id"]: f["verdict"] for f in entry.get("found") or []}
    moved = []
    for f in entry.get("versus") or []:
        g = other.get(f["id"])
        if g is None or g == "no data" or f["id"] in skip:
            continue
        if g != f["verdict"]:
            moved.append((f["id"], f["verdict"], g))
    return moved


def section_readings(ctx) -> list:
    """The report's section: for each of issue 8's six changes, which findings moved.

    ``ctx`` is :class:`eos_bridge.report.Context`; the section is empty unless the
    reading ablations ran (``--ablations readings``).
    """
    from .findings import TITLES
    from .findings import SEEDLESS_FINDINGS
    from .report import _md_table

    runs = {a["name"]: a for a in ctx.ablations if a.get("group") == GROUP}
    if not runs:
        return []
    seeds = sorted({s for a in runs.values() for s in a.get("seeds") or []})
    lines = ["## Issue 8's readings, each reverted alone", "",
             "Each change of issue 8 undone by its named setting (docs/fidelity.md, \"Named "
             "settings\"), everything else at the default, beside the default at the same "
             f"seed{'s' if len(seeds) > 1 else ''} ({', '.join(map(str, seeds))}). A finding "
             "*moved* with a change when its verdict with the change reverted differs from "
             "the default's. The jaw findings (no seed, not rerun) cannot move.", ""]
    summary = []
    for ab in READINGS:
        entry = runs.get(ab["name"])
        head = f"{ab['reading']}. {ab['change']} ({ab['commit']}; seed lines {ab['lines']})"
        if entry is None:
            continue
        if not entry.get("found"):
            summary.append([head, "not run: " + (entry.get("reason") or "")])
            continue
        moved = _moves(entry, SEEDLESS_FINDINGS)
        summary.append([head, "; ".join(f"{fid} {TITLES.get(fid, '')}: {a} → {b}"
                                        for fid, a, b in moved) or "none"])
    summary.append([f"{IDENTICAL['reading']}. {IDENTICAL['change']} ({IDENTICAL['commit']}; "
                    f"seed lines {IDENTICAL['lines']})", "none: " + IDENTICAL["why"]])
    lines += _md_table(["change", "findings that move when it is reverted (default → reverted)"],
                       summary)
    lines.append("")
    names = [ab["name"] for ab in READINGS if (runs.get(ab["name"]) or {}).get("found")]
    if names:
        first = runs[names[0]]
        rows = []
        for f in first.get("versus") or []:
            if f.get("construction") or f["id"] in SEEDLESS_FINDINGS:
                continue
            row = [f["id"], TITLES.get(f["id"], ""), f["verdict"]]
            for name in names:
                other = {g["id"]: g["verdict"] for g in runs[name]["found"]}
                v = other.get(f["id"], "no data")
                row.append(f"**{v}**" if v not in ("no data", f["verdict"]) else v)
            rows.append(row)
        lines += ["Every finding (bold: moved):", ""]
        lines += _md_table(["id", "finding", "default"]
                           + [f"{runs[n]['label']}" for n in names], rows)
        lines.append("")
    return lines
