"""The report of ``eos reproduce``: figures and Markdown drawn from the store's records.

:func:`write_report` writes ``report.md`` and its PNG figures.  The report is a list
of sections (:data:`SECTIONS`), each a function ``section(ctx) -> list of lines``
over a :class:`Context` (the records, the findings, the output folder, the store's
extras); a later issue appends its section to :data:`SECTIONS` (or passes
``sections=`` to :func:`write_report`) without touching the others.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Optional

from ..checks.paths import Outputs
from ..episode.scene import CASES, RING_POLAR_DEG, front_offset, positions
from ..jaw.gripper import FACES, THESIS
from ..plot import pyplot
from ..plot.episode import SHAPE_DESCRIPTION_AGENTS, execution_profile, plot_episode
from ..stansfield.rules import stansfield_section
from ._markdown import md_table
from .closure_report import closure_records, closure_section
from .findings import (_EPS, _SHAPES, _TABLE8_SEED, BASELINE, DOUBLE_CONTACT, MAX_CYCLES,
                       MECHANISMS, SEEDLESS_FINDINGS, SPECIAL_3FG, THESIS_GRASPED,
                       THESIS_LOWEST_STABLE_TOTAL, THESIS_OPTIMUM_WO, THESIS_TABLE9, TITLES,
                       TRAINING, _by, _complex, _cyc)
from .findings import _fmt as _fmt1
from .findings import (_jaw_runs, _ok, _position_index, _positions, _runs, _stable_by_23, _table8,
                       _weights_runs, finding_set)
from .quality_report import quality_section
from .readings import section_readings

__all__ = ["write_report", "SECTIONS", "Context"]

# ---------------------------------------------------------------------------
# The report
# ---------------------------------------------------------------------------


# ---------------------------------------------------------------------------
# Several seeds: one record per run setting, its result the median over the seeds
# ---------------------------------------------------------------------------


def _median(values):
    v = sorted(values)
    n = len(v)
    if not n:
        return None
    m = v[n // 2] if n % 2 else (v[n // 2 - 1] + v[n // 2]) / 2.0
    return int(round(m))


def collapse(records: list) -> list:
    """One record per run setting (experiment and parameters but the seed).

    A setting run at one seed keeps its record.  Over several seeds the result is
    a summary: ``outcome`` ``tip_grasp`` if at least half the runs grasped (else
    the commonest other outcome), ``cycles`` the medians over those runs, and
    ``spread``: ``n``, ``grasped``, the ``outcomes`` and, per stage, the values
    (``info``, ``grasp``, ``total``) of the runs that the medians are over.
    """
    from collections import Counter

    groups: dict = {}
    for r in records:
        p = {k: v for k, v in (r.get("params") or {}).items() if k != "seed"}
        groups.setdefault((r.get("experiment"), json.dumps(p, sort_keys=True)), []).append(r)
    out = []
    for rs in groups.values():
        if len(rs) == 1:
            out.append(rs[0])
            continue
        rs = sorted(rs, key=lambda r: int(r["params"].get("seed") or 0))
        results = [r["result"] or {} for r in rs]
        grasped = [x for x in results if _ok(x)]
        outcomes = Counter(str(x.get("outcome")) for x in results)
        if grasped and 2 * len(grasped) >= len(results):
            over, outcome = grasped, "tip_grasp"
        else:
            outcome = max((o for o in outcomes if o != "tip_grasp"), key=lambda o: outcomes[o])
            over = [x for x in results if str(x.get("outcome")) == outcome]
        stages = {name: [_cyc(x)[i] for x in over if _cyc(x)[i] is not None]
                  for i, name in enumerate(("info", "grasp", "total"))}
        summary = {"outcome": outcome, "success": outcome == "tip_grasp",
                   "cycles": {k: _median(v) for k, v in stages.items()},
                   "reason": next((x.get("reason") for x in results if x.get("reason")), None),
                   "spread": {"n": len(results), "grasped": len(grasped),
                              "outcomes": dict(outcomes), **stages,
                              "seeds": [int(r["params"].get("seed") or 0) for r in rs]}}
        out.append({"experiment": rs[0]["experiment"], "params": dict(rs[0]["params"], seed=None),
                    "result": summary})
    return out


def _fmt(result) -> str:
    """``info/grasp/total`` of a grasp, else the outcome; over seeds, with the spread."""
    text = _fmt1(result)
    spread = (result or {}).get("spread")
    if not spread:
        return text
    totals = spread.get("total") or []
    rng = f", total {min(totals)}-{max(totals)}" if len(totals) > 1 else ""
    return f"{text} (median; {spread['grasped']}/{spread['n']} grasped{rng})"


def _errbar(result, stage: int):
    """``(below, above)`` the median of one stage over the seeds, or ``(0, 0)``."""
    spread = (result or {}).get("spread")
    values = (spread or {}).get(("info", "grasp", "total")[stage]) or []
    mid = _cyc(result)[stage]
    if not values or mid is None:
        return 0, 0
    return mid - min(values), max(values) - mid


def _fig_radius(records, out: Path) -> list:
    """Figures 30-32 analogs: info, grasp and total cycles against the radius."""
    t8 = _table8(records)
    if not any(t8[s] for s in _SHAPES):
        return []
    plt = pyplot()
    paths = []
    for index, (number, stage, label) in enumerate(
            ((30, 0, "info Stage"), (31, 1, "grasp Stage"), (32, 2, "info + grasp"))):
        fig, ax = plt.subplots(figsize=(6.4, 4.2), dpi=110)
        try:
            for shape, marker, color in (("cylinder", "x", "tab:orange"), ("sphere", "o", "tab:blue")):
                rs = sorted(r for r, res in t8[shape].items() if _ok(res))
                errs = [_errbar(t8[shape][r], stage) for r in rs]
                ax.errorbar(rs, [_cyc(t8[shape][r])[stage] for r in rs],
                            yerr=[[e[0] for e in errs], [e[1] for e in errs]] if rs else None,
                            marker=marker, color=color, linestyle=":", capsize=3, label=shape)
                bad = sorted(r for r, res in t8[shape].items() if not _ok(res))
                if bad:
                    ax.plot(bad, [0] * len(bad), marker=marker, color=color, linestyle="none",
                            markersize=9, markeredgewidth=2, alpha=0.5)
            ax.set_xlim(5, 42)
            ax.set_ylim(bottom=-20)
            ax.set_xlabel("Radius [units]")
            ax.set_ylabel("Number of cycles")
            ax.set_title(f"Figure {number} analog: Sphere vs. Cylinder - {label}\n"
                         "(markers on 0: not grasped; bars: range over the seeds)", fontsize=10)
            ax.grid(True, linestyle=":", color="0.8")
            ax.legend()
            fig.tight_layout()
            path = out / f"fig{number}_{['info', 'grasp', 'total'][index]}_vs_radius.png"
            fig.savefig(path)
            paths.append(path)
        finally:
            plt.close(fig)
    return paths


def _fig_complex(records, out: Path) -> list:
    cx = _complex(records)
    if not cx:
        return []
    plt = pyplot()
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.2), dpi=110, sharey=True)
    try:
        for ax, kind, number in zip(axes, _SHAPES, (34, 37)):
            names = [c for c in cx if c.startswith(kind)]
            names.sort(key=lambda c: ("I", "II", "III", "IV", "V").index(c.split("-")[1]))
            xs = range(len(names))
            info = [_cyc(cx[c])[0] if _ok(cx[c]) else 0 for c in names]
            total = [_cyc(cx[c])[2] if _ok(cx[c]) else 0 for c in names]
            def yerr(stage):
                errs = [_errbar(cx[c], stage) if _ok(cx[c]) else (0, 0) for c in names]
                return [[e[0] for e in errs], [e[1] for e in errs]]

            ax.bar([x - 0.2 for x in xs], total, width=0.4, color="0.25", label="Total",
                   yerr=yerr(2), capsize=3, ecolor="tab:red")
            ax.bar([x + 0.2 for x in xs], info, width=0.4, color="0.75", label="Info",
                   yerr=yerr(0), capsize=3, ecolor="tab:red")
            for x, c in zip(xs, names):
                if not _ok(cx[c]):
                    ax.text(x, 20, f"not grasped\n({cx[c].get('outcome')})", ha="center",
                            fontsize=7, color="tab:red", rotation=90, va="bottom")
            ax.set_xticks(list(xs), [f"Case {c.split('-')[1]}" for c in names])
            ax.set_title(f"Figure {number} analog: {kind.capitalize()}-Based Objects", fontsize=10)
            ax.set_ylabel("Number of cycles")
            ax.legend(fontsize=8)
        fig.tight_layout()
        path = out / "fig34_37_complex.png"
        fig.savefig(path)
    finally:
        plt.close(fig)
    return [path]


def _fig_table9(records, out: Path) -> list:
    t9 = _by(records, "table9", "shape", "finger")
    if not t9:
        return []
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(8, 4), dpi=110)
    try:
        labels, xs = [], 0
        for shape in _SHAPES:
            th = THESIS_TABLE9[shape]
            ax.bar(xs, th["info"], color="0.8", hatch="//", edgecolor="0.4", width=0.8,
                   label="thesis info" if shape == "sphere" else None)
            ax.bar(xs, th["grasp"], bottom=th["info"], color="0.95", hatch="//", edgecolor="0.4",
                   width=0.8, label="thesis grasp" if shape == "sphere" else None)
            labels.append(f"{shape}\nthesis")
            xs += 1
            for f in (1, 2, 3):
                res = t9.get((shape, f))
                if res is None:
                    continue
                i, g, _ = _cyc(res) if _ok(res) else (0, 0, 0)
                ax.bar(xs, i, color="tab:blue", width=0.8,
                       label="ours info" if (shape, f) == ("sphere", 1) else None)
                lo, hi = _errbar(res, 2) if _ok(res) else (0, 0)
                ax.bar(xs, g, bottom=i, color="tab:green", width=0.8,
                       label="ours grasp" if (shape, f) == ("sphere", 1) else None,
                       yerr=[[lo], [hi]], capsize=3, ecolor="k")
                if not _ok(res):
                    ax.text(xs, 20, res.get("outcome"), rotation=90, ha="center", color="tab:red")
                labels.append(f"{shape}\nfinger {f}")
                xs += 1
            xs += 0.5
        ticks, x = [], 0
        for shape in _SHAPES:
            n = 1 + sum(1 for f in (1, 2, 3) if (shape, f) in t9)
            ticks.extend(x + k for k in range(n))
            x += n + 0.5
        ax.set_xticks(ticks, labels, fontsize=8)
        ax.set_ylabel("Number of cycles (info + grasp)")
        ax.set_title("Table 9: varying the finger in contact (position 1)", fontsize=10)
        ax.legend(fontsize=8, ncol=2)
        fig.tight_layout()
        path = out / "table9.png"
        fig.savefig(path)
    finally:
        plt.close(fig)
    return [path]


def _fig_positions(records, out: Path) -> list:
    data = {f: _positions(records, f) for f in (2, 3)}
    if not any(data.values()):
        return []
    plt = pyplot()
    infos = [_cyc(r)[0] for d in data.values() for r in d.values() if _ok(r)]
    vmin, vmax = (min(infos), max(infos)) if infos else (0, 1)
    if vmin == vmax:
        vmin, vmax = vmin - 1, vmax + 1
    fig, axes = plt.subplots(1, 2, figsize=(11.5, 5.6), dpi=110)
    try:
        mappable = None
        for ax, finger in zip(axes, (2, 3)):
            pos = data[finger]
            ax.add_patch(plt.Circle((0, 0), 1.0, fill=False, color="k", linewidth=1.2))
            for alpha in RING_POLAR_DEG.values():
                ax.add_patch(plt.Circle((0, 0), math.sin(math.radians(alpha)), fill=False,
                                        color="0.85", linestyle="--", linewidth=0.7))
            for name in positions():
                res = pos.get(name)
                dy, dz = front_offset(name, 1.0)
                sx = -dy  # the hand's view: screen-right is -y
                if res is None:
                    continue
                if _ok(res):
                    mappable = ax.scatter([sx], [dz], c=[_cyc(res)[0]], cmap="viridis",
                                          vmin=vmin, vmax=vmax, s=140, edgecolors="k",
                                          linewidths=0.5)
                    text = f"{name}\n{_cyc(res)[0]}"
                elif res.get("outcome") == "refused":
                    ax.scatter([sx], [dz], facecolors="none", edgecolors="0.5", s=140)
                    text = f"{name}\nrefused"
                else:
                    ax.scatter([sx], [dz], marker="x", color="tab:red", s=90)
                    text = f"{name}\n{res.get('outcome')}"
                ax.annotate(text, (sx, dz), textcoords="offset points", xytext=(0, 8),
                            ha="center", fontsize=6)
            ax.set_xlim(-1.2, 1.2)
            ax.set_ylim(-1.2, 1.25)
            ax.set_aspect("equal")
            ax.set_xlabel("-Y axis (front view, seen from the hand)")
            ax.set_ylabel("+Z")
            ax.set_title(f"finger {finger}" + (" (Figure 40 analog)" if finger == 2 else
                                                " (Table 11)"), fontsize=10)
        if mappable is not None:
            fig.colorbar(mappable, ax=list(axes), label="info cycles", shrink=0.8)
        fig.suptitle("Contact positions on a sphere r 30, coloured by info cycles", fontsize=11)
        path = out / "fig40_positions.png"
        fig.savefig(path)
    finally:
        plt.close(fig)
    return [path]


def _fig_weights(records, out: Path) -> list:
    rows = _weights_runs(records)
    if not rows:
        return []
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(7.2, 4.4), dpi=110)
    try:
        ok = [(wo, res) for wd, wo, res in rows if _ok(res)]
        for stage, name, style in ((2, "total", "-o"), (0, "info", "--s"), (1, "grasp", ":^")):
            ax.plot([w for w, _ in ok], [_cyc(r)[stage] for _, r in ok], style, label=f"ours {name}",
                    markersize=4)
            if any(_errbar(r, stage) != (0, 0) for _, r in ok):
                ax.fill_between([w for w, _ in ok], [_cyc(r)[stage] - _errbar(r, stage)[0]
                                                     for _, r in ok],
                                [_cyc(r)[stage] + _errbar(r, stage)[1] for _, r in ok],
                                alpha=0.15, label=f"{name}: range over the seeds")
        bad = [(wo, res) for wd, wo, res in rows if not _ok(res)]
        if bad:
            ax.plot([w for w, _ in bad], [0] * len(bad), "x", color="tab:red", markersize=8,
                    label="ours unstable (" + ", ".join(sorted({r.get('outcome') for _, r in bad}))
                    + ")")
        ax.axvspan(-0.025, 0.5 + 0.0001, color="tab:red", alpha=0.07,
                   label="unstable by (23): Wo <= Wd or Wd = 0")
        ax.axvspan(0.975, 1.025, color="tab:red", alpha=0.07)
        ax.plot([0.55], [THESIS_LOWEST_STABLE_TOTAL], "*", color="k", markersize=12,
                label="thesis: 932 at the lowest stable Wo")
        ax.axvline(THESIS_OPTIMUM_WO, color="k", linestyle="-.", linewidth=0.8,
                   label="thesis optimum Wo 0.80")
        ax.set_xlim(-0.03, 1.03)
        ax.set_xlabel("Opportunistic Weight (= 1 - Default Weight)")
        ax.set_ylabel("Number of cycles")
        ax.set_title("Figure 45 analog: system performance for various weighting factors",
                     fontsize=10)
        ax.legend(fontsize=7)
        ax.grid(True, linestyle=":", color="0.85")
        fig.tight_layout()
        path = out / "fig45_weights.png"
        fig.savefig(path)
    finally:
        plt.close(fig)
    return [path]


def _img(path: Path, out: Path, alt: str) -> str:
    return f"![{alt}]({path.relative_to(out).as_posix()})"


def _heading(lines: list, title: str, runs) -> bool:
    """A section's title; ``Not run`` under it (and False) if it has no ``runs``."""
    lines += [title, ""]
    if not runs:
        lines += ["Not run (`--only`).", ""]
    return bool(runs)


