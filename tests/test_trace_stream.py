"""The trace on request (issue 10, issue 9 defect 6): none kept unless asked, streamed to a
file as the cycles run, written atomically; the result needs no trace."""

import pytest

from eos_bridge import run_episode
from eos_bridge.episode.api import read_trace
from eos_bridge.bridge import PrologError, Var

SHORT = dict(max_cycles=60)


@pytest.fixture(scope="module")
def kept():
    return run_episode(trace=True, **SHORT)


def test_no_trace_keeps_no_snapshot_and_the_same_result(eng, kept):
    bare = run_episode(**SHORT)
    assert bare.trace == []
    (entries,) = eng.once("controller", "trace_entries", Var())
    assert entries == []                       # nothing kept on the Prolog side either
    doc, want = bare.to_json(), kept.to_json()
    doc.pop("wall_s"), want.pop("wall_s")
    assert doc == want


def test_counts_agree_with_the_trace(kept):
    stages = [e["stage"] for e in kept.trace]
    assert kept.cycles["info"] == stages.count("info")
    assert kept.cycles["grasp"] == stages.count("grasp")
    for agent, n in kept.executions.items():
        assert n == sum(e["agent"] == agent for e in kept.trace)


def test_streamed_file_holds_the_trace(tmp_path, kept):
    path = tmp_path / "t.jsonl"
    ep = run_episode(trace_file=path, **SHORT)
    assert ep.trace == []
    assert read_trace(path) == kept.trace
    assert [p.name for p in tmp_path.iterdir()] == ["t.jsonl"]   # no temporary left
    both = run_episode(trace_file=path, trace=True, **SHORT)
    assert both.trace == kept.trace


#: An agent from outside (docs/usage.md, agents_dir) that first wins at cycle 4, once
#: EP1's rating has decayed (tests/test_extensions.py), and whose body then fails: the
#: run stops with a PrologError after three cycles of the trace were streamed.  Its
#: module name is its own: test_extensions.py loads a failbody agent into the same engine.
FAILING_AGENT = """\
:- module(streamfail_agent, []).
:- use_module(eos(ib)).
:- use_module(eos(agents)).
agents:extra_agent(streamfail, 0.50, 1.00).
streamfail:pre :- bb_get(stage, info).
streamfail:rating(R) :- agent_rating(streamfail, R).
streamfail:body :- fail.
"""


def test_a_failed_run_leaves_the_old_file(tmp_path):
    agents = tmp_path / "agents"
    agents.mkdir()
    (agents / "streamfail.pl").write_text(FAILING_AGENT)
    path = tmp_path / "t.jsonl"
    path.write_text("old\n")
    with pytest.raises(PrologError, match="the body of agent streamfail failed"):
        run_episode(trace_file=path, agents_dir=agents, **SHORT)
    assert path.read_text() == "old\n"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["agents", "t.jsonl"]  # no temporary


def test_cli_trace_streams_and_plot_still_gets_the_trace(tmp_path, kept):
    from eos_bridge.cli import main

    path = tmp_path / "t.jsonl"
    assert main(["run", "--max-cycles", "60", "--json", "--trace", str(path),
                 "--plot", str(tmp_path / "figs")]) == 0
    assert read_trace(path) == kept.trace
    assert (tmp_path / "figs" / "profile.png").is_file()
