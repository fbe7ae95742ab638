"""The store and the output files under bad input and faults, through the real commands.

Output targets that are not regular files (a FIFO and a character device made with
``mknod`` in a temporary folder), a database that is not a store, a read-only file
system (a tmpfs remounted read-only), another process holding the write lock, a
store damaged by bytes written into a copy, a full disk (a small tmpfs), and two
sweeps into one store at once.  Each test runs ``eos`` in its own process.  The
mounts need root (the project's test machine runs as root); without it those tests
are skipped.
"""

import hashlib
import json
import os
import re
import shutil
import sqlite3
import stat
import subprocess
import sys
from contextlib import contextmanager
from pathlib import Path

import pytest

from eos_bridge.experiments.store import Store


def eos(*args, timeout=120, **kw):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", *args],
                          capture_output=True, text=True, timeout=timeout, **kw)


def one_line(done, status=2) -> str:
    """The command's one error line (it exited with ``status`` and no traceback)."""
    assert done.returncode == status, (done.returncode, done.stdout, done.stderr)
    assert "Traceback" not in done.stderr
    lines = [line for line in done.stderr.splitlines() if line.startswith("eos: error:")]
    assert len(lines) == 1, done.stderr
    return lines[0]


def spec(path: Path, name="faults", seeds=(0, 1), radii=(25.0, 30.0), max_cycles=60,
         trace=True) -> Path:
    path.write_text(f'name = "{name}"\nseeds = {list(seeds)}\ntrace = {str(trace).lower()}\n'
                    f'[fixed]\nshape = "sphere"\nfinger = 3\nmax_cycles = {max_cycles}\n'
                    f'[axes]\nradius = {list(radii)}\n')
    return path


def digest(path: Path) -> str:
    return hashlib.sha256(path.read_bytes()).hexdigest()


def side_files(path: Path) -> list:
    return sorted(p.name for p in path.parent.iterdir()
                  if p.name.startswith(path.name) and p.name != path.name)


@pytest.fixture(scope="module")
def store(tmp_path_factory) -> Path:
    """A store of four short traced episodes, made by ``eos sweep``; tests use copies."""
    folder = tmp_path_factory.mktemp("store")
    path = folder / "s.sqlite"
    done = eos("sweep", str(spec(folder / "s.toml")), "--store", str(path), "--jobs", "1",
               "--quiet")
    assert done.returncode == 0, done.stderr
    return path


@pytest.fixture
def copy(store, tmp_path) -> Path:
    target = tmp_path / "copy.sqlite"
    shutil.copyfile(store, target)
    return target


def nodes(folder: Path) -> dict:
    """A FIFO and a character device (the null device's numbers) in ``folder``."""
    fifo, dev = folder / "fifo", folder / "chardev"
    os.mknod(fifo, 0o600 | stat.S_IFIFO)
    try:
        os.mknod(dev, 0o600 | stat.S_IFCHR, os.makedev(1, 3))
    except PermissionError:
        pytest.skip("mknod of a device needs root")
    return {"pipe": fifo, "device": dev}


def still(node: Path, kind: str) -> bool:
    mode = os.lstat(node).st_mode
    return stat.S_ISFIFO(mode) if kind == "pipe" else stat.S_ISCHR(mode)


@contextmanager
def tmpfs(folder: Path, size: str):
    folder.mkdir()
    got = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={size}", "tmpfs", str(folder)],
                         capture_output=True, text=True)
    if got.returncode != 0:
        pytest.skip(f"cannot mount a tmpfs here: {got.stderr.strip()}")
    try:
        yield folder
    finally:
        subprocess.run(["umount", "-l", str(folder)], check=False)


# ---------------------------------------------------------------------------
# Output files: never a device or a pipe (D1), unwritable paths first (D17)
# ---------------------------------------------------------------------------


@pytest.mark.parametrize("flag", ["--json", "--csv", "--parquet"])
def test_results_refuse_a_pipe_or_a_device_and_leave_it(store, tmp_path, flag):
    for kind, node in nodes(tmp_path).items():
        line = one_line(eos("results", str(store), flag, str(node)))
        assert flag in line and f"(a {kind})" in line, line
        assert still(node, kind), f"{flag} replaced the {kind}"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["chardev", "fifo"]  # no temporary


def test_learn_out_refuses_a_pipe_or_a_device(store, tmp_path):
    for kind, node in nodes(tmp_path).items():
        line = one_line(eos("learn", str(store), "--out", str(node), "--min-visits", "1"))
        assert "--out" in line and f"(a {kind})" in line, line
        assert still(node, kind)


