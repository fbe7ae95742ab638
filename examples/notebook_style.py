"""notebook_style.py: an episode read the way a notebook reads it.

    .venv/bin/python examples/notebook_style.py [--out DIR]

What it shows: the Python API as cells of a notebook would use it.  One baseline
episode (:func:`eos_bridge.run_episode`); its trace, one entry per cycle, as a table
(a pandas DataFrame if pandas is installed, else plain rows of dicts); and one
sub-rating over the cycles, the wrist's opportunistic sub-rating, recovered from the
trace's ratings by Equation (2):

    rating = Wd * default + Wo * opportunistic  =>  opportunistic = (rating - Wd * default) / Wo

(the wrist is rated only in the cycles it passes its pre-condition, from the start of
shape matching on), drawn into ``DIR/wrist_opportunistic.png``.

What it prints:

    table: 679 rows (pandas DataFrame | plain rows), columns cycle, stage, agent, ...
    first rows:
      cycle stage agent ...
    wrist rated in 667 cycles; its opportunistic sub-rating from 0.00 to 1.00, mean ...
    figure: DIR/wrist_opportunistic.png

Its own check (an AssertionError, exit status 1): one row per cycle, numbered 1..N;
the rows' executed agents count what ``Episode.executions`` says; every recovered
sub-rating lies in [0, 1]; the figure is a PNG.
"""

import argparse
import inspect
import sys
from collections import Counter
from pathlib import Path

from eos_bridge import run_episode


def episode():
    """The baseline with its trace (asked for explicitly where the API lets one)."""
    if "trace" in inspect.signature(run_episode).parameters:
        return run_episode(trace=True)
    return run_episode()


def table(trace):
    """The trace as a table: pandas if installed, else a list of flat dicts."""
    rows = [{"cycle": e["cycle"], "stage": e["stage"], "agent": e["agent"],
             "wrist_x": e["wrist"][0], "wrist_y": e["wrist"][1], "wrist_z": e["wrist"][2],
             **{f"rating_{a}": r for a, r in e["ratings"].items()}} for e in trace]
    try:
        import pandas as pd
    except ImportError:
        return rows, "plain rows"
    return pd.DataFrame(rows), "pandas DataFrame"


def column(tab, name):
    if isinstance(tab, list):
        return [row.get(name) for row in tab]
    return [None if v != v else v for v in tab[name].tolist()]  # NaN -> None


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/examples/notebook_style")
    out = Path(parser.parse_args(argv).out)
    out.mkdir(parents=True, exist_ok=True)

    ep = episode()
    tab, kind = table(ep.trace)
    names = list(tab[0]) if isinstance(tab, list) else list(tab.columns)
    print(f"table: {len(ep.trace)} rows ({kind}), columns {', '.join(names[:6])}, ...")
    print("first rows:")
    for cycle, stage, agent in list(zip(column(tab, "cycle"), column(tab, "stage"),
                                        column(tab, "agent")))[:3]:
        print(f"  {cycle:5d} {stage:6s} {agent}")

    wd, wo = ep.config["weights"]
    default = ep.config["default_sub_rating"]["wrist"]
    points = [(c, (r - wd * default) / wo)
              for c, r in zip(column(tab, "cycle"), column(tab, "rating_wrist")) if r is not None]
    subs = [s for _, s in points]
    print(f"wrist rated in {len(points)} cycles; its opportunistic sub-rating from "
          f"{min(subs):.2f} to {max(subs):.2f}, mean {sum(subs) / len(subs):.2f}")

    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(9, 3.2), dpi=100)
    ax.plot([c for c, _ in points], subs, lw=0.8, color="k")
    ax.axvline(ep.cycles["info"] + 0.5, color="tab:red", lw=1.0)
    ax.set_xlabel("Cycle Number")
    ax.set_ylabel("wrist:opportunistic")
    ax.set_title("The wrist's opportunistic sub-rating (from the trace, Equation 2)")
    fig.tight_layout()
    figure = out / "wrist_opportunistic.png"
    fig.savefig(figure)
    plt.close(fig)
    print(f"figure: {figure}")

    cycles = column(tab, "cycle")
    assert cycles == list(range(1, ep.cycles["total"] + 1))
    counts = Counter(column(tab, "agent"))
    assert all(counts.get(a, 0) == n for a, n in ep.executions.items()), (counts, ep.executions)
    assert points and all(-1e-9 <= s <= 1 + 1e-9 for s in subs), (min(subs), max(subs))
    assert figure.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return 0


if __name__ == "__main__":
    sys.exit(main())
