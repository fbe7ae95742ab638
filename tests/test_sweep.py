"""``eos sweep`` and ``eos results`` (issue 11): the store, resume, signals, Dask.

Everything here is real: the ``eos`` command in its own process, SQLite files,
SIGKILL and SIGINT sent to real processes, a real Dask ``LocalCluster`` with two
worker processes, one of them killed mid-sweep.  The grids are small and their
episodes short (a cycle limit of a few hundred) so that the whole file stays cheap.
"""

import json
import os
import signal
import sqlite3
import subprocess
import sys
import time
from pathlib import Path

import pytest

from eos_bridge.experiments import sweep as sw
from eos_bridge.experiments.store import Store, episode_key


def eos(*args, timeout=300, **kw):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", *args],
                          capture_output=True, text=True, timeout=timeout, **kw)


def cli(capsys, *args):
    """The ``eos`` command in this process (its real code path): (status, stdout, stderr)."""
    from eos_bridge.cli import main

    capsys.readouterr()
    try:
        status = main(list(args))
    except SystemExit as stop:
        status = stop.code
    out, err = capsys.readouterr()
    return status, out, err


def _sigint_default():
    """In the child: SIGINT as at a terminal (a shell's background job inherits it
    ignored, and Python keeps an ignored SIGINT ignored)."""
    signal.signal(signal.SIGINT, signal.SIG_DFL)


def start(*args):
    return subprocess.Popen([sys.executable, "-m", "eos_bridge.cli", *args],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                            start_new_session=True, preexec_fn=_sigint_default)


def write_spec(path: Path, name="small", seeds=range(4), radii=(25.0, 30.0), max_cycles=150,
               extra=""):
    path.write_text(
        f'name = "{name}"\nseeds = {list(seeds)}\n{extra}\n[fixed]\nshape = "sphere"\n'
        f'finger = 3\nmax_cycles = {max_cycles}\n[axes]\nradius = {list(radii)}\n')
    return path


def rows(store: Path) -> list:
    """The rows, read by plain sqlite3 (not through our Store)."""
    if not store.exists():
        return []
    db = sqlite3.connect(f"file:{store}?mode=ro", uri=True, timeout=30)
    try:
        return db.execute("SELECT key, status, outcome, result, error FROM episodes").fetchall()
    except sqlite3.OperationalError:  # the schema is not there yet
        return []
    finally:
        db.close()


def wait_rows(store: Path, n: int, proc, timeout=120.0) -> int:
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        got = len(rows(store))
        if got >= n:
            return got
        if proc.poll() is not None:
            raise AssertionError(f"the sweep ended early: {proc.communicate()}")
        time.sleep(0.05)
    raise AssertionError(f"fewer than {n} rows after {timeout} s")


def children(pid: int) -> list:
    """``[(pid, cmdline)]`` of the live children of ``pid``."""
    out = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text()
            ppid = int(stat.rsplit(")", 1)[1].split()[1])
            state = stat.rsplit(")", 1)[1].split()[0]
            cmd = (entry / "cmdline").read_bytes().replace(b"\0", b" ").decode()
        except (OSError, IndexError, ValueError):
            continue
        if ppid == pid and state != "Z":
            out.append((int(entry.name), cmd))
    return out


def alive(pid: int) -> bool:
    try:
        stat = Path(f"/proc/{pid}/stat").read_text()
    except OSError:
        return False
    return stat.rsplit(")", 1)[1].split()[0] != "Z"


def assert_sound(store: Path, total=None):
    db = sqlite3.connect(store)
    try:
        assert db.execute("PRAGMA integrity_check").fetchone()[0] == "ok"
        dupes = db.execute("SELECT key FROM episodes GROUP BY key HAVING COUNT(*) > 1").fetchall()
        assert dupes == []
        for key, status, outcome, result, error in db.execute(
                "SELECT key, status, outcome, result, error FROM episodes"):
            assert status in ("done", "error")
            if status == "done":  # a whole row: the result parses and agrees with its columns
                parsed = json.loads(result)
                assert parsed["outcome"] == outcome
            else:
                assert error
        if total is not None:
            assert db.execute("SELECT COUNT(*) FROM episodes").fetchone()[0] == total
    finally:
        db.close()


# ---------------------------------------------------------------------------
# Specs
# ---------------------------------------------------------------------------


