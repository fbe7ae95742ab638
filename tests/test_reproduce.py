"""``eos reproduce`` (issue 4): the command on one small experiment, and findings().

The full reproduce is not run here (about 40 s): ``--only table9`` (6 runs) checks
the command's outputs end to end, and :func:`eos_bridge.reproduce.findings` is
tested on small synthetic record lists, one where each claim holds and one where
it differs, so the verdict logic is tested without long runs.
"""

import json
import re
import subprocess
import sys

import pytest

from eos_bridge import reproduce as rp
from eos_bridge.api import JSON_KEYS
from eos_bridge.scene import positions


def eos(*args, timeout=180):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", *args],
                          capture_output=True, text=True, timeout=timeout)


# ---------------------------------------------------------------------------
# The command, end to end
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def table9(tmp_path_factory):
    out = tmp_path_factory.mktemp("reproduce") / "tmp"
    done = eos("reproduce", "--only", "table9", "--out", str(out), "--jobs", "2")
    assert done.returncode == 0, done.stderr
    return out, done


def test_results_json_has_six_records_with_the_schema(table9):
    out, _ = table9
    records = json.loads((out / "results.json").read_text())
    assert len(records) == 6
    assert {(r["params"]["shape"], r["params"]["finger"]) for r in records} == \
        {(s, f) for s in ("sphere", "cylinder") for f in (1, 2, 3)}
    for r in records:
        assert set(r) == {"experiment", "params", "result"}
        assert r["experiment"] == "table9"
        p = r["params"]
        for key in ("shape", "radius", "finger", "position", "case", "weights", "seed"):
            assert key in p
        assert p["position"] == "1" and p["radius"] == 30.0 and p["case"] is None
        assert isinstance(p["weights"], list) and p["weights"] == [0.3, 0.7]
        # the `eos run --json` object; a grasped run's with `verify` (`eos run --verify --json`)
        grasped = r["result"]["outcome"] == "tip_grasp"
        assert list(r["result"]) == list(JSON_KEYS) + (["verify"] if grasped else [])
        if grasped:
            assert r["result"]["verify"]["directions_held"] in range(15)
        assert r["result"]["outcome"] in ("tip_grasp", "ended", "cycle_limit")
        assert r["result"]["config"]["max_cycles"] == rp.MAX_CYCLES
    assert records == sorted(records, key=rp.record_key)


def test_report_and_its_figures_exist(table9):
    out, _ = table9
    report = (out / "report.md").read_text()
    quality = report.split("## Grasp quality")[1].split("\n## ")[0]
    records = json.loads((out / "results.json").read_text())
    grasped = [r for r in records if r["result"]["outcome"] == "tip_grasp"]
    rows = [line for line in quality.splitlines() if line.startswith("| table9:")]
    assert len(rows) == len(grasped)  # every grasped run, with epsilon and the physics verdict
    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", report)
    assert images, "the report shows no figure"
    for name in images:
        assert name.endswith(".png")
        assert (out / name).is_file(), name
    assert "## 5.3.1 The finger in initial contact (Table 9)" in report
    assert "Not run (`--only`)." in report  # the other experiments say so


def test_report_verdicts_are_findings_of_results_json(table9):
    out, _ = table9
    records = json.loads((out / "results.json").read_text())
    expected = rp.findings(records)
    report = (out / "report.md").read_text()
    printed = dict(re.findall(r"^\*\*(F\d+) [^*]+\*\* — verdict: (.+)$", report, re.M))
    assert printed == {f["id"]: f["verdict"] for f in expected}
    assert json.loads((out / "findings.json").read_text()) == expected
    assert printed["F4"] in ("holds", "differs")  # table9 gives F4 its data
    assert printed["F3"] == "no data"             # no table8 in this run


def test_progress_goes_to_stderr_not_stdout(table9):
    _, done = table9
    assert "[6/6] table9" in done.stderr
    assert "[" not in done.stdout.splitlines()[0]
    assert "wrote" in done.stdout


