"""The MuJoCo physics check (eos_bridge.quality.physics), calibrated on synthetic grasps.

A real simulation every time: MuJoCo is the [physics] extra that make setup installs.
"""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from eos_bridge.quality import physics as ph

R = 30.0
SPHERE = ["sphere", [0.0, 0.0, 0.0, R]]


def ring(longitudes, latitude=0.0, r=R):
    lat = math.radians(latitude)
    return np.array([[r * math.cos(lat) * math.cos(math.radians(a)),
                      r * math.cos(lat) * math.sin(math.radians(a)),
                      r * math.sin(lat)] for a in longitudes])


def test_fourteen_directions_axes_and_diagonals():
    d = np.array(ph.DIRECTIONS)
    assert d.shape == (14, 3)
    assert np.linalg.norm(d, axis=1) == pytest.approx(np.ones(14))
    assert len({tuple(np.round(v, 9)) for v in d}) == 14
    assert len(ph.DIRECTION_NAMES) == 14


def test_mass_of_a_water_sphere_in_mm():
    # r 30 mm of water: 4/3 pi (0.03 m)^3 1000 kg/m^3 = 0.1131 kg
    assert ph.object_mass(SPHERE) == pytest.approx(4 / 3 * math.pi * 0.03 ** 3 * 1000)


def test_equatorial_120_at_mu_half_holds_every_direction():
    v = ph.verify_grasp(ring([0, 120, 240]), SPHERE, 0.5, find_grip=False)
    assert v["held"] and v["directions_held"] == 14
    assert v["worst_shift_mm"] < 0.5 and v["worst_turn_deg"] < 1.0
    assert v["weight_n"] == pytest.approx(ph.object_mass(SPHERE) * 9.81)


@pytest.mark.parametrize("name, contacts, mu, most_held", [
    ("above the equator at 45 degrees", ring([0, 120, 240], latitude=45), 0.5, 0),
    ("nearly collinear", ring([-10, 0, 10]), 0.5, 0),
    ("mu 0.05, a wide triangle", ring([0, 120, 240]), 0.05, 12),
])
def test_non_closure_grasps_drop(name, contacts, mu, most_held):
    v = ph.verify_grasp(contacts, SPHERE, mu, find_grip=False)
    assert not v["held"]
    assert v["directions_held"] <= most_held
    assert v["worst_shift_mm"] > 3.0


def test_mu_005_holds_in_plane_and_drops_along_the_axis():
    # the wide triangle's normals hold any in-plane load; +-z rests on friction alone
    v = ph.verify_grasp(ring([0, 120, 240]), SPHERE, 0.05, find_grip=False)
    by = {r["direction"]: r["held"] for r in v["directions"]}
    assert by["+x"] and by["-y"]
    assert not by["+z"] and not by["-z"]


def test_grip_needed_is_below_the_grip_that_holds():
    v = ph.verify_grasp(ring([0, 120, 240]), SPHERE, 0.5)
    assert v["held"] and 0 < v["grip_needed_n"] <= 5.0
    weaker = ph.verify_grasp(ring([0, 120, 240]), SPHERE, 0.5,
                             grip=0.5 * v["grip_needed_n"], find_grip=False)
    assert not weaker["held"]


def test_bad_grip_and_density_are_value_errors():
    with pytest.raises(ValueError, match="grip"):
        ph.verify_grasp(ring([0, 120, 240]), SPHERE, 0.5, grip=0)
    with pytest.raises(ValueError, match="density"):
        ph.verify_grasp(ring([0, 120, 240]), SPHERE, 0.5, density=float("nan"))


def eos(*args, stdin=None):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", *args], input=stdin,
                          capture_output=True, text=True, timeout=300)


def test_eos_run_verify_json_and_eos_verify_agree(tmp_path):
    done = eos("run", "--verify", "--json")
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout)
    assert result["verify"]["held"] and result["verify"]["directions_held"] == 14
    assert {"worst_shift_mm", "grip_needed_n"} <= set(result["verify"])
    assert result["final"]["quality"]["epsilon"] > 0
    path = tmp_path / "run.json"
    path.write_text(done.stdout)
    again = eos("verify", str(path))
    assert again.returncode == 0
    assert again.stdout.startswith("verify: held in 14 of 14 directions")
    stdin = eos("verify", "--json", stdin=done.stdout)
    assert json.loads(stdin.stdout)["verify"]["directions_held"] == 14


@pytest.mark.parametrize("args, stdin, message", [
    (["verify", "--grip", "-1"], "{}", "--grip must be a number > 0"),
    (["verify", "--density", "x"], "{}", "--density must be a number > 0"),
    (["verify"], "not json", "standard input is not JSON"),
    (["verify"], "[1, 2]", "not a JSON object"),
    (["verify", "/nonexistent/run.json"], None, "cannot read /nonexistent/run.json"),
    (["verify"], "{}", "lacks final or config.mu"),
    (["run", "--verify", "--grip", "0"], None, "--grip must be a number > 0"),
])
def test_bad_verify_input_is_one_line_exit_2(args, stdin, message):
    done = eos(*args, stdin=stdin)
    assert done.returncode == 2
    assert message in done.stderr and "Traceback" not in done.stderr
    assert done.stdout == ""