def test_the_issue_example_parses_to_eight_tasks():
    spec = sw.load_spec("radius-demo")
    tasks = sw.spec_tasks(spec, model="m")
    assert len(tasks) == 8 == spec.size()
    assert [(t["params"]["radius"], t["seed"]) for t in tasks] == \
        [(r, s) for r in (25.0, 27.5, 30.0, 32.5) for s in (0, 1)]
    assert all(t["params"]["shape"] == "sphere" and t["params"]["finger"] == 3 for t in tasks)
    assert len({t["key"] for t in tasks}) == 8
    # the key is the episode's: defaults filled, so a spec that spells them out agrees
    spelled = sw.parse_spec({"name": "x", "seeds": [1], "fixed": {
        "shape": "sphere", "finger": 3, "radius": 25.0, "position": "1", "weights": [0.3, 0.7],
        "max-cycles": 2000}})
    (one,) = sw.spec_tasks(spelled, model="m")
    assert one["key"] == tasks[1]["key"]
    assert episode_key("episode", tasks[0]["params"], 0, "other model") != tasks[0]["key"]


@pytest.mark.parametrize("data,words", [
    ({"seeds": [0]}, "name"),
    ({"name": "x", "colour": 1}, "unknown key 'colour'"),
    ({"name": "x", "seeds": [0, 0]}, "seeds"),
    ({"name": "x", "seeds": [-1]}, "seeds"),
    ({"name": "x", "fixed": {"radious": 3}}, "no option 'radious'"),
    ({"name": "x", "fixed": {"radius": "big"}}, "[fixed] radius must be a number"),
    ({"name": "x", "axes": {"radius": 30}}, "[axes] radius must be a non-empty list"),
    ({"name": "x", "axes": {"finger": [1, 2.5]}}, "[axes] finger must be an integer"),
    ({"name": "x", "fixed": {"finger": 1}, "axes": {"finger": [1]}}, "both fixed and an axis"),
    ({"name": "x", "kind": "gripper"}, "kind"),
    ({"name": "x", "extras": "stansfield"}, "extras must be a list of names (stansfield)"),
    ({"name": "x", "extras": ["stansfeld"]}, "extras has no 'stansfeld'; expected some of "
                                             "stansfield"),
    ({"name": "x", "extras": ["stansfield", "stansfield"]}, "twice"),
    ({"name": "x", "kind": "jaw", "extras": ["stansfield"]}, "a jaw spec has none"),
])
def test_bad_specs_are_named(data, words):
    with pytest.raises(sw.SpecError) as error:
        sw.parse_spec(data, "s.toml")
    assert str(error.value).startswith("s.toml: ") and words in str(error.value)


@pytest.mark.parametrize("args,flag", [
    (["nosuch.toml"], "nosuch.toml"),
    (["radius-demo", "--jobs", "0"], "--jobs"),
    (["radius-demo", "--scheduler", "local:0"], "--scheduler"),
    (["radius-demo", "--jobs", "2", "--scheduler", "local:2"], "--jobs"),
    (["radius-demo", "--seeds", "a-b"], "--seeds"),
    (["radius-demo", "--set", "radius"], "--set"),
    (["radius-demo", "--set", "radius=-3"], "every episode is refused"),
])
def test_bad_sweep_commands_are_one_line_exit_2(tmp_path, args, flag):
    store = tmp_path / "s.sqlite"
    done = eos("sweep", *args, "--store", str(store), timeout=60)
    assert done.returncode == 2, done
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("eos: error: ") and flag in lines[0]
    assert "Traceback" not in done.stderr
    assert not store.exists()


def test_list_shows_the_shipped_specs():
    done = eos("sweep", "--list", timeout=60)
    assert done.returncode == 0
    names = [line.split()[0] for line in done.stdout.splitlines()]
    for name in ("radius-demo", "behaviour", "table8", "complex", "table9", "positions",
                 "table12", "jaw"):
        assert name in names
    assert "radius-demo" in done.stdout and " 8 episodes" in done.stdout


