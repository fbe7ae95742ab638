"""The episode viewer (eos_bridge.view): its data, its command, and the page in a real browser.

The browser test opens the page in Debian's chromium (``make browser``) through
Playwright.  Without a browser it is skipped with one line, except under CI
(the environment variable ``CI`` set, as ``.ci/run`` runs), where it fails.
"""

import base64
import gzip
import json
import os
import re
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from eos_bridge import run_episode, sim
from eos_bridge.cli import main
from eos_bridge.plot.episode import PROFILE_ROWS
from eos_bridge.view import (MAX_BYTES, TraceError, check_entries, hand_document,
                             read_trace_file, write_jaw_view, write_view)
from eos_bridge.view import _page

CHROMIUM = shutil.which("chromium") or "/usr/bin/chromium"


@pytest.fixture(scope="module")
def baseline():
    """The baseline episode with the viewer's detail."""
    return run_episode(trace=True, detail=True)


def _first_grasp(episode) -> int:
    """The first cycle of the grasp stage."""
    return next(e["cycle"] for e in episode.trace if e["stage"] == "grasp")


@pytest.fixture(scope="module")
def page(baseline, tmp_path_factory):
    path = tmp_path_factory.mktemp("view") / "episode.html"
    return path, baseline.view(path)


def _document(path: Path) -> dict:
    text = path.read_text(encoding="utf-8")
    data = re.search(r'id="eos-data" data-encoding="gzip\+base64">([^<]*)<', text).group(1)
    return json.loads(gzip.decompress(base64.b64decode(data)))


# ---------------------------------------------------------------------------
# The trace's detail and the page's data
# ---------------------------------------------------------------------------


def test_detail_subratings_give_every_rating_by_equation_2(baseline):
    wd, wo = baseline.config["weights"]
    checked = 0
    for entry in baseline.trace:
        subs = entry["subratings"]
        assert set(subs) == set(baseline.executions)  # every agent, rated or not
        for agent, rating in entry["ratings"].items():
            d, o = subs[agent]
            assert d * wd + o * wo == rating, (entry["cycle"], agent)
            checked += 1
    assert checked > 2000


def test_detail_starts_from_the_initial_sub_ratings(baseline):
    first = baseline.trace[0]["subratings"]
    assert first["finger1"] == [0.6, 0.0]           # Table 7's 0.60, no opportunity yet
    assert first["ep1"][1] == 1.0                   # EP1 is what the hand does first
    assert baseline.trace[0]["estimated"] == []     # nothing estimated before EP1 ran
    assert baseline.trace[-1]["estimated"] == baseline.estimated_shapes


def test_without_detail_the_trace_is_as_before():
    entry = run_episode(trace=True, max_cycles=3).trace[0]
    assert "subratings" not in entry and "estimated" not in entry


def test_a_trace_without_detail_has_ratings_and_no_sub_ratings():
    trace = run_episode(trace=True, max_cycles=30).trace
    doc = hand_document(trace)
    assert doc["has_subratings"] is False and set(doc["frames"]["subratings"]) == {-1}
    first = doc["tables"]["ratings"][doc["frames"]["ratings"][0]]
    assert {doc["agents"][a]: r for a, r in first} == pytest.approx(trace[0]["ratings"], abs=1e-6)
    assert "ep3" not in trace[0]["ratings"]         # so the page lists it apart


def test_the_document_draws_the_packages_kinematics(baseline):
    doc = hand_document(baseline.trace)
    frames, tables = doc["frames"], doc["tables"]
    grasp = _first_grasp(baseline)
    i = frames["cycle"].index(grasp)
    entry = baseline.trace[grasp - 1]
    assert doc["stages"][frames["stage"][i]] == "grasp"
    assert doc["agents"][frames["agent"][i]] == entry["agent"]
    for f in (1, 2, 3):
        joints = np.array(tables["pose"][frames["pose"][i][f - 1]])
        want = sim.fingertip(f, entry["wrist"], entry["angles"][str(f)])
        assert np.allclose(joints, want, atol=0.005)
    angles = frames["triangle"][i]
    assert angles is not None and abs(sum(angles) - 180.0) < 0.2
    assert frames["triangle"][0] is None            # no triangle in the info stage
    assert len(doc["profile"]["cycle"]) == len(frames["cycle"]) == len(baseline.trace)


