"""The findings of ``eos reproduce``: each claim Chapter 5 (and 6) makes in words, as a rule.

Each finding is one small function of the records (``{"experiment", "params",
"result"}``, as in ``results.json``, drawn from the results store) that returns
``{"id", "claim", "thesis", "ours", "verdict", "evidence"}``; the thesis's numbers
and the tolerances are the constants below, each with its seed line.
:func:`findings` judges every finding at each seed separately and then over the
seeds: ``holds`` at 80% of the seeds or more, ``differs`` at 20% or fewer, else
``mixed`` (one seed: that seed's verdict, as before).  Findings that agree by
construction (the calibration target, the jaw faces chosen to fit) are marked in
:data:`BY_CONSTRUCTION` and are not counted among those that hold.
"""

from __future__ import annotations

from collections import Counter

from ..episode.scene import CASES, positions
from ..jaw.gripper import FACES, THESIS

__all__ = ["findings", "TITLES", "BY_CONSTRUCTION", "TRAINING", "finding_set",
           "judge_over_seeds", "MECHANISMS", "CATEGORIES"]

#: The cycle limit of every Chapter 5 run: far above any grasp seen (the thesis's
#: largest total is about 930), so a run that reaches it is one that never ends.
MAX_CYCLES = 2000

#: The baseline (Section 5.1, seed lines 2701-2716): what every run starts from.
BASELINE = {"shape": "sphere", "radius": 30.0, "case": None, "finger": 3, "position": "1",
            "weights": [0.30, 0.70], "seed": 0, "max_cycles": MAX_CYCLES}

_SHAPES = ("sphere", "cylinder")

# ---------------------------------------------------------------------------
# What the thesis says (seed line numbers of 000_d9b90850dc172b64.txt)
# ---------------------------------------------------------------------------

#: Section 5.1 (seed lines 2714-2728): the baseline.
THESIS_BASELINE = {"info": 471, "grasp": 208, "total": 679}

#: Table 9 (seed lines 3313-3323): the same for fingers 1, 2 and 3.
THESIS_TABLE9 = {"sphere": {"info": 471, "grasp": 208, "total": 679},
                 "cylinder": {"info": 418, "grasp": 217, "total": 635}}

#: Table 8 (seed lines 2988-3008) with the text (lines 3017-3019, 3573-3609):
#: spheres grasped for 17.5 <= r <= 37.5, cylinders for 10 <= r <= 37.5; r = 40
#: (80 units tall) is "not graspable and the program ends" (lines 3586-3592).
THESIS_GRASPED = {"sphere": (17.5, 37.5), "cylinder": (10.0, 37.5)}

#: What survives of Table 8's cells, radius -> (sphere cell, cylinder cell).
#: "Yes" survives in the scan; "lost" is a cell the scan dropped; the text's
#: reading is in :func:`_thesis_table8_cell`.
_TABLE8_SEED = {
    10.0: (None, "Yes"), 12.5: (None, "Yes"), 15.0: (None, "Yes"),
    17.5: ("Yes", "Yes"), 20.0: ("lost", "lost"), 22.5: ("Yes", "Yes"), 25.0: ("Yes", "Yes"),
    27.5: ("Yes", "Yes"), 30.0: ("Yes", "Yes"), 32.5: ("Yes?", "Yes?"), 35.0: ("Yes?", "Yes?"),
    37.5: ("Yes", "Yes"), 40.0: (None, None),
}

#: Table 10's finger-2 positions the text names (seed lines 3404-3411, 3459-3469).
DOUBLE_CONTACT = ("2a", "3a", "4f", "5f", "4g", "5g")
SPECIAL_3FG = ("3f", "3g")

#: Section 5.4 (seed lines 3526-3533): the total at the lowest stable Wo, where the
#: monotonic fall ends, and the optimum.
THESIS_LOWEST_STABLE_TOTAL = 932
THESIS_FALL_END_WO = 0.75
THESIS_OPTIMUM_WO = 0.80

#: Tolerances of the verdicts (stated in the report beside each use).
SLIGHT = 0.10      # "slightly fewer info cycles": at most 10% fewer
MARKED = 0.10      # "markedly different": at least 10% apart
NEAR_NUMBER = 0.10  # a single number of the thesis (932) "holds" within 10%
ABOUT = 0.20       # "about 900 ... about 400": within 20%
SIMILAR = 0.05     # "similar to Case I": within 5%

_EPS = 1e-9


def _face_index(face) -> int:
    return FACES.index(face) if face in FACES else -1


def _position_index(position) -> int:
    names = positions()
    return names.index(position) if position in names else len(names)



# ---------------------------------------------------------------------------
# Findings: pure functions of the records
# ---------------------------------------------------------------------------


def _runs(records, experiment: str) -> list:
    return [r for r in records if r.get("experiment") == experiment]


def _ok(result) -> bool:
    return isinstance(result, dict) and result.get("outcome") == "tip_grasp"


def _cyc(result) -> tuple:
    """``(info, grasp, total)``; a jaw run's ``cycles`` is one number: ``(None, None, n)``."""
    c = (result or {}).get("cycles") or {}
    if isinstance(c, int):
        return None, None, c
    return c.get("info"), c.get("grasp"), c.get("total")


def _fmt(result) -> str:
    """``info/grasp/total`` of a grasp, else the outcome."""
    if result is None:
        return "not run"
    if not _ok(result):
        outcome = result.get("outcome")
        total = _cyc(result)[2]
        return f"{outcome}" + (f" at {total}" if total is not None else "")
    i, g, t = _cyc(result)
    return f"{i}/{g}/{t}"


def _pct(ours, thesis) -> str:
    return f"{100.0 * (ours - thesis) / thesis:+.0f}%"


def _by(records, experiment: str, *keys) -> dict:
    """``{(param values...): result}`` of one experiment (one key: the bare value)."""
    out = {}
    for r in _runs(records, experiment):
        p = r.get("params", {})
        k = tuple(tuple(p.get(x)) if isinstance(p.get(x), list) else p.get(x) for x in keys)
        out[k[0] if len(keys) == 1 else k] = r.get("result")
    return out


def _finding(fid, claim, thesis, ours, verdict, evidence) -> dict:
    return {"id": fid, "claim": claim, "thesis": thesis, "ours": ours, "verdict": verdict,
            "evidence": evidence}


def _no_data(fid, claim, thesis, what) -> dict:
    return _finding(fid, claim, thesis, f"no data: {what} not in the records", "no data", {})


def _holds(flag: bool) -> str:
    return "holds" if flag else "differs"


def _slope(xs, ys) -> float:
    n = len(xs)
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    return sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx if sxx else 0.0


def _table8(records) -> dict:
    """``{shape: {radius: result}}``."""
    out = {s: {} for s in _SHAPES}
    for (shape, radius), result in _by(records, "table8", "shape", "radius").items():
        out.setdefault(shape, {})[float(radius)] = result
    return out


