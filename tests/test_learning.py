"""The learner of Equation (24)'s third sub-rating (eos_bridge/learning/credit.py, learn_store.py).

Credit assignment is checked on hand-made episodes whose answer is worked by hand
(docs/learning.md's equations), the table on its round trip through Prolog's reader,
the store adapter on a SQLite file of ``eos sweep``'s layout.
"""

import json
import math
import random
import sqlite3
import zlib

import pytest

from eos_bridge.learning.credit import (Context, EpisodeRecord, LearnError, check_table, credit,
                                 goal_cycle, read_episodes, table_text, write_episodes,
                                 write_table)

A = Context("info", "sphere", ("none", "none", "link"), False)
B = Context("grasp", "sphere", ("tip", "tip", "link"), True)


def _doc(c: Context) -> dict:
    return {"stage": c.stage, "shape": c.shape, "contacts": list(c.contacts),
            "verified": c.verified}


def episode(steps, outcome="tip_grasp", max_cycles=2000, seed=1):
    trace = [{"cycle": t, "agent": a, "context": _doc(c)} for t, (a, c) in enumerate(steps, 1)]
    return EpisodeRecord({"max_cycles": max_cycles}, seed,
                         {"outcome": outcome, "cycles": {"total": len(steps)}}, trace)


def sigma(z):
    return 1 / (1 + math.exp(-z))


# Episode 1: x moves A -> B at once; episode 2: z stays in A, then x moves it.
#   g: (3, 2, 1) and (4, 3, 2, 1); V(A) = (3 + 4 + 3) / 3 = 10/3, V(B) = 6/4 = 1.5
#   r: (V(A) - V(B), 0, V(B) - 0) and (0, V(A) - V(B), 0, V(B))
#   context A: r of x = 11/6 twice, of z = 0; mean 11/9 -> A(x) = 11/18, A(z) = -11/9
#   context B: only y acts -> A(y) = 0
HAND = [episode([("x", A), ("y", B), ("y", B)]),
        episode([("z", A), ("x", A), ("y", B), ("y", B)])]


def test_credit_on_a_hand_made_store():
    rows = {(r.agent, r.context): r for r in credit(HAND, scale=1.0, min_visits=1)}
    assert set(rows) == {("x", A), ("z", A), ("y", B)}
    assert rows[("x", A)].advantage == pytest.approx(11 / 18)
    assert rows[("z", A)].advantage == pytest.approx(-11 / 9)
    assert rows[("y", B)].advantage == pytest.approx(0.0)
    assert rows[("x", A)].value == pytest.approx(sigma(11 / 18))
    assert rows[("z", A)].value == pytest.approx(sigma(-11 / 9))
    assert rows[("y", B)].value == pytest.approx(0.5)
    assert (rows[("x", A)].visits, rows[("z", A)].visits, rows[("y", B)].visits) == (2, 1, 4)
    # the agent that moves the hand on is the one preferred
    assert rows[("x", A)].value > 0.5 > rows[("z", A)].value


def test_scale_and_min_visits():
    rows = {(r.agent, r.context): r for r in credit(HAND, scale=2.0, min_visits=2)}
    assert set(rows) == {("x", A), ("y", B)}            # z acted once
    assert rows[("x", A)].value == pytest.approx(sigma(11 / 36))


def test_auto_scale_is_the_median_advantage():
    # |A| = 11/18, 11/9, 0: the median is 11/18, so x's value is sigma(1)
    rows = {(r.agent, r.context): r for r in credit(HAND, min_visits=1)}
    assert rows[("x", A)].value == pytest.approx(sigma(1.0))
    assert rows[("z", A)].value == pytest.approx(sigma(-2.0))


def test_a_run_that_does_not_grasp_counts_to_its_cycle_limit():
    ended = episode([("z", A), ("z", A)], outcome="ended", max_cycles=10)
    limited = episode([("z", A)] * 3, outcome="cycle_limit", max_cycles=3)
    assert goal_cycle(ended) == 10 and goal_cycle(limited) == 3 and goal_cycle(HAND[1]) == 4
    # ended after 2 of 10: g = 10, 9 and 8 still to go after the last cycle
    #   V(A) = 9.5, r = (0, 9.5 - 8) -> z's mean 0.75 = the context's mean
    (row,) = credit([ended], min_visits=1)
    assert row.advantage == pytest.approx(0.0)
    # beside a grasp from A in 2, ending is the worse thing to do in A
    rows = {r.agent: r for r in credit([ended, episode([("x", A), ("x", A)])], min_visits=1)}
    assert rows["x"].advantage > 0 > rows["z"].advantage