def _figure_lines(figures: list, out: Path) -> list:
    """Each figure's image line, then a blank line."""
    return [line for p in figures for line in (_img(p, out, p.stem), "")]


def _thesis_table8_cell(shape: str, radius: float) -> str:
    cell = _TABLE8_SEED.get(radius, (None, None))[_SHAPES.index(shape)]
    lo, hi = THESIS_GRASPED[shape]
    implied = "Yes" if lo - _EPS <= radius <= hi + _EPS else "No"
    if radius == 40.0:
        return "not in the table; §5.5 ⇒ No"
    if cell == "Yes":
        return "Yes"
    if cell == "Yes?":
        return "one of the two cells survives; text ⇒ Yes"
    if cell == "lost":
        return f"lost; text ⇒ {implied}"
    return f"blank; text ⇒ {implied}"


def _behaviour_section(records, out: Path, lines: list) -> None:
    runs = _runs(records, "behaviour")
    if not _heading(lines, "## 5.1 Resultant behaviour (Figures 24-29)", runs):
        return
    res = runs[0]["result"]
    lines.append(f"The baseline (sphere r 30, finger 3 at position 1, weights 0.30/0.70): "
                 f"thesis 471 info + 208 grasp = 679 cycles; ours {_fmt(res)} "
                 f"({res.get('outcome')}). The total is the calibration target (design.md §8).")
    lines.append("")
    trace_path = out / "behaviour" / "trace.jsonl"
    if trace_path.is_file():
        trace = [json.loads(line) for line in trace_path.read_text().splitlines() if line.strip()]
        start = next((e["cycle"] for e in trace if e.get("stage", "info") == "info"
                      and e["agent"] not in SHAPE_DESCRIPTION_AGENTS), None)
        info_end = max((e["cycle"] for e in trace if e.get("stage") == "info"), default=None)
        if start is not None:
            lines.append(f"Shape description: thesis cycles 1-13, ours 1-{start - 1}; shape "
                         f"matching: thesis 14-471, ours {start}-{info_end} (Figure 26).")
            lines.append("")
    figs = [("profile.png", "Figure 24: agent execution profile"),
            ("profile_info.png", "Figure 26: info stage"),
            ("profile_first100.png", "Figure 27: the first 100 cycles"),
            ("profile_grasp.png", "Figure 29: grasp stage")]
    for name, alt in figs:
        p = out / "behaviour" / name
        if p.is_file():
            lines += [f"{alt} (ours; the thesis's plot survives only as its caption and axis "
                      "labels):", "", _img(p, out, alt), ""]
    snaps = sorted((out / "behaviour").glob("snapshot_cycle*.png"))
    if snaps:
        lines.append("Figures 25 and 28 (snapshots; thesis cycles 1, 13, 131, 331, 429, 471 and "
                     "471, 474, 529, 562, 617, 679; the drawings are lost). Ours, at the start, "
                     "the start of shape matching, the stage change and the end:")
        lines.append("")
        lines.append(" ".join(_img(p, out, p.stem) for p in snaps))
        lines.append("")