@pytest.mark.parametrize("args,flag", [
    (["--only", "table9,nosuch"], "--only"),
    (["--only", ","], "--only"),
    (["--jobs", "0"], "--jobs"),
    (["--jobs", "two"], "--jobs"),
])
def test_bad_options_are_one_line_exit_2_and_nothing_written(tmp_path, args, flag):
    out = tmp_path / "never"
    done = eos("reproduce", *args, "--out", str(out), timeout=60)
    assert done.returncode == 2
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1, done.stderr
    assert lines[0].startswith(f"eos: error: {flag} ")
    assert "Traceback" not in done.stderr
    assert not out.exists()


def test_plan_counts_and_order():
    runs = rp.plan()
    counts = {}
    for experiment, _ in runs:
        counts[experiment] = counts.get(experiment, 0) + 1
    assert counts == {"behaviour": 1, "table8": 26, "complex": 10, "table9": 6,
                      "positions": 66, "table12": 21, "jaw": 9}
    records = [{"experiment": e, "params": p} for e, p in runs]
    assert records == sorted(records, key=rp.record_key)
    wds = [p["weights"][0] for e, p in runs if e == "table12"]
    assert wds == [round(0.05 * k, 2) for k in range(21)]
    assert all(abs(sum(p["weights"]) - 1) < 1e-12 for _, p in runs)
    assert rp.run_kwargs("positions", runs[0][1])["allow_other_contacts"] is True
    assert rp.run_kwargs("table8", runs[0][1])["allow_other_contacts"] is False
    with pytest.raises(ValueError):
        rp.plan(["nosuch"])


def test_progress_line(capsys):
    import io

    class Tty(io.StringIO):
        def isatty(self):
            return True

    tty = Tty()
    bar = rp.Progress(3, stream=tty)
    for k in range(3):
        bar.update(f"table9 finger={k}")
    bar.close()
    text = tty.getvalue()
    assert text.count("\r") == 3 and text.endswith("\n") and "[3/3] table9 finger=2" in text
    plain = io.StringIO()
    bar = rp.Progress(30, stream=plain)
    for k in range(30):
        bar.update("x")
    lines = plain.getvalue().splitlines()
    assert lines[-1] == "[30/30] x" and 1 < len(lines) < 30


# ---------------------------------------------------------------------------
# findings() on synthetic records
# ---------------------------------------------------------------------------


def ok(info, grasp):
    return {"outcome": "tip_grasp", "success": True,
            "cycles": {"info": info, "grasp": grasp, "total": info + grasp}}


def fail(outcome="cycle_limit", info=2000, grasp=0):
    return {"outcome": outcome, "success": False,
            "cycles": {"info": info, "grasp": grasp, "total": info + grasp}}


def rec(experiment, result, **changes):
    params = dict(rp.BASELINE, weights=list(rp.BASELINE["weights"]))
    params.update(changes)
    return {"experiment": experiment, "params": params, "result": result}


def table8(sphere=None, cylinder=None):
    """Table 8 as the thesis says, totals falling with radius; overrides by radius."""
    out = []
    for shape, over in (("sphere", sphere or {}), ("cylinder", cylinder or {})):
        lo, hi = rp.THESIS_GRASPED[shape]
        for k, r in enumerate(rp.TABLE8_RADII):
            if r in over:
                res = over[r]
            elif lo <= r <= hi:
                total = int(900 - 25 * (r - 17.5)) + (20 if shape == "sphere" else 0)
                grasp = 200 + 10 * (-1) ** k * (1 if shape == "sphere" else -1)  # no trend
                res = ok(total - grasp, grasp)
            else:
                res = fail("ended", 13, 0) if r == 40.0 else fail()
            out.append(rec("table8", res, shape=shape, radius=r))
    return out


def places(finger, default=(450, 229), **over):
    return [rec("positions", over.get(p, ok(*default)), finger=finger, position=p)
            for p in positions()]