def test_advantages_average_to_zero_in_every_context():
    rng = random.Random(3)
    contexts = [A, B, Context("info", "none", ("tip", "none", "none"), False)]
    records = []
    for k in range(12):
        n = rng.randint(3, 30)
        steps = [(rng.choice("pqrs"), rng.choice(contexts)) for _ in range(n)]
        records.append(episode(steps, outcome=rng.choice(["tip_grasp", "ended"]),
                               max_cycles=60, seed=k))
    rows = credit(records, min_visits=1)
    for c in contexts:
        mine = [r for r in rows if r.context == c]
        assert mine and sum(r.visits * r.advantage for r in mine) == pytest.approx(0.0, abs=1e-9)
    assert all(0.0 < r.value < 1.0 for r in rows)


def test_cycles_without_an_agent_get_no_row_but_count():
    rows = credit([episode([("none", A), ("x", A), ("x", B)])], min_visits=1)
    assert {r.agent for r in rows} == {"x"}


def test_a_trace_without_contexts_is_refused():
    bare = EpisodeRecord({}, 0, {"outcome": "tip_grasp"}, [{"cycle": 1, "agent": "ep1"}])
    with pytest.raises(LearnError, match="context=True"):
        credit([bare])
    with pytest.raises(LearnError, match="no episodes"):
        credit([])
    with pytest.raises(LearnError, match="scale"):
        credit(HAND, scale=0)


def test_contexts_are_checked():
    with pytest.raises(LearnError):
        Context("info", "cube", ("none", "none", "none"), False)
    with pytest.raises(LearnError):
        Context.from_json({"stage": "info"})
    assert A.to_prolog() == "context(info, sphere, [none, none, link], unverified)"


def test_the_table_reads_back_through_prolog(tmp_path):
    rows = credit(HAND, min_visits=1)
    rows = [r.__class__(a, r.context, r.value, r.visits, r.advantage)
            for r, a in zip(rows, ["finger1", "wrist", "tip"])]
    path = write_table(rows, tmp_path / "t.pl", header=["hand-made"])
    text = path.read_text()
    assert text.startswith("% hand-made\n") and "% n=" in text
    got = check_table(path)
    assert [(a, c) for a, c, _ in got] == [(r.agent, r.context) for r in rows]
    assert [v for _, _, v in got] == pytest.approx([round(r.value, 4) for r in rows])


def test_an_edited_bad_table_names_its_file_and_line(tmp_path):
    from eos_bridge.episode.scene import ArgumentError

    path = tmp_path / "t.pl"
    path.write_text(table_text([]) + "learned(wrist, context(info, none, [none], verified), 1).\n")
    with pytest.raises(ArgumentError) as info:
        check_table(path)
    line = len(table_text([]).splitlines()) + 1
    assert info.value.argument == "learned"
    assert str(info.value).startswith(f"learned {path}:{line}: the context must be")


def test_episodes_round_trip_as_json_lines(tmp_path):
    for name in ("e.jsonl", "e.jsonl.gz"):
        path = write_episodes(HAND, tmp_path / name)
        back = list(read_episodes(path))
        assert [r.to_json() for r in back] == [r.to_json() for r in HAND]
    (tmp_path / "bad.jsonl").write_text('{"params": {}}\n')
    with pytest.raises(LearnError, match="bad.jsonl:1"):
        list(read_episodes(tmp_path / "bad.jsonl"))


# ---------------------------------------------------------------------------
# eos learn
# ---------------------------------------------------------------------------


def _real_agents(records):
    names = {"x": "finger1", "y": "tip", "z": "wrist"}
    return [EpisodeRecord(r.params, r.seed, r.result,
                          [dict(e, agent=names[e["agent"]]) for e in r.trace]) for r in records]


def test_eos_learn_writes_a_table(tmp_path, capsys):
    from eos_bridge.cli import main

    store = write_episodes(_real_agents(HAND), tmp_path / "e.jsonl")
    out = tmp_path / "table.pl"
    assert main(["learn", str(store), "--out", str(out), "--min-visits", "1",
                 "--scale", "1"]) == 0
    assert "3 rows from 2 episodes (tau 1 cycles)" in capsys.readouterr().out
    got = {(a, c): v for a, c, v in check_table(out)}
    assert got[("finger1", A)] == pytest.approx(round(sigma(11 / 18), 4))