def _table8_section(records, out: Path, figures: list, lines: list) -> None:
    t8 = _table8(records)
    if not _heading(lines, "## 5.2.1 Sphere vs. cylinder (Table 8, Figures 30-32)",
                    any(t8[s] for s in _SHAPES)):
        return
    lines.append("Table 8 as the seed gives it (lines 2988-3008): the row for r 20.0 is lost, "
                 "r 32.5 and 35.0 keep one \"Yes\" each (which column is lost), and the sphere "
                 "column is blank below 17.5; the text (lines 3017-3019) gives the ranges "
                 "sphere 17.5-37.5 and cylinder 10.0-37.5, and §5.5 the upper bound (80 units "
                 "tall, within 5% not graspable: r 40 fails). Ours: outcome and "
                 "info/grasp/total cycles.")
    lines.append("")
    rows = []
    for r in sorted({r for shape in _SHAPES for r in t8[shape]} | set(_TABLE8_SEED)):
        row = [f"{r:.1f}"]
        for shape in _SHAPES:
            res = t8[shape].get(r)
            row += [_thesis_table8_cell(shape, r),
                    "—" if res is None else ("Yes " if _ok(res) else "No ") + f"({_fmt(res)})"]
        rows.append(row)
    lines += md_table(["radius", "thesis sphere", "ours sphere", "thesis cylinder",
                        "ours cylinder"], rows)
    lines.append("")
    lines.append("Figures 30-32: the thesis's plotted points are unreadable in the seed; only "
                 "the text's trends survive (sphere above cylinder in the info stage, no trend "
                 "in the grasp stage, both falling with radius, not monotonically). Ours:")
    lines.append("")
    lines += _figure_lines(figures, out)


