"""``eos reproduce`` (issues 4, 8, 9, 11): the command end to end, and findings().

The reproduction runs its shipped sweep specs into a results store and draws its
records, findings and report from the store.  Here: the whole reproduction at one
seed once (a module fixture, which also makes every ``--only`` cheap: the store
already holds their runs), ``--only table9`` at two seeds with the EP1-noise
ablation, the signals, and :func:`eos_bridge.experiments.reproduce.findings` on small synthetic
record lists, one where each claim holds and one where it differs.
"""

import json
import os
import re
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from eos_bridge.experiments import reproduce as rp
from eos_bridge.experiments.report import collapse, same_at_every_seed
from eos_bridge.episode.api import JSON_KEYS
from eos_bridge.episode.scene import positions


def eos(*args, timeout=900):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", *args],
                          capture_output=True, text=True, timeout=timeout)


# ---------------------------------------------------------------------------
# The command, end to end
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def full(full_reproduction):
    """The whole reproduction at seed 0, without ablations (conftest.py: run once)."""
    return full_reproduction


@pytest.fixture(scope="module")
def table9(full):
    """``--only table9`` at seeds 0 and 1 with the ablations, into the same store."""
    out = full[0].parent / "table9"
    done = eos("reproduce", "--only", "table9", "--seeds", "2",
               "--out", str(out), "--store", str(full[0] / "store.sqlite"), "--jobs", "2")
    assert done.returncode == 0, done.stderr
    return out, done


def test_results_json_has_a_record_per_run_and_seed(table9):
    out, _ = table9
    records = json.loads((out / "results.json").read_text())
    assert len(records) == 12
    assert {(r["params"]["shape"], r["params"]["finger"], r["params"]["seed"]) for r in records} \
        == {(s, f, seed) for s in ("sphere", "cylinder") for f in (1, 2, 3) for seed in (0, 1)}
    for r in records:
        assert set(r) == {"experiment", "params", "result"}
        assert r["experiment"] == "table9"
        p = r["params"]
        for key in ("shape", "radius", "finger", "position", "case", "weights", "seed"):
            assert key in p
        assert p["position"] == "1" and p["radius"] == 30.0 and p["case"] is None
        assert isinstance(p["weights"], list) and p["weights"] == [0.3, 0.7]
        # the `eos run --json` object; no `verify`: the default `--physics table8` checks
        # Table 8's grasped runs alone (quality_report.physics_todo, tests/test_physics.py)
        assert list(r["result"]) == list(JSON_KEYS)
        assert r["result"]["outcome"] in ("tip_grasp", "ended", "cycle_limit")
        assert r["result"]["config"]["max_cycles"] == rp.MAX_CYCLES
        assert r["result"]["seed"] == p["seed"]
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
    assert "(median; " in report            # two seeds: cells give the spread
    assert "## Agrees by construction" in report and "## Ablations" in report


def test_report_verdicts_are_findings_of_results_json(table9):
    out, _ = table9
    records = json.loads((out / "results.json").read_text())
    expected = rp.findings(records)
    report = (out / "report.md").read_text()
    printed = dict(re.findall(r"^\*\*(F\d+) [^*]+\*\* — verdict: (.+)$", report, re.M))
    assert printed == {f["id"]: f["verdict"] for f in expected}
    assert json.loads((out / "findings.json").read_text()) == expected
    f4 = next(f for f in expected if f["id"] == "F4")
    assert printed["F4"] in ("holds", "differs", "mixed") and f4["seeds"]["of"] == 2
    assert set(f4["seeds"]["by_seed"]) == {"0", "1"}
    assert printed["F3"] == "no data"             # no table8 in this run


