"""How long a viewer page takes to open in headless chromium, step by step.

``python -m eos_bridge.view._timing PAGE.html [--runs N] [--json]`` opens the
page N times in Debian's chromium through Playwright (as tests/test_view.py
does), each time in a fresh browser context, and prints what each step took.
"Opens" is from the navigation to the page's own ready mark: plotly.js parsed
and run, the data inflated, the execution profile and the first cycle's scene
drawn (their ``Plotly.newPlot``/``Plotly.react`` resolved).  The page sets a
``performance.mark`` at each step (page.html, page.js):

- ``eos:plotly``: the HTML before plotly.js read;
- ``eos:script``: plotly.js parsed and run (the page's script starts);
- ``eos:data``: the data document inflated and parsed;
- ``eos:profile``: the execution profile drawn;
- ``eos:ready``: the first cycle drawn: the scene, the side panel, the cursor.

The machine is shared, so a time means little without the load beside it: the
load average is printed before and after the runs, and so is the CPU time that
chromium's processes (the page's renderer, the GPU process doing WebGL in
software, the browser) spent on each opening, which another program's load
changes much less.
"""

from __future__ import annotations

import argparse
import json
import os
import shutil
import statistics
import sys
from pathlib import Path

__all__ = ["time_opening"]

#: the steps, each from the one before (the first from the navigation)
STEPS = ("plotly", "script", "data", "profile", "ready")

_READ = """() => {
  const marks = {};
  for (const m of performance.getEntriesByType("mark"))
    if (m.name.startsWith("eos:")) marks[m.name.slice(4)] = m.startTime;
  return marks;
}"""


def _cpu_ms(pids: dict) -> float:
    """CPU time (ms) of this process's chromium descendants; ``pids`` keeps the dead's last."""
    import psutil

    for child in psutil.Process().children(recursive=True):
        try:
            if "chrom" in child.name():
                t = child.cpu_times()
                pids[child.pid] = 1000 * (t.user + t.system)
        except psutil.NoSuchProcess:
            pass
    return sum(pids.values())


def time_opening(path, runs: int = 5, executable: str | None = None) -> list[dict]:
    """Open the page ``runs`` times; each run's marks in ms from its navigation.

    Each run's dict has the marks (``plotly`` ... ``ready``) and ``cpu``, the
    CPU time in ms that chromium's processes spent from before the navigation
    to the ready mark.  Raises RuntimeError if the page logs an error.
    """
    from playwright.sync_api import sync_playwright  # the dev extra, only here

    executable = executable or shutil.which("chromium") or "/usr/bin/chromium"
    uri = Path(path).resolve().as_uri()
    times = []
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=executable)
        try:
            for _ in range(runs):
                context = browser.new_context(viewport={"width": 1280, "height": 980})
                try:
                    view = context.new_page()
                    errors = []
                    view.on("console", lambda m: errors.append(m.text)
                            if m.type == "error" else None)
                    view.on("pageerror", lambda e: errors.append(str(e)))
                    pids = {}
                    start = _cpu_ms(pids)
                    view.goto(uri, timeout=180_000)
                    view.wait_for_selector("body[data-ready=true]", state="attached",
                                           timeout=180_000)
                    cpu = _cpu_ms(pids) - start
                    if errors:
                        raise RuntimeError(f"the page logged an error: {errors[0]}")
                    times.append(dict(view.evaluate(_READ), cpu=cpu))
                finally:
                    context.close()
        finally:
            browser.close()
    return times


def _summary(times: list[dict]) -> dict:
    """Median, least and most of the whole opening and of each step."""
    out = {}
    previous = None
    for step in STEPS:
        if previous is None:
            values = [t[step] for t in times]
        else:
            values = [t[step] - t[previous] for t in times]
        out[step] = values
        previous = step
    out["opens"] = [t["ready"] for t in times]
    out["cpu"] = [t["cpu"] for t in times]
    return {k: {"median": statistics.median(v), "min": min(v), "max": max(v),
                "runs": [round(x) for x in v]} for k, v in out.items()}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m eos_bridge.view._timing",
        description="Time how long a viewer page takes to open in headless chromium.")
    parser.add_argument("page", metavar="PAGE.html")
    parser.add_argument("--runs", type=int, default=5, metavar="N")
    parser.add_argument("--json", action="store_true", help="print JSON")
    args = parser.parse_args(argv)
    if not Path(args.page).is_file():
        print(f"timing: error: {args.page} is not a file", file=sys.stderr)
        return 2
    if args.runs < 1:
        print("timing: error: --runs must be at least 1", file=sys.stderr)
        return 2
    before = os.getloadavg()
    summary = _summary(time_opening(args.page, args.runs))
    after = os.getloadavg()
    size = Path(args.page).stat().st_size
    if args.json:
        print(json.dumps({"page": args.page, "bytes": size, "load_before": before,
                          "load_after": after, "ms": summary}, indent=1))
        return 0
    print(f"{args.page}: {size / 1e6:.2f} MB, {args.runs} runs, load average "
          f"{before[0]:.2f} before, {after[0]:.2f} after")
    names = {"plotly": "to plotly.js", "script": "plotly.js parsed and run",
             "data": "data inflated", "profile": "profile drawn",
             "ready": "first scene drawn", "opens": "opens (navigation to ready)",
             "cpu": "chromium's CPU time"}
    for step, s in summary.items():
        print(f"  {names[step]:28s} median {s['median']:6.0f} ms  "
              f"({s['min']:.0f} to {s['max']:.0f}; {', '.join(map(str, s['runs']))})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
