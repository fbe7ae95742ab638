"""``eos haptic reproduce``: the seed's Tables 5-7 and Figures 11, 13-15 beside ours.

The models of the three prisms (Section 3.1.3) for two and three contacts, their
similarity tables in the seed's form (cells occupied in both models whose normalised
gradients' inner product exceeds 0.99; the percentage is of the row model's cells),
the seed's numbers beside ours and a verdict per claim.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Optional

from ..checks.paths import atomic_write
from ._api import build_model, grasp_trial
from ._model import Model, equilibrium_clusters, similarity
from ._objects import FIGURE11, PRISMS
from ._plot import phase_planes
from ._trial import params

__all__ = ["SEED_TABLE5", "SEED_SIMILARITY", "reproduce", "claims", "format_tables"]

_LABEL = {"triangle": "Triangular prism", "square": "Square prism", "circle": "Circular prism"}

#: Table 5 (seed lines 369-377): trials, probes, visited states per object and contacts.
SEED_TABLE5 = {("triangle", 2): (20, 207, 587), ("triangle", 3): (27, 352, 884),
               ("square", 2): (20, 148, 1241), ("square", 3): (30, 167, 539),
               ("circle", 2): (12, 82, 681), ("circle", 3): (20, 213, 908)}

#: Tables 6 and 7 (seed lines 397-409): matches (percentage of the row's cells).
SEED_SIMILARITY = {
    2: {("triangle", "triangle"): (587, 100), ("triangle", "square"): (111, 19),
        ("triangle", "circle"): (6, 1), ("square", "triangle"): (111, 9),
        ("square", "square"): (1241, 100), ("square", "circle"): (171, 13),
        ("circle", "triangle"): (6, 0.9), ("circle", "square"): (171, 25),
        ("circle", "circle"): (681, 100)},
    3: {("triangle", "triangle"): (884, 100), ("triangle", "square"): (24, 3),
        ("triangle", "circle"): (6, 0.7), ("square", "triangle"): (24, 4),
        ("square", "square"): (539, 100), ("square", "circle"): (246, 47),
        ("circle", "triangle"): (6, 0.7), ("circle", "square"): (246, 27),
        ("circle", "circle"): (908, 100)},
}


def _pair_matches(table: dict, a: str, b: str) -> int:
    return table[(a, b)][0]


def claims(tables: dict, clusters: dict) -> list:
    """The seed's claims on Tables 6-7 and Figures 13-15, each with our verdict.

    ``tables[k][(row, col)] = (matches, percent)``; ``clusters[(obj, k)] = count``."""
    out = []
    diag = all(tables[k][(o, o)][1] == 100.0 for k in tables for o in PRISMS)
    out.append({"claim": "the diagonal is 100%", "seed": "100% in Tables 6 and 7",
                "ours": "100%" if diag else "not 100%", "holds": diag})
    pairs = [("triangle", "square"), ("triangle", "circle"), ("square", "circle")]
    for k in sorted(tables):
        counts = {p: _pair_matches(tables[k], *p) for p in pairs}
        least = min(counts, key=counts.get)
        out.append({"claim": f"triangle and circle are the least alike ({k} contacts)",
                    "seed": f"{SEED_SIMILARITY[k][('triangle', 'circle')][0]} matches, the fewest",
                    "ours": f"{counts[('triangle', 'circle')]} matches; fewest: "
                            f"{least[0]}-{least[1]} ({counts[least]})",
                    "holds": counts[("triangle", "circle")] == min(counts.values())})
    if 3 in tables:
        counts = {p: _pair_matches(tables[3], *p) for p in pairs}
        most = max(counts, key=counts.get)
        pct = tables[3][("square", "circle")][1]
        out.append({"claim": "square and circle are the most alike with 3 contacts",
                    "seed": "246 matches, 47% of the square's cells",
                    "ours": f"{counts[('square', 'circle')]} matches, {pct:.0f}% of the square's "
                            f"cells; most: {most[0]}-{most[1]} ({counts[most]})",
                    "holds": counts[("square", "circle")] == max(counts.values())})
    for k in sorted({k for _, k in clusters}):
        circle = clusters[("circle", k)]
        prisms = {o: clusters[(o, k)] for o in ("triangle", "square")}
        holds = circle == 1 and all(v == 2 for v in prisms.values())
        out.append({"claim": f"the circle has one cluster of equilibria, the prisms two ({k} contacts)",
                    "seed": "circle 1; triangle 2, square 2 (Figures 13-15)",
                    "ours": f"circle {circle}; triangle {prisms['triangle']}, square {prisms['square']}",
                    "holds": holds})
    return out


def _figure11_claim(rows) -> dict:
    polygons = [r for r in rows if r["object"] in ("triangle", "irregular-triangle")]
    smooth = [r for r in rows if r["object"] in ("peanut", "rounded-triangle")]
    holds = all(r["noiseless_rising"] == 0 for r in polygons) and \
        all(r["noiseless_rising"] > 0 for r in smooth)
    return {"claim": "Figure 11: convex polygons stay in the lower half plane, the rounded and "
                     "concave shapes do not",
            "seed": "(a), (d) lower half only; (b), (c) upper half too",
            "ours": "without noise: " + ", ".join(
                f"{r['object']} {r['contacts']}: {r['noiseless_rising']}/{r['noiseless_trials']} "
                f"trials rising" for r in rows),
            "holds": holds}


def format_tables(result: dict) -> str:
    """The tables and verdicts as Markdown, the seed's numbers beside ours."""
    lines = ["# Seed 002, Tables 5-7: the seed beside this reproduction", "",
             f"{result['trials']} trials per model, the seed's sensor noise, random initial "
             "contacts.", "",
             "## Table 5: summary of the study", "",
             "| Object | contacts | trials (seed / ours) | probes | probes/trial | visited states |",
             "|---|---|---|---|---|---|"]
    for row in result["table5"]:
        s = SEED_TABLE5[(row["object"], row["contacts"])]
        lines.append(f"| {_LABEL[row['object']]} | {row['contacts']} | {s[0]} / {row['trials']} | "
                     f"{s[1]} / {row['probes']} | {s[1] / s[0]:.1f} / "
                     f"{row['probes'] / row['trials']:.1f} | {s[2]} / {row['visited']} |")
    for k, number in ((2, 6), (3, 7)):
        if str(k) not in result["similarity"]:
            continue
        table = result["similarity"][str(k)]
        lines += ["", f"## Table {number}: similarity between models, {k} contacts "
                      "(seed / ours: matches (percentage of the row's cells))", "",
                  f"| {k} contacts | " + " | ".join(_LABEL[o] for o in PRISMS) + " |",
                  "|---|---|---|---|"]
        for a in PRISMS:
            cells = []
            for b in PRISMS:
                sm, sp = SEED_SIMILARITY[k][(a, b)]
                om, op = table[f"{a}/{b}"]
                cells.append(f"{sm} ({sp:g}%) / {om} ({op:.0f}%)")
            lines.append(f"| {_LABEL[a]} | " + " | ".join(cells) + " |")
    lines += ["", "## Clusters of equilibria (Figures 13-15)", "",
              "| Object | contacts | clusters | their log10 eps_w ranges (trials) |", "|---|---|---|---|"]
    for row in result["table5"]:
        ranges = ", ".join(f"{lo:.1f}..{hi:.1f} ({n})" for lo, hi, n in row["clusters"])
        lines.append(f"| {_LABEL[row['object']]} | {row['contacts']} | {len(row['clusters'])} | {ranges} |")
    lines += ["", "## Figure 11: visits of the upper half plane (eps_w rising)", "",
              "| Shape | contacts | with noise: upper-half visits / all | without: trials rising "
              "(upper-half visits) |", "|---|---|---|---|"]
    for row in result["figure11"]:
        lines.append(f"| {row['object']} | {row['contacts']} | {row['upper']} / {row['visits']} | "
                     f"{row['noiseless_rising']} / {row['noiseless_trials']} "
                     f"({row['noiseless_upper']}) |")
    lines += ["", "## Verdicts", "", "| Claim | Seed | Ours | Holds |", "|---|---|---|---|"]
    for c in result["claims"]:
        lines.append(f"| {c['claim']} | {c['seed']} | {c['ours']} | {'yes' if c['holds'] else 'no'} |")
    return "\n".join(lines) + "\n"