def test_ablation_verdicts_are_findings_of_its_runs(table9, full):
    """The ablation's verdicts recomputed from the store: the same runs with ep1_noise 0."""
    from eos_bridge.experiments.store import Store

    out, _ = table9
    (noise,) = [a for a in json.loads((out / "ablations.json").read_text())
                if a["name"] == "ep1_noise_0"]
    assert noise["available"] and noise["seeds"] == [0]
    with Store(full[0] / "store.sqlite") as st:
        rows = st.rows(where={"sweep": "table9+ep1_noise_0"})
    assert len(rows) == 6 and all(r["params"]["params"] == {"ep1_noise": 0} for r in rows)
    records = [{"experiment": "table9", "params": dict(r["params"], seed=r["seed"]),
                "result": r["result"]} for r in rows]
    by_id = {f["id"]: f["verdict"] for f in rp.findings(records)}
    assert {f["id"]: f["verdict"] for f in noise["found"]}["F4"] == by_id["F4"]
    assert all(r["result"]["config"]["ep1_noise"] == 0 for r in rows)


def test_the_centring_ablation_runs_on_its_constant(table9):
    from eos_bridge.episode.overrides import param_defaults

    out, _ = table9
    report = (out / "report.md").read_text()
    centre = [a for a in rp.ABLATIONS if a["name"] == "centre_estimate"][0]
    assert centre["params"] == {"orientation_centre": "estimate"}
    assert param_defaults()["orientation_centre"] == "object"  # the constant it needs
    assert "**centring on the estimate**" in report
    assert "no constant orientation_centre yet" not in report


def test_notes_go_to_stderr_and_no_bar_off_a_terminal(table9):
    _, done = table9
    assert "episodes to run" in done.stderr
    assert "\r" not in done.stderr and "ep/s" not in done.stderr  # the bar is silent off a tty
    assert "wrote" in done.stdout and "runs at 2 seeds" in done.stdout.splitlines()[0]


@pytest.mark.parametrize("only", list(rp.EXPERIMENTS) + ["behaviour,jaw", "table12,jaw,table9"])
def test_every_only_value_writes_its_report(full, only):
    """Issue 9, defect 1: every ``--only`` (jaw's integer cycles included) gives a report."""
    out = full[0].parent / ("only-" + only.replace(",", "-"))
    done = eos("reproduce", "--only", only, "--seeds", "1", "--ablations", "none", "--out",
               str(out), "--store", str(full[0] / "store.sqlite"), "--jobs", "1000")
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr
    assert "0 run now" in done.stdout  # the store had every run
    assert "1000 worker" not in done.stdout   # --jobs is capped: nothing to run, no pool
    records = json.loads((out / "results.json").read_text())
    assert {r["experiment"] for r in records} == set(only.split(","))
    report = (out / "report.md").read_text()
    assert "## Run time" in report
    printed = dict(re.findall(r"^\*\*(F\d+) [^*]+\*\* — verdict: (.+)$", report, re.M))
    assert printed == {f["id"]: f["verdict"] for f in rp.findings(records)}


def test_the_full_reproduction_at_one_seed(full):
    out, done = full
    records = json.loads((out / "results.json").read_text())
    counts = {}
    for r in records:
        counts[r["experiment"]] = counts.get(r["experiment"], 0) + 1
    assert counts == {"behaviour": 1, "table8": 26, "complex": 10, "table9": 6,
                      "positions": 66, "table12": 21, "jaw": 9}
    found = json.loads((out / "findings.json").read_text())
    assert found == rp.findings(records)
    assert {f["id"] for f in found if f["construction"]} == {"F0", "F23", "F24"}
    assert all(f["seeds"]["of"] <= 1 for f in found)  # one seed: today's single-seed verdicts
    # the default --physics table8: Table 8's grasped runs carry `verify` (`eos run --verify
    # --json`), the other experiments' do not (but for the same episode: the baseline is r 30)
    table8 = {json.dumps(r["params"], sort_keys=True) for r in records
              if r["experiment"] == "table8"}
    for r in records:
        grasped = json.dumps(r["params"], sort_keys=True) in table8 and \
            r["result"]["outcome"] == "tip_grasp"
        assert ("verify" in r["result"]) == grasped, r["params"]
        if grasped:
            assert r["result"]["verify"]["directions_held"] in range(15)
    assert any(r["experiment"] == "table8" and "verify" in r["result"] for r in records)
    # the baseline's trace came from the store: the behaviour figures exist
    assert (out / "behaviour" / "profile.png").is_file()
    assert (out / "behaviour" / "trace.jsonl").is_file()
    assert "agree by construction" in done.stdout