def test_a_target_that_becomes_a_pipe_during_the_work_is_not_renamed_over(tmp_path):
    from eos_bridge.checks.paths import NotReplaceable, Outputs

    target = tmp_path / "t.json"
    with pytest.raises(NotReplaceable, match="a pipe, not a regular file"):
        with Outputs() as out:
            out.file(target).write_text("new")
            os.mkfifo(target)  # another program's pipe appears before the rename
    assert stat.S_ISFIFO(os.lstat(target).st_mode)
    assert [p.name for p in tmp_path.iterdir()] == ["t.json"]  # the staged file is gone


def test_a_link_to_a_regular_file_is_written_through(tmp_path):
    from eos_bridge.checks.paths import atomic_write

    real = tmp_path / "real.txt"
    real.write_text("old")
    (tmp_path / "link.txt").symlink_to(real)
    atomic_write(tmp_path / "link.txt", "new")
    assert (tmp_path / "link.txt").is_symlink() and real.read_text() == "new"


@pytest.mark.parametrize("args,flag", [
    (["results", "{store}", "--csv", "/proc/x.csv"], "--csv"),
    (["results", "{store}", "--json", "/proc/x.json"], "--json"),
    (["learn", "{store}", "--out", "/proc/x.pl"], "--out"),
    (["learn", "--evaluate", "--quick", "--out", "/proc/x"], "--out"),
])
def test_unwritable_output_paths_are_one_line_before_the_work(store, args, flag):
    line = one_line(eos(*[a.format(store=store) for a in args]))
    assert flag in line and "/proc" in line


def test_learn_evaluate_makes_its_default_out_folder(tmp_path):
    # a fresh clone has no out/: the default --out out/learn is made, not refused; the
    # missing STORE then stops the command (nothing runs), after --out was accepted
    line = one_line(eos("learn", "nosuch.sqlite", "--evaluate", "--quick", cwd=tmp_path))
    assert "STORE nosuch.sqlite" in line and "--out" not in line


# ---------------------------------------------------------------------------
# Reading never writes (D3), works read-only and never waits (D4)
# ---------------------------------------------------------------------------


def test_an_unrelated_database_is_refused_and_left_as_it_was(tmp_path):
    other = tmp_path / "other.db"
    db = sqlite3.connect(other)
    db.execute("CREATE TABLE birds (name TEXT)")
    db.execute("INSERT INTO birds VALUES ('wren')")
    db.commit()
    db.close()
    before = digest(other)
    for args in (["results", str(other)], ["results", str(other), "--json"],
                 ["learn", str(other), "--out", str(tmp_path / "t.pl")],
                 ["sweep", str(spec(tmp_path / "x.toml")), "--store", str(other)]):
        line = one_line(eos(*args))
        assert "not an eos results store" in line and "episodes, traces, meta" in line, line
        assert digest(other) == before and side_files(other) == [], args
    db = sqlite3.connect(f"file:{other}?mode=ro", uri=True)
    assert db.execute("PRAGMA journal_mode").fetchone() == ("delete",)
    db.close()
    assert not (tmp_path / "t.pl").exists()


def test_reading_a_store_changes_no_byte_and_makes_no_file(copy):
    before = digest(copy)
    for args in (["--json"], ["--csv"], []):
        done = eos("results", str(copy), *args)
        assert done.returncode == 0, done.stderr
        assert digest(copy) == before and side_files(copy) == []


def test_results_on_a_read_only_file_system(store, tmp_path):
    with tmpfs(tmp_path / "ro", "1m") as folder:
        shutil.copyfile(store, folder / "s.sqlite")
        shutil.copyfile(store, folder / "wal.sqlite")  # as a writer's crash leaves it: WAL
        db = sqlite3.connect(folder / "wal.sqlite")
        assert db.execute("PRAGMA journal_mode=WAL").fetchone() == ("wal",)
        db.close()
        subprocess.run(["mount", "-o", "remount,ro", str(folder)], check=True)
        for name in ("s.sqlite", "wal.sqlite"):
            done = eos("results", str(folder / name), "--json")
            assert done.returncode == 0, done.stderr
            assert len(done.stdout.splitlines()) == 4
        summary = eos("results", str(folder / "s.sqlite"))
        assert summary.returncode == 0 and "4 episodes" in summary.stdout
        # a sweep needs to write: one line naming the store, no traceback
        line = one_line(eos("sweep", str(spec(tmp_path / "x.toml")), "--store",
                            str(folder / "s.sqlite")))
        assert "--store" in line