def _weights_runs(records) -> list:
    """``[(wd, wo, result)]`` of table12, by ascending Wo."""
    rows = [(float(w[0]), float(w[1]), res)
            for w, res in _by(records, "table12", "weights").items()]
    return sorted(rows, key=lambda row: row[1])


def _stable_by_23(wd: float, wo: float) -> bool:
    """Equation (23) read as the stable region: Wo > Wd and Wd != 0 (seed line 3497)."""
    return wo > wd + _EPS and wd > _EPS


def _f0_baseline(records):
    fid, claim = "F0", "the baseline episode takes 471 info + 208 grasp = 679 cycles (§5.1)"
    thesis = "471 + 208 = 679 (sphere r 30, finger 3, position 1, weights 0.30/0.70)"
    runs = _runs(records, "behaviour")
    if not runs:
        return _no_data(fid, claim, thesis, "the behaviour run")
    res = runs[0]["result"]
    if not _ok(res):
        return _finding(fid, claim, thesis, _fmt(res), "differs", {"outcome": res.get("outcome")})
    i, g, t = _cyc(res)
    ours = (f"{i} + {g} = {t} (the calibration target, design.md §8: the total is fitted; "
            f"info {i - 471:+d}, grasp {g - 208:+d})")
    return _finding(fid, claim, thesis, ours, _holds(t == THESIS_BASELINE["total"]),
                    {"info": i, "grasp": g, "total": t, "thesis": THESIS_BASELINE,
                     "calibrated": True})


def _f1_sphere_vs_cylinder(records):
    fid = "F1"
    claim = "spheres need more cycles than cylinders (§5.2.1 summary (i), Figures 30 and 32)"
    thesis = "sphere > cylinder in most cases (info stage and total); r 30: 679 vs 635 (Table 9)"
    t8 = _table8(records)
    common = sorted(r for r in t8["sphere"] if _ok(t8["sphere"][r]) and _ok(t8["cylinder"].get(r)))
    if not common:
        return _no_data(fid, claim, thesis, "radii where both shapes are grasped (table8)")
    sph = [_cyc(t8["sphere"][r]) for r in common]
    cyl = [_cyc(t8["cylinder"][r]) for r in common]
    more_total = [r for r, s, c in zip(common, sph, cyl) if s[2] > c[2]]
    more_info = [r for r, s, c in zip(common, sph, cyl) if s[0] > c[0]]
    mean_diff = sum(s[2] - c[2] for s, c in zip(sph, cyl)) / len(common)
    n = len(common)
    ours = (f"sphere total > cylinder total at {len(more_total)} of {n} radii both grasp "
            f"(info: {len(more_info)} of {n}); mean total difference {mean_diff:+.0f} cycles")
    return _finding(fid, claim, thesis, ours, _holds(len(more_total) > n / 2),
                    {"radii": common, "sphere_total": [s[2] for s in sph],
                     "cylinder_total": [c[2] for c in cyl], "sphere_info": [s[0] for s in sph],
                     "cylinder_info": [c[0] for c in cyl],
                     "sphere_more_total": len(more_total), "sphere_more_info": len(more_info),
                     "mean_total_difference": round(mean_diff, 1)})


def _f2_radius_trend(records):
    fid = "F2"
    claim = "cycles fall as the radius grows: the general trend, not monotonic (§5.2.1, Fig. 30-32)"
    thesis = "decreasing for both shapes, not monotonically"
    t8 = _table8(records)
    evidence, parts, flags = {}, [], []
    for shape in _SHAPES:
        rs = sorted(r for r, res in t8[shape].items() if _ok(res))
        if len(rs) < 2:
            continue
        totals = [_cyc(t8[shape][r])[2] for r in rs]
        slope = _slope(rs, totals)
        monotonic = all(b < a for a, b in zip(totals, totals[1:]))
        rises = sum(1 for a, b in zip(totals, totals[1:]) if b > a)
        evidence[shape] = {"radii": rs, "total": totals, "slope_per_unit": round(slope, 2),
                           "monotonic_decrease": monotonic, "rises": rises}
        flags.append(slope < 0)
        parts.append(f"{shape} {slope * 10:+.0f} cycles per 10 units of radius "
                     f"({'monotonic' if monotonic else f'not monotonic, {rises} rises'}, "
                     f"{totals[0]} at r {rs[0]:g} to {totals[-1]} at r {rs[-1]:g})")
    if len(flags) < 2:
        return _no_data(fid, claim, thesis, "at least two grasped radii per shape (table8)")
    return _finding(fid, claim, thesis, "; ".join(parts), _holds(all(flags)), evidence)


def _f3_radius_ranges(records):
    fid = "F3"
    claim = ("grasped radii: spheres 17.5-37.5, cylinders 10-37.5; r 40 fails for both "
             "(Table 8, §5.5)")
    thesis = "sphere 17.5-37.5, cylinder 10.0-37.5, r 40 not graspable"
    t8 = _table8(records)
    if not any(t8[s] for s in _SHAPES):
        return _no_data(fid, claim, thesis, "table8")
    mismatches, grasped = [], {}
    for shape in _SHAPES:
        lo, hi = THESIS_GRASPED[shape]
        grasped[shape] = sorted(r for r, res in t8[shape].items() if _ok(res))
        for r, res in sorted(t8[shape].items()):
            expected = lo - _EPS <= r <= hi + _EPS
            if _ok(res) != expected:
                mismatches.append(f"{shape} r {r:g}: {'grasped' if _ok(res) else res.get('outcome')}"
                                  f" (thesis: {'grasped' if expected else 'not grasped'})")

    def span(rs):
        return f"{rs[0]:g}-{rs[-1]:g} ({len(rs)} radii)" if rs else "none"

    ours = (f"sphere grasped {span(grasped['sphere'])}, cylinder {span(grasped['cylinder'])}; "
            + ("every radius as the thesis" if not mismatches else
               f"{len(mismatches)} radii differ: " + "; ".join(mismatches)))
    return _finding(fid, claim, thesis, ours, _holds(not mismatches),
                    {"grasped": grasped, "mismatches": mismatches})


def _f4_initial_finger(records):
    fid = "F4"
    claim = "the initial finger does not matter at position 1 (Table 9, §5.3.1)"
    thesis = "fingers 1, 2, 3 alike: sphere 471/208/679, cylinder 418/217/635"
    t9 = _by(records, "table9", "shape", "finger")
    evidence, parts, flags = {}, [], []
    for shape in _SHAPES:
        rows = {f: t9[(shape, f)] for f in (1, 2, 3) if (shape, f) in t9}
        if len(rows) < 2:
            continue
        same = all(_ok(r) for r in rows.values()) and \
            len({_cyc(r)[:2] for r in rows.values()}) == 1
        totals = [_cyc(r)[2] for r in rows.values() if _ok(r)]
        spread = max(totals) - min(totals) if totals else None
        evidence[shape] = {str(f): _fmt(r) for f, r in rows.items()}
        evidence[shape]["spread_total"] = spread
        flags.append(same)
        th = THESIS_TABLE9[shape]
        thesis_cells = f"thesis {th['info']}/{th['grasp']}/{th['total']}"
        if same:
            parts.append(f"{shape}: {_fmt(next(iter(rows.values())))} for every finger "
                         f"({thesis_cells}; total {_pct(totals[0], th['total'])})")
        else:
            parts.append(f"{shape}: " + ", ".join(f"finger {f} {_fmt(r)}" for f, r in rows.items())
                         + (f" (spread {spread} cycles" if spread is not None else " (")
                         + f"; {thesis_cells} for every finger)")
    if not flags:
        return _no_data(fid, claim, thesis, "table9")
    return _finding(fid, claim, thesis, "; ".join(parts), _holds(all(flags)), evidence)