def test_sampling_keeps_the_profile_and_each_stages_first_cycle(baseline):
    doc = hand_document(baseline.trace, stride=10)
    cycles = doc["frames"]["cycle"]
    total = len(baseline.trace)
    assert cycles[0] == 1 and cycles[-1] == total and _first_grasp(baseline) in cycles
    assert len(cycles) < 80 and len(doc["profile"]["cycle"]) == total


def test_a_cycle_without_an_agent_gets_a_row_of_its_own(baseline):
    entries = [dict(e) for e in baseline.trace[:3]]
    entries[1].update(agent="none", ratings={})    # no agent passed its pre-condition
    doc = hand_document(entries)
    assert doc["agents"][-1] == "none" and doc["profile"]["row"][1] == len(doc["agents"]) - 1


def test_a_bad_trace_is_named():
    with pytest.raises(TraceError, match="entry 2 .*no cycle"):
        check_entries([{"cycle": 1, "stage": "info", "agent": "ep1", "wrist": [0, 0, 0],
                        "angles": {"1": [0, 0, 0], "2": [0, 0, 0], "3": [0, 0, 0]}}, {"a": 1}])
    with pytest.raises(TraceError, match="no cycle entries"):
        check_entries([])


# ---------------------------------------------------------------------------
# Writing the page
# ---------------------------------------------------------------------------


def test_the_baseline_page_is_one_file_under_5_mb(page, baseline):
    path, written = page
    total = len(baseline.trace)
    text = path.read_text(encoding="utf-8")
    assert written == path and path.stat().st_size < 5_000_000
    assert "<script src" not in text and "http://" not in text.split("<script>")[0]
    assert _document(path)["frames_shown"] == total
    assert f"every one of its {total} cycles is a frame" in text


def _gl3d_bundle() -> str:
    """The gl3d partial bundle's text (make viewer-js), or a skip (a failure under CI)."""
    if not _page._BUNDLE.is_file():
        reason = "plotly.js's gl3d bundle is not installed (make viewer-js: it needs npm)"
        if os.environ.get("CI"):
            pytest.fail(f"the viewer's bundle test cannot run under CI: {reason}")
        pytest.skip(f"the viewer's bundle test is skipped: {reason}")
    return _page._BUNDLE.read_text(encoding="utf-8")


def test_the_page_inlines_the_gl3d_bundle_with_every_trace_type_it_draws(page):
    bundle = _gl3d_bundle()
    path, _ = page
    text = path.read_text(encoding="utf-8")
    assert bundle.startswith("/**\n* plotly.js (gl3d - minified) v") and bundle in text
    # the full bundle alone is 4.82 MB; the gl3d one 1.75 MB and the baseline's data 0.05
    assert path.stat().st_size < 2_500_000
    script = _page._SCRIPT.read_text(encoding="utf-8")
    drawn = set(re.findall(r'type: "(\w+)"', script)) - {"line"}   # "line": a layout shape
    assert drawn == {"scatter3d", "surface", "scatter"}
    for kind in drawn:                               # each registered in the bundle
        assert f'moduleType:"trace",name:"{kind}"' in bundle, kind
    assert 'name:"scattergl"' not in bundle         # hence the full bundle for a long profile


def test_a_profile_drawn_with_scattergl_takes_the_full_bundle():
    script = _page._SCRIPT.read_text(encoding="utf-8")
    # page.js draws a profile of more than GL_PROFILE marks with scattergl
    assert re.search(r'P\.cycle\.length > (\d+) \? "scattergl" : "scatter"',
                     script).group(1) == str(_page.GL_PROFILE)
    js, bundle = _page.plotly_js(_page.GL_PROFILE + 1)
    assert bundle == "full" and 'moduleType:"trace",name:"scattergl"' in js
    _gl3d_bundle()
    assert _page.plotly_js(_page.GL_PROFILE)[1] == "gl3d"


def test_without_the_gl3d_bundle_the_page_inlines_the_full_one_and_says_so(
        baseline, tmp_path, monkeypatch):
    monkeypatch.setattr(_page, "_BUNDLE", tmp_path / "absent.js")
    written = write_view(baseline, tmp_path / "full.html")
    text = (tmp_path / "full.html").read_text(encoding="utf-8")
    assert written["plotly"] == "full" and written["bytes"] > 4_000_000
    assert 'moduleType:"trace",name:"scattergl"' in text
    assert "full bundle, as the gl3d one is not installed (make setup)" in text


