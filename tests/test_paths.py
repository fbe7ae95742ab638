"""Issue 9, defect 3: output paths checked before the work, outputs written atomically."""

from __future__ import annotations

import errno
from pathlib import Path

import pytest

from eos_bridge import cli
from eos_bridge.checks.limits import ArgumentError
from eos_bridge.checks.paths import (Outputs, atomic_open, atomic_write, check_writable_dir,
                              check_writable_file, write_into)


def _listing(folder: Path) -> list:
    return sorted(str(p.relative_to(folder)) for p in folder.rglob("*"))


# --- the checks -------------------------------------------------------------------------


@pytest.mark.parametrize("target,needle", [
    ("/dev/full", "regular file"),
    ("/dev/null", "regular file"),
    ("/sys/eos-trace.jsonl", "cannot be written"),
    ("/proc/eos-trace.jsonl", "cannot be written"),
    ("FILE/t.jsonl", "FILE is not one"),
    ("FILE/a/b/t.jsonl", "FILE is not one"),
    ("DIR", "got the directory"),
    ("missing/t.jsonl", "needs an existing directory"),
    ("", "empty value"),
])
def test_check_writable_file_refuses(tmp_path, monkeypatch, target, needle):
    (tmp_path / "FILE").write_text("x")
    (tmp_path / "DIR").mkdir()
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ArgumentError) as info:
        check_writable_file("--trace", target)
    assert info.value.argument == "trace" and needle in info.value.reason
    assert _listing(tmp_path) == ["DIR", "FILE"]  # the probe left nothing


@pytest.mark.parametrize("target,parents,needle", [
    ("/dev/full", False, "got the file"),
    ("/sys/eos-out", True, "cannot be written"),
    ("FILE", False, "got the file"),
    ("FILE/sub", False, "FILE is not one"),
    ("FILE/a/b", True, "FILE is not one"),
    ("missing/figs", False, "needs an existing directory"),
    ("", False, "empty value"),
])
def test_check_writable_dir_refuses(tmp_path, monkeypatch, target, parents, needle):
    (tmp_path / "FILE").write_text("x")
    monkeypatch.chdir(tmp_path)
    with pytest.raises(ArgumentError) as info:
        check_writable_dir("--out", target, parents=parents)
    assert info.value.argument == "out" and needle in info.value.reason
    assert _listing(tmp_path) == ["FILE"]


def test_checks_accept_what_can_be_written(tmp_path):
    assert check_writable_file("--trace", tmp_path / "t.jsonl") == tmp_path / "t.jsonl"
    (tmp_path / "old.jsonl").write_text("old")
    check_writable_file("--trace", tmp_path / "old.jsonl")  # replaced later, atomically
    check_writable_dir("--plot", tmp_path / "figs")
    check_writable_dir("--out", tmp_path / "a" / "b" / "c", parents=True)
    check_writable_dir("--plot", tmp_path)
    assert _listing(tmp_path) == ["old.jsonl"]  # nothing made


# --- atomic writes ----------------------------------------------------------------------


def test_atomic_write_replaces_whole(tmp_path):
    target = tmp_path / "r.json"
    target.write_text("old")
    atomic_write(target, "new")
    assert target.read_text() == "new" and _listing(tmp_path) == ["r.json"]
    atomic_write(tmp_path / "b.bin", b"\x00\x01")
    assert (tmp_path / "b.bin").read_bytes() == b"\x00\x01"
    assert oct(target.stat().st_mode & 0o777) != oct(0o600)  # not mkstemp's private mode


def test_a_crash_while_writing_leaves_the_old_file(tmp_path):
    target = tmp_path / "r.json"
    target.write_text("old")
    with pytest.raises(OSError):
        with atomic_open(target) as out:
            out.write("half of the new")
            raise OSError(errno.ENOSPC, "No space left on device")
    assert target.read_text() == "old" and _listing(tmp_path) == ["r.json"]


def test_a_set_appears_whole_or_not_at_all(tmp_path):
    (tmp_path / "figs").mkdir()
    (tmp_path / "figs" / "profile.png").write_bytes(b"old")
    with pytest.raises(KeyboardInterrupt):
        with Outputs() as out:
            out.file(tmp_path / "t.jsonl").write_text("trace")
            stage = out.directory(tmp_path / "figs")
            (stage / "profile.png").write_bytes(b"new")
            out.file(tmp_path / "new" / "deep" / "x.json").write_text("{}")
            raise KeyboardInterrupt  # a Ctrl-C half-way
    assert _listing(tmp_path) == ["figs", "figs/profile.png"]  # folders made are gone too
    assert (tmp_path / "figs" / "profile.png").read_bytes() == b"old"
    with Outputs() as out:
        out.file(tmp_path / "t.jsonl").write_text("trace")
        stage = out.directory(tmp_path / "figs")
        (stage / "profile.png").write_bytes(b"new")
        (stage / "snapshot.png").write_bytes(b"new")
    assert _listing(tmp_path) == ["figs", "figs/profile.png", "figs/snapshot.png", "t.jsonl"]
    assert (tmp_path / "figs" / "profile.png").read_bytes() == b"new"