def reproduce(out: Path, trials: Optional[int] = None, store=None, progress=None) -> dict:
    """Build the six prism models and Figure 11's, write the tables (``tables.md``,
    ``haptic.json``) and the figures into ``out``; return the result."""
    p = params()
    trials = int(trials or p["trials_per_model"])
    models = {}
    for obj in PRISMS:
        for k in (2, 3):
            models[(obj, k)] = build_model(obj, k, trials, store=store, progress=progress)
    tables = {}
    for k in (2, 3):
        tables[k] = {(a, b): similarity(models[(a, k)], models[(b, k)], p["similarity_dot"],
                                        p["similarity_gradient"])
                     for a in PRISMS for b in PRISMS}
    clusters = {key: len(equilibrium_clusters(m)) for key, m in models.items()}
    table5 = [{"object": o, "contacts": k, "trials": models[(o, k)].trials,
               "probes": models[(o, k)].probes, "visited": models[(o, k)].visited,
               "clusters": equilibrium_clusters(models[(o, k)])}
              for o in PRISMS for k in (2, 3)]
    fig11 = []
    fig11_models = []
    small = max(4, trials // 4)
    for obj in FIGURE11:
        for k in (2, 3):
            m = build_model(obj, k, small, store=store, progress=progress)
            # Figure 11 is the theory's: drawn from noiseless trials
            theory = Model(obj, k, grid=m.grid)
            rising = 0
            for seed in range(small):
                r = grasp_trial(obj, k, seed, noise=False)
                theory.add_trial(r.interpolated, r.mu0_true, final=r.final_state,
                                 probes=r.probes, gradients=r.gradients)
                rising += any(st[3] is not None and st[3] > 1e-12 for st in r.states)
            fig11.append({"object": obj, "contacts": k, "upper": m.upper_half(),
                          "visits": sum(c.visits for c in m.cells.values()),
                          "noiseless_rising": rising, "noiseless_trials": small,
                          "noiseless_upper": theory.upper_half()})
            if k == 3:
                fig11_models.append(theory)
    result = {
        "trials": trials,
        "similarity_gradient": p["similarity_gradient"],
        "table5": table5,
        "similarity": {str(k): {f"{a}/{b}": list(v) for (a, b), v in tables[k].items()}
                       for k in tables},
        "figure11": fig11,
        "claims": claims(tables, clusters) + [_figure11_claim(fig11)],
        "figures": [],
    }
    out.mkdir(parents=True, exist_ok=True)
    for obj, number in zip(PRISMS, (13, 14, 15)):
        path = phase_planes([models[(obj, 2)], models[(obj, 3)]],
                            out / f"figure{number}_{obj}.png",
                            [f"Figure {number}(a): {obj}, 2 contacts",
                             f"Figure {number}(b): {obj}, 3 contacts"])
        result["figures"].append(str(path))
    path = phase_planes(fig11_models, out / "figure11.png",
                        [f"Figure 11({'abcd'[i]}): {m.name}, 3 contacts, no noise"
                         for i, m in enumerate(fig11_models)])
    result["figures"].append(str(path))
    atomic_write(out / "tables.md", format_tables(result))
    atomic_write(out / "haptic.json", json.dumps(result, indent=1) + "\n")
    return result