def test_extras_are_a_spec_option_that_the_complex_spec_asks_for():
    """Stansfield's grasp sets come from the spec's ``extras``, not from its name."""
    complex_ = sw.load_spec("complex")
    assert complex_.extras == ["stansfield"]
    tasks = sw.spec_tasks(complex_, model="m")
    assert len(tasks) == 10 and all(t["extras"] == ["stansfield"] for t in tasks)
    # the same episodes without the extras are other rows of a store
    data = {"name": "complex", "fixed": {"finger": 2, "position": "1", "weights": [0.3, 0.7],
                                         "max_cycles": 2000},
            "axes": {"case": [t["params"]["case"] for t in tasks]}}
    plain = sw.spec_tasks(sw.parse_spec(data), model="m")
    assert [t["params"] for t in plain] == [t["params"] for t in tasks]
    assert all(t["extras"] == [] for t in plain)
    assert not {t["key"] for t in plain} & {t["key"] for t in tasks}
    again = sw.spec_tasks(sw.parse_spec(dict(data, name="other", extras=["stansfield"])),
                          model="m")
    assert [t["key"] for t in again] == [t["key"] for t in tasks]  # the name is not the key
    # the reproduction's ablations run the complex objects without them
    from eos_bridge.experiments.reproduce import experiment_spec

    assert experiment_spec("complex", [0], {"ep1_noise": 0}, "+x").extras == []


def test_execute_adds_the_extras_the_task_asks_for_whatever_the_sweep(eng):
    """One short episode three ways: the stored result has Stansfield's sets only when asked."""
    data = {"fixed": {"case": "sphere-I", "finger": 2, "max_cycles": 600}}
    asked = sw.spec_tasks(sw.parse_spec(dict(data, name="mine", extras=["stansfield"])),
                          model="m")[0]
    named = sw.spec_tasks(sw.parse_spec(dict(data, name="complex")), model="m")[0]
    with_extra, by_name = sw.execute(asked), sw.execute(named)
    assert with_extra["status"] == by_name["status"] == "done", (with_extra, by_name)
    assert "stansfield" not in by_name["result"]  # no special case for the name "complex"
    st = with_extra["result"].pop("stansfield")
    for reply in (with_extra, by_name):
        reply["result"].pop("wall_s")
    assert with_extra["result"] == by_name["result"]  # the same episode otherwise
    assert set(st) == {"span", "support", "sensed", "modelled", "eos"}
    assert st["eos"]["outcome"] == with_extra["result"]["outcome"]
    assert st["span"] == pytest.approx(76.0)


# ---------------------------------------------------------------------------
# The example, end to end, and reading back
# ---------------------------------------------------------------------------


@pytest.fixture(scope="module")
def demo(tmp_path_factory):
    """The issue's example spec as written (a copy in a file, as a user has it)."""
    folder = tmp_path_factory.mktemp("demo")
    spec = folder / "spec.toml"
    spec.write_text('name = "radius-demo"\nseeds = [0, 1]\n[fixed]\nshape = "sphere"\n'
                    'finger = 3\n[axes]\nradius = [25.0, 27.5, 30.0, 32.5]\n')
    store = folder / "s.sqlite"
    done = eos("sweep", str(spec), "--store", str(store), "--jobs", "2")
    assert done.returncode == 0, done.stderr
    return spec, store, done


def test_example_writes_eight_rows_and_results_json_prints_them(demo):
    spec, store, done = demo
    assert "8 episodes, 8 run now, 0 done before, 0 errors" in done.stdout
    assert_sound(store, total=8)
    shown = eos("results", str(store), "--json", timeout=60)
    assert shown.returncode == 0, shown.stderr
    objects = [json.loads(line) for line in shown.stdout.splitlines()]
    assert len(objects) == 8
    for o in objects:
        assert {"params", "seed", "outcome", "cycles", "status"} <= set(o)
        assert o["status"] == "done" and o["outcome"] in ("tip_grasp", "ended", "cycle_limit")
        assert o["cycles"]["total"] == o["cycles"]["info"] + o["cycles"]["grasp"]
        assert o["result"]["config"]["radius"] == o["params"]["radius"]
        assert o["result"]["seed"] == o["seed"]
    assert sorted((o["params"]["radius"], o["seed"]) for o in objects) == \
        [(r, s) for r in (25.0, 27.5, 30.0, 32.5) for s in (0, 1)]
    # the baseline at seed 0 is the episode `eos run` gives
    (base,) = [o for o in objects if o["params"]["radius"] == 30.0 and o["seed"] == 0]
    from eos_bridge import run_episode

    direct = run_episode(shape="sphere", finger=3, radius=30.0, seed=0)
    assert (base["outcome"], base["cycles"]) == (direct.outcome, direct.cycles)


