"""Episodes with the third weight of Equation (24): Wl = 0 changes nothing, Wl > 0 uses the table.

The two-weight path gives the pinned baseline (tests/test_pinned.py: its cycles, the agent
of every cycle, its final floats within the stated tolerance), and the Wl = 0 path with a
table and contexts gives the two-weight path's episode bit for bit, trace and result.
"""

import json

import pytest

from eos_bridge import run_episode

from test_pinned import FIXTURE, close, eos_record


def _canonical(trace) -> str:
    return json.dumps(trace, sort_keys=True, separators=(",", ":"))


def _without_context(trace):
    return [{k: v for k, v in entry.items() if k != "context"} for entry in trace]


@pytest.fixture(scope="module")
def table(tmp_path_factory):
    path = tmp_path_factory.mktemp("learned") / "table.pl"
    path.write_text(
        "% every agent a strong opinion in the baseline's commonest contexts\n"
        "learned(finger2, context(info, sphere, [none, none, none], unverified), 1.0).\n"
        "learned(wrist, context(info, sphere, [none, none, none], unverified), 0.0).\n"
        "learned(finger1, context(info, sphere, [none, none, none], unverified), 0.0).\n")
    return path


@pytest.fixture(scope="module")
def baseline():
    return run_episode(trace=True)


def test_two_weights_give_the_pinned_baseline(baseline):
    ep = baseline
    assert (ep.outcome, ep.cycles["total"]) == ("tip_grasp", ep.cycles["info"] + ep.cycles["grasp"])
    got, want = eos_record(ep), json.loads(FIXTURE.read_text())["baseline"]
    assert got["agents"] == want["agents"] and got["executions"] == want["executions"]
    assert not close(got["floats"], want["floats"])


def test_wl_zero_with_a_table_and_contexts_is_the_same_episode(baseline, table):
    base = baseline
    ep = run_episode(weights=(0.3, 0.7, 0.0), learned=table, context=True)
    assert all("context" in entry for entry in ep.trace)
    assert _canonical(_without_context(ep.trace)) == _canonical(base.trace)
    a, b = base.to_json(), ep.to_json()
    for key in ("outcome", "cycles", "executions", "final", "estimated_shapes"):
        assert a[key] == b[key], key
    assert b["config"]["weights"] == [0.3, 0.7, 0.0] and b["config"]["learned"] == str(table)
    assert "learned" not in a["config"] and "context" not in a["config"]
    assert "context" not in base.trace[0]


def test_the_trace_context_is_the_context_the_rating_used(table):
    # Wl = 0.9: finger2's 1.0 in its context outweighs anything else (at most
    # 0.1 + 0.9 * 0.5), so it runs in every cycle of that context in which it
    # passes its pre-condition; finger1 and wrist (0.0) never run there.
    ep = run_episode(weights=(0.03, 0.07, 0.9), learned=table, max_cycles=150, trace=True)
    key = {"stage": "info", "shape": "sphere", "contacts": ["none", "none", "none"],
           "verified": False}
    there = [e for e in ep.trace if e["context"] == key]
    assert there, "the context never came up"
    assert [e for e in there if "finger2" in e["ratings"]], "finger2 never rated there"
    for e in there:
        if "finger2" in e["ratings"]:
            assert e["agent"] == "finger2", e["cycle"]
        assert e["agent"] not in ("finger1", "wrist"), e["cycle"]
    base = run_episode(max_cycles=150, context=True)
    assert [e["agent"] for e in base.trace] != [e["agent"] for e in ep.trace]


def test_the_api_checks_weights_and_table(tmp_path, table):
    from eos_bridge.episode.scene import ArgumentError

    with pytest.raises(ArgumentError, match="^learned a table is needed"):
        run_episode(weights=(0.2, 0.6, 0.2))
    with pytest.raises(ArgumentError, match="^weights must sum to 1"):
        run_episode(weights=(0.2, 0.6, 0.3), learned=table)
    with pytest.raises(ArgumentError, match="^weights"):
        run_episode(weights=(0.2, 0.3, 0.4, 0.1), learned=table)
    bad = tmp_path / "bad.pl"
    bad.write_text("% one comment\nlearned(wrist, context(info), 0.5).\n")
    with pytest.raises(ArgumentError, match=f"^learned {bad}:2: the context must be"):
        run_episode(weights=(0.2, 0.6, 0.2), learned=bad)


@pytest.mark.parametrize("args,text", [
    (["--weights", "0.2,0.6,0.2"], "--learned a table is needed"),
    (["--weights", "0.2,0.6,0.2", "--learned", "{tmp}/bad.pl"], "--learned {tmp}/bad.pl:1: "),
    (["--weights", "0.2,0.6,0.2", "--learned", "{tmp}"], "is a directory"),
    (["--weights", "0.2,0.6,0.3", "--learned", "{tmp}/good.pl"], "--weights must sum to 1"),
    (["--weights", "0.2,0.6,0.1,0.1"], "--weights must be two numbers WD,WO (or three WD,WO,WL)"),
])
def test_eos_run_bad_learned_input(tmp_path, capsys, args, text):
    from eos_bridge.cli import main

    (tmp_path / "bad.pl").write_text("learned(nobody, x, 2).\n")
    (tmp_path / "good.pl").write_text("")
    assert main(["run"] + [a.format(tmp=tmp_path) for a in args]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and text.format(tmp=tmp_path) in err


def test_eos_run_with_a_table(tmp_path, capsys, table):
    from eos_bridge.cli import main

    trace = tmp_path / "t.jsonl"
    assert main(["run", "--weights", "0.24,0.56,0.2", "--learned", str(table), "--max-cycles",
                 "60", "--json", "--trace", str(trace)]) == 0
    doc = json.loads(capsys.readouterr().out)
    assert doc["config"]["weights"] == [0.24, 0.56, 0.2]
    first = json.loads(trace.read_text().splitlines()[0])
    assert first["context"]["stage"] == "info" and len(first["context"]["contacts"]) == 3