def test_results_do_not_wait_for_a_writer(copy):
    writer = Store(copy)
    try:
        writer.db.execute("BEGIN IMMEDIATE")  # another process's write, not committed
        writer.db.execute("UPDATE episodes SET outcome = 'pending'")
        done = eos("results", str(copy), "--json", timeout=30)  # 60 s of busy timeout before
        assert done.returncode == 0, done.stderr
        objects = [json.loads(line) for line in done.stdout.splitlines()]
        assert len(objects) == 4 and all(o["outcome"] != "pending" for o in objects)
    finally:
        writer.db.execute("ROLLBACK")
        writer.close()


# ---------------------------------------------------------------------------
# A damaged store (D5)
# ---------------------------------------------------------------------------


def _garbage_row(path: Path) -> None:
    """One row's params no longer JSON (the record's format intact: quick_check passes)."""
    data = bytearray(path.read_bytes())
    at = data.find(b'{"allow_other_contacts"')
    assert at > 0
    data[at] = ord("#")
    path.write_bytes(bytes(data))


def _corrupt_page(path: Path) -> None:
    """The overflow page that holds the end of the first episode row's result (its
    ``"wall_s"``), overwritten with noise: quick_check fails, the other rows still read."""
    db = sqlite3.connect(path)
    (size,) = db.execute("PRAGMA page_size").fetchone()
    db.close()
    data = bytearray(path.read_bytes())
    start = data.find(b'"wall_s": ') // size * size
    assert start > size
    data[start:start + size] = b"\xa5" * size
    path.write_bytes(bytes(data))


@pytest.mark.parametrize("damage,words", [
    (_garbage_row, "1 of its 4 episode rows do not read whole"),
    (_corrupt_page, "3 of its 4 episode rows are still readable"),
])
def test_a_damaged_store_is_one_line_for_results_sweep_and_learn(copy, tmp_path, damage,
                                                                words):
    damage(copy)
    before = digest(copy)
    for args in (["results", str(copy)], ["results", str(copy), "--json"],
                 ["sweep", str(spec(tmp_path / "s.toml")), "--store", str(copy)],
                 ["learn", str(copy), "--out", str(tmp_path / "t.pl"), "--min-visits", "1"]):
        line = one_line(eos(*args))
        assert "is damaged" in line and words in line and "readable" in line, line
    assert digest(copy) == before  # nothing was written into it
    assert not (tmp_path / "t.pl").exists()


# ---------------------------------------------------------------------------
# A full disk (D6)
# ---------------------------------------------------------------------------


def test_a_full_disk_is_one_line_the_store_stays_sound_and_a_rerun_resumes(tmp_path):
    path = spec(tmp_path / "f.toml", name="full", seeds=range(4))
    with tmpfs(tmp_path / "small", "160k") as folder:
        target = folder / "f.sqlite"
        full = eos("sweep", str(path), "--store", str(target), "--jobs", "1", "--quiet")
        line = one_line(full, status=1)
        got = re.match(r"eos: error: (\d+) of 8 stored; the disk is full", line)
        assert got, line
        k = int(got.group(1))
        assert k < 8
        db = sqlite3.connect(f"file:{target}?mode=ro", uri=True)
        assert db.execute("PRAGMA integrity_check").fetchone() == ("ok",)
        assert db.execute("SELECT COUNT(*) FROM episodes").fetchone() == (k,)
        db.close()
        subprocess.run(["mount", "-o", "remount,size=8m", str(folder)], check=True)
        again = eos("sweep", str(path), "--store", str(target), "--jobs", "1", "--quiet")
        assert again.returncode == 0, again.stderr
        assert f"8 episodes, {8 - k} run now, {k} done before, 0 errors" in again.stdout


# ---------------------------------------------------------------------------
# --where (D15)
# ---------------------------------------------------------------------------