def test_a_long_run_stays_under_the_limit_compressed(tmp_path):
    long_run = run_episode(weights=(1, 0), max_cycles=2000, trace=True, detail=True)
    assert long_run.cycles["total"] == 2000
    big = write_view(long_run, tmp_path / "long.html")
    assert big["bytes"] < MAX_BYTES and big["stride"] == 1 and big["frames"] == 2000
    assert "stored gzip-compressed" in (tmp_path / "long.html").read_text(encoding="utf-8")


def test_a_page_past_its_limit_samples_and_says_so(baseline, tmp_path):
    size = write_view(baseline, tmp_path / "full.html")["bytes"]
    limit = size - 20_000
    tight = write_view(baseline, tmp_path / "tight.html", max_bytes=limit)
    assert tight["stride"] > 1 and tight["bytes"] <= limit
    text = (tmp_path / "tight.html").read_text(encoding="utf-8")
    total = len(baseline.trace)
    assert f"{tight['frames']} of its {total} cycles are frames (every {tight['stride']}th" in text
    assert len(_document(tmp_path / "tight.html")["profile"]["cycle"]) == total


def test_an_episode_without_trace_has_nothing_to_view(tmp_path):
    with pytest.raises(ValueError, match="kept no trace"):
        run_episode(max_cycles=3).view(tmp_path / "x.html")
    assert not (tmp_path / "x.html").exists()


def test_the_jaw_page(tmp_path):
    from eos_bridge.jaw.gripper import run_jaw

    run = run_jaw("square2")
    write_jaw_view(run, tmp_path / "jaw.html")
    doc = _document(tmp_path / "jaw.html")
    assert doc["kind"] == "jaw" and doc["agents"] == ["A", "B", "C", "D"]
    last = len(doc["frames"]["cycle"]) - 1
    contacts = doc["tables"]["contacts"][doc["frames"]["contacts"][last]]
    assert len(contacts["edge"]) == run.edge_contacts and len(contacts["face"]) == run.face_contacts
    assert doc["agents"][doc["frames"]["disc"][last]] == run.disc


# ---------------------------------------------------------------------------
# The commands: bad input is one line and exit 2, and nothing is written
# ---------------------------------------------------------------------------


def _one_error(capsys) -> str:
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("eos: error: "), err
    return err


def test_eos_view_writes_the_page_beside_the_trace(tmp_path, capsys, baseline):
    trace = tmp_path / "t.jsonl"
    baseline.write_trace(trace)
    assert main(["view", str(trace)]) == 0
    assert "view: " in capsys.readouterr().out
    assert _document(tmp_path / "t.html")["has_subratings"] is True


@pytest.mark.parametrize("case, says", [
    ("missing", "t.jsonl does not exist"),
    ("not_json", "t.jsonl is not a trace: line 2 is not JSON"),
    ("not_a_trace", "t.jsonl: entry 1 is not a cycle of a hand episode"),
    ("empty", "t.jsonl is not a trace: it is empty"),
    ("directory", "t.jsonl is a directory"),
])
def test_eos_view_refuses_what_is_not_a_trace(tmp_path, capsys, monkeypatch, case, says):
    monkeypatch.chdir(tmp_path)
    trace = Path("t.jsonl")
    if case == "not_json":
        trace.write_text('{"cycle": 1}\nhello\n')
    elif case == "not_a_trace":
        trace.write_text('{"cycle": 1}\n')
    elif case == "empty":
        trace.write_text("\n")
    elif case == "directory":
        trace.mkdir()
    out = Path("page.html")
    out.write_text("old")
    assert main(["view", str(trace), "--out", str(out)]) == 2
    assert says in _one_error(capsys)
    assert out.read_text() == "old"                 # a page that was there is left alone
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(["page.html"] + (
        [] if case == "missing" else ["t.jsonl"]))   # no temporary file left