def _complex_section(records, out: Path, figures: list, lines: list) -> None:
    cx = _complex(records)
    if not _heading(lines, "## 5.2.2 Simple vs. complex (Figures 33-38)", cx):
        return
    lines.append("Figures 34 and 37 (the bar charts) are lost; what the text says is in the "
                 "thesis column. Finger 2 touches at position 1 (the y-z centre); the "
                 "placements are those of `docs/contact-map.md`.")
    lines.append("")
    thesis_text = {
        "sphere-I": "the simple sphere", "sphere-II": "cylinder met by finger 3 at cycle 154",
        "sphere-III": "cylinder never met: = case I", "sphere-IV":
            "cylinder met by fingers 1 and 2 at cycle 15",
        "sphere-V": "both shapes found during shape description",
        "cylinder-I": "the simple cylinder", "cylinder-II": "grasped, more cycles than case I",
        "cylinder-III": "cannot be grasped (stagnates)", "cylinder-IV":
            "sphere not detected: like case I",
        "cylinder-V": "sphere found during shape description",
    }
    rows = []

    for c in CASES:
        res = cx.get(c)
        if res is None:
            continue
        i, g, t = _cyc(res)
        rows.append([c, thesis_text[c], res.get("outcome"), i, g, t])
    lines += md_table(["case", "thesis (text)", "ours outcome", "info", "grasp", "total"], rows)
    lines.append("")
    lines += _figure_lines(figures, out)


def _table9_section(records, out: Path, figures: list, lines: list) -> None:
    t9 = _by(records, "table9", "shape", "finger")
    if not _heading(lines, "## 5.3.1 The finger in initial contact (Table 9)", t9):
        return
    lines.append("Table 9 survives whole in the seed (lines 3313-3323).")
    lines.append("")
    rows = []
    for f in (1, 2, 3):
        row = [f"finger {f}"]
        for shape in _SHAPES:
            th = THESIS_TABLE9[shape]
            res = t9.get((shape, f))
            row += [f"{th['info']}/{th['grasp']}/{th['total']}", _fmt(res)]
        rows.append(row)
    lines += md_table(["finger", "thesis sphere", "ours sphere", "thesis cylinder",
                        "ours cylinder"], rows)
    lines.append("")
    lines.append("(info/grasp/total cycles)")
    lines.append("")
    lines += _figure_lines(figures, out)


def _positions_section(records, out: Path, figures: list, lines: list) -> None:
    data = {f: _positions(records, f) for f in (2, 3)}
    if not _heading(lines, "## 5.3.2 Contact location (Tables 10-11, Figure 40)",
                    any(data.values())):
        return
    lines.append("Sphere r 30. The seed keeps only Table 10's row for position 1 (471/208/679) "
                 "and Table 11's single uniform row (471/208/679 at every position); the other "
                 "cells of Table 10 and Figure 40 are lost, and the text says which positions "
                 "differ. Every start here accepts another finger already touching "
                 "(`allow_other_contacts=True`): with finger 2, positions 4f, 4g, 5f and 5g "
                 "start with finger 1's tip inside the sphere (`docs/contact-map.md`).")
    lines.append("")
    text2 = {p: "slightly fewer info, same grasp" for p in DOUBLE_CONTACT}
    text2.update({p: "markedly different; 3f = 3g" for p in SPECIAL_3FG})
    text2["1"] = "471/208/679"
    rows = []
    for p in positions():
        r2, r3 = data[2].get(p), data[3].get(p)
        rows.append([p, text2.get(p, "majority (lost)"), _fmt(r2), "471/208/679", _fmt(r3)])
    lines += md_table(["position", "thesis finger 2 (Table 10)", "ours finger 2",
                        "thesis finger 3 (Table 11)", "ours finger 3"], rows)
    lines.append("")
    refused = [(f, p, r.get("reason")) for f, d in data.items() for p, r in d.items()
               if r.get("outcome") == "refused"]
    if refused:
        lines.append("Refused scenes: " + "; ".join(f"finger {f} at {p}: {why}"
                                                     for f, p, why in refused))
        lines.append("")
    lines += _figure_lines(figures, out)


def _table12_section(records, out: Path, figures: list, lines: list) -> None:
    rows_w = _weights_runs(records)
    if not _heading(lines, "## 5.4 The rating system (Table 12, Figure 45)", rows_w):
        return
    lines.append("Table 12's cells are all lost: the seed (lines 3481-3487) keeps only its "
                 "header (Wd, Wo, outcome, info and total cycles). What survives is Equation (23) "
                 "(line 3497, printed as the stable region {Wo > Wd, Wd != 0}: unstable for "
                 "Wo <= Wd or Wd = 0), the total 932 at the lowest stable Wo (0.55 on this "
                 "grid), the monotonic fall to Wo 0.75 and the optimum Wo 0.80 (lines "
                 "3526-3533). Unstable = the cycle limit (an endless loop) or the end agent "
                 f"(an inappropriate end); the cycle limit is {MAX_CYCLES}.")
    lines.append("")
    rows = []
    for wd, wo, res in sorted(rows_w):
        th = "stable" if _stable_by_23(wd, wo) else "unstable"
        tt = "932 (text)" if abs(wo - 0.55) < _EPS else ("optimum" if abs(wo - 0.80) < _EPS else "lost")
        i, g, t = _cyc(res)
        rows.append([f"{wd:.2f}", f"{wo:.2f}", th, tt, res.get("outcome"), i, g, t])
    lines += md_table(["Wd", "Wo", "thesis (23)", "thesis total", "ours outcome", "info",
                        "grasp", "total"], rows)
    lines.append("")
    lines += _figure_lines(figures, out)