def test_rerun_skips_what_is_done(demo):
    spec, store, _ = demo
    again = eos("sweep", str(spec), "--store", str(store), timeout=120)
    assert again.returncode == 0
    assert "8 episodes, 0 run now, 8 done before" in again.stdout
    assert_sound(store, total=8)


def test_results_where_csv_and_parquet(demo, tmp_path, capsys):
    _, store, _ = demo
    import csv

    import pyarrow.parquet as pq

    status, out, _ = cli(capsys, "results", str(store), "--where", "radius=30", "--json")
    objects = [json.loads(line) for line in out.splitlines()]
    assert status == 0 and sorted(o["seed"] for o in objects) == [0, 1]
    assert {o["params"]["radius"] for o in objects} == {30.0}
    status, out, _ = cli(capsys, "results", str(store), "--where", "radius=31", "--json")
    assert status == 0 and out == ""
    out_csv, out_pq = tmp_path / "r.csv", tmp_path / "r.parquet"
    assert cli(capsys, "results", str(store), "--csv", str(out_csv))[0] == 0
    table = list(csv.DictReader(out_csv.open()))
    assert len(table) == 8 and {"key", "seed", "status", "total", "p_radius"} <= set(table[0])
    assert cli(capsys, "results", str(store), "--parquet", str(out_pq))[0] == 0
    frame = pq.read_table(out_pq).to_pylist()
    assert len(frame) == 8
    assert sorted(r["p_radius"] for r in frame) == sorted([25.0, 27.5, 30.0, 32.5] * 2)
    assert {r["key"] for r in frame} == {r["key"] for r in table}
    status, out, _ = cli(capsys, "results", str(store))
    assert "8 episodes" in out and "radius-demo" in out


@pytest.mark.parametrize("args,flag", [
    (["--where", "radius"], "--where"),
    (["--json", "-", "--csv", "-"], "one of"),
    (["--parquet", "/nonexistent/dir/x.parquet"], "--parquet"),
])
def test_bad_results_commands(demo, args, flag, capsys):
    _, store, _ = demo
    status, _, err = cli(capsys, "results", str(store), *args)
    assert status == 2 and flag in err and "Traceback" not in err


def test_results_refuses_what_is_not_a_store(tmp_path, capsys):
    junk = tmp_path / "junk.sqlite"
    junk.write_bytes(b"this is not SQLite at all" * 100)
    status, _, err = cli(capsys, "results", str(junk))
    assert status == 2 and "not an eos results store" in err
    assert cli(capsys, "results", str(tmp_path / "none.sqlite"))[0] == 2


# ---------------------------------------------------------------------------
# Nothing lost
# ---------------------------------------------------------------------------


def test_sigkill_leaves_a_valid_store_no_orphans_and_a_rerun_finishes(tmp_path):
    spec = write_spec(tmp_path / "k.toml")
    store = tmp_path / "k.sqlite"
    proc = start("sweep", str(spec), "--store", str(store), "--jobs", "2", "--quiet")
    got = wait_rows(store, 2, proc)
    workers = [pid for pid, cmd in children(proc.pid) if "eos_bridge._worker" in cmd]
    assert len(workers) == 2
    proc.kill()  # SIGKILL: no handler runs
    proc.wait(timeout=30)
    deadline = time.monotonic() + 15
    while any(alive(p) for p in workers) and time.monotonic() < deadline:
        time.sleep(0.05)
    assert not any(alive(p) for p in workers), "a worker outlived its parent"
    assert_sound(store)
    k = len(rows(store))
    assert got <= k < 8
    again = eos("sweep", str(spec), "--store", str(store), "--jobs", "2")
    assert again.returncode == 0, again.stderr
    assert f"8 episodes, {8 - k} run now, {k} done before, 0 errors" in again.stdout
    assert_sound(store, total=8)


