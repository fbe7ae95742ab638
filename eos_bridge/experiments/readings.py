"""The readings of the thesis, each set to its other value alone: ``eos reproduce --ablations readings``.

Each reading of the thesis that issue 8 changed is a named setting of ``prolog/params.pl``
(docs/fidelity.md, "Named settings"): its default is the thesis's reading, its other value
the first pass's.  :data:`READINGS` are five ablations of :data:`eos_bridge.experiments.reproduce.ABLATIONS`,
one per reading that changed the code (at one seed unless ``--seeds`` is fewer), and
:func:`section_readings` is the report's section that says, for each change, which findings
moved: the verdict at the default beside the verdict with that one reading reverted, at the
same seed.  The sixth reading (Table 4's "behind", 0615f18) changed the ledger, not the
motion: the first pass's motion is the default's, so there is nothing to run and no finding
can move (:data:`IDENTICAL`).  ``table4_printed`` (Table 4 as printed, read with Table 5's
"behind") is a further opt-in ablation, not a revert.

The third pass's readings (:data:`PASS3`: M1, M2, R1, R2, M3 of docs/fidelity.md, "Named
settings: the third pass") are ablations of the same group, each at 3 seeds: one setting
reverted to the behaviour before the third pass, everything else at the default (the
thesis's reading, each entry's ``thesis``).  ``pass3_all`` (in :data:`EXTRA`) reverts all
of them together: the second pass's model.

None of these is part of the default reproduction (each is ``optional``).
"""

from __future__ import annotations

from ._markdown import md_table
from .findings import SEEDLESS_FINDINGS, TITLES

__all__ = ["READINGS", "PASS3", "IDENTICAL", "EXTRA", "GROUP", "PRE_CALIBRATION",
           "section_readings"]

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

_PASS3 = ("the behaviour before the third pass, everything else at the default; at the "
          "first 3 seeds, against the default at the same seeds.")