@pytest.mark.parametrize("where", ["directory", "no_folder", "read_only"])
def test_eos_view_refuses_an_output_it_cannot_write(tmp_path, capsys, baseline, where):
    trace = tmp_path / "t.jsonl"
    baseline.write_trace(trace)
    if where == "directory":
        out = tmp_path
    elif where == "no_folder":
        out = tmp_path / "missing" / "p.html"
    else:
        out = Path("/proc/eos-view.html")
    assert main(["view", str(trace), "--out", str(out)]) == 2
    assert "--out" in _one_error(capsys)


def test_eos_run_view_checks_before_running(tmp_path, capsys):
    assert main(["run", "--view", str(tmp_path)]) == 2
    assert "--view must name a file" in _one_error(capsys)
    same = tmp_path / "a.html"
    assert main(["run", "--trace", str(same), "--view", str(same)]) == 2
    assert "same path as --trace" in _one_error(capsys)
    assert not same.exists()


def test_eos_run_view_writes_trace_and_page(tmp_path, capsys):
    trace, view = tmp_path / "t.jsonl", tmp_path / "v.html"
    assert main(["run", "--max-cycles", "40", "--trace", str(trace), "--view", str(view)]) == 0
    assert f"view: {view}" in capsys.readouterr().out
    assert "subratings" in read_trace_file(trace)[0]  # --view records the detail
    assert _document(view)["cycles_total"] == 40


def test_eos_jaw_view(tmp_path, capsys):
    assert main(["jaw", "--face", "square1", "--dual", "--view", str(tmp_path / "j.html")]) == 2
    assert "--view" in _one_error(capsys)
    assert main(["jaw", "--face", "square1", "--view", str(tmp_path / "j.html")]) == 0
    assert _document(tmp_path / "j.html")["kind"] == "jaw"


# ---------------------------------------------------------------------------
# In a real browser
# ---------------------------------------------------------------------------


def _browser():
    """Playwright's Chromium driver over Debian's chromium, or a skip (a failure under CI)."""
    reason = None
    try:
        from playwright.sync_api import sync_playwright
    except ImportError:
        reason = "Playwright is not installed (pip install -e '.[dev]')"
    if reason is None and not os.access(CHROMIUM, os.X_OK):
        reason = "no chromium (make browser installs Debian's)"
    if reason is not None:
        if os.environ.get("CI"):
            pytest.fail(f"the viewer's browser test cannot run under CI: {reason}")
        pytest.skip(f"the viewer's browser test is skipped: {reason}")
    return sync_playwright


def _colours(png: bytes) -> int:
    from io import BytesIO

    from PIL import Image

    pixels = np.asarray(Image.open(BytesIO(png)).convert("RGB")).reshape(-1, 3)
    return len(np.unique(pixels, axis=0))


@pytest.fixture(scope="module")
def chromium():
    """Debian's chromium under Playwright (one per module), or a skip (a failure under CI)."""
    sync_playwright = _browser()
    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM)
        try:
            yield browser
        finally:
            browser.close()


def _open(browser, path: Path):
    """A new tab on ``path``, ready; its console errors and off-machine requests listed."""
    problems, remote = [], []
    view = browser.new_page(viewport={"width": 1280, "height": 980})
    view.set_default_timeout(120_000)               # a shared, loaded machine: generous waits
    view.on("console", lambda m: problems.append(m.text) if m.type == "error" else None)
    view.on("pageerror", lambda e: problems.append(str(e)))
    view.on("request", lambda r: remote.append(r.url)
            if not r.url.startswith(("file:", "data:", "blob:")) else None)
    view.goto(path.as_uri(), timeout=180_000)
    view.wait_for_selector("body[data-ready=true]", timeout=180_000)
    return view, problems, remote


def _at(view, cycle: int) -> None:
    view.wait_for_function(
        f"document.getElementById('cycle-label').textContent.startsWith('{cycle} ')")


def _middle(view, selector: str) -> bytes:
    """A screenshot of the middle half of an element (where the hand is drawn)."""
    box = view.locator(selector).bounding_box()
    x, y, w, h = box["x"], box["y"], box["width"], box["height"]
    return view.screenshot(clip={"x": x + w / 4, "y": y + h / 4, "width": w / 2, "height": h / 2})