def test_sigint_to_the_process_group_stops_cleanly(tmp_path):
    # episodes that run to their end (about 700 cycles), not the 150-cycle default: with
    # today's cycle cost the seven left after the first row could all finish before the
    # signal arrives on a loaded machine
    spec = write_spec(tmp_path / "i.toml", name="interrupt", max_cycles=1500)
    store = tmp_path / "i.sqlite"
    proc = start("sweep", str(spec), "--store", str(store), "--jobs", "2", "--quiet")
    wait_rows(store, 1, proc)
    workers = [pid for pid, cmd in children(proc.pid) if "eos_bridge._worker" in cmd]
    os.killpg(proc.pid, signal.SIGINT)  # as Ctrl-C: the parent and its workers
    out, err = proc.communicate(timeout=60)
    assert proc.returncode == 130
    lines = err.strip().splitlines()
    assert len(lines) == 1, err
    assert lines[0].startswith("eos: interrupted: ") and " of 8 done" in lines[0]
    assert "Traceback" not in err
    done = int(lines[0].split("interrupted: ")[1].split(" of ")[0])
    assert done == len(rows(store))
    assert not any(alive(p) for p in workers)
    assert_sound(store)


def test_two_sweeps_into_one_store_at_once(tmp_path):
    spec = write_spec(tmp_path / "c.toml", name="twice", seeds=range(2), max_cycles=100)
    store = tmp_path / "c.sqlite"
    a = start("sweep", str(spec), "--store", str(store), "--jobs", "1", "--quiet")
    b = start("sweep", str(spec), "--store", str(store), "--jobs", "1", "--quiet")
    outs = [p.communicate(timeout=300) for p in (a, b)]
    assert a.returncode == 0 and b.returncode == 0, outs
    assert_sound(store, total=4)


AGENTS = ["end", "finger1", "finger2", "finger3", "wrist", "ep3", "tip", "ep1_set", "ep1",
          "post_shape", "orientation"]


def test_a_run_that_raises_is_an_error_row_and_the_sweep_goes_on(tmp_path):
    # a constant of the wrong kind or range is refused before anything runs
    # (tests/test_cluster_faults.py); an agent that does not exist is found by the run
    bad_agents = AGENTS[:-1] + ["nosuch"]
    spec = write_spec(tmp_path / "e.toml", name="errors", seeds=[0], radii=[30.0],
                      extra=f'[axes.params]\nagents = [{json.dumps(AGENTS)}, '
                            f'{json.dumps(bad_agents)}]')
    store = tmp_path / "e.sqlite"
    done = eos("sweep", str(spec), "--store", str(store), "--jobs", "2")
    assert done.returncode == 0, done.stderr
    assert "2 episodes, 2 run now, 0 done before, 1 errors" in done.stdout
    assert_sound(store, total=2)
    with Store(store) as st:
        (bad,) = st.rows(where={"status": "error"})
        (good,) = st.rows(where={"status": "done"})
    assert bad["params"]["params"] == {"agents": bad_agents} and "nosuch" in bad["error"]
    assert bad["result"] is None and good["result"]["config"]["overrides"] == {"agents": AGENTS}
    # --force reruns everything; the error row stays an error row
    again = eos("sweep", str(spec), "--store", str(store), "--force")
    assert "2 run now" in again.stdout and "1 errors" in again.stdout


def test_jobs_are_capped_at_the_runs_and_said_so(tmp_path):
    spec = write_spec(tmp_path / "j.toml", name="cap", seeds=[0], radii=[30.0], max_cycles=50)
    done = eos("sweep", str(spec), "--store", str(tmp_path / "j.sqlite"), "--jobs", "1000")
    assert done.returncode == 0
    assert "on 1 local worker process (--jobs 1000 capped at the 1 to run)" in done.stderr


def test_the_store_api_round_trips_a_row_and_its_trace(tmp_path):
    with Store(tmp_path / "a.sqlite") as st:
        st.put("k1", sweep="s", kind="episode", params={"radius": 30.0}, seed=3, model="m",
               status="done", result={"outcome": "tip_grasp", "cycles": {"info": 1, "grasp": 2,
                                                                         "total": 3}},
               wall_s=0.5, host="h", pid=1, trace=[{"cycle": 1}, {"cycle": 2}])
        (row,) = st.rows()
        assert (row["info"], row["grasp"], row["total"], row["seed"]) == (1, 2, 3, 3)
        assert st.trace("k1") == [{"cycle": 1}, {"cycle": 2}] and st.trace("k2") is None
        assert st.rows(where={"radius": 30}) == [row] and st.rows(where={"radius": 31}) == []
        with pytest.raises(ValueError):
            st.put("k2", sweep="s", kind="episode", params={}, seed=0, model="m", status="maybe")
        assert st.count() == 1