def test_a_staged_subfolder_replaces_its_namesake_whole(tmp_path):
    """A report folder: its figure subfolder is one run's set, never old and new mixed."""
    old = tmp_path / "rep" / "behaviour"
    old.mkdir(parents=True)
    (old / "snapshot_cycle9.png").write_bytes(b"old")
    (old / "profile.png").write_bytes(b"old")
    (tmp_path / "rep" / "store.sqlite").write_bytes(b"kept")
    with pytest.raises(KeyboardInterrupt):
        with Outputs() as out:
            stage = out.directory(tmp_path / "rep")
            (stage / "behaviour").mkdir()
            (stage / "behaviour" / "profile.png").write_bytes(b"new")
            raise KeyboardInterrupt
    assert _listing(tmp_path) == ["rep", "rep/behaviour", "rep/behaviour/profile.png",
                                  "rep/behaviour/snapshot_cycle9.png", "rep/store.sqlite"]
    with Outputs() as out:
        stage = out.directory(tmp_path / "rep")
        (stage / "behaviour").mkdir()
        (stage / "behaviour" / "profile.png").write_bytes(b"new")
        (stage / "behaviour" / "snapshot_cycle5.png").write_bytes(b"new")
        (stage / "report.md").write_text("new")
    assert _listing(tmp_path) == ["rep", "rep/behaviour", "rep/behaviour/profile.png",
                                  "rep/behaviour/snapshot_cycle5.png", "rep/report.md",
                                  "rep/store.sqlite"]  # the stale snapshot went with its set
    assert (old / "profile.png").read_bytes() == b"new"
    assert (tmp_path / "rep" / "store.sqlite").read_bytes() == b"kept"


def test_write_into_a_new_folder_leaves_none_on_failure(tmp_path):
    def draw(stage):
        (stage / "profile.png").write_bytes(b"png")
        raise OSError(errno.ENOSPC, "No space left on device")

    with pytest.raises(OSError):
        write_into(tmp_path / "figs", draw)
    assert _listing(tmp_path) == []

    def draw_two(stage):
        (stage / "a.png").write_bytes(b"a")
        (stage / "b.png").write_bytes(b"b")
        return [stage / "a.png", stage / "b.png"]

    assert write_into(tmp_path / "figs", draw_two) == [tmp_path / "figs" / "a.png",
                                                       tmp_path / "figs" / "b.png"]
    assert _listing(tmp_path) == ["figs", "figs/a.png", "figs/b.png"]


def test_eos_run_leaves_no_trace_without_its_figures(tmp_path, monkeypatch, capsys, eng):
    """A figure that fails to write: neither the trace nor any figure is left, one line, 1."""
    import eos_bridge.cli._main

    def failing(episode, directory):
        (Path(directory) / "profile.png").write_bytes(b"half")
        raise OSError(errno.ENOSPC, "No space left on device")

    monkeypatch.setattr(eos_bridge.cli._main, "plot_episode", failing)  # where eos run calls it
    trace, figs = tmp_path / "t.jsonl", tmp_path / "figs"
    status = cli.main(["run", "--max-cycles", "5", "--trace", str(trace), "--plot", str(figs)])
    out, err = capsys.readouterr()
    assert status == 1 and out == ""
    assert err.splitlines() == ["eos: error: could not write the outputs (No space left on "
                                "device); nothing was written"]
    assert _listing(tmp_path) == []


def test_eos_run_writes_trace_and_figures(tmp_path, capsys, eng):
    trace, figs = tmp_path / "t.jsonl", tmp_path / "figs"
    assert cli.main(["run", "--max-cycles", "5", "--trace", str(trace), "--plot", str(figs)]) == 0
    out = capsys.readouterr().out
    assert len(trace.read_text().splitlines()) == 5
    pngs = sorted(p.name for p in figs.iterdir())
    assert "profile.png" in pngs and all(f"figure: {figs / name}" in out for name in pngs)
    assert not [p for p in tmp_path.rglob(".*")]  # no temporary left behind