def test_physics_on_the_episode_workers_loses_and_reorders_nothing(full):
    """The physics checks run on the episodes' workers as each grasp is stored
    (quality_report.PhysicsFollowUps): results.json is still one record per run in plan
    order, and a check's verdict is the one computed here from the record (the search
    for the grip too), but for its seconds."""
    from eos_bridge.quality.physics import verify_final

    out, done = full
    records = json.loads((out / "results.json").read_text())
    assert [(r["experiment"], r["params"]) for r in records] == rp.plan(seeds=[0])
    checked = [r for r in records if r["experiment"] == "table8" and "verify" in r["result"]]
    searched = [r for r in checked if r["result"]["verify"]["grip_searched"]]
    assert searched and len(searched) == len(checked)  # one seed: each with the search
    for r in sorted(searched, key=lambda r: r["result"]["verify"]["wall_s"])[:2]:
        again = verify_final(r["result"]["final"], r["result"]["config"]["mu"])
        stored = dict(r["result"]["verify"])
        for key in ("wall_s", "check_s"):  # the seconds differ
            stored.pop(key), again.pop(key)
        assert stored == json.loads(json.dumps(again))
    text = (out / "report.md").read_text()
    assert "(episodes and physics checks " in text


def _worker_children(pid):
    out = []
    for entry in Path("/proc").iterdir():
        if entry.name.isdigit():
            try:
                stat = (entry / "stat").read_text().rsplit(")", 1)[1].split()
                cmd = (entry / "cmdline").read_bytes().decode(errors="replace")
            except OSError:
                continue
            if int(stat[1]) == pid and stat[0] != "Z" and "eos_bridge._worker" in cmd:
                out.append(int(entry.name))
    return out