# ---------------------------------------------------------------------------
# Dask
# ---------------------------------------------------------------------------


def test_dask_local_cluster_with_a_worker_killed_mid_sweep(tmp_path):
    spec = write_spec(tmp_path / "d.toml", name="dask", seeds=range(4))
    store = tmp_path / "d.sqlite"
    proc = start("sweep", str(spec), "--store", str(store), "--scheduler", "local:2", "--quiet")
    wait_rows(store, 1, proc, timeout=180)
    workers = [pid for pid, cmd in children(proc.pid)
               if "multiprocessing" in cmd and "resource_tracker" not in cmd]
    assert len(workers) == 2, children(proc.pid)
    os.kill(workers[0], signal.SIGKILL)
    out, err = proc.communicate(timeout=300)
    assert proc.returncode == 0, err
    assert "8 episodes, 8 run now" in out
    assert_sound(store, total=8)
    with Store(store) as st:
        done = st.rows(where={"status": "done"})
    assert len(done) == 8  # the killed worker's episode was run again elsewhere
    # the same episodes as the local workers compute
    local = tmp_path / "l.sqlite"
    assert eos("sweep", str(spec), "--store", str(local), "--jobs", "2",
               "--quiet").returncode == 0
    with Store(local) as st:
        expected = {r["key"]: r["result"]["cycles"] for r in st.rows()}
    assert {r["key"]: r["result"]["cycles"] for r in done} == expected


def _worker_pids() -> list:
    """This process's live local sweep workers (``python -m eos_bridge._worker``)."""
    return [pid for pid, cmd in children(os.getpid()) if "eos_bridge._worker" in cmd]


def test_local_worker_killed_holding_a_prefetched_task(tmp_path):
    """A local worker holds two tasks (sw.PREFETCH). Both workers SIGKILLed after the
    first reply (the other one then holds a task it has not begun), and dead before the
    runner sends the replying one its next task (a closed pipe): the tasks they were
    running run again on new workers and those held go back as they were; every task
    replies exactly once, all done."""
    assert sw.PREFETCH == 2
    spec = sw.load_spec(write_spec(tmp_path / "s.toml", seeds=range(4), radii=(25.0, 30.0),
                                   max_cycles=120))
    tasks = sw.spec_tasks(spec, model="m")
    replies, killed = [], []

    def on_reply(reply):
        replies.append(reply)
        if not killed:
            pids = _worker_pids()
            assert len(pids) == 2
            for pid in pids:
                os.kill(pid, signal.SIGKILL)
            killed.extend(pids)
            deadline = time.monotonic() + 30
            while any(alive(pid) for pid in pids):  # so that the next send to one of
                assert time.monotonic() < deadline      # them meets a closed pipe
                time.sleep(0.01)

    sw._run_local(tasks, 2, on_reply)
    assert killed
    assert sorted(r["key"] for r in replies) == sorted(t["key"] for t in tasks)
    assert all(r["status"] == "done" for r in replies), [r.get("error") for r in replies]
    assert not _worker_pids()  # none left behind


def _kills_its_worker_if_bad(task):
    """A pool task (run in a worker): SIGKILLs its own worker for the key ``bad``."""
    if task["key"] == "bad":
        os.kill(os.getpid(), signal.SIGKILL)
    time.sleep(0.05)
    return {"key": task["key"], "status": "done", "pid": os.getpid()}


def test_only_the_task_that_kills_its_worker_is_an_error(tmp_path):
    """A task that kills its worker each time breaks the pool, and every task in flight
    with it: they run again one at a time on a renewed pool, and only the one whose
    worker dies again, alone, gets the error reply; each task replies exactly once."""
    from eos_bridge.experiments import _executor

    tasks = [{"key": k} for k in ("a", "b", "bad", "c", "d", "e")]
    replies = []
    _executor.run_local(_kills_its_worker_if_bad, tasks, 2, replies.append, engine=False,
                        fail=lambda t, message: {"key": t["key"], "status": "error",
                                                 "error": message})
    assert sorted(r["key"] for r in replies) == sorted(t["key"] for t in tasks)
    assert {r["key"]: r["status"] for r in replies} == {
        "a": "done", "b": "done", "bad": "error", "c": "done", "d": "done", "e": "done"}
    (bad,) = [r for r in replies if r["status"] == "error"]
    assert bad["error"] == "the worker died twice running it"
    assert not _worker_pids()