def _jaw_section(records, lines: list) -> None:
    runs = _jaw_runs(records)
    if not runs:
        return
    lines += ["## 6.3 The jaw gripper (Tables 15-17)", "",
              "The EOS of Chapter 6 on the nine faces (`eos jaw --face NAME`; the pins, the faces "
              "and Table 14's sub-ratings are chosen in `docs/jaw.md`, the faces from the chapter's "
              "words, so success and the disc order are not independent evidence). Thesis columns "
              "Tables 15, 16, 17 at seed lines 4160, 4301, 4377.", ""]
    rows = []
    for face in FACES:
        if face not in runs:
            continue
        o, t = runs[face], THESIS[face]
        rows.append([str(t["table"]), face,
                     f"{'yes' if o.get('success') else 'no'} / {'yes' if t['success'] else 'no'}",
                     f"{_cyc(o)[2]} / {t['cycles']}",
                     f"{','.join(o.get('discs_tried', []))} / {','.join(t['discs_tried'])}",
                     str(o.get("distinct_edges", ""))])
    lines += md_table(["Table", "Face", "Success (ours / thesis)", "Cycles (ours / thesis)",
                        "Discs tried (ours / thesis)", "Distinct edges (ours)"], rows)
    lines.append("")


def _evidence_text(evidence: dict) -> str:
    return json.dumps(evidence, separators=(", ", ": "))


# ---------------------------------------------------------------------------
# The report: a list of sections over a context
# ---------------------------------------------------------------------------


@dataclass
class Context:
    """What every section reads.

    Attributes
    ----------
    out : Path
        The report's folder (figures go beside ``report.md``).
    records : list of dict
        Every run's record, at every seed (``results.json``).
    cells : list of dict
        :func:`collapse` of ``records``: one record per run setting.
    found : list of dict
        The findings (:func:`eos_bridge.experiments.findings.findings` of ``records``).
    seeds : list of int
    ablations : list of dict
        Each ``name``, ``label``, ``params``, ``available`` (False if this model
        lacks the constant), ``reason``, ``found`` (its findings, or None).
    timing : dict or None
        ``wall_s``, ``workers``, ``runs`` (distinct episodes), ``ran`` (run now),
        ``seconds`` (``[(record, wall_s)]`` from the store).
    trace : list or None
        The behaviour run's trace (seed 0), from the store.
    calibration : str or None
        The calibration every run was under (its name or file), None for params.pl's.
    """

    out: Path
    records: list
    cells: list
    found: list
    seeds: list = field(default_factory=lambda: [0])
    ablations: list = field(default_factory=list)
    timing: Optional[dict] = None
    trace: Optional[list] = None
    figures: dict = field(default_factory=dict)
    calibration: Optional[str] = None


def _lines(function, *args) -> list:
    lines: list = []
    function(*args, lines)
    return lines


def _counted(found: list) -> list:
    return [f for f in found if not f.get("construction")]


def _depends(ctx: Context) -> dict:
    """``{finding id: [ablation labels under which its verdict changes]}``."""
    out = {f["id"]: [] for f in ctx.found}
    for ab in ctx.ablations:
        if not ab.get("found"):
            continue
        other = {f["id"]: f["verdict"] for f in ab["found"]}
        for f in ab.get("versus") or ctx.found:
            if other.get(f["id"]) not in (None, "no data", f["verdict"]):
                out[f["id"]].append(ab["label"])
    return out


def _set(f: dict) -> str:
    """``training`` or ``held out`` (design.md §8), as findings.json has it."""
    return f.get("set") or finding_set(f["id"])


def _verdict_text(f: dict) -> str:
    seeds = f.get("seeds") or {}
    if seeds.get("of", 0) > 1:
        return f"**{f['verdict']}** ({seeds['holds']} of {seeds['of']} seeds)"
    return f"**{f['verdict']}**"


def same_at_every_seed(cells: list) -> tuple:
    """``(same, of)``: of the run settings run at several seeds, how many took the same
    outcome and the same cycles of each stage at every seed."""
    several = [c["result"]["spread"] for c in cells
               if (c.get("result") or {}).get("spread", {}).get("n", 1) > 1]
    same = sum(1 for sp in several if len(sp["outcomes"]) == 1
               and all(len(set(sp[stage])) <= 1 for stage in ("info", "grasp", "total")))
    return same, len(several)


def _seed_independence(cells: list) -> str:
    same, of = same_at_every_seed(cells)
    if not of:
        return ""
    text = (f"{same} of the {of} run settings took the same outcome and cycles at every "
            "seed (the seeds draw EP1's noise only)")
    if same * 5 >= of * 4:
        text += ("; so the seeds are hardly independent evidence here, and a finding's "
                 "robustness is better judged across the positions, radii and scenes it reads")
    return text + ". "