@pytest.mark.parametrize("args,text", [
    (["learn", "{tmp}/none.jsonl", "--out", "{tmp}/t.pl"], "no such file"),
    (["learn", "{tmp}/e.jsonl"], "--out"),
    (["learn", "--out", "{tmp}/t.pl"], "STORE"),
    (["learn", "{tmp}/e.jsonl", "--out", "{tmp}/no/t.pl"], "existing directory"),
    (["learn", "{tmp}/e.jsonl", "--out", "{tmp}/t.pl", "--scale", "-1"], "scale"),
])
def test_eos_learn_bad_input_is_one_line_and_exit_2(tmp_path, capsys, args, text):
    from eos_bridge.cli import main

    write_episodes(HAND, tmp_path / "e.jsonl")
    assert main([a.format(tmp=tmp_path) for a in args]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("eos: error:") and text in err
    assert not (tmp_path / "t.pl").exists()


# ---------------------------------------------------------------------------
# The store of eos sweep
# ---------------------------------------------------------------------------

_SCHEMA = """
CREATE TABLE episodes (key TEXT PRIMARY KEY, sweep TEXT NOT NULL, kind TEXT NOT NULL,
    params TEXT NOT NULL, seed INTEGER NOT NULL, model TEXT NOT NULL, status TEXT NOT NULL,
    outcome TEXT, info INTEGER, grasp INTEGER, total INTEGER, quality TEXT, wall_s REAL,
    host TEXT, pid INTEGER, error TEXT, result TEXT, finished REAL NOT NULL);
CREATE TABLE traces (key TEXT PRIMARY KEY, trace BLOB NOT NULL);
CREATE TABLE meta (name TEXT PRIMARY KEY, value TEXT NOT NULL);
INSERT INTO meta VALUES ('schema', '1');
"""


def _store(path, rows):
    db = sqlite3.connect(path)
    db.executescript(_SCHEMA)
    for key, kind, status, params, seed, result, trace in rows:
        db.execute("INSERT INTO episodes (key, sweep, kind, params, seed, model, status, outcome,"
                   " result, finished) VALUES (?, 's', ?, ?, ?, 'm', ?, ?, ?, 0)",
                   (key, kind, json.dumps(params), seed, status, (result or {}).get("outcome"),
                    json.dumps(result)))
        if trace is not None:
            blob = zlib.compress("\n".join(json.dumps(e) for e in trace).encode())
            db.execute("INSERT INTO traces VALUES (?, ?)", (key, blob))
    db.commit()
    db.close()
    return path


def test_episodes_from_a_store_with_traces(tmp_path):
    from eos_bridge.learning import open_episodes

    rows = [(f"k{i}", "episode", "done", {"max_cycles": 2000, "radius": 22.5}, 1, r.result,
             r.trace) for i, r in enumerate(HAND)]
    rows.append(("kj", "jaw", "done", {"face": "square1"}, 0, {"outcome": "grasp"}, None))
    rows.append(("ke", "episode", "error", {}, 0, None, None))
    store = _store(tmp_path / "s.sqlite", rows)
    got = list(open_episodes(store))
    assert [len(r.trace) for r in got] == [3, 4]
    assert [(r.agent, r.context, r.visits) for r in credit(got, min_visits=1)] == \
        [(r.agent, r.context, r.visits) for r in credit(HAND, min_visits=1)]


def test_a_store_trace_without_contexts_is_replayed(tmp_path):
    from eos_bridge import run_episode
    from eos_bridge.learning.store import episodes

    ep = run_episode(max_cycles=40, seed=2, trace=True)
    params = {"shape": "sphere", "radius": 30.0, "finger": 3, "position": "1",
              "weights": [0.3, 0.7], "max_cycles": 40}
    store = _store(tmp_path / "s.sqlite",
                   [("k", "episode", "done", params, 2, ep.to_json(), ep.trace)])
    (record,) = list(episodes(store))
    assert len(record.trace) == 40 and all("context" in e for e in record.trace)
    assert [e["agent"] for e in record.trace] == [e["agent"] for e in ep.trace]
    with pytest.raises(LearnError, match="no trace with contexts"):
        list(episodes(store, replay=False))
    changed = dict(ep.to_json(), cycles={"info": 39, "grasp": 0, "total": 39})
    other = _store(tmp_path / "o.sqlite", [("k", "episode", "done", params, 2, changed, None)])
    with pytest.raises(LearnError, match="another model"):
        list(episodes(other))


def test_not_a_store(tmp_path):
    from eos_bridge.learning.store import episodes

    path = tmp_path / "x.sqlite"
    db = sqlite3.connect(path)
    db.execute("CREATE TABLE t (a)")
    db.commit()
    db.close()
    with pytest.raises(LearnError, match="not an eos results store: it has no episodes, "
                                         "traces, meta tables"):
        list(episodes(path))