def _alive(pid):
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def _sigint_default():
    """In the child: SIGINT as at a terminal (a shell's background job inherits it
    ignored, and Python keeps an ignored SIGINT ignored)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def _start_reproduce(tmp_path):
    # 18 episodes (three seeds), so that the run is still going when the signal arrives
    proc = subprocess.Popen([sys.executable, "-m", "eos_bridge.cli", "reproduce", "--only",
                             "table9", "--seeds", "3", "--ablations", "none", "--quiet",
                             "--out", str(tmp_path / "out"), "--jobs", "2"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, preexec_fn=_sigint_default)
    deadline = time.monotonic() + 120
    workers = []
    while len(workers) < 2 and time.monotonic() < deadline and proc.poll() is None:
        time.sleep(0.1)
        workers = _worker_children(proc.pid)
    assert len(workers) == 2, "the workers never started"
    return proc, workers


def test_sigkill_of_reproduce_leaves_no_worker(tmp_path):
    """Issue 9, defect 5: the workers die with their parent (PR_SET_PDEATHSIG)."""
    proc, workers = _start_reproduce(tmp_path)
    proc.kill()
    proc.wait(timeout=30)
    deadline = time.monotonic() + 15
    while any(_alive(p) for p in workers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not any(_alive(p) for p in workers)


def test_sigint_of_reproduce_is_one_line_and_130(tmp_path):
    """Issue 9, defect 4: Ctrl-C (SIGINT to the process group) gives one line and exit 130."""
    proc, workers = _start_reproduce(tmp_path)
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    lines = err.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("eos: interrupted"), err
    assert "Traceback" not in err
    assert not any(_alive(p) for p in workers)


def _files(folder: Path) -> dict:
    return {str(p.relative_to(folder)): p.read_bytes() for p in folder.rglob("*") if p.is_file()}


def test_a_failed_report_leaves_the_last_whole_set(full, tmp_path):
    """The figures are staged with the report: a section that fails leaves the old set."""
    from eos_bridge.experiments import report

    records = [r for r in json.loads((full[0] / "results.json").read_text())
               if r["experiment"] in ("behaviour", "table8")]
    trace = [json.loads(line) for line in
             (full[0] / "behaviour" / "trace.jsonl").read_text().splitlines()]
    found = rp.findings(records)
    out = tmp_path / "rep"
    assert report.write_report(out, records, found, trace=trace) == out / "report.md"
    before = _files(out)
    assert {"report.md", "behaviour/profile.png", "behaviour/trace.jsonl",
            "fig30_info_vs_radius.png"} <= set(before)

    def broken(ctx):
        raise RuntimeError("a section that fails after the figures were drawn")

    other = [dict(r, result=dict(r["result"], cycles={"info": 1, "grasp": 1, "total": 2}))
             for r in records]  # another run's numbers: every figure would differ
    with pytest.raises(RuntimeError):
        report.write_report(out, other, rp.findings(other), trace=trace[:50],
                            sections=report.SECTIONS + [broken])
    assert _files(out) == before  # the old report and figures, byte for byte
    assert sorted(p.name for p in tmp_path.iterdir()) == ["rep"]  # no staging left


def test_the_behaviour_figures_drawn_beside_are_the_same(full, tmp_path):
    """jobs=2 draws the behaviour figures in a child process while the sections are
    written: the same report and the same figures, byte for byte, as jobs=1."""
    from eos_bridge.experiments import report

    records = [r for r in json.loads((full[0] / "results.json").read_text())
               if r["experiment"] in ("behaviour", "table8")]
    trace = [json.loads(line) for line in
             (full[0] / "behaviour" / "trace.jsonl").read_text().splitlines()][:120]
    found = rp.findings(records)
    parent = os.getpid()

    def json_file(name):  # eos reproduce writes its JSON files so, beside the sections
        def write():
            (tmp_path / name).write_text(json.dumps([os.getpid() != parent, records]))
        return write

    report.write_report(tmp_path / "serial", records, found, trace=trace, jobs=1,
                        beside=json_file("serial.json"))
    report.write_report(tmp_path / "beside", records, found, trace=trace, jobs=2,
                        beside=json_file("beside.json"))
    serial, beside = _files(tmp_path / "serial"), _files(tmp_path / "beside")
    assert {"behaviour/profile.png", "behaviour/profile_first100.png",
            "behaviour/trace.jsonl"} <= set(serial)
    assert any(name.startswith("behaviour/snapshot_cycle") for name in serial)
    assert beside == serial
    here, there = (json.loads((tmp_path / f"{n}.json").read_text()) for n in ("serial", "beside"))
    assert here == [False, records] and there == [True, records]  # the child wrote that one


def test_a_failed_child_is_one_error_and_leaves_nothing(full, tmp_path):
    """The child that draws the behaviour figures fails (a trace it cannot draw): one
    RuntimeError naming what failed, and nothing written, as a failed section."""
    from eos_bridge.experiments import report

    records = [r for r in json.loads((full[0] / "results.json").read_text())
               if r["experiment"] == "behaviour"]
    failed = r"drawing the behaviour figures failed: ValueError: trace\[0\]"
    with pytest.raises(RuntimeError, match=failed):
        report.write_report(tmp_path / "rep", records, rp.findings(records),
                            trace=[{"cycle": 1}], jobs=2)
    assert list(tmp_path.iterdir()) == []  # no report, no staging left


def test_a_failure_beside_the_report_is_one_error_and_leaves_nothing(full, tmp_path):
    """What runs beside the sections in the child (eos reproduce's JSON files) fails:
    one RuntimeError naming it, and no report, no figure, no staging left."""
    from eos_bridge.experiments import report

    records = [r for r in json.loads((full[0] / "results.json").read_text())
               if r["experiment"] == "table8"]

    def broken():
        raise OSError("no space left on the device")

    with pytest.raises(RuntimeError, match="writing beside the report failed: OSError: no space"):
        report.write_report(tmp_path / "rep", records, rp.findings(records), jobs=2,
                            beside=broken)
    assert list(tmp_path.iterdir()) == []


def test_a_ctrl_c_during_the_fork_stops_the_child_before_the_staging_goes(full, tmp_path,
                                                                          monkeypatch):
    """A Ctrl-C whose handler runs just as the report's child is forked (Python runs a
    signal's handler at its next check, which may come inside os.fork): the child is
    stopped before the staged folder is removed, so it cannot draw into the folder
    after that and leave it behind (as eos reproduce did now and then)."""
    from eos_bridge.experiments import report

    records = [r for r in json.loads((full[0] / "results.json").read_text())
               if r["experiment"] == "table8"]
    parent, real_fork, forks = os.getpid(), os.fork, []

    def fork():
        pid = real_fork()
        if pid != 0:
            forks.append(pid)
            signal.getsignal(signal.SIGINT)(signal.SIGINT, None)  # the handler runs here
        return pid

    def beside():  # in the child: keeps writing into the staged folder for a while
        for _ in range(40):
            time.sleep(0.05)
            folder = next(tmp_path.glob(".rep.*.tmp"), tmp_path / "gone")
            folder.mkdir(parents=True, exist_ok=True)
            (folder / "late.json").write_text("{}")

    monkeypatch.setattr(os, "fork", fork)
    with pytest.raises(KeyboardInterrupt):
        report.write_report(tmp_path / "rep", records, rp.findings(records), jobs=2,
                            beside=beside)
    monkeypatch.undo()
    assert len(forks) == 1 and os.getpid() == parent
    time.sleep(2.5)  # longer than the child would have gone on writing
    assert list(tmp_path.iterdir()) == []


def test_sigint_while_the_figures_are_drawn_leaves_none(full, tmp_path):
    """Ctrl-C during the figures (every run already in the store): exit 130, no partial set."""
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "eos_bridge.cli", "reproduce", "--only",
                             "behaviour,table8,positions,table12", "--seeds", "1",
                             "--ablations", "none", "--quiet", "--out", str(out),
                             "--store", str(full[0] / "store.sqlite")],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, preexec_fn=_sigint_default)
    deadline = time.monotonic() + 300
    while not list(tmp_path.glob(".out.*.tmp")):  # the staged set is being drawn
        assert proc.poll() is None and time.monotonic() < deadline, proc.communicate()
        time.sleep(0.01)
    os.killpg(proc.pid, signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert err.strip().splitlines() == ["eos: interrupted"] and "Traceback" not in err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]  # no staging left
    assert _files(out) == {}  # neither JSON nor report nor any figure


@pytest.mark.parametrize("args,flag", [
    (["--only", "table9,nosuch"], "--only"),
    (["--only", ","], "--only"),
    (["--jobs", "0"], "--jobs"),
    (["--jobs", "two"], "--jobs"),
    (["--seeds", "0"], "--seeds"),
    (["--seeds", "ten"], "--seeds"),
    (["--ablations", "nosuch"], "--ablations"),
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
    first = {e: p for e, p in reversed(runs)}
    assert rp.run_kwargs("positions", first["positions"])["allow_other_contacts"] is True
    assert rp.run_kwargs("table8", first["table8"])["allow_other_contacts"] is False
    assert all(p["seed"] == 0 for e, p in runs if e != "jaw")
    assert len(rp.plan(["table9"], seeds=[0, 1, 2])) == 18
    with pytest.raises(ValueError):
        rp.plan(["nosuch"])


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
    assert set(found) == {"id", "claim", "thesis", "ours", "verdict", "evidence", "seeds",
                          "construction", "set"}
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
    from eos_bridge.jaw.gripper import FACES, THESIS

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
    from eos_bridge.experiments.reproduce import findings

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
    from eos_bridge.experiments.reproduce import EXPERIMENTS, plan

    assert "jaw" in EXPERIMENTS
    runs = plan(["jaw"])
    assert [p["face"] for _, p in runs] == ["triangle1", "triangle2", "triangle3", "square1", "square2",
                                            "square3", "pentagon1", "pentagon2", "pentagon3"]


# --- over seeds ---------------------------------------------------------------------


def _at_seed(records, seed):
    return [dict(r, params=dict(r["params"], seed=seed)) for r in records]


def test_a_finding_is_judged_over_the_seeds():
    good, bad = places(3), places(3, **{"4c": ok(460, 229)})
    def f8(records):
        return next(f for f in rp.findings(records) if f["id"] == "F8")

    every = f8(_at_seed(good, 0) + _at_seed(good, 1) + _at_seed(good, 2) + _at_seed(good, 3)
               + _at_seed(bad, 4))
    assert every["verdict"] == "holds" and every["seeds"]["holds"] == 4
    assert every["seeds"]["of"] == 5 and every["ours"].startswith("holds at 4 of 5 seeds")
    half = f8(_at_seed(good, 0) + _at_seed(bad, 1))
    assert half["verdict"] == "mixed" and half["seeds"]["by_seed"] == {"0": "holds", "1": "differs"}
    none = f8(_at_seed(bad, 0) + _at_seed(bad, 1) + _at_seed(bad, 2))
    assert none["verdict"] == "differs" and none["seeds"]["holds"] == 0
    # one seed: exactly the single-seed verdict
    assert f8(good)["verdict"] == "holds" and f8(good)["seeds"] == \
        {"holds": 1, "of": 1, "by_seed": {"0": "holds"}}


def test_judge_over_seeds_thresholds():
    from eos_bridge.experiments.findings import judge_over_seeds

    assert judge_over_seeds(["holds"] * 8 + ["differs"] * 2) == ("holds", 8, 10)
    assert judge_over_seeds(["holds"] * 7 + ["differs"] * 3) == ("mixed", 7, 10)
    assert judge_over_seeds(["holds"] * 2 + ["differs"] * 8) == ("differs", 2, 10)
    assert judge_over_seeds(["no data", "holds"]) == ("holds", 1, 1)
    assert judge_over_seeds(["no data"]) == ("no data", 0, 0)


def test_jaw_findings_are_judged_once_whatever_the_seeds():
    records = _jaw_records() + _at_seed([rec("table9", ok(450, 229))], 0) + \
        _at_seed([rec("table9", ok(450, 229))], 1)
    f23 = next(f for f in rp.findings(records) if f["id"] == "F23")
    assert f23["seeds"]["of"] == 1 and f23["construction"]


def test_collapse_gives_medians_and_the_spread(tmp_path):
    from eos_bridge.experiments.report import collapse, section_table9, write_report

    runs = [rec("table9", ok(400 + 10 * s, 200), seed=s) for s in range(3)] + \
        [rec("table9", fail(), seed=3)]
    (cell,) = collapse(runs)
    assert cell["result"]["outcome"] == "tip_grasp"
    assert cell["result"]["cycles"] == {"info": 410, "grasp": 200, "total": 610}
    assert cell["result"]["spread"]["grasped"] == 3 and cell["result"]["spread"]["n"] == 4
    report = write_report(tmp_path / "r", runs, [], sections=[section_table9]).read_text()
    assert "| finger 3 | 471/208/679 | 410/200/610 (median; 3/4 grasped, total 600-620) |" \
        in report  # the report's cell (BASELINE's sphere, finger 3) gives the spread
    assert collapse(runs[:1]) == runs[:1]  # one seed: the record itself


def test_the_report_counts_the_settings_the_seeds_do_not_move():
    def run(seed, radius, info, outcome="tip_grasp"):
        return {"experiment": "table8", "params": {"shape": "sphere", "radius": radius,
                                                   "seed": seed},
                "result": {"outcome": outcome, "cycles": {"info": info, "grasp": 200,
                                                          "total": info + 200}}}
    # r 20: the same at both seeds; r 30: one more info cycle at seed 1; r 40: an outcome
    records = [run(0, 20.0, 500), run(1, 20.0, 500), run(0, 30.0, 470), run(1, 30.0, 471),
               run(0, 40.0, 400), run(1, 40.0, 400, "ended")]
    assert same_at_every_seed(collapse(records)) == (1, 3)
    assert same_at_every_seed(collapse(records[:2] + [run(0, 30.0, 470), run(1, 30.0, 470)])) \
        == (2, 2)
    assert same_at_every_seed(collapse(records[:1])) == (0, 0)     # one seed: nothing to say