def test_where_checks_names_and_kinds_and_credits_every_sweep(copy, tmp_path):
    # the same four episodes asked for by a second sweep: nothing to run, yet its own
    second = eos("sweep", str(spec(tmp_path / "b.toml", name="second")), "--store",
                 str(copy), "--quiet")
    assert second.returncode == 0 and "0 run now, 4 done before" in second.stdout
    shown = eos("results", str(copy), "--where", "sweep=second", "--json")
    assert shown.returncode == 0, shown.stderr
    objects = [json.loads(line) for line in shown.stdout.splitlines()]
    assert len(objects) == 4 and all(o["sweeps"] == ["faults", "second"] for o in objects)
    summary = eos("results", str(copy))
    assert re.search(r"second\s+\S+ \(this eos\)\s+done", summary.stdout), summary.stdout
    assert re.search(r"faults\s+\S+ \(this eos\)\s+done", summary.stdout)
    # an older model's row is shown as such, in a group of its own
    with Store(copy) as st:
        (row,) = st.rows(where={"radius": 30.0, "seed": 1})
        st.put("old-model-key", sweep="faults", kind="episode", params=row["params"], seed=1,
               model="0.0.9+0123456789ab", status="done", result=row["result"])
    summary = eos("results", str(copy))
    assert "5 episodes, of 2 model versions" in summary.stdout
    assert re.search(r"faults\s+0\.0\.9\+0123456789ab\s+done\s+\S+\s+1$", summary.stdout, re.M)
    # a value of the wrong kind, an unknown name: one line naming it
    line = one_line(eos("results", str(copy), "--where", "seed=true"))
    assert "seed is a number" in line
    line = one_line(eos("results", str(copy), "--where", "nosuch=1"))
    assert "'nosuch'" in line and "radius" in line
    seed1 = eos("results", str(copy), "--where", "seed=1", "--json")
    assert len(seed1.stdout.splitlines()) == 3
    pos = eos("results", str(copy), "--where", "position=1", "--json")  # stored as "1"
    assert len(pos.stdout.splitlines()) == 5


# ---------------------------------------------------------------------------
# The store's path (D16)
# ---------------------------------------------------------------------------


def test_a_store_that_is_a_pipe_or_a_device_is_refused_before_sqlite_opens_it(tmp_path):
    path = spec(tmp_path / "s.toml")
    for kind, node in nodes(tmp_path).items():
        line = one_line(eos("sweep", str(path), "--store", str(node), timeout=60))
        assert "--store" in line and f"is a {kind}, not a store file" in line, line
        assert "STORE" in one_line(eos("results", str(node), timeout=60))
        assert still(node, kind)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["chardev", "fifo", "s.toml"]


# ---------------------------------------------------------------------------
# Two sweeps at once: each episode runs once
# ---------------------------------------------------------------------------


def test_two_sweeps_at_once_share_the_work(tmp_path):
    path = spec(tmp_path / "c.toml", name="twice", seeds=range(3), max_cycles=400, trace=False)
    target = tmp_path / "c.sqlite"
    procs = [subprocess.Popen([sys.executable, "-m", "eos_bridge.cli", "sweep", str(path),
                               "--store", str(target), "--jobs", "1", "--quiet"],
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
             for _ in range(2)]
    outs = [p.communicate(timeout=300) for p in procs]
    assert all(p.returncode == 0 for p in procs), outs
    ran = [int(re.search(r"(\d+) run now", out).group(1)) for out, _ in outs]
    assert sum(ran) == 6, outs  # each episode once, whichever sweep ran it
    db = sqlite3.connect(target)
    assert db.execute("SELECT COUNT(*) FROM episodes").fetchone() == (6,)
    assert db.execute("SELECT COUNT(*) FROM claims").fetchone() == (0,)
    db.close()


def test_a_claim_of_a_live_process_holds_and_of_a_dead_one_is_taken_over(tmp_path):
    dead = subprocess.Popen([sys.executable, "-c", "pass"])
    dead.wait()  # reaped: its pid names no process now
    path = tmp_path / "c.sqlite"
    # another live process claims 'live' through its own Store and holds it until told
    holder = subprocess.Popen(
        [sys.executable, "-c", "import sys\nfrom eos_bridge.experiments.store import Store\n"
         f"with Store({str(path)!r}) as st:\n"
         "    assert st.claim('live') is None\n    print('held', flush=True)\n"
         "    sys.stdin.read()\n"],
        stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline() == "held\n"
        with Store(path) as st:
            (host,) = st.db.execute("SELECT host FROM claims WHERE key = 'live'").fetchone()
            st.db.execute("INSERT INTO claims VALUES ('gone', ?, ?, '12345', 0)",
                          (host, dead.pid))
            st.db.execute("INSERT INTO claims VALUES ('reused', ?, ?, 'another start', 0)",
                          (host, holder.pid))  # a live pid, but not the start that claimed
            assert st.claim("live") == f"pid {holder.pid} on {host}"
            assert st.claim("gone") is None and st.claim("reused") is None
            assert st.claim("new") is None and st.claim("new") is None  # one's own: again
            st.put("new", sweep="s", kind="episode", params={}, seed=0, model="m",
                   status="done", result={"outcome": "x"})
            st.release()
            assert st.db.execute("SELECT key FROM claims").fetchall() == [("live",)]
    finally:
        holder.communicate(timeout=60)
    assert holder.returncode == 0