def _f5_info_longer(records):
    fid = "F5"
    claim = "the info stage usually takes more cycles than the grasp stage (§5.1, §5.2.1 (ii))"
    thesis = "usually info > grasp (baseline 471 > 208)"
    ok = [r for r in records if _ok(r.get("result"))]
    if not ok:
        return _no_data(fid, claim, thesis, "a grasped run")
    longer = [r for r in ok if _cyc(r["result"])[0] > _cyc(r["result"])[1]]
    per = {}
    for r in ok:
        e = per.setdefault(r["experiment"], [0, 0])
        e[1] += 1
        e[0] += _cyc(r["result"])[0] > _cyc(r["result"])[1]
    ratio = sum(_cyc(r["result"])[0] / max(_cyc(r["result"])[1], 1) for r in ok) / len(ok)
    ours = f"info > grasp in {len(longer)} of {len(ok)} grasped runs; mean info/grasp {ratio:.2f}"
    return _finding(fid, claim, thesis, ours, _holds(len(longer) > len(ok) / 2),
                    {"info_longer": len(longer), "grasped_runs": len(ok),
                     "mean_info_over_grasp": round(ratio, 3),
                     "by_experiment": {k: {"info_longer": v[0], "grasped": v[1]}
                                       for k, v in sorted(per.items())}})


def _positions(records, finger: int) -> dict:
    return {pos: res for (f, pos), res in _by(records, "positions", "finger", "position").items()
            if f == finger}


def _majority(pos_results: dict) -> tuple:
    """The reference of Table 10's comparisons: position 1's (info, grasp).

    The text compares positions with "the majority" (seed lines 3363-3366), and the
    one surviving row of Table 10, position 1 (471/208/679), is the majority's value
    (Tables 10 and 11 agree on it).  Returns ``((info, grasp), matching, others)``:
    the reference, how many of the other (unnamed) grasped positions equal it,
    and how many there are; ``(None, 0, 0)`` if position 1 is missing or failed.
    """
    one = pos_results.get("1")
    if not _ok(one):
        return None, 0, 0
    ref = _cyc(one)[:2]
    named = set(DOUBLE_CONTACT) | set(SPECIAL_3FG) | {"1"}
    pairs = [_cyc(res)[:2] for p, res in pos_results.items() if p not in named and _ok(res)]
    return ref, sum(1 for pair in pairs if pair == ref), len(pairs)


