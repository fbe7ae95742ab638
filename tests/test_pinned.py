"""The pinned episodes: what no change of processor, BLAS kernel or C library may move.

Five episodes guard the numeric core and the controller: the baseline (seed 0), the
cylinder (its contact kernel), weights 1,0 (ep1 acting every cycle, the growing
``pshape`` of Listing 21), composite case sphere-IV (several objects, the orientation
agent moving them) and a jaw face (Chapter 6's EOS).  Each is pinned by

* what is discrete, exactly: the outcome, the cycles of each stage, the executions,
  and the agent executed at every cycle;
* its floats (the final grasp, the estimated shape, the grasp quality, the last
  wrist position and joint angles), within ``RTOL`` relative or ``ATOL`` absolute.

Why a tolerance and not a hash of the floats: another processor or C library may round
``math``'s sin, cos, atan2 or acos, or numpy's SVD and linear programs, differently in
the last place (eos_bridge/sim.py, "Determinism").  Measured: rewriting the numeric core
on plain ``math`` moved these floats by at most 2e-14 relative, and 3e-17 absolute on a
grasp-matrix entry that is 0; ``RTOL`` leaves five orders of magnitude above that and
still catches any change of a formula.  Bit for bit holds on one machine: the last test
runs the baseline in a second process and compares everything exactly.

A fidelity change moves these episodes: rewrite the fixture with
``python tests/test_pinned.py --write`` and say in the commit why they moved.
"""

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

FIXTURE = Path(__file__).parent / "fixtures" / "pinned.json"
RTOL = 1e-9
ATOL = 1e-9

EPISODES = {
    "baseline": {},
    "cylinder": {"shape": "cylinder"},
    "weights_1_0": {"weights": (1, 0), "max_cycles": 400},
    "sphere_IV": {"case": "sphere-IV"},
}
JAW = {"jaw_square1": {"face": "square1"}}


def eos_record(episode) -> dict:
    """The pinned part of an EOS episode (run with ``trace=True``)."""
    last = episode.trace[-1]
    return {
        "outcome": episode.outcome,
        "cycles": episode.cycles,
        "executions": episode.executions,
        "agents": [entry["agent"] for entry in episode.trace],
        "floats": {"final": episode.final, "estimated_shapes": episode.estimated_shapes,
                   "wrist": last["wrist"], "angles": last["angles"]},
    }


def jaw_record(run) -> dict:
    doc = run.to_json()
    return {
        "outcome": doc["outcome"],
        "cycles": doc["cycles"],
        "discs_tried": doc["discs_tried"],
        "agents": [[entry.get("action"), entry.get("disc")] for entry in run.trace],
        "floats": {"rotary_angle": doc["rotary_angle"], "contacts": doc["contacts"]},
    }


def record(name: str) -> dict:
    if name in JAW:
        from eos_bridge.jaw.gripper import run_jaw

        return jaw_record(run_jaw(**JAW[name]))
    from eos_bridge import run_episode

    return eos_record(run_episode(seed=0, trace=True, **EPISODES[name]))


def close(got, want, path="") -> list:
    """The places where ``got`` differs from ``want``: floats beyond the tolerance,
    anything else at all."""
    if isinstance(want, dict):
        if not isinstance(got, dict) or set(got) != set(want):
            return [f"{path}: keys {sorted(got) if isinstance(got, dict) else got!r} "
                    f"!= {sorted(want)}"]
        return [d for k in want for d in close(got[k], want[k], f"{path}.{k}")]
    if isinstance(want, list):
        if not isinstance(got, list) or len(got) != len(want):
            return [f"{path}: {got!r} != {want!r}"]
        return [d for i, (g, w) in enumerate(zip(got, want)) for d in close(g, w, f"{path}[{i}]")]
    if isinstance(want, float) and not isinstance(got, bool) and isinstance(got, (int, float)):
        if math.isclose(got, want, rel_tol=RTOL, abs_tol=ATOL) or (math.isnan(got) and math.isnan(want)):
            return []
    elif got == want and type(got) is type(want):
        return []
    return [f"{path}: {got!r} != {want!r}"]


@pytest.fixture(scope="module")
def pinned():
    return json.loads(FIXTURE.read_text())


@pytest.mark.parametrize("name", sorted(EPISODES) + sorted(JAW))
def test_episode_is_pinned(pinned, name):
    got, want = record(name), pinned[name]
    for key in ("outcome", "cycles", "executions", "discs_tried"):
        if key in want:
            assert got[key] == want[key], key
    if got["agents"] != want["agents"]:
        first = next(i for i, (g, w) in enumerate(zip(got["agents"] + [None], want["agents"]))
                     if g != w)
        pytest.fail(f"the agent executed at cycle {first + 1} is {got['agents'][first:first + 1]}, "
                    f"pinned {want['agents'][first:first + 1]}")
    differences = close(got["floats"], want["floats"])
    assert not differences, differences[:10]


def test_the_tolerance_catches_a_change_of_formula(pinned):
    """A float moved by 1e-7 relative (a changed constant or formula moves far more) is
    caught; one moved in its last bits is not."""
    want = pinned["baseline"]["floats"]
    value = want["final"]["plane_offset"]
    moved = json.loads(json.dumps(want))
    moved["final"]["plane_offset"] = value * (1 + 1e-7)
    assert close(moved, want) == [f".final.plane_offset: {value * (1 + 1e-7)!r} != {value!r}"]
    moved["final"]["plane_offset"] = math.nextafter(value, math.inf)
    assert close(moved, want) == []
    moved["final"]["active_closure"] = not want["final"]["active_closure"]
    assert close(moved, want)


def test_a_second_process_gives_the_same_episode_bit_for_bit(tmp_path):
    """The same machine and versions: the baseline in a fresh process (the CLI) is this
    process's, every float to the bit (its trace and its JSON result)."""
    from eos_bridge import run_episode

    here = run_episode(seed=0, trace=True)
    trace = tmp_path / "trace.jsonl"
    done = subprocess.run([sys.executable, "-m", "eos_bridge.cli", "run", "--json",
                           "--trace", str(trace)], capture_output=True, text=True, timeout=300)
    assert done.returncode == 0, done.stderr
    there = json.loads(done.stdout)
    mine = here.to_json()
    for doc in (there, mine):
        doc.pop("wall_s")
    assert json.dumps(there, sort_keys=True) == json.dumps(mine, sort_keys=True)
    lines = [json.loads(line) for line in trace.read_text().splitlines()]
    assert json.dumps(lines, sort_keys=True) == json.dumps(here.trace, sort_keys=True)


if __name__ == "__main__":
    if sys.argv[1:] != ["--write"]:
        sys.exit("usage: python tests/test_pinned.py --write  (rewrites tests/fixtures/pinned.json)")
    records = {name: record(name) for name in sorted(EPISODES) + sorted(JAW)}
    FIXTURE.write_text(json.dumps(records, indent=1, sort_keys=True) + "\n")
    print(f"wrote {FIXTURE}: {', '.join(records)}")