#   The final grasp of `eos run --shape cylinder --radius 15` (seed 0) under the readings of
#   issue 3 (commit 6e62e3d): the thesis's test accepted it with d at 95% of its limit.  Since
#   issue 8's readings that run ends without a grasp, so its grasp is kept here as an input.
R15_FINAL = {
    "contacts": [
        {"finger": 1, "link": 3, "tip": True,
         "point": [135.9041382858053, -2.4139937363773463, 18.811467874167366]},
        {"finger": 2, "link": 3, "tip": True,
         "point": [135.9041382858053, 27.586006263622654, 18.811467874167366]},
        {"finger": 3, "link": 3, "tip": True,
         "point": [135.83573701457556, 12.586006263622654, -8.3527381985228]},
    ],
    "objects": [["cyl", [142.23586652751482, 0, 5.213335007, 15.0,
                         -24.913993736377346, 55.08600626362265], "y"]],
}


def test_fragile_cylinder_r15_is_reported_dropping():
    from eos_bridge.quality import measures as quality

    q = quality.final_quality(R15_FINAL, 0.5)
    assert q["thesis_true"]["active_closure"]  # the thesis's test accepts it ...
    assert q["thesis_true"]["plane_offset"] > 0.9 * q["thesis_true"]["plane_offset_max"]
    v = ph.verify_final(R15_FINAL, 0.5, find_grip=False)
    assert not v["held"] and v["directions_held"] < 14  # ... physics does not


def test_squeeze_presses_with_the_grip_and_balances():
    v = ph.verify_grasp(ring([0, 120, 240]), SPHERE, 0.5, grip=3.0, find_grip=False)
    forces = np.array(v["contact_forces_n"])
    assert np.linalg.norm(forces, axis=1) == pytest.approx([3.0] * 3, rel=0.03)
    assert np.linalg.norm(forces.sum(axis=0)) < 0.05


def test_quality_section_counts_and_lists_disagreements(tmp_path):
    from eos_bridge.experiments.quality_report import quality_section

    def record(radius, eps, accepts, held):
        quality = {"epsilon": eps, "li": {"alpha_min_deg": 1.0},
                   "thesis_true": {"active_closure": accepts, "plane_offset": 1.0,
                                   "plane_offset_max": 2.0}}
        verify = {"held": held, "directions_held": 14 if held else 3, "worst_shift_mm": 0.1,
                  "grip_needed_n": None, "wall_s": 1.0, "check_s": 0.5}
        return {"experiment": "table8", "params": {"shape": "sphere", "radius": radius,
                                                   "finger": 3, "position": "1",
                                                   "weights": [0.3, 0.7]},
                "result": {"outcome": "tip_grasp", "verify": verify,
                           "final": {"active_closure": accepts, "quality": quality}}}

    lines = quality_section([record(20, 0.1, True, True), record(15, 0.01, True, False),
                             record(30, 0.0, True, True)], tmp_path)
    text = "\n".join(lines)
    assert "accepts: **3** of 3" in text
    assert "force closure by epsilon on the true object: **2**" in text
    assert "held in all 14 directions in physics: **2** of 3" in text
    disagreements = text.split("### Where the thesis's test and physics disagree")[1]
    assert "r 15" in disagreements and "r 20" not in disagreements


def test_physics_scope_picks_table8_and_searches_the_grip_at_the_first_seed():
    from eos_bridge.experiments.quality_report import physics_todo

    def record(experiment, seed, outcome="tip_grasp"):
        return {"experiment": experiment, "params": {"seed": seed, "radius": 20},
                "result": {"outcome": outcome, "final": {"quality": {"epsilon": 0.1}}}}

    records = [record("table8", 0), record("table8", 1), record("table8", 2, "cycle_limit"),
               record("positions", 0), record("complex", 1), record("jaw", 0)]
    todo = physics_todo(records, "table8")
    assert [(r["experiment"], r["params"]["seed"], grip) for r, grip in todo] == \
        [("table8", 0, True), ("table8", 1, False)]
    assert [(r["experiment"], grip) for r, grip in physics_todo(records, "all")] == \
        [("table8", True), ("table8", True), ("positions", True), ("complex", True)]
    assert physics_todo(records, "none") == []
    with pytest.raises(ValueError, match="physics scope"):
        physics_todo(records, "everything")


def test_reproduce_rejects_a_bad_physics_scope(tmp_path):
    import subprocess
    import sys

    out = subprocess.run([sys.executable, "-m", "eos_bridge.cli", "reproduce", "--physics",
                          "most", "--out", str(tmp_path / "r")], capture_output=True, text=True)
    assert out.returncode == 2
    assert out.stderr.count("\n") == 1 and "--physics must be one of" in out.stderr
    assert not (tmp_path / "r").exists()


def test_run_verify_that_fails_writes_nothing(tmp_path, monkeypatch, capsys):
    """`eos run --verify --trace F`: the check runs inside the outputs block, so a check
    that raises (here a MuJoCo error injected into the check itself) leaves no trace file,
    one line on stderr and exit 1; the same run without the failure writes the trace."""
    from eos_bridge import cli
    from eos_bridge.cli import verify as verify_cli

    def broken(result, grip, density):
        raise RuntimeError("mjModel: a simulated MuJoCo failure")

    trace = tmp_path / "t.jsonl"
    args = ["run", "--max-cycles", "60", "--verify", "--trace", str(trace)]
    monkeypatch.setattr(verify_cli, "verify_result", broken)
    assert cli.main(args) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "the physics check failed" in err and "nothing was written" in err
    assert not trace.exists() and list(tmp_path.iterdir()) == []
    monkeypatch.undo()
    assert cli.main(args) == 0
    assert trace.exists() and trace.read_text().count("\n") == 60
