"""Stansfield's rules from Python and the command line (issue 15).

The rules and the six printed cases are plunit tests (prolog/stansfield/stansfield.plt);
here: ``eos stansfield FILE`` on a Prolog term and on JSON, its bad input, the grasp
set in ``eos prolog``'s engine, ``eos run --stansfield`` on the baseline and the
reproduction's section.
"""

import json
import subprocess
import sys
from pathlib import Path

import pytest

from eos_bridge.bridge import Compound, Var

ROOT = Path(__file__).parents[1]
FIG9 = ROOT / "examples" / "stansfield_fig9.pl"

#: Figure 14 (seed 001, lines 275-300), in grasp_dict's words.
FIG14 = {
    ("wrap", "body", "right", "center_of(curved_surface)",
     ("from(curved_surface,front)", "from(curved_surface,back)")),
    ("pinch", "body", "top", "point_on(rim_contour)",
     ("point_inside(rim_contour)", "point_outside(rim_contour)")),
    ("grip", "body", "top", "center_of(contour)", ("from(contour,left)", "from(contour,right)")),
    ("grip", "body", "top", "center_of(contour)", ("from(contour,front)", "from(contour,back)")),
    ("wrap", "part", "left", "center_of(part)", ("from(part,front)", "from(part,back)")),
}


def eos(*args):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", *args],
                          capture_output=True, text=True, timeout=120)


def as_set(grasps):
    return {(g["preshape"], g["component"], g["approach"], g["target"], tuple(g["oppositions"]))
            for g in grasps}


def test_example_fig9_is_figure_14():
    from eos_bridge.stansfield.rules import file_grasp_set

    result = file_grasp_set(FIG9)
    assert as_set(result["grasps"]) == FIG14
    assert len(result["grasps"]) == 5


def test_json_round_trip_gives_the_same_set(tmp_path):
    from eos_bridge.stansfield.rules import file_grasp_set

    first = file_grasp_set(FIG9)
    path = tmp_path / "fig9.json"
    path.write_text(json.dumps(first["aspect_polyhedron"]))
    second = file_grasp_set(path)
    assert second["aspect_polyhedron"] == first["aspect_polyhedron"]
    assert as_set(second["grasps"]) == FIG14


def test_span_option_narrows_the_set():
    from eos_bridge.stansfield.rules import file_grasp_set

    # the body is 81 front/back and 80 left/right: with span 80 only the left/right grip
    # and the wraps... of which the body wrap (81 across front/back) is lost too
    grasps = as_set(file_grasp_set(FIG9, span=80)["grasps"])
    assert {g[2] for g in grasps if g[0] == "grip"} == {"top"}
    assert [g[4] for g in grasps if g[0] == "grip"] == [("from(contour,left)", "from(contour,right)")]
    assert not any(g[0] == "wrap" and g[1] == "body" for g in grasps)


def test_cli_prints_the_papers_words():
    proc = eos("stansfield", str(FIG9))
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.count("Use hand preshape") == 5
    assert "Use hand preshape Wrap for component Part\n" \
           "Approach target is the center of the part from left\n" \
           "Opposition 1: part from front\nOpposition 2: part from back" in proc.stdout


def test_cli_json():
    proc = eos("stansfield", str(FIG9), "--json")
    assert proc.returncode == 0, proc.stderr
    assert as_set(json.loads(proc.stdout)["grasps"]) == FIG14


@pytest.mark.parametrize("content,suffix,message", [
    (None, ".pl", "no such file"),
    ("aspect_polyhedron(object([1,2,3], 3, [body]),", ".pl", "Syntax error"),
    ("foo(bar).\n", ".pl", "aspect_polyhedron"),
    ('{"object": {}}', ".json", "enclosing_volume"),
    ("{not json", ".json", "json"),
    ("aspect_polyhedron(object([1,2,3], 3, [body]), [component(body, 1, [1,2,3])], "
     "[view(under, [])], []).", ".pl", "view"),
])
def test_cli_bad_file(tmp_path, content, suffix, message):
    path = tmp_path / f"ap{suffix}"
    if content is not None:
        path.write_text(content)
    proc = eos("stansfield", str(path))
    assert proc.returncode == 2
    assert proc.stdout == ""
    assert "Traceback" not in proc.stderr
    assert proc.stderr.startswith("eos: error:") and proc.stderr.count("\n") == 1
    assert message.lower() in proc.stderr.lower()