def test_the_page_in_headless_chromium(chromium, page, baseline):
    path, _ = page
    view, problems, remote = _open(chromium, path)
    try:
        total = len(baseline.trace)
        assert view.inner_text("#cycle-label").startswith(f"1 of {total}")

        # cycle 476: the first of the grasp stage when the issue was written (the baseline
        # of the second pass); the stage and agent read back are the trace's
        for cycle in (476, _first_grasp(baseline)):
            view.fill("#cycle", str(cycle))
            _at(view, cycle)
            entry = baseline.trace[cycle - 1]
            assert view.inner_text("#stage") == entry["stage"]
            assert view.inner_text("#agent") == entry["agent"]
            assert view.get_attribute("#ratings tr.winner", "data-agent") == entry["agent"]
            failed = view.eval_on_selector_all("#ratings tr.failed",
                                               "rows => rows.map(r => r.dataset.agent)")
            assert set(failed) == set(baseline.executions) - set(entry["ratings"])
        assert view.inner_text("#stage") == "grasp"

        view.keyboard.press("ArrowRight")
        _at(view, cycle + 1)
        view.click("#play")
        view.wait_for_function(
            f"parseInt(document.getElementById('cycle-label').textContent) > {cycle + 2}")
        view.click("#play")
        assert view.inner_text("#play") == "play"
        paused = view.inner_text("#cycle-label")
        view.wait_for_timeout(300)
        assert view.inner_text("#cycle-label") == paused  # paused: no more steps
        view.click("#prev")
        _at(view, int(paused.split()[0]) - 1)

        view.wait_for_timeout(500)              # the scene's canvas drawn
        assert _colours(_middle(view, "#scene-plot")) > 50  # the WebGL scene, not the legend

        # click the one mark of the orientation agent in the profile
        target = next(e["cycle"] for e in baseline.trace if e["agent"] == "orientation")
        x, y = view.evaluate(
            """([cycle, row]) => {
                const gd = document.getElementById('profile'), L = gd._fullLayout;
                const box = gd.getBoundingClientRect();
                return [box.left + L.margin.l + L.xaxis.l2p(cycle),
                        box.top + L.margin.t + L.yaxis.l2p(row)];
            }""", [target, PROFILE_ROWS.index("orientation")])
        view.mouse.move(x, y)
        view.mouse.click(x, y)
        _at(view, target)
        assert view.inner_text("#agent") == "orientation"
    finally:
        view.close()
    assert problems == [] and remote == []


def test_the_jaw_page_in_headless_chromium(chromium, tmp_path):
    from eos_bridge.jaw.gripper import run_jaw

    run = run_jaw("square2")
    view, problems, remote = _open(chromium, run.view(tmp_path / "jaw.html"))
    try:
        view.fill("#cycle", "170")
        _at(view, 170)
        disc = run.trace[169]["disc"]
        assert view.inner_text("#agent") == disc and view.inner_text("#stage") == "run"
        assert view.get_attribute("#ratings tr.winner", "data-agent") == disc
        view.wait_for_timeout(300)
        assert _colours(view.locator("#scene-plot").screenshot()) > 20
    finally:
        view.close()
    assert problems == [] and remote == []


def test_without_plotly_view_is_refused_before_the_run(tmp_path, capsys, monkeypatch):
    monkeypatch.setitem(sys.modules, "plotly", None)  # not importable: as if not installed
    assert main(["run", "--view", str(tmp_path / "v.html")]) == 2
    assert "--view needs plotly: pip install 'eos-bridge[view]'" in _one_error(capsys)
    assert list(tmp_path.iterdir()) == []


def test_the_opening_timer_reports_each_step_from_the_one_before(tmp_path, capsys):
    from eos_bridge.view import _timing

    runs = [{"plotly": 100, "script": 1100, "data": 1150, "profile": 1450, "ready": 2450,
             "cpu": 3000},
            {"plotly": 120, "script": 1320, "data": 1360, "profile": 1760, "ready": 2960,
             "cpu": 3400}]
    summary = _timing._summary(runs)
    assert summary["script"]["runs"] == [1000, 1200]           # plotly.js parsed and run
    assert summary["ready"]["runs"] == [1000, 1200]            # the first scene
    assert summary["opens"] == {"median": 2705, "min": 2450, "max": 2960, "runs": [2450, 2960]}
    assert _timing.main([str(tmp_path / "absent.html")]) == 2
    assert "is not a file" in capsys.readouterr().err