#: The third pass's readings, one ablation each: the setting reverted to the behaviour
#: before the third pass.  ``thesis`` is the value that is the thesis's reading (the
#: default).
PASS3 = (
    {"name": "m1_ep1_set_period", "reading": "M1", "group": GROUP, "optional": True,
     "seeds": 3, "label": "M1 reverted: ep1_set in all of info", "commit": "8e319ce",
     "setting": "ep1_set_period", "thesis": "description",
     "change": "ep1_set acts in shape description only (Figure 2)",
     "params": {"ep1_set_period": "info"}, "requires": "ep1_set_period",
     "lines": "836-837, 2852-2857",
     "reason": "ep1_set acts in the whole info stage, shape matching too "
               "(ep1_set_period=info), " + _PASS3},
    {"name": "m2_orientation_push", "reading": "M2", "group": GROUP, "optional": True,
     "seeds": 3, "label": "M2 reverted: push by the estimate", "commit": "158d47c",
     "setting": "orientation_push", "thesis": "object",
     "change": "Listing 11's push uses the true object's radius",
     "params": {"orientation_push": "estimate"}, "requires": "orientation_push",
     "lines": "1433-1451",
     "reason": "orientation's push Wx + R - 13 takes the estimated radius "
               "(orientation_push=estimate), " + _PASS3},
    {"name": "r1_ep3_start", "reading": "R1", "group": GROUP, "optional": True,
     "seeds": 3, "label": "R1 reverted: ep3 starts at 0.5", "commit": "07ba2fe",
     "setting": "ep3_start_rate", "thesis": "listing5",
     "change": "ep3's sub-rating when shape matching starts is Listing 5's 0.20",
     "params": {"ep3_start_rate": "assumed"}, "requires": "ep3_start_rate",
     "lines": "2375, 1253",
     "reason": "ep3 starts shape matching at the assumed 0.5 (ep3_start_rate=assumed), "
               + _PASS3},
    {"name": "r2_decrease_step", "reading": "R2", "group": GROUP, "optional": True,
     "seeds": 3, "label": "R2 reverted: decrease as a factor", "commit": "b3f3249",
     "setting": "decrease_rule", "thesis": "step",
     "change": "\"decrease\" subtracts 1 - factor, floored at 0",
     "params": {"decrease_rule": "factor"}, "requires": "decrease_rule",
     "lines": "1124, 1160, (II-3) 4888-4890, 3502-3506",
     "reason": "decrease(...) multiplies by the factor (decrease_rule=factor), " + _PASS3},
    {"name": "m3_ep1_slide", "reading": "M3", "group": GROUP, "optional": True,
     "seeds": 3, "label": "M3 reverted: slide on the touched object", "commit": "sim.next_contact_first",
     "setting": "ep1_slide", "thesis": "first_surface",
     "change": "an EP1 slide meets the first surface along its way over all objects",
     "params": {"ep1_slide": "touched"}, "requires": "ep1_slide",
     "lines": "3209-3212",
     "reason": "an EP1 slide is projected onto the touched object only "
               "(ep1_slide=touched), " + _PASS3},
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

#: The third pass's readings reverted together: the second pass's model.
PASS3_ALL = {"name": "pass3_all", "label": "all five reverted (the second pass)",
             "optional": True, "seeds": 3,
             "params": {k: v for ab in PASS3 for k, v in ab["params"].items()},
             "requires": "ep1_slide",
             "reason": "every reading of the third pass reverted together "
                       "(docs/fidelity.md, \"Named settings: the third pass\"): the second "
                       "pass's model; at the first 3 seeds, against the default at the same "
                       "seeds."}

#: Opt-in, not single reverts: the first pass whole (every reading reverted, the third
#: pass's too, and the calibration before issue 8: the episodes of main at c1a8163,
#: tests/test_readings.py),
#: the six readings before the recalibration, and Table 4 as printed.
EXTRA = (
    {"name": "first_pass", "label": "the first pass", "optional": True, "seeds": 1,
     "params": dict({k: v for ab in READINGS + PASS3 for k, v in ab["params"].items()},
                    **PRE_CALIBRATION),
     "requires": "eq16_count",
     "reason": "every reading reverted and the constants calibrated before issue 8 "
               "(wrist_step 0.85, grasp_wrist_step 2.6): the first pass's episodes exactly "
               "(main at c1a8163); at seed 0."},
    {"name": "uncalibrated", "label": "before the recalibration", "optional": True,
     "seeds": 1, "params": dict(PASS3_ALL["params"], **PRE_CALIBRATION),
     "requires": "wrist_step",
     "reason": "issue 8's six readings (the third pass's reverted) with the constants "
               "calibrated before them (wrist_step 0.85, grasp_wrist_step 2.6, 2e97645's "
               "parent): what the recalibration moved; at seed 0."},
    {"name": "table4_printed", "label": "Table 4 as printed", "optional": True, "seeds": 1,
     "params": {"table4_behind": "printed"}, "requires": "table4_behind",
     "reason": "the wrist moves forward when the grasp plane is behind the centre, as Table 4 "
               "prints it read with Table 5's \"behind\" (seed lines 1201-1202, 1495); not the "
               "first pass's reading (its motion is the default's); at seed 0."},
    PASS3_ALL,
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


def _every_finding(runs: dict, names: list, TITLES, skip, md_table) -> list:
    """The table of every finding: the default beside each of ``names`` (bold: moved)."""
    first = runs[names[0]]
    rows = []
    for f in first.get("versus") or []:
        if f.get("construction") or f["id"] in skip:
            continue
        row = [f["id"], TITLES.get(f["id"], ""), f["verdict"]]
        for name in names:
            other = {g["id"]: g["verdict"] for g in runs[name]["found"]}
            v = other.get(f["id"], "no data")
            row.append(f"**{v}**" if v not in ("no data", f["verdict"]) else v)
        rows.append(row)
    return (["Every finding (bold: moved):", ""]
            + md_table(["id", "finding", "default"] + [f"{runs[n]['label']}" for n in names],
                        rows)
            + [""])


def section_readings(ctx) -> list:
    """The report's section: for each reading, which findings moved with its other value.

    Issue 8's six changes, each reverted alone, then the third pass's readings, each at
    its other value alone and all together.  ``ctx`` is :class:`eos_bridge.experiments.report.Context`;
    the section is empty unless the reading ablations ran (``--ablations readings``).
    """
    runs = {a["name"]: a for a in ctx.ablations if a.get("group") == GROUP}
    if not runs:
        return []
    issue8 = {n: a for n, a in runs.items() if n in {ab["name"] for ab in READINGS}}
    lines = []
    if issue8:
        seeds = sorted({s for a in issue8.values() for s in a.get("seeds") or []})
        lines += ["## Issue 8's readings, each reverted alone", "",
                  "Each change of issue 8 undone by its named setting (docs/fidelity.md, \"Named "
                  "settings\"), everything else at the default, beside the default at the same "
                  f"seed{'s' if len(seeds) > 1 else ''} ({', '.join(map(str, seeds))}). A "
                  "finding *moved* with a change when its verdict with the change reverted "
                  "differs from the default's. The jaw findings (no seed, not rerun) cannot "
                  "move.", ""]
        summary = []
        for ab in READINGS:
            entry = issue8.get(ab["name"])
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
        lines += md_table(["change",
                            "findings that move when it is reverted (default → reverted)"],
                           summary)
        lines.append("")
        names = [ab["name"] for ab in READINGS if (issue8.get(ab["name"]) or {}).get("found")]
        if names:
            lines += _every_finding(issue8, names, TITLES, SEEDLESS_FINDINGS, md_table)
    pass3 = {n: a for n, a in runs.items() if n in {ab["name"] for ab in PASS3}}
    together = next((a for a in ctx.ablations if a["name"] == PASS3_ALL["name"]), None)
    if together is not None:
        pass3[PASS3_ALL["name"]] = together
    if pass3:
        seeds = sorted({s for a in pass3.values() for s in a.get("seeds") or []})
        lines += ["## The third pass's readings, each reverted alone", "",
                  "Each reading of the third pass (docs/fidelity.md, \"Named settings: the third "
                  "pass\") set back by its named setting to the behaviour before, everything "
                  "else at the default, then all of them together, beside the default at the same "
                  f"seed{'s' if len(seeds) > 1 else ''} ({', '.join(map(str, seeds))}). "
                  "\"thesis\" is the value that is the thesis's reading.", ""]
        summary = []
        for ab in PASS3 + (PASS3_ALL,):
            entry = pass3.get(ab["name"])
            if entry is None:
                continue
            if "reading" in ab:
                head = (f"{ab['reading']}. {ab['change']}: `{ab['setting']}` = "
                        f"{entry['params'][ab['setting']]} (thesis: {ab['thesis']}; "
                        f"{ab['commit']}; seed lines {ab['lines']})")
            else:
                head = "all together: " + ", ".join(f"`{k}` = {v}"
                                                    for k, v in entry["params"].items())
            if not entry.get("found"):
                summary.append([head, "not run: " + (entry.get("reason") or "")])
                continue
            moved = _moves(entry, SEEDLESS_FINDINGS)
            summary.append([head, "; ".join(f"{fid} {TITLES.get(fid, '')}: {a} → {b}"
                                            for fid, a, b in moved) or "none"])
        lines += md_table(["reading", "findings that move when it is reverted "
                            "(default → reverted)"], summary)
        lines.append("")
        names = [ab["name"] for ab in PASS3 + (PASS3_ALL,)
                 if (pass3.get(ab["name"]) or {}).get("found")]
        if names:
            lines += _every_finding(pass3, names, TITLES, SEEDLESS_FINDINGS, md_table)
    return lines