def section_header(ctx: Context) -> list:
    from collections import Counter

    ran = sorted({r["experiment"] for r in ctx.records},
                 key=lambda e: (EXPERIMENT_ORDER.index(e) if e in EXPERIMENT_ORDER else 99, e))
    limited = sum(1 for r in ctx.records if (r["result"] or {}).get("outcome") == "cycle_limit")
    counted = Counter(f["verdict"] for f in _counted(ctx.found))
    by_set = {part: Counter(f["verdict"] for f in _counted(ctx.found) if _set(f) == part)
              for part in ("training", "held out")}
    seeds = ctx.seeds
    seed_text = (f"seed {seeds[0]}" if len(seeds) == 1 else
                 f"seeds {seeds[0]}-{seeds[-1]} ({len(seeds)} seeds)")
    return [
        "# Chapter 5 side by side: the thesis and this rebuild",
        "",
        f"Written by `eos reproduce`: {len(ctx.records)} runs ({', '.join(ran)}) at {seed_text}, "
        "each the baseline (sphere r 30, finger 3 at position 1, weights 0.30/0.70) but for what "
        f"its experiment varies, with a cycle limit of {MAX_CYCLES} (a run that never ends shows "
        f"as `cycle_limit`; {limited} did). "
        + (f"Every run is under the calibration `{ctx.calibration}` (`eos calibrate`, "
           "fitted to the training set only; its overrides beneath each experiment's own). "
           if ctx.calibration else
           "The model's constants are `prolog/params.pl`'s, calibrated on the baseline's "
           "total only (design.md §8). ")
        + "Every other number is as it came out. "
        "Each finding is marked *training* or *held out*: a calibration may fit the declared "
        "training set only (design.md §8: "
        + ", ".join(f"{fid} {what}" for fid, what in TRAINING.items())
        + "); a held-out finding is never an objective nor a reason to pick a value, so its "
        "agreement is the evidence. "
        "Thesis numbers are from the seed `000_d9b90850dc172b64.txt` (line numbers given); a "
        "cell the scan lost is marked lost. Every record is in `results.json` (one per run, with "
        "its seed; the store holds the same rows), the verdicts in `findings.json`. "
        + ("With several seeds a table cell is the median over the seeds, with how many "
           "grasped and the range of the total; the figures' bars and bands are that range. "
           + _seed_independence(ctx.cells) if len(seeds) > 1 else ""),
        "",
        "## Findings",
        "",
        "Each claim that Sections 5.1-5.5 make in words, with our verdict, computed by "
        "`eos_bridge.experiments.findings.findings` from `results.json` alone (`no data` when its runs were "
        "not run). " + ("Each finding is judged at every seed on that seed's runs; it holds if "
                        "it holds at 80% of the seeds or more, differs at 20% or fewer, and is "
                        "mixed in between. " if len(seeds) > 1 else "")
        + "Of the findings that do not agree by construction (next section): "
        + (", ".join(f"{n} {v}" for v, n in sorted(counted.items())) or "none") + " ("
        + "; ".join(f"{part}: " + (", ".join(f"{n} {v}" for v, n in sorted(c.items()))
                                   or "none")
                    for part, c in by_set.items()) + ").",
        "",
    ] + md_table(["id", "set", "claim", "thesis", "ours", "verdict", "depends on"],
                  [[f["id"], _set(f), f["claim"], f["thesis"], f["ours"], _verdict_text(f),
                    ", ".join(_depends(ctx)[f["id"]]) or
                    ("—" if any(a.get("found") for a in ctx.ablations) else "not tested")]
                   for f in _counted(ctx.found)]) + [""]


def section_construction(ctx: Context) -> list:
    lines = ["## Agrees by construction", "",
             "These agree with the thesis because the model was made to fit them; they are not "
             "evidence and are not counted among the findings that hold.", ""]
    rows = []
    for f in ctx.found:
        if not f.get("construction"):
            continue
        rows.append([f["id"], f["claim"], f["construction"], f["ours"], f["verdict"]])
    lines += md_table(["id", "claim", "why by construction", "ours", "verdict"], rows)
    spread = _baseline_spread(ctx.records)
    if spread:
        lines += ["", spread]
    return lines + [""]


def _baseline_spread(records: list) -> Optional[str]:
    runs = [r for r in records if r.get("experiment") == "behaviour" and _ok(r.get("result"))]
    if len(runs) < 2:
        return None
    runs.sort(key=lambda r: int(r["params"].get("seed") or 0))
    totals = [_cyc(r["result"])[2] for r in runs]
    seeds = [int(r["params"].get("seed") or 0) for r in runs]
    return (f"The baseline's 679 is the calibration target at seed 0; over seeds "
            f"{min(seeds)}-{max(seeds)} it takes median {_median(totals)} cycles, "
            f"{min(totals)}-{max(totals)} ({len(runs)} grasped runs): "
            + ", ".join(f"seed {s} {t}" for s, t in zip(seeds, totals)) + ".")


def section_ablations(ctx: Context) -> list:
    if not ctx.ablations:
        return []
    lines = ["## Ablations", "",
             "The same experiments with one setting changed (`run_episode(params=...)`); a "
             "finding *depends on* an ablation when its verdict changes under it.", ""]
    for ab in ctx.ablations:
        if ab.get("group"):  # issue 8's readings: their own section (eos_bridge/experiments/readings.py)
            continue
        lines.append(f"**{ab['label']}** (`params={json.dumps(ab['params'])}`): "
                     + (ab.get("reason") or ""))
        lines.append("")
        if not ab.get("found"):
            continue
        other = {f["id"]: f for f in ab["found"]}
        rows = []
        for f in ab.get("versus") or ctx.found:
            g = other.get(f["id"])
            if g is None or g["verdict"] == "no data" or f.get("construction") \
                    or f["id"] in SEEDLESS_FINDINGS:
                continue
            rows.append([f["id"], TITLES.get(f["id"], ""), _verdict_text(f), _verdict_text(g),
                         "**yes**" if g["verdict"] != f["verdict"] else "no"])
        seeds = ab.get("seeds") or []
        lines += [f"Both columns at seed{'s' if len(seeds) > 1 else ''} "
                  f"{', '.join(str(x) for x in seeds)} (the default's verdict there may differ "
                  "from its verdict over all the seeds above).", ""]
        lines += md_table(["id", "finding", "default", ab["label"], "depends"], rows)
        lines.append("")
    return lines


def section_behaviour(ctx: Context) -> list:
    return _lines(_behaviour_section, ctx.cells, ctx.out)


def section_table8(ctx: Context) -> list:
    return _lines(_table8_section, ctx.cells, ctx.out, _fig_radius(ctx.cells, ctx.out))


def section_complex(ctx: Context) -> list:
    return _lines(_complex_section, ctx.cells, ctx.out, _fig_complex(ctx.cells, ctx.out))


def section_table9(ctx: Context) -> list:
    return _lines(_table9_section, ctx.cells, ctx.out, _fig_table9(ctx.cells, ctx.out))


def section_positions(ctx: Context) -> list:
    return _lines(_positions_section, ctx.cells, ctx.out, _fig_positions(ctx.cells, ctx.out))


def section_table12(ctx: Context) -> list:
    return _lines(_table12_section, ctx.cells, ctx.out, _fig_weights(ctx.cells, ctx.out))


def section_jaw(ctx: Context) -> list:
    return _lines(_jaw_section, ctx.cells)


def section_quality(ctx: Context) -> list:
    """Issue 12's grasp-quality section (:func:`eos_bridge.experiments.quality_report.quality_section`)."""
    return quality_section(ctx.records, ctx.out)


def section_closure(ctx: Context) -> list:
    """Issue 12's stricter acceptances (:func:`eos_bridge.experiments.closure_report.closure_section`);
    nothing unless the closure experiment ran (``eos reproduce --only closure``)."""
    return closure_section(ctx.records, ctx.out) if closure_records(ctx.records) else []


def section_stansfield(ctx: Context) -> list:
    """Issue 15's section: Stansfield's rules beside the EOS (:mod:`eos_bridge.stansfield.rules`)."""
    return stansfield_section(ctx.records, ctx.out)