def weights(total_by_wo=None, outcome=None):
    """Table 12 as (23) says: stable where Wo > Wd and Wd != 0."""
    out = []
    for wd in rp.TABLE12_WD:
        wo = round(1 - wd, 2)
        stable = wo > wd and wd > 0
        if outcome and wd in outcome:
            res = outcome[wd]
        elif stable:
            total = (total_by_wo or {}).get(wo, 700)
            res = ok(total - 200, 200)
        else:
            res = fail()
        out.append(rec("table12", res, weights=[wd, wo]))
    return out


def cases(**over):
    base = {"sphere-I": ok(450, 229), "sphere-II": ok(500, 229), "sphere-III": ok(450, 229),
            "sphere-IV": ok(400, 229), "sphere-V": ok(520, 229),
            "cylinder-I": ok(400, 200), "cylinder-II": ok(420, 200),
            "cylinder-III": fail(), "cylinder-IV": ok(400, 200), "cylinder-V": ok(405, 200)}
    base.update({k.replace("_", "-"): v for k, v in over.items()})
    return [rec("complex", res, shape=c.split("-")[0], case=c, finger=2)
            for c, res in base.items()]


def table9_recs(cyl=None):
    out = [rec("table9", ok(450, 229), shape="sphere", finger=f) for f in (1, 2, 3)]
    cyl = cyl or {}
    out += [rec("table9", cyl.get(f, ok(395, 177)), shape="cylinder", finger=f) for f in (1, 2, 3)]
    return out


def verdict(records, fid):
    (found,) = [f for f in rp.findings(records) if f["id"] == fid]
    assert set(found) == {"id", "claim", "thesis", "ours", "verdict", "evidence"}
    json.dumps(found)  # JSON-ready
    return found["verdict"]


DOUBLE = {p: ok(447, 229) for p in rp.DOUBLE_CONTACT}
FAST = {"3f": ok(300, 200), "3g": ok(300, 200)}

CASES = [
    ("F0", [rec("behaviour", ok(450, 229))], [rec("behaviour", ok(400, 200))]),
    ("F1", table8(), table8(sphere={r: ok(300, 100) for r in rp.TABLE8_RADII})),
    ("F2", table8(), table8(cylinder={r: ok(int(10 * r), 100) for r in rp.TABLE8_RADII
                                      if r <= 37.5})),
    ("F3", table8(), table8(sphere={12.5: ok(700, 200)})),
    ("F4", table9_recs(), table9_recs(cyl={2: ok(397, 187)})),
    ("F5", [rec("table9", ok(400, 200)), rec("table9", ok(300, 200)), rec("table9", ok(100, 200))],
     [rec("table9", ok(100, 200)), rec("table9", ok(150, 200)), rec("table9", ok(300, 200))]),
    ("F6", places(2, **DOUBLE, **FAST), places(2, **dict(DOUBLE, **{"2a": ok(500, 229)}))),
    ("F7", places(2, **DOUBLE, **FAST), places(2, **{"3f": ok(300, 200), "3g": ok(310, 200)})),
    ("F8", places(3), places(3, **{"4c": ok(460, 229)})),
    ("F9", weights(), weights(outcome={0.0: ok(500, 200)})),
    ("F10", weights({0.8: 600}), weights({0.55: 600})),
    ("F11", weights({0.55: 930}), weights({0.55: 472})),
    ("F12", weights({0.55: 932, 0.6: 850, 0.65: 800, 0.7: 750, 0.75: 700}),
     weights({0.55: 472, 0.6: 520, 0.65: 505, 0.7: 679, 0.75: 672})),
    ("F13", cases(), cases(sphere_III=ok(460, 229))),
    ("F14", cases(), cases(cylinder_III=ok(400, 200))),
    ("F15", table8(), table8(sphere={r: ok(800, 400) for r in rp.TABLE8_RADII
                                     if 17.5 <= r <= 37.5})),
    ("F16", places(2, **DOUBLE, **FAST), places(2, **{"5h": ok(383, 176)})),
    ("F17", cases(), cases(cylinder_II=ok(400, 200))),
    ("F18", cases(), cases(cylinder_IV=ok(500, 200))),
    ("F19", cases(), cases(sphere_V=ok(1039, 167))),
    ("F20", weights({0.55: 900, 0.6: 700}), [
        rec("table12", ok(300, 400), weights=[0.45, 0.55]),
        rec("table12", ok(310, 200), weights=[0.4, 0.6])]),
    ("F21", table8(), table8(sphere={r: ok(300, 100) for r in rp.TABLE8_RADII
                                     if 17.5 <= r <= 37.5},
                             cylinder={r: ok(300, 100) for r in rp.TABLE8_RADII
                                       if 10 <= r <= 37.5})),
    ("F22", table8() + cases() + places(3, **{"2a": ok(700, 229)}),
     table8() + cases(sphere_V=ok(1800, 200)) + places(3, **{"2a": ok(700, 229)})),
]