@pytest.mark.parametrize("args,message", [
    (["--support", "floor"], "--support must be table or none"),
    (["--span", "abc"], "--span must be a finite number"),
    (["--span", "-1"], "--span must be a finite number > 0"),
    (["--span", "inf"], "--span must be a finite number > 0"),
    (["--span", "nan"], "--span must be a finite number > 0"),
])
def test_cli_bad_option(args, message):
    proc = eos("stansfield", str(FIG9), *args)
    assert proc.returncode == 2
    assert message in proc.stderr and "Traceback" not in proc.stderr


def test_grasp_set_in_the_engine(eng):
    """stansfield:grasp_set/2 is loaded with the EOS (load.pl), as in ``eos prolog``."""
    (_, ap, _) = eng.once("stansfield_cases", "printed_case", "fig16", Var(), Var())
    (_, grasps) = eng.once("stansfield", "grasp_set", ap, Var())
    assert [g.args[0] for g in grasps] == ["grip", "pinch"]


@pytest.fixture(scope="module")
def baseline():
    proc = eos("run", "--stansfield", "--json")
    assert proc.returncode == 0, proc.stderr
    return json.loads(proc.stdout)


def test_run_stansfield_baseline(baseline):
    st = baseline["stansfield"]
    assert baseline["outcome"] == "tip_grasp"
    assert st["eos"] == {"outcome": "tip_grasp", "preshape": "tip_prehension",
                         "approach": "front", "oppositions": ["top", "bottom"]}
    assert st["span"] == pytest.approx(76.0)
    # the sphere as modelled: only wraps (no rim, no planar surface), from every view
    assert st["modelled"]["preshapes"] == ["wrap"]
    assert {g["approach"] for g in st["modelled"]["grasps"]} == {"top", "front", "back",
                                                                 "left", "right"}
    # as sensed: the front (first contact, EP1) and the top (fingers 1-2 in the wrap)
    assert st["sensed"]["views"] == ["top", "front"]
    assert st["sensed"]["grasps"] == []
    # on a table, no top/bottom opposition
    assert not any("top)" in g["oppositions"][0] for g in st["modelled"]["grasps"])


def test_run_stansfield_support_none_admits_top_bottom():
    proc = eos("run", "--stansfield", "--json", "--param", "stansfield_support=none")
    assert proc.returncode == 0, proc.stderr
    st = json.loads(proc.stdout)["stansfield"]
    assert st["support"] == "none"
    assert "bottom" in st["modelled"]["views"]
    assert any(g["approach"] == "front" and g["oppositions"] == ["from(curved_surface,top)",
                                                                 "from(curved_surface,bottom)"]
               for g in st["modelled"]["grasps"])


def test_run_without_flag_has_no_stansfield():
    proc = eos("run", "--json", "--max-cycles", "5")
    assert proc.returncode == 0, proc.stderr
    assert "stansfield" not in json.loads(proc.stdout)


def test_section_sphere_and_cylinder():
    from eos_bridge.stansfield.rules import compare_objects, stansfield_section

    records = compare_objects(["sphere-I", "cylinder-I"])
    text = "\n".join(stansfield_section(records))
    assert "| sphere-I | tip_grasp" in text and "| cylinder-I | tip_grasp" in text
    sphere, cylinder = (r["result"]["stansfield"] for r in records)
    assert sphere["modelled"]["preshapes"] == ["wrap"]
    # the cylinder, turned to lie across the hand, shows its caps left and right
    assert "grip" in cylinder["modelled"]["preshapes"]
    assert {g["approach"] for g in cylinder["modelled"]["grasps"]
            if g["preshape"] == "grip"} == {"left", "right"}
    assert "1 of 1 sphere objects get only wraps, 0 a grip, and 0 nothing" in text
    assert "1 of 1 cylinder objects" in text
    assert "tip prehension on 2 of 2 objects" in text
    assert "0 of 2 objects get such a pair with support table" in text


def test_section_without_complex_runs():
    from eos_bridge.stansfield.rules import stansfield_section

    lines = stansfield_section([{"experiment": "table9", "params": {}, "result": {}}])
    assert "Not run (`--only`)" in "\n".join(lines)