def _why(f: dict) -> Optional[str]:
    """The one line on why a finding that differs or is mixed does so
    (:data:`eos_bridge.experiments.findings.MECHANISMS`), else None."""
    if f["verdict"] not in ("differs", "mixed"):
        return None
    category, mechanism, seed_lines = MECHANISMS.get(f["id"], ("not traced", "not traced", "-"))
    said = mechanism if mechanism.startswith(category) else f"{category}: {mechanism}"
    return f"{said} (seed lines {seed_lines})"


def section_mechanisms(ctx: Context) -> list:
    """One line per finding that differs or is mixed: its category and mechanism."""
    rows = [[f["id"], TITLES.get(f["id"], ""), _verdict_text(f), _why(f)]
            for f in ctx.found if _why(f)]
    if not rows:
        return []
    return (["## Why each finding differs", "",
             "Each finding that differs or is mixed, with its mechanism as traced on the "
             "default (uncalibrated) model and its "
             "category: a reading, an open constant, a lost scene, irreducible, or not traced "
             "(`eos_bridge.experiments.findings.MECHANISMS`).", ""]
            + md_table(["id", "finding", "verdict", "category: mechanism (thesis)"], rows)
            + [""])


def section_details(ctx: Context) -> list:
    lines = ["## The findings in detail", ""]
    for f in ctx.found:
        lines.append(f"**{f['id']} {TITLES.get(f['id'], '')}** — verdict: {f['verdict']}")
        lines.append("")
        if _why(f):
            lines.append(f"- why it differs: {_why(f)}")
        lines.append(f"- claim: {f['claim']}")
        lines.append("- set: " + (f"training ({TRAINING[f['id']]}; design.md §8)"
                                  if _set(f) == "training" else
                                  "held out (never an objective of a calibration)"))
        lines.append(f"- thesis: {f['thesis']}")
        lines.append(f"- ours: {f['ours']}")
        seeds = f.get("seeds") or {}
        if seeds.get("of", 0) > 1:
            lines.append("- by seed: " + ", ".join(f"{s} {v}" for s, v in
                                                  seeds["by_seed"].items()))
        if f.get("construction"):
            lines.append(f"- by construction: {f['construction']}")
        lines.append(f"- evidence: `{_evidence_text(f['evidence'])}`")
        lines.append("")
    return lines


def _phases(timing: dict) -> str:
    phases = timing.get("phases")
    if not phases:
        return ""
    return " (" + ", ".join(f"{name} {seconds:.1f} s" for name, seconds in phases.items()) + ")"


def section_timing(ctx: Context) -> list:
    t = ctx.timing
    if not t:
        return []
    secs = [(r, s or 0.0) for r, s in t.get("seconds", [])]
    limited = [(r, s) for r, s in secs if (r["result"] or {}).get("outcome") == "cycle_limit"]
    total_s = sum(s for _, s in secs)
    lines = ["## Run time", "",
             f"{t['runs']} distinct episodes ({t['ran']} run now, the rest read from the store) "
             f"on {t['workers']} in {t['wall_s']:.1f} s wall{_phases(t)}, before the figures and "
             f"this report (the runs' own seconds, as stored, sum to {total_s:.1f} s, mean "
             f"{total_s / max(len(secs), 1):.2f} s per run); {len(limited)} runs hit the cycle "
             f"limit of {MAX_CYCLES}, taking {sum(s for _, s in limited):.1f} s of it.", ""]
    by_exp: dict = {}
    for r, s in secs:
        e = by_exp.setdefault(r["experiment"], [0, 0.0, 0])
        e[0] += 1
        e[1] += s
        e[2] += (r["result"] or {}).get("outcome") == "cycle_limit"
    lines += md_table(["experiment", "runs", "seconds (sum)", "cycle limits"],
                       [[k, v[0], f"{v[1]:.1f}", v[2]] for k, v in sorted(by_exp.items())])
    lines.append("")
    slow = sorted(secs, key=lambda rs: -rs[1])[:6]
    if slow:
        lines.append("The slowest runs: " + "; ".join(
            f"{describe(r['experiment'], r['params'])} {s:.1f} s ({_fmt(r['result'])}, "
            f"{1000.0 * s / max(_cyc(r['result'])[2] or 1, 1):.2f} ms per cycle)"
            for r, s in slow) + ".")
        lines.append("")
    return lines



#: The report's sections, in order: each ``section(ctx) -> list of lines``.  Append a
#: function here (or pass ``sections=`` to :func:`write_report`) to add a section.
SECTIONS = [section_header, section_mechanisms, section_construction, section_ablations,
            section_readings,
            section_behaviour,
            section_table8, section_complex, section_table9, section_positions,
            section_table12, section_jaw, section_quality, section_closure, section_stansfield,
            section_details,
            section_timing]

#: The experiments in the order of Chapter 5.
EXPERIMENT_ORDER = ("behaviour", "table8", "complex", "table9", "positions", "table12", "jaw")

_VARIED = {"table8": ("shape", "radius"), "table9": ("shape", "finger"),
           "positions": ("finger", "position"), "table12": ("weights",)}


def describe(experiment: str, params: dict) -> str:
    """A short label of a run: what differs from the baseline."""
    if experiment == "jaw":
        return f"jaw face={params['face']}"
    parts = []
    for key in ("case", "shape", "radius", "finger", "position", "weights", "seed"):
        value = params.get(key)
        if key == "case" and value is None:
            continue
        if key != "case" and value == BASELINE[key] and key not in _VARIED.get(experiment, ()):
            continue
        if key == "shape" and params.get("case"):
            continue
        if value is None:
            continue
        if key == "weights":
            value = ",".join(f"{v:.2f}" for v in value)
        elif isinstance(value, float):
            value = f"{value:g}"
        parts.append(f"{key}={value}")
    return f"{experiment} {' '.join(parts)}".strip()


def _behaviour_objects(ctx: Context) -> list:
    """The true objects at the end of the behaviour run (its first seed), or []."""
    run = next((r for r in ctx.records if r.get("experiment") == "behaviour"
                and int(r["params"].get("seed") or 0) == ctx.seeds[0]), None)
    return ((run or {}).get("result") or {}).get("objects") or []


def _write_trace(trace: list, directory: Path) -> None:
    directory.mkdir(parents=True, exist_ok=True)
    with (directory / "trace.jsonl").open("w", encoding="utf-8") as out:
        for entry in trace:
            out.write(json.dumps(entry, separators=(",", ":")) + "\n")


def draw_behaviour(trace: list, objects: list, directory) -> None:
    """The behaviour run's figures (Figures 24-29 analogs) into ``directory``: the
    execution profiles (whole run, each stage, the first 100 cycles) and the snapshots."""
    from types import SimpleNamespace


    directory = Path(directory)
    plot_episode(SimpleNamespace(trace=trace, objects=objects), directory)
    execution_profile(trace, directory / "profile_first100.png",
                      title="Agent Execution Profile - first 100 cycles", cycles=(1, 100))