def _median(values: list) -> float:
    v = sorted(values)
    n = len(v)
    return float(v[n // 2]) if n % 2 else (v[n // 2 - 1] + v[n // 2]) / 2.0


def _f6_double_contact(records):
    fid = "F6"
    claim = ("finger 2 at 2a, 3a, 4f, 5f, 4g, 5g (a double finger contact): slightly fewer info "
             "cycles than the majority, the same grasp cycles (Table 10 text, §5.3.2)")
    thesis = ("one 3-agent shape-description pattern fewer (about 3 info cycles fewer), grasp "
              "unchanged")
    pos = _positions(records, 2)
    major, count, n = _majority(pos)
    if major is None or not any(p in pos for p in DOUBLE_CONTACT):
        return _no_data(fid, claim, thesis, "finger 2's positions")
    mi, mg = major
    rows, good = {}, 0
    for p in DOUBLE_CONTACT:
        res = pos.get(p)
        if res is None:
            continue
        if not _ok(res):
            rows[p] = {"result": _fmt(res), "fits": False}
            continue
        i, g, _ = _cyc(res)
        fits = 0 < mi - i <= SLIGHT * mi and g == mg
        good += fits
        rows[p] = {"info": i, "grasp": g, "info_minus_majority": i - mi,
                   "grasp_minus_majority": g - mg, "fits": fits}
    desc = ", ".join(f"{p} {r['info_minus_majority']:+d} info/{r['grasp_minus_majority']:+d} grasp"
                     if "info" in r else f"{p} {r['result']}" for p, r in rows.items())
    ours = (f"against position 1's {mi}/{mg} (the majority's value; {count} of {n} other "
            f"positions equal it): {good} of {len(rows)} fit (fewer info cycles by at most "
            f"{SLIGHT:.0%}, grasp equal): {desc}")
    return _finding(fid, claim, thesis, ours, _holds(good == len(rows) == len(DOUBLE_CONTACT)),
                    {"majority": {"info": mi, "grasp": mg, "count": count, "of": n},
                     "positions": rows})


def _f7_3f_3g(records):
    fid = "F7"
    claim = ("finger 2 at 3f and 3g: markedly different from the majority (faster), identical "
             "to each other (§5.3.2)")
    thesis = "3f = 3g, a big variation, the faster achievement of each stage's goal"
    pos = _positions(records, 2)
    major, count, n = _majority(pos)
    if major is None or not all(p in pos for p in SPECIAL_3FG):
        return _no_data(fid, claim, thesis, "finger 2's positions 3f and 3g")
    f, g = pos["3f"], pos["3g"]
    mtotal = major[0] + major[1]
    if not (_ok(f) and _ok(g)):
        return _finding(fid, claim, thesis, f"3f {_fmt(f)}, 3g {_fmt(g)}", "differs",
                        {"3f": _fmt(f), "3g": _fmt(g)})
    identical = _cyc(f)[:2] == _cyc(g)[:2]
    dev = [(_cyc(x)[2] - mtotal) / mtotal for x in (f, g)]
    marked = all(d <= -MARKED for d in dev)
    ours = (f"3f {_fmt(f)}, 3g {_fmt(g)} ({'identical' if identical else 'not identical'}); "
            f"against position 1's total {mtotal}: {dev[0]:+.0%} and {dev[1]:+.0%} "
            f"(marked = at least {MARKED:.0%} fewer)")
    return _finding(fid, claim, thesis, ours, _holds(identical and marked),
                    {"3f": _fmt(f), "3g": _fmt(g), "identical": identical,
                     "majority_total": mtotal, "relative_difference": [round(d, 3) for d in dev]})


def _uniform(pos: dict) -> tuple:
    pairs = Counter(_cyc(res)[:2] for res in pos.values() if _ok(res))
    failed = sorted(p for p, res in pos.items() if not _ok(res))
    return pairs, failed


def _uniform_finding(fid, claim, thesis, pos: dict):
    """F8 and F16: whether every position of ``pos`` takes position 1's cycles."""
    pairs, failed = _uniform(pos)
    one = pos.get("1")
    ref = _cyc(one)[:2] if _ok(one) else None
    same = sorted((p for p, r in pos.items() if _ok(r) and _cyc(r)[:2] == ref),
                  key=_position_index)
    totals = [_cyc(r)[2] for r in pos.values() if _ok(r)]
    ours = (f"{len(pairs)} distinct info/grasp pairs over {len(pos)} positions; "
            f"{len(same)} of {len(pos)} equal position 1's {_fmt(one)}"
            + (f"; totals {min(totals)}-{max(totals)} (median {_median(totals):g})"
               if totals else "")
            + (f"; not grasped: {', '.join(sorted(failed, key=_position_index))}"
               if failed else ""))
    return _finding(fid, claim, thesis, ours, _holds(len(pairs) == 1 and not failed),
                    {"distinct_pairs": len(pairs), "positions": len(pos),
                     "equal_to_position_1": same, "not_grasped": failed,
                     "total_min": min(totals) if totals else None,
                     "total_max": max(totals) if totals else None})


def _f8_finger3_uniform(records):
    fid = "F8"
    claim = "finger 3: the same cycles at every contact position (Table 11)"
    thesis = "471/208/679 at every position"
    pos = _positions(records, 3)
    if not pos:
        return _no_data(fid, claim, thesis, "finger 3's positions")
    return _uniform_finding(fid, claim, thesis, pos)


def _f16_finger2_majority(records):
    fid = "F16"
    claim = ("finger 2: the positions other than 2a, 3a, 3f, 3g, 4f, 4g, 5f, 5g (the "
             "\"majority\") all take the cycles of position 1 (Table 10)")
    thesis = "the majority: 471/208/679, as position 1"
    pos = _positions(records, 2)
    named = set(DOUBLE_CONTACT) | set(SPECIAL_3FG)
    rest = {p: r for p, r in pos.items() if p not in named}
    if not rest:
        return _no_data(fid, claim, thesis, "finger 2's positions")
    return _uniform_finding(fid, claim, thesis, rest)


def _f9_instability(records):
    fid = "F9"
    claim = "the system is unstable for Wo <= Wd or Wd = 0, stable otherwise (Equation (23), §5.4)"
    thesis = "stable exactly where Wo > Wd and Wd != 0 (Wd 0.05 ... 0.45 on the grid)"
    rows = _weights_runs(records)
    if not rows:
        return _no_data(fid, claim, thesis, "table12")
    wrong = []
    for wd, wo, res in rows:
        if _ok(res) != _stable_by_23(wd, wo):
            wrong.append(f"Wd {wd:.2f}: {res.get('outcome')} ({'stable' if _ok(res) else 'unstable'}"
                         f", (23): {'stable' if _stable_by_23(wd, wo) else 'unstable'})")
    stable = [round(wd, 2) for wd, wo, res in rows if _ok(res)]
    ours = (f"stable (tip grasp) at Wd {', '.join(f'{w:.2f}' for w in sorted(stable)) or 'none'}; "
            + ("every Wd as (23)" if not wrong else f"{len(wrong)} of {len(rows)} differ: "
               + "; ".join(wrong)))
    outcomes = {f"{wd:.2f}": res.get("outcome") for wd, wo, res in rows}
    return _finding(fid, claim, thesis, ours, _holds(not wrong),
                    {"outcomes_by_wd": outcomes, "disagreements": len(wrong), "runs": len(rows)})


def _stable_totals(rows) -> list:
    """``[(wo, result)]`` of the runs stable both by (23) and in fact, ascending Wo."""
    return [(wo, res) for wd, wo, res in rows if _stable_by_23(wd, wo) and _ok(res)]


def _f10_optimum(records):
    fid = "F10"
    claim = "the optimum weights (fewest total cycles) are near Wo = 0.80, Wd = 0.20 (§5.4)"
    thesis = "optimum Wo = 0.80, Wd = 0.20 (the design's 0.70 is not the best)"
    rows = _weights_runs(records)
    ok = [(wo, res) for wd, wo, res in rows if _ok(res)]
    if not ok:
        return _no_data(fid, claim, thesis, "a stable table12 run")
    best = min(_cyc(res)[2] for _, res in ok)
    argmin = [round(wo, 2) for wo, res in ok if _cyc(res)[2] == best]
    at = {round(wo, 2): _cyc(res)[2] for wo, res in ok}
    near = any(abs(wo - THESIS_OPTIMUM_WO) <= 0.05 + _EPS for wo in argmin)
    ours = (f"fewest total {best} at Wo {', '.join(f'{w:.2f}' for w in argmin)}; "
            f"Wo 0.80: {at.get(0.8, 'not grasped')}, Wo 0.70: {at.get(0.7, 'not grasped')} "
            f"(near = within one 0.05 step)")
    return _finding(fid, claim, thesis, ours, _holds(near),
                    {"best_total": best, "best_wo": argmin, "total_by_wo":
                     {f"{w:.2f}": t for w, t in sorted(at.items())}})


def _f11_lowest_stable(records):
    fid = "F11"
    claim = "the total at the lowest stable Wo is 932 cycles (§5.4)"
    thesis = "932 at the lowest stable Wo (0.55 by (23))"
    rows = _weights_runs(records)
    st = _stable_totals(rows)
    if not st:
        return _no_data(fid, claim, thesis, "a run stable by (23) and grasped (table12)")
    wo, res = st[0]
    total = _cyc(res)[2]
    diff = (total - THESIS_LOWEST_STABLE_TOTAL) / THESIS_LOWEST_STABLE_TOTAL
    ours = (f"{total} at Wo {wo:.2f} ({diff:+.0%} against 932; holds = within "
            f"{NEAR_NUMBER:.0%})")
    return _finding(fid, claim, thesis, ours, _holds(abs(diff) <= NEAR_NUMBER + _EPS),
                    {"wo": round(wo, 2), "total": total, "thesis": THESIS_LOWEST_STABLE_TOTAL,
                     "relative_difference": round(diff, 3)})


def _f12_monotonic_fall(records):
    fid = "F12"
    claim = ("from the lowest stable Wo the total falls monotonically until Wo = 0.75, then "
             "oscillates (§5.4, Figure 45)")
    thesis = "monotonic decrease from 932 to Wo 0.75; up and down beyond"
    rows = _weights_runs(records)
    st = _stable_totals(rows)
    head = [(wo, _cyc(res)[2]) for wo, res in st if wo <= THESIS_FALL_END_WO + _EPS]
    tail = [(wo, _cyc(res)[2]) for wo, res in st if wo >= THESIS_FALL_END_WO - _EPS]
    if len(head) < 2:
        return _no_data(fid, claim, thesis, "two stable table12 runs up to Wo 0.75")
    steps = [b - a for (_, a), (_, b) in zip(head, head[1:])]
    falls = all(s <= 0 for s in steps) and head[-1][1] < head[0][1]
    turns = sum(1 for (_, a), (_, b), (_, c) in zip(tail, tail[1:], tail[2:])
                if (b - a) * (c - b) < 0)
    ours = (f"totals {' -> '.join(str(t) for _, t in head)} for Wo "
            f"{head[0][0]:.2f}-{head[-1][0]:.2f} ({'monotonic fall' if falls else 'not a monotonic fall'}"
            f"; steps {', '.join(f'{s:+d}' for s in steps)}); beyond 0.75: "
            f"{' -> '.join(str(t) for _, t in tail)} ({turns} turns)")
    return _finding(fid, claim, thesis, ours, _holds(falls),
                    {"wo": [round(w, 2) for w, _ in head], "total": [t for _, t in head],
                     "steps": steps, "after_0.75": {f"{w:.2f}": t for w, t in tail},
                     "turns_after": turns})


def _f20_info_dominates(records):
    fid = "F20"
    claim = "the weights' effect on the total is mostly the info stage's (§5.4)"
    thesis = "the variation of the total is mostly due to the info stage"
    st = _stable_totals(_weights_runs(records))
    if len(st) < 2:
        return _no_data(fid, claim, thesis, "two stable table12 runs")
    info = [_cyc(r)[0] for _, r in st]
    grasp = [_cyc(r)[1] for _, r in st]
    ri, rg = max(info) - min(info), max(grasp) - min(grasp)
    ours = f"over the stable Wo: info ranges {min(info)}-{max(info)} ({ri}), grasp " \
           f"{min(grasp)}-{max(grasp)} ({rg})"
    return _finding(fid, claim, thesis, ours, _holds(ri > rg),
                    {"info_range": ri, "grasp_range": rg, "runs": len(st)})


def _complex(records) -> dict:
    return _by(records, "complex", "case")


def _case_pair(records, first: str, second: str):
    """The results of two complex cases, or None if either was not run."""
    cx = _complex(records)
    if first not in cx or second not in cx:
        return None
    return cx[first], cx[second]


def _cases_text(a, b, first: str, second: str, delta: bool) -> str:
    """``case I 450/229/679, case III ...``, with the total's difference if ``delta``."""
    ours = f"case {first.split('-')[1]} {_fmt(a)}, case {second.split('-')[1]} {_fmt(b)}"
    if delta and _ok(a) and _ok(b):
        ours += f" (total {_cyc(b)[2] - _cyc(a)[2]:+d})"
    return ours


def _f13_sphere_iii(records):
    fid = "F13"
    claim = "sphere case III (cylinder on the left) never meets the cylinder: the counts of case I (§5.2.2)"
    thesis = "case III = case I at each stage"
    pair = _case_pair(records, "sphere-I", "sphere-III")
    if pair is None:
        return _no_data(fid, claim, thesis, "sphere-I and sphere-III")
    a, b = pair
    same = _ok(a) and _ok(b) and _cyc(a)[:2] == _cyc(b)[:2]
    ours = _cases_text(a, b, "sphere-I", "sphere-III", delta=not same)
    return _finding(fid, claim, thesis, ours, _holds(same),
                    {"sphere-I": _fmt(a), "sphere-III": _fmt(b)})


def _f14_cylinder_iii(records):
    fid = "F14"
    claim = "cylinder case III (r 30 cylinder, r 10 sphere on the left, 80 across) cannot be grasped: it stagnates (§5.2.2, §5.5)"
    thesis = "Figure 37 has no bar for case III: the hand stagnates and never grasps"
    cx = _complex(records)
    if "cylinder-III" not in cx:
        return _no_data(fid, claim, thesis, "cylinder-III")
    res = cx["cylinder-III"]
    outcome = res.get("outcome")
    kind = {"cycle_limit": "stagnation: the cycle limit", "ended": "the end agent stopped it",
            "tip_grasp": "grasped"}.get(outcome, outcome)
    ours = f"{_fmt(res)} ({kind})"
    one = cx.get("cylinder-I")
    if _ok(res) and one is not None:
        ours += f"; case I {_fmt(one)}"
    return _finding(fid, claim, thesis, ours, _holds(not _ok(res)),
                    {"outcome": outcome, "cycles": (res or {}).get("cycles")})


def _f17_cylinder_ii(records):
    fid = "F17"
    claim = "cylinder case II (sphere behind) is grasped, with more cycles than case I (§5.2.2)"
    thesis = "case II succeeds with a higher cycle requirement overall than case I"
    pair = _case_pair(records, "cylinder-I", "cylinder-II")
    if pair is None:
        return _no_data(fid, claim, thesis, "cylinder-I and cylinder-II")
    a, b = pair
    holds = _ok(a) and _ok(b) and _cyc(b)[2] > _cyc(a)[2]
    ours = _cases_text(a, b, "cylinder-I", "cylinder-II", delta=True)
    return _finding(fid, claim, thesis, ours, _holds(holds),
                    {"cylinder-I": _fmt(a), "cylinder-II": _fmt(b)})


def _f18_cylinder_iv(records):
    fid = "F18"
    claim = "cylinder case IV (sphere on top) is not detected: similar to case I (§5.2.2)"
    thesis = "case IV performs like case I"
    pair = _case_pair(records, "cylinder-I", "cylinder-IV")
    if pair is None:
        return _no_data(fid, claim, thesis, "cylinder-I and cylinder-IV")
    a, b = pair
    if not (_ok(a) and _ok(b)):
        return _finding(fid, claim, thesis,
                        _cases_text(a, b, "cylinder-I", "cylinder-IV", delta=False), "differs",
                        {"cylinder-I": _fmt(a), "cylinder-IV": _fmt(b)})
    d = (_cyc(b)[2] - _cyc(a)[2]) / _cyc(a)[2]
    ours = f"case I {_fmt(a)}, case IV {_fmt(b)} (total {d:+.1%}; similar = within {SIMILAR:.0%})"
    return _finding(fid, claim, thesis, ours, _holds(abs(d) <= SIMILAR + _EPS),
                    {"cylinder-I": _fmt(a), "cylinder-IV": _fmt(b), "relative_difference": round(d, 3)})


def _f19_complex_ranges(records):
    fid = "F19"
    claim = ("sphere-based objects vary within less than 200 cycles, cylinder-based ones are "
             "steadier (§5.5, Figures 34 and 37)")
    thesis = "sphere-based: a range under 200; cylinder-based: hardly any change (case III aside)"

    cx = _complex(records)
    tot = {k: [_cyc(cx[c])[2] for c in CASES if c.startswith(k) and _ok(cx.get(c))]
           for k in _SHAPES}
    if len(tot["sphere"]) < 2 or len(tot["cylinder"]) < 2:
        return _no_data(fid, claim, thesis, "two grasped cases of each kind")
    rs = max(tot["sphere"]) - min(tot["sphere"])
    rc = max(tot["cylinder"]) - min(tot["cylinder"])
    ours = (f"sphere-based range {rs} ({len(tot['sphere'])} grasped), cylinder-based {rc} "
            f"({len(tot['cylinder'])} grasped)")
    return _finding(fid, claim, thesis, ours, _holds(rs < 200 and rc < rs),
                    {"sphere_range": rs, "cylinder_range": rc, "sphere_totals": tot["sphere"],
                     "cylinder_totals": tot["cylinder"]})


def _f15_grasp_no_trend(records):
    fid = "F15"
    claim = "in the grasp stage neither shape consistently needs more cycles (§5.2.1, Figure 31)"
    thesis = "no sphere-vs-cylinder trend in grasp cycles"
    t8 = _table8(records)
    common = sorted(r for r in t8["sphere"] if _ok(t8["sphere"][r]) and _ok(t8["cylinder"].get(r)))
    if len(common) < 2:
        return _no_data(fid, claim, thesis, "radii where both shapes are grasped (table8)")
    more = [r for r in common if _cyc(t8["sphere"][r])[1] > _cyc(t8["cylinder"][r])[1]]
    share = len(more) / len(common)
    ours = (f"sphere grasp > cylinder grasp at {len(more)} of {len(common)} radii "
            f"(no trend = between 25% and 75%)")
    return _finding(fid, claim, thesis, ours, _holds(0.25 <= share <= 0.75),
                    {"sphere_more_grasp": len(more), "radii": len(common), "share": round(share, 3)})


def _f21_900_to_400(records):
    fid = "F21"
    claim = "from r 17.5 to 37.5 the total falls from about 900 to about 400 cycles (§5.5, Figure 32)"
    thesis = "about 900 -> about 400"
    t8 = _table8(records)
    tot = [_cyc(res)[2] for s in _SHAPES for r, res in t8[s].items()
           if 17.5 - _EPS <= r <= 37.5 + _EPS and _ok(res)]
    if len(tot) < 2:
        return _no_data(fid, claim, thesis, "grasped table8 runs between r 17.5 and 37.5")
    hi, lo = max(tot), min(tot)
    ok = abs(hi - 900) <= ABOUT * 900 and abs(lo - 400) <= ABOUT * 400
    ours = (f"largest total {hi} ({_pct(hi, 900)} against 900), smallest {lo} "
            f"({_pct(lo, 400)} against 400); about = within {ABOUT:.0%}")
    return _finding(fid, claim, thesis, ours, _holds(ok), {"max_total": hi, "min_total": lo})


def _f22_influence(records):
    fid = "F22"
    claim = ("of the factors varied, the radius has the most influence on the cycles, the "
             "secondary feature's location the least (§5.5)")
    thesis = ("radius: about 900 -> 400; secondary feature: under 200 (sphere-based), hardly "
              "any (cylinder-based); contact position and weights in between")

    def spread(results):
        t = [_cyc(r)[2] for r in results if _ok(r)]
        return (max(t) - min(t)) if len(t) >= 2 else None

    def widest(groups):
        """The largest spread of total cycles within one group (one shape, one finger)."""
        spreads = [v for v in (spread(g) for g in groups) if v is not None]
        return max(spreads) if spreads else None


    t8 = _table8(records)
    cx = _complex(records)
    # each factor varied on its own, with the rest fixed: one shape (or finger) at a time;
    # the initial finger alone is not a factor here (Table 9: no effect, §5.3.1)
    factors = {
        "radius": widest([list(t8[s].values()) for s in _SHAPES]),
        "contact position": widest([list(_positions(records, f).values()) for f in (2, 3)]),
        "weights": spread([res for _, res in _stable_totals(_weights_runs(records))]),
        "secondary feature": widest([[cx[c] for c in CASES if c.startswith(k) and c in cx]
                                     for k in _SHAPES]),
    }
    known = {k: v for k, v in factors.items() if v is not None}
    if "radius" not in known or "secondary feature" not in known or len(known) < 3:
        return _no_data(fid, claim, thesis, "table8, complex and one more experiment")
    most = max(known, key=known.get)
    least = min(known, key=known.get)
    ours = ("the widest total-cycle range when one factor is varied (one shape or finger at a "
            "time): " + ", ".join(f"{k} {v}" for k, v in sorted(known.items(), key=lambda kv: -kv[1]))
            + f"; most: {most}, least: {least}")
    return _finding(fid, claim, thesis, ours,
                    _holds(known["radius"] == known[most]
                           and known["secondary feature"] == known[least]),
                    {"ranges": known, "most": most, "least": least})


def _jaw_runs(records) -> dict:
    return {r["params"]["face"]: r["result"] for r in _runs(records, "jaw")}


def _f23_jaw_success(records):
    fid, claim = "F23", "which faces the jaw gripper grasps (Tables 15-17, §6.3)"
    thesis = ", ".join(f"{f} {'yes' if THESIS[f]['success'] else 'no'}" for f in FACES)
    runs = _jaw_runs(records)
    if set(runs) != set(FACES):
        return _no_data(fid, claim, thesis, "the jaw runs")
    differ = [f for f in FACES if bool(runs[f].get("success")) != THESIS[f]["success"]]
    ours = (", ".join(f"{f} {'yes' if runs[f].get('success') else 'no'}" for f in FACES)
            + (f"; differ: {', '.join(differ)}" if differ else "; all nine agree"))
    return _finding(fid, claim, thesis, ours, _holds(not differ), {"differ": differ})


def _f24_jaw_disc_order(records):
    fid, claim = "F24", "the discs tried and their order follow from the ratings (Tables 15-17)"
    thesis = "; ".join(f"{f} {','.join(THESIS[f]['discs_tried'])}" for f in FACES)
    runs = _jaw_runs(records)
    if set(runs) != set(FACES):
        return _no_data(fid, claim, thesis, "the jaw runs")
    differ = [f for f in FACES if list(runs[f].get("discs_tried", [])) != THESIS[f]["discs_tried"]]
    ours = ("; ".join(f"{f} {','.join(runs[f].get('discs_tried', []))}" for f in FACES)
            + (f"; differ: {', '.join(differ)}" if differ else "; all nine agree"))
    return _finding(fid, claim, thesis, ours, _holds(not differ), {"differ": differ})


def _f25_jaw_cycles(records):
    fid = "F25"
    claim = "the cycles each face takes (Tables 15-17; 631 is the cap)"
    thesis = ", ".join(f"{f} {THESIS[f]['cycles']}" for f in FACES)
    runs = _jaw_runs(records)
    if set(runs) != set(FACES):
        return _no_data(fid, claim, thesis, "the jaw runs")
    off = {f: _cyc(runs[f])[2] - THESIS[f]["cycles"] for f in FACES}
    far = [f for f in FACES if abs(off[f]) > NEAR_NUMBER * THESIS[f]["cycles"]]
    ours = (", ".join(f"{f} {_cyc(runs[f])[2]} ({off[f]:+d})" for f in FACES)
            + f"; {len(FACES) - len(far)} of {len(FACES)} within 10%"
            + (f" (off: {', '.join(far)})" if far else ""))
    return _finding(fid, claim, thesis, ours, _holds(not far), {"offsets": off, "far": far})


_FINDINGS = (
    _f0_baseline, _f1_sphere_vs_cylinder, _f2_radius_trend, _f3_radius_ranges,
    _f4_initial_finger, _f5_info_longer, _f6_double_contact, _f7_3f_3g, _f8_finger3_uniform,
    _f9_instability, _f10_optimum, _f11_lowest_stable, _f12_monotonic_fall, _f13_sphere_iii,
    _f14_cylinder_iii, _f15_grasp_no_trend, _f16_finger2_majority, _f17_cylinder_ii,
    _f18_cylinder_iv, _f19_complex_ranges, _f20_info_dominates, _f21_900_to_400, _f22_influence,
    _f23_jaw_success, _f24_jaw_disc_order, _f25_jaw_cycles,
)

#: Short titles of the findings, as printed in the report (``**F4 initial finger**``).
TITLES = {
    "F0": "baseline", "F1": "sphere vs cylinder", "F2": "radius trend",
    "F3": "radius ranges", "F4": "initial finger", "F5": "info longer than grasp",
    "F6": "double finger contact", "F7": "positions 3f and 3g", "F8": "finger 3 uniform",
    "F9": "instability (23)", "F10": "optimum weights", "F11": "total at lowest stable Wo",
    "F12": "fall to Wo 0.75", "F13": "sphere case III", "F14": "cylinder case III",
    "F15": "grasp stage no shape trend", "F16": "finger 2 majority",
    "F17": "cylinder case II", "F18": "cylinder case IV", "F19": "complex objects' ranges",
    "F20": "weights act on info", "F21": "900 to 400 cycles", "F22": "factor influence",
    "F23": "jaw faces grasped", "F24": "jaw disc order", "F25": "jaw cycles",
}


#: The findings that agree by construction, with why: listed apart in the report,
#: never counted among the findings that hold (issue 8).
BY_CONSTRUCTION = {
    "F0": "the baseline's total of 679 cycles is the calibration target (design.md §8): "
          "the open constants were fitted to it",
    "F23": "the faces were chosen to fit the words that say who succeeds (docs/jaw.md)",
    "F24": "Table 14's sub-ratings were derived from the thesis's disc orders (docs/jaw.md)",
}

#: design.md §8's declared training set, with what each finding targets: the only
#: findings a calibration may fit.  Every other finding is held out: never an
#: objective, never a reason to pick a value (its agreement is the evidence).
TRAINING = {
    "F0": "the baseline's 471 info + 208 grasp cycles",
    "F3": "Table 8's grasped ranges (spheres 17.5-37.5, cylinders 10-37.5, r 40 not)",
    "F9": "Table 12's stability boundary (Equation 23)",
    "F10": "Table 12's optimum at Wo 0.80",
    "F11": "Table 12's 932 cycles at the lowest stable Wo",
    "F12": "Table 12's fall to Wo 0.75",
}


#: The kinds of mechanism a finding that differs from the thesis can have.
CATEGORIES = ("reading", "open constant", "lost scene", "irreducible", "not traced")

#: Why a finding differs where it does: ``(category, mechanism, thesis seed lines)``,
#: from the traces (docs/fidelity-pass3.md, docs/sensitivity.md); the report prints it
#: under every finding that differs or is mixed.  "not traced": no trace found it.
MECHANISMS = {
    "F0": ("open constant", "the grasp stage is 58 short (500 + 150): the readings took EP1's "
           "error out of it and nothing was refitted; wrist_step alone does not mend the split "
           "(0.75: 526 + 151), Table 7's lost defaults and the grasp steps decide it",
           "2714-2728, 1642"),
    "F1": ("not traced", "not traced: holds under every reading and ablation tried",
           "3117-3118"),
    "F2": ("not traced", "not traced: holds under every reading and ablation tried",
           "3119-3121, 3640-3645"),
    "F3": ("open constant", "spheres r 35, 37.5 end as too big: 2R_est >= 76 on four EP1 "
           "readings whose curvature error is absolute (ep1_noise; 0.0001 grasps r 37.5); "
           "cylinders r 10-17.5 end as Equation (22) fails, contacts 29-37 deg before the "
           "poles (mu, max_overlap); the training fits pin ep1_noise at 0.0003-0.0009, where "
           "sphere r 37.5 still ends; training-wide-f3-3seeds holds it (ep1_noise 9e-6, mu "
           "0.99, max_overlap 11.9)",
           "2988-3008, 3573-3609"),
    "F4": ("open constant", "wrist_decay moves it most (sensitivity.md); reverting M1 (the "
           "stray ep1_set slide of shape matching) loses it; its one differing seed is not "
           "traced", "3313-3323, 836-837"),
    "F5": ("open constant", "wrist_decay moves it (sensitivity.md); no reading moved it",
           "2714-2728, 3118-3119"),
    "F6": ("irreducible", "4f, 5f, 4g, 5g fit (finger 1 touches at the start, 3 info "
           "cycles fewer); no map of 45 deg sectors also puts 2a and 3a on finger 1's side",
           "3404-3411, 3338-3341"),
    "F7": ("irreducible", "3f and 3g are a double contact, 3 info cycles fewer, not markedly "
           "faster: the thesis leaves the cause of their big variation open", "3459-3476"),
    "F8": ("open constant", "EP1's noise: its readings' error, met at each position's own "
           "contacts, moves the estimate, and some positions' grasp stage takes one cycle "
           "more (seed 0: 500/150 at 18 positions, 500/151 at 15) at half the seeds; "
           "with ep1_noise 0 (the ablation) all 33 positions give one episode (498/151/649), "
           "and the fits that lower it hold it (training-wide-3seeds, 0.0005: 8 of 10; "
           "training-wide-f3-3seeds, 9e-6: 10 of 10)", "3375-3391, 2234"),
    "F9": ("reading", "R1 (ep3's 0.20 at shape matching) and R2 (decrease as a step) make "
           "it; reverting either loses it, and so does a wrist default under ep3's (both fits "
           "stay stable at some Wd >= Wo)",
           "3497-3522, 1253, 2375, 1124, 1160"),
    "F10": ("open constant", "the fewest cycles sit next to the boundary (Wo 0.55-0.65): the "
            "wrist makes about 85 forward moves at every weight and turns more with Wd; "
            "Table 7's lost defaults set the slope (training-wide-3seeds holds it at 10 of "
            "10: fingers 2 and 3 over finger 1's 0.60, the wrist under ep3)",
            "3546-3549, 1642"),
    "F11": ("open constant", "602 at the lowest stable Wo against 932, for the slope of F10: "
            "Table 7's lost defaults (training-wide-3seeds: 930)", "3542-3543, 1642"),
    "F12": ("open constant", "the total is flat from Wo 0.55 and rises at 0.70, no fall: "
            "Table 7's lost defaults, the slope of F10 (training-wide-3seeds falls "
            "930 -> 667)", "3542-3545, 1642"),
    "F13": ("reading", "M1 and M3 together keep the probe off the cylinder; reverting M1, or "
            "M3 without M1, meets it", "3206-3208, 3209-3212"),
    "F14": ("reading", "reverting M1 or R2 makes it mixed; the demo fit and the training "
            "fit at 140 trials lose it (case III grasped, 480 cycles), not traced further; "
            "training-wide-f3-3seeds loses it by max_overlap 11.9 (fitted for Table 8's small "
            "cylinders): a link-3 contact that far from the tip counts as a fingertip and "
            "case III is grasped in 433 (at 10 it ends, 437)",
            "3257-3264, 3596-3600"),
    "F15": ("not traced", "not traced: the shapes' grasp stages are close, so one radius "
            "decides a seed (holds at 8 of 10)", "2982-3121"),
    "F16": ("lost scene", "positions outside the thesis's list take a double contact (3 "
            "info cycles fewer) or one cycle more: the lost map (Figure 39) and EP1's first "
            "slide direction (Listing 9 leaves its sign open) decide which", "3338-3351, "
            "1339-1340, 3404-3411"),
    "F17": ("lost scene", "the wrap passes 5.05 units short of the sphere behind, so case II "
            "is case I; the sphere's placement (Figure 36) is lost (20 units lower: touched, "
            "862 cycles)", "3215-3220, 3255-3257"),
    "F18": ("reading", "M1 and M3 together keep the probe off the sphere on top; M3 without "
            "M1 meets it", "3266-3267, 3209-3212"),
    "F19": ("lost scene", "sphere case IV's cylinder is met early and grasped in 337, 313 "
            "under case I; case II's never met: the placements of Figure 33 are lost",
            "3130-3212, 3650-3652"),
    "F20": ("open constant", "holds by default; every fit (Table 7's wrist and ep3 defaults, "
            "the wrist's decay and steps) widens the grasp stage over the stable Wo (demo "
            "114-374, training-3seeds 146-226, training-wide-3seeds 160-331: finger 2's fitted "
            "0.85 keeps the fingers moving in the grasp stage at high Wd, 290 finger moves "
            "at Wo 0.55 against 130 at 0.80)", "3544-3545"),
    "F21": ("open constant", "the fingers' closing on a small sphere: at r 17.5 they move "
            "1,021 times against 507 at r 30 (joint_step's 5 deg a move), 1,235 cycles; "
            "joint_step, calibrated on the baseline and in no fit, moves it unevenly (7 deg: "
            "985; 9 deg: the cycle limit), and so do the fits (1,169-1,173)", "3640-3645"),
    "F22": ("irreducible", "the contact position varies the total least (4 cycles), as 3f "
            "and 3g are not markedly faster (F7); the secondary feature by 318 (F19)",
            "3640-3652"),
    "F25": ("lost scene", "square 1 meets disc A's goal at cycle 6 against 33: the faces' "
            "sizes and turns are lost, chosen to fit who succeeds; the cycles were not tuned",
            "4301-4310"),
}


def finding_set(fid: str) -> str:
    """``"training"`` if finding ``fid`` is in design.md §8's training set, else ``"held out"``."""
    return "training" if fid in TRAINING else "held out"


#: At least this share of the seeds for "holds", at most 1 - this for "differs".
HOLDS_SHARE = 0.8

#: Experiments whose runs have no seed (the jaw gripper's EOS is deterministic):
#: their records join every seed's findings.
SEEDLESS = ("jaw",)

#: The findings over seedless runs alone: judged once, not once per seed.
SEEDLESS_FINDINGS = ("F23", "F24", "F25")


def _findings_one(records: list) -> list:
    return [f(records) for f in _FINDINGS]


def _seed(record) -> int:
    return int((record.get("params") or {}).get("seed") or 0)


def judge_over_seeds(verdicts: list) -> tuple:
    """``(verdict, holds, of)`` over the seeds' verdicts (``no data`` ones left out)."""
    judged = [v for v in verdicts if v in ("holds", "differs")]
    if not judged:
        return "no data", 0, 0
    k, n = judged.count("holds"), len(judged)
    if n == 1:
        return judged[0], k, n
    if k >= HOLDS_SHARE * n - 1e-9:
        return "holds", k, n
    if k <= (1 - HOLDS_SHARE) * n + 1e-9:
        return "differs", k, n
    return "mixed", k, n


def findings(records: list) -> list:
    """The verdict on each claim Sections 5.1-5.5 make in words, from the records alone.

    Parameters
    ----------
    records : list of dict
        ``{"experiment", "params", "result"}`` as in ``results.json`` (any
        subset: a claim whose runs are missing gets the verdict ``"no data"``),
        at one seed or several (``params["seed"]``).

    Returns
    -------
    list of dict
        ``{"id", "claim", "thesis", "ours", "verdict", "evidence", "seeds",
        "construction"}``.  Each finding is judged at every seed on that seed's
        runs (the seedless jaw runs join each); ``verdict`` is the judgement over
        the seeds (:func:`judge_over_seeds`): ``"holds"``, ``"differs"``,
        ``"mixed"`` or ``"no data"``; ``seeds`` is ``{"holds": k, "of": n,
        "by_seed": {seed: verdict}}``; ``ours`` and ``evidence`` are the first
        seed's (prefixed, with several seeds, by "holds at k of n seeds");
        ``construction`` says why the finding agrees by construction, or is None;
        ``set`` is ``"training"`` or ``"held out"`` (:data:`TRAINING`).
    """
    seeded = [r for r in records if r.get("experiment") not in SEEDLESS]
    shared = [r for r in records if r.get("experiment") in SEEDLESS]
    seeds = sorted({_seed(r) for r in seeded}) or [0]
    per_seed = {s: _findings_one([r for r in seeded if _seed(r) == s] + shared) for s in seeds}
    out = []
    for index, first in enumerate(per_seed[seeds[0]]):
        if first["id"] in SEEDLESS_FINDINGS:
            by_seed = {"-": first["verdict"]}
        else:
            by_seed = {str(s): per_seed[s][index]["verdict"] for s in seeds}
        verdict, k, n = judge_over_seeds(list(by_seed.values()))
        found = dict(first)
        if n > 1:
            found["ours"] = f"holds at {k} of {n} seeds; at seed {seeds[0]}: {first['ours']}"
        found["verdict"] = verdict
        found["seeds"] = {"holds": k, "of": n, "by_seed": by_seed}
        found["construction"] = BY_CONSTRUCTION.get(first["id"])
        found["set"] = finding_set(first["id"])
        out.append(found)
    return out
