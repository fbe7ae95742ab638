"""``eos bench --instructions``: instructions per cycle, counted by callgrind.

Times move with the load of a shared machine; instruction counts do not (repeated
runs agree to about 0.02 %).  This runs a child Python under ``valgrind
--tool=callgrind --instr-atstart=no``; the child warms each path up, then switches
instrumentation on around each measured part only (``callgrind_control -i on/off``)
and dumps the counts (``callgrind_control -d``), so engine start-up, the warm-up and
the child's own bookkeeping are not counted.  Measured, each for the bare
``eos:episode/2`` (no trace) and for :func:`eos_bridge.run_episode` (the public path,
the result read back as JSON and assembled):

* ``baseline``: the thesis's baseline (sphere r 30, finger 3 at position 1, weights
  0.30/0.70, seed 0);
* ``weights_1_0``: weights 1,0 for ``cycles`` cycles (ep1 acts every cycle, so
  Listing 21's ``pshape`` grows every cycle); the bare path also runs a quarter of
  that, so that ``flatness`` (per-cycle cost of the long run over the short one)
  shows whether the cost per cycle grows with the run;
* the rare foreign calls (ep1_reading, grasp_triangle, next_contact,
  active_closure, wrist_touching, wrist_cycle), instructions per call from Prolog;
* ``extra_16``: the baseline with 16 more spheres out of the hand's reach (behind
  the wrist), so that ``per_extra_object`` is what one more object costs a cycle;
* ``parts``: where the baseline's ``run_episode`` goes, per cycle: the episode
  (``eos:episode/2``), ``eos:result_json/1`` and the assembly of the result
  (:func:`eos_bridge.episode.api.episode_from_json`, with the final grasp's quality).

valgrind comes from Debian's package (``make setup`` installs it when missing).
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

from ..bridge import Var, engine
from ..episode.api import (episode_from_json, loads_result, run_prepared, run_scene, setup_terms,
                           validate_run, with_constants)
from .calls import _loop_us, _rare_goals

__all__ = ["instructions", "extra_objects", "CASES"]

#: (name, path, weights, max_cycles or None for the default, extra objects)
CASES = (
    ("baseline", "episode", (0.30, 0.70), None, 0),
    ("weights_1_0_short", "episode", (1.0, 0.0), "quarter", 0),
    ("weights_1_0", "episode", (1.0, 0.0), "full", 0),
    ("extra_16", "episode", (0.30, 0.70), None, 16),
    ("baseline", "run_episode", (0.30, 0.70), None, 0),
    ("weights_1_0", "run_episode", (1.0, 0.0), "full", 0),
    ("extra_16", "run_episode", (0.30, 0.70), None, 16),
)


#: calls of each rare foreign predicate in its measurement
RARE_CALLS = 200


def extra_objects(n: int) -> list:
    """``n`` spheres of radius 10 behind the wrist (x = -300), out of every finger's reach."""
    return [["sphere", [-300.0, -160.0 + 40.0 * (k % 8), -40.0 + 80.0 * (k // 8), 10.0]]
            for k in range(n)]


def _control(*args: str) -> None:
    subprocess.run(["callgrind_control", *args, str(os.getpid())], check=True,
                   stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def _child(cycles: int) -> None:
    """The measured process (under callgrind): prints one JSON object of cycles per case."""
    from dataclasses import replace


    eng = engine()

    def prepare(weights, limit, extra):
        max_cycles = {None: 2000, "full": cycles, "quarter": cycles // 4}[limit]
        scene, params = validate_run(weights=weights, max_cycles=max_cycles)
        params["overrides"] = {}
        scene = replace(scene, env=scene.env + extra_objects(extra))
        return scene, params, max_cycles

    def bare(scene, params, max_cycles):
        setup = setup_terms(scene, params["weights"], params["seed"], max_cycles, trace="none")
        eng.reset()
        eng.once("eos", "episode", setup, Var())
        return eng.once("eos", "bb_get", "cycle", Var())[1]

    def api(scene, params, max_cycles):
        return run_scene(scene, params).cycles["total"]

    out = []
    for name, path, weights, limit, extra in CASES:
        run = bare if path == "episode" else api
        prepared = prepare(weights, limit, extra)
        run(*prepare((0.30, 0.70), None, extra))          # warm-up
        _control("-i", "on")
        n = run(*prepared)
        _control("-i", "off")
        _control("-d", f"{path}:{name}")
        out.append({"case": name, "path": path, "cycles": n})
    # where run_episode's baseline goes: the episode, the result read back, its assembly
    # (episode_from_json, which measures the final grasp's quality on the true object)

    scene, params, max_cycles = prepare((0.30, 0.70), None, 0)
    setup = setup_terms(scene, params["weights"], params["seed"], max_cycles, trace="none")
    run_scene(scene, params)                                # warm-up
    _control("-i", "on")
    outcome, wall_s = run_prepared(eng, setup)
    _control("-i", "off")
    _control("-d", "parts:episode")
    _control("-i", "on")
    text, constants = eng.once("eos", "result_json", Var(), Var())
    result = with_constants(loads_result(text, "result_json"), constants)
    _control("-i", "off")
    _control("-d", "parts:result_json")
    _control("-i", "on")
    episode = episode_from_json(result, [], scene, params, wall_s, outcome)
    _control("-i", "off")
    _control("-d", "parts:assembly")
    for part in ("episode", "result_json", "assembly"):
        out.append({"case": part, "path": "parts", "cycles": episode.cycles["total"]})

    for name, goal in _rare_goals(eng).items():
        _loop_us(eng, goal, 20)                             # warm-up
        _control("-i", "on")
        _loop_us(eng, goal, RARE_CALLS)
        _control("-i", "off")
        _control("-d", f"rare:{name}")
        out.append({"case": name, "path": "rare", "cycles": RARE_CALLS})
    print(json.dumps(out))


_TOTALS = re.compile(r"^totals:\s*(\d+)", re.M)
_TRIGGER = re.compile(r"^desc: Trigger: dump (\S+)", re.M)


def instructions(cycles: int = 4000) -> dict:
    """Run the child under callgrind and return the counts (see the module docstring).

    Raises ``RuntimeError`` if valgrind is missing or the child fails.
    """
    if shutil.which("valgrind") is None or shutil.which("callgrind_control") is None:
        raise RuntimeError("valgrind is not installed (make setup installs Debian's valgrind)")
    with tempfile.TemporaryDirectory(prefix="eos-callgrind-") as folder:
        out_file = Path(folder) / "cg.out"
        command = ["valgrind", "--tool=callgrind", "--instr-atstart=no",
                   f"--callgrind-out-file={out_file}", sys.executable, "-m",
                   "eos_bridge.bench.instructions", "--child", str(cycles)]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"the callgrind run failed: {done.stderr.strip()[-400:]}")
        runs = json.loads(done.stdout.strip().splitlines()[-1])
        by_name = {}
        for dump in Path(folder).glob("cg.out.*"):
            text = dump.read_text()
            trigger = _TRIGGER.search(text)
            if trigger:
                by_name[trigger.group(1)] = int(_TOTALS.search(text).group(1))
    missing = [f"{r['path']}:{r['case']}" for r in runs
               if f"{r['path']}:{r['case']}" not in by_name]
    if missing:
        raise RuntimeError(f"callgrind wrote no dump for {', '.join(missing)}")
    result: dict = {"episode": {}, "run_episode": {}, "rare": {}, "parts": {}}
    for run in runs:
        count = by_name[f"{run['path']}:{run['case']}"]
        if run["path"] == "rare":
            result["rare"][run["case"]] = round(count / run["cycles"])
            continue
        if run["path"] == "parts":
            result["parts"][run["case"]] = round(count / max(run["cycles"], 1))
            continue
        result[run["path"]][run["case"]] = {
            "instructions": count, "cycles": run["cycles"],
            "instructions_per_cycle": round(count / max(run["cycles"], 1))}
    bare, api = result["episode"], result["run_episode"]
    result["flatness"] = round(bare["weights_1_0"]["instructions_per_cycle"]
                               / bare["weights_1_0_short"]["instructions_per_cycle"], 4)
    for path in (bare, api):
        base = path["baseline"]["instructions_per_cycle"]
        path["per_extra_object"] = round(
            (path["extra_16"]["instructions_per_cycle"] / base - 1) / 16, 5)
    result["instructions_per_cycle"] = api["baseline"]["instructions_per_cycle"]
    return result


def report(result: dict) -> str:
    """The figures as lines of text."""
    lines = []
    for path, title in (("episode", "eos:episode/2 (no trace)"), ("run_episode", "run_episode")):
        for case, figures in result[path].items():
            if isinstance(figures, dict):
                lines.append(f"{title:26} {case:18} {figures['cycles']:6} cycles  "
                             f"{figures['instructions_per_cycle'] / 1e6:7.3f} M instructions/cycle")
        lines.append(f"{title:26} one extra object: "
                     f"{100 * result[path]['per_extra_object']:+.2f} % per cycle")
    lines.append(f"weights 1,0: per-cycle cost of the long run / the short run = "
                 f"{result['flatness']:.3f}")
    if result.get("parts"):
        lines.append("run_episode's baseline, instructions per cycle: " + ", ".join(
            f"{part} {count / 1e3:.1f} k" for part, count in result["parts"].items()))
    lines.append("rare calls (instructions per call, from Prolog): " + ", ".join(
        f"{name} {count / 1e3:.1f} k" for name, count in result["rare"].items()))
    return "\n".join(lines)


if __name__ == "__main__":  # pragma: no cover - the child process
    if len(sys.argv) == 3 and sys.argv[1] == "--child":
        _child(int(sys.argv[2]))