def _behaviour_figures(ctx: Context) -> None:
    """The behaviour run's trace file and figures, from its stored trace (if any)."""
    if not ctx.trace:
        return
    directory = ctx.out / "behaviour"
    _write_trace(ctx.trace, directory)
    draw_behaviour(ctx.trace, _behaviour_objects(ctx), directory)


class _Background:
    """``work()`` done by a child process while this one writes the other sections: the
    behaviour figures (a third to a half of the report's time) and what the caller puts
    beside them (``eos reproduce``: its JSON files).

    The child is a fork of this process, so it has the records, the trace and the
    imported matplotlib as they are here; it writes into the same staged folder and
    ends with ``os._exit`` (never back into this process's frames).  It runs in its own
    session with SIGINT ignored (blocked from before the fork until then), so that a
    Ctrl-C reaches this process alone, which then stops it (:meth:`stop`).
    :meth:`wait` raises ``RuntimeError`` naming the step (``what[0]``, which ``work``
    updates) and the child's error if it failed.  The new child is appended to
    ``started`` before a Ctrl-C that came during its start is raised, so that the
    caller's cleanup stops it first: a child left running would draw into the staged
    folder after its removal."""

    def __init__(self, work, what: list, started: list):
        import os
        import signal
        import threading

        self.what, self.done = what, False  # what: [the step], updated by work()
        # A Ctrl-C from here until the child is in ``started`` is held back: Python raises
        # KeyboardInterrupt at its next check, which may come after the fork, and a child
        # the caller does not know of would go on drawing into the staged folder after
        # the caller removed it.  (One already pending is raised here, before any fork.)
        held = []
        main = threading.current_thread() is threading.main_thread()
        previous = signal.signal(signal.SIGINT, lambda *_: held.append(True)) if main else None
        try:
            read, write = os.pipe()
            blocked = signal.pthread_sigmask(signal.SIG_BLOCK, {signal.SIGINT})
            try:
                pid = os.fork()
            except BaseException:
                signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
                os.close(read)
                os.close(write)
                raise
            if pid == 0:  # pragma: no cover - the child (its work is tested through wait)
                code = 1
                try:
                    os.close(read)
                    signal.signal(signal.SIGINT, signal.SIG_IGN)
                    os.setsid()
                    signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
                    work()
                    code = 0
                except BaseException as error:  # noqa: BLE001 - said to the parent
                    try:
                        message = " ".join(f"{what[0]} failed: {type(error).__name__}: "
                                           f"{error}".split())
                        os.write(write, message.encode(errors="replace")[:4000])
                    except BaseException:  # noqa: BLE001
                        pass
                finally:
                    os._exit(code)
            self.pid, self.pipe = pid, read
            started.append(self)
            os.close(write)
            signal.pthread_sigmask(signal.SIG_SETMASK, blocked)
        finally:
            if main:
                signal.signal(signal.SIGINT, previous)
        if held:
            raise KeyboardInterrupt

    def _reap(self) -> int:
        import os

        _, status = os.waitpid(self.pid, 0)
        self.done = True
        os.close(self.pipe)
        return status

    def wait(self) -> None:
        import os

        chunks = []
        while chunk := os.read(self.pipe, 1 << 16):
            chunks.append(chunk)
        status = self._reap()
        if status != 0:
            message = b"".join(chunks).decode(errors="replace").strip() or \
                f"the report's child process failed: exit status " \
                f"{os.waitstatus_to_exitcode(status)}"
            raise RuntimeError(message)

    def stop(self) -> None:
        """Kill the child if it still runs (a section failed, or a Ctrl-C came)."""
        import os
        import signal

        if not self.done:
            try:
                os.kill(self.pid, signal.SIGKILL)
            except ProcessLookupError:  # pragma: no cover - it had just ended
                pass
            self._reap()


def write_report(out, records: list, found: list, *, seeds=None, ablations=None, timing=None,
                 trace=None, sections=None, jobs: int = 1, beside=None,
                 calibration: Optional[str] = None) -> Path:
    """Write ``report.md`` and its figures into ``out``; returns the report's path.

    Parameters
    ----------
    out : str or Path
    records, found : list
        The records and their findings.
    seeds : list of int, optional
        Default: the seeds in the records.
    ablations, timing, trace, calibration : optional
        See :class:`Context`.
    sections : list of callables, optional
        Default :data:`SECTIONS`.
    jobs : int
        With 2 or more (``eos reproduce`` passes its worker count), a child process
        draws the behaviour run's figures (and runs ``beside``) while this one writes
        the other sections; the report and the figures are the same as with 1.
    beside : callable, optional
        Called with no argument before the behaviour figures, in that child with
        ``jobs`` > 1, else here first (``eos reproduce`` writes its JSON files so).

    The figures and the report are staged together (:class:`eos_bridge.checks.paths.Outputs`)
    and renamed into ``out`` only when every section is done: a failure or a Ctrl-C
    on the way leaves ``out`` as it was, never a part of a figure set.
    """
    out = Path(out)
    if seeds is None:
        seeds = sorted({int((r.get("params") or {}).get("seed") or 0) for r in records
                        if r.get("experiment") != "jaw"}) or [0]
    chosen = SECTIONS if sections is None else sections
    with Outputs() as staged:
        stage = staged.directory(out)  # the sections draw here, as if it were out
        ctx = Context(out=stage, records=records, cells=collapse(records), found=found,
                      seeds=list(seeds), ablations=list(ablations or []), timing=timing,
                      trace=trace, calibration=calibration)

        step = ["writing beside the report"]

        def work() -> None:
            if beside is not None:
                beside()
            step[0] = "drawing the behaviour figures"
            _behaviour_figures(ctx)

        started = []  # the background child, once forked
        try:
            if jobs > 1 and (ctx.trace or beside is not None):
                pyplot()  # imported once, here: the child has it too
                _Background(work, step, started)
            else:
                work()
            background = started[0] if started else None
            # the behaviour section lists the behaviour figures: it comes once they are drawn
            parts = {i: section(ctx) for i, section in enumerate(chosen)
                     if background is None or section is not section_behaviour}
            if background is not None:
                background.wait()
                parts.update((i, section(ctx)) for i, section in enumerate(chosen)
                             if section is section_behaviour)
        finally:
            for child in started:  # before the staged folder goes (Outputs' exit)
                child.stop()
        lines = [line for i in range(len(chosen)) for line in parts[i]]
        (stage / "report.md").write_text("\n".join(lines) + "\n", encoding="utf-8")
    return out / "report.md"