# ---------------------------------------------------------------------------
# Follow-ups: more work on the same workers (the reproduction's physics checks)
# ---------------------------------------------------------------------------


def test_follow_ups_run_once_each_on_the_episodes_workers_before_the_queue(tmp_path):
    """run_tasks' ``follow``: a stored episode asks for a follow-up (here the physics check
    of a fixed grasp, kind ``physics``), which runs on the episodes' own workers before
    the episodes still queued; each once (two asks with one key: one run), its reply to
    its ``done`` alone (nothing of it in the store), its verdict the one computed here."""
    from test_physics import R15_FINAL

    from eos_bridge.quality import physics

    spec = sw.load_spec(write_spec(tmp_path / "f.toml", seeds=range(3), radii=(25.0, 30.0),
                                   max_cycles=120))
    tasks = sw.spec_tasks(spec, model="m")
    index = {t["key"]: i for i, t in enumerate(tasks)}
    events, replies = [], {}

    def follow(task, reply):
        i = index[task["key"]]
        events.append(("stored", i))
        key = "physics:last two" if i >= 4 else f"physics:{i}"  # episodes 5 and 6 share one

        def done(answer):
            events.append(("checked", key))
            replies.setdefault(key, []).append(answer)

        return [({"key": key, "kind": "physics", "final": R15_FINAL, "mu": 0.5,
                  "options": {"find_grip": False}}, done)]

    with Store(tmp_path / "f.sqlite") as store:
        summary = sw.run_tasks(tasks, store, jobs=2, follow=follow)
        rows = store.rows()
    assert summary["ran"] == 6 and summary["followed"] == 5
    assert sorted(r["key"] for r in rows) == sorted(index)  # episodes only in the store
    assert sorted(replies) == ["physics:0", "physics:1", "physics:2", "physics:3",
                               "physics:last two"]
    assert all(len(v) == 1 and v[0]["status"] == "done" for v in replies.values())
    assert {v[0]["pid"] for v in replies.values()} <= {r["pid"] for r in rows}
    # two workers hold two tasks each: episodes 5 and 6 start after a follow-up replied
    stored = [i for what, i in events if what == "stored"]
    assert events.index(("stored", stored[4])) > next(
        k for k, e in enumerate(events) if e[0] == "checked")
    expected = physics.verify_final(R15_FINAL, 0.5, find_grip=False)
    for v in replies.values():
        got = dict(v[0]["result"])
        for key in ("wall_s", "check_s"):
            got.pop(key), expected.pop(key, None)
        assert got == json.loads(json.dumps(expected))


def test_spec_tasks_checks_a_point_once_for_all_its_seeds():
    """spec_tasks builds a point's scene at its first seed only: every task is what the
    point's own check at that seed gives (_normal_params), refusals included."""
    spec = sw.parse_spec({"name": "p", "seeds": [0, 7, 3], "fixed": {"shape": "sphere"},
                          "axes": {"radius": [20.0, 500.0], "position": ["1", "3c"],
                                   "finger": [2, 3]}})
    tasks = sw.spec_tasks(spec, model="m")
    assert len(tasks) == 24 and any(t["refused"] for t in tasks)
    i = 0
    for radius in (20.0, 500.0):
        for position in ("1", "3c"):
            for finger in (2, 3):
                for seed in (0, 7, 3):
                    point = {"shape": "sphere", "radius": radius, "position": position,
                             "finger": finger}
                    params, kwargs, refused = sw._normal_params("episode", point, seed)
                    t = tasks[i]
                    assert (t["params"], t["kwargs"], t["refused"], t["seed"]) == \
                        (params, kwargs, refused, seed)
                    assert t["key"] == episode_key("episode", params, seed, "m")
                    i += 1


def test_a_worker_whose_parent_goes_before_handing_over_says_nothing():
    """A Ctrl-C while the pool starts: the parent goes before it sends a worker its
    preparation data, and the worker (reading EOF) ends with no traceback of its own
    beside the parent's one line."""
    done = subprocess.run([sys.executable, "-m", "eos_bridge._worker", "--multiprocessing-fork",
                           "pipe_handle=0"], input="", capture_output=True, text=True,
                          timeout=60)
    assert done.returncode == 1
    assert done.stderr == "" and done.stdout == ""