JAW_FINDINGS = ("F23", "F24", "F25")  # their synthetic cases are the jaw tests at the end


def test_every_finding_has_a_synthetic_case():
    assert [c[0] for c in CASES] + list(JAW_FINDINGS) == [f["id"] for f in rp.findings([])]
    assert set(rp.TITLES) == {c[0] for c in CASES} | set(JAW_FINDINGS)


@pytest.mark.parametrize("fid,holds,differs", CASES, ids=[c[0] for c in CASES])
def test_finding_holds_and_differs(fid, holds, differs):
    assert verdict(holds, fid) == "holds"
    assert verdict(differs, fid) == "differs"


def test_no_records_no_data():
    assert {f["verdict"] for f in rp.findings([])} == {"no data"}


def test_refused_and_failed_runs_are_not_grasps():
    refused = {"outcome": "refused", "reason": "position '5f' does not fit"}
    records = places(3, **{"5f": refused})
    assert verdict(records, "F8") == "differs"
    found = [f for f in rp.findings(records) if f["id"] == "F8"][0]
    assert "5f" in found["evidence"]["not_grasped"]


def test_findings_ignore_record_order():
    records = table8() + cases() + places(2, **DOUBLE, **FAST) + weights() + table9_recs()
    assert rp.findings(records) == rp.findings(list(reversed(records)))


# --- Chapter 6: Tables 15-17 (experiment "jaw") -------------------------------------


def _jaw_records(change=None):
    from eos_bridge.jaw import FACES, THESIS

    records = []
    for face in FACES:
        t = THESIS[face]
        result = {"success": t["success"], "cycles": t["cycles"], "discs_tried": list(t["discs_tried"])}
        if change and face in change:
            result.update(change[face])
        records.append({"experiment": "jaw", "params": {"face": face, "weights": [0.4, 0.6], "max_cycles": 631},
                        "result": result})
    return records


def _verdict(records, fid):
    from eos_bridge.reproduce import findings

    return {f["id"]: f["verdict"] for f in findings(records)}[fid]


def test_jaw_findings_hold_on_the_thesis_numbers():
    records = _jaw_records()
    assert [_verdict(records, f) for f in ("F23", "F24", "F25")] == ["holds"] * 3


def test_jaw_findings_differ_when_a_face_differs():
    records = _jaw_records({"square3": {"success": True, "cycles": 200, "discs_tried": ["A", "C", "B"]}})
    assert [_verdict(records, f) for f in ("F23", "F24", "F25")] == ["differs"] * 3


def test_jaw_findings_without_jaw_runs_are_no_data():
    assert _verdict([], "F23") == "no data"


def test_jaw_is_an_experiment_of_the_plan():
    from eos_bridge.reproduce import EXPERIMENTS, plan

    assert "jaw" in EXPERIMENTS
    runs = plan(["jaw"])
    assert [p["face"] for _, p in runs] == ["triangle1", "triangle2", "triangle3", "square1", "square2",
                                            "square3", "pentagon1", "pentagon2", "pentagon3"]