def test_reproduce_complex_carries_the_comparison(full_reproduction):
    """The reproduction (conftest.py, every experiment at seed 0): only complex asks her."""
    out, _ = full_reproduction
    records = json.loads((out / "results.json").read_text())
    complex_ = [r for r in records if r["experiment"] == "complex"]
    assert len(complex_) == 10
    assert all("stansfield" in r["result"] for r in complex_)
    assert not any("stansfield" in r["result"] for r in records if r["experiment"] != "complex")
    report = (out / "report.md").read_text()
    assert "## Stansfield's rules beside the EOS (seed 001)" in report
    for case in ("sphere-I", "sphere-V", "cylinder-I", "cylinder-V"):
        assert f"| {case} |" in report


def test_eos_prolog_top_level_has_grasp_set():
    goal = ("stansfield_cases:printed_case(fig16, AP, _), stansfield:grasp_set(AP, G), "
            "length(G, N), format('grasps=~w~n', [N]).\nhalt.\n")
    proc = subprocess.run([sys.executable, "-m", "eos_bridge.cli", "prolog"], input=goal,
                          capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert "grasps=2" in proc.stdout


def test_run_stansfield_before_any_shape():
    proc = eos("run", "--stansfield", "--json", "--max-cycles", "1")
    assert proc.returncode == 0, proc.stderr
    st = json.loads(proc.stdout)["stansfield"]
    for side in ("sensed", "modelled"):
        assert st[side]["grasps"] == [] and st[side]["aspect_polyhedron"] is None
        assert "no sphere or cylinder" in st[side]["note"]
    assert st["eos"]["preshape"] == "none"


#: An agent from outside the package (as examples/new_agent) that leaves a contact Stansfield's
#: rules cannot read in `foreign_pts` once in the grasp stage: the episode ends as usual (the
#: grasp stage never reads it) and her rules, asked afterwards, raise a type error.
SPOIL_AGENT = """\
:- module(spoil_agent, []).
:- use_module(eos(ib)).
:- use_module(eos(agents)).

agents:extra_agent(spoil, 1.00, 1.00).

spoil:pre :-
    bb_get(stage, grasp),
    bb_get(foreign_pts, []).

spoil:rating(Rating) :-
    agent_rating(spoil, Rating).

spoil:body :-
    bb_put(foreign_pts, [[not_a_number, 0, 0]]).
"""


def test_run_stansfield_failure_writes_nothing(tmp_path):
    """Her rules failing after the episode: exit 1, one line, and no trace or figure written."""
    agents = tmp_path / "agents"
    agents.mkdir()
    (agents / "spoil.pl").write_text(SPOIL_AGENT)
    trace, figures = tmp_path / "trace.jsonl", tmp_path / "figs"
    trace.write_text("the old trace\n")
    proc = eos("run", "--stansfield", "--agents-dir", str(agents), "--trace", str(trace),
               "--plot", str(figures), "--json")
    assert proc.returncode == 1 and proc.stdout == ""
    assert proc.stderr.startswith("eos: error: Stansfield's rules failed: Type error: `number' "
                                  "expected, found `not_a_number'")
    assert proc.stderr.rstrip().endswith("nothing was written")
    assert proc.stderr.count("\n") == 1 and "Traceback" not in proc.stderr
    assert trace.read_text() == "the old trace\n"  # untouched, not the new run's
    assert sorted(p.name for p in tmp_path.iterdir()) == ["agents", "trace.jsonl"]  # no temp
    # the same run without --stansfield writes its trace: the failure is her rules' alone
    proc = eos("run", "--agents-dir", str(agents), "--trace", str(trace), "--json")
    assert proc.returncode == 0, proc.stderr
    assert json.loads(proc.stdout)["executions"]["spoil"] == 1
    assert json.loads(trace.read_text().splitlines()[0])["cycle"] == 1


@pytest.mark.parametrize("param,message", [
    ("stansfield_support=floor", "stansfield_support must be table or none, got floor"),
    ("stansfield_views=some", "stansfield_views must be sensed or all"),
    ("stansfield_extent=part", "stansfield_extent must be component or object"),
    ("stansfield_span=-3", "stansfield_span: the value must be above 0 and at most 10000, got -3"),
    ("stansfield_large_enough=0", "stansfield_large_enough: the value must be above 0"),
])
def test_run_bad_stansfield_setting(param, message):
    proc = eos("run", "--stansfield", "--param", param)
    assert proc.returncode == 2 and proc.stdout == ""
    assert proc.stderr.startswith(f"eos: error: --param {message}")
    assert proc.stderr.count("\n") == 1
