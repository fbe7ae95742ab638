"""eos_bridge.plot.episode on synthetic traces: the data behind each figure, and the files."""

from types import SimpleNamespace

import pytest

from eos_bridge.plot import episode as plot
from eos_bridge.plot.episode import PROFILE_ROWS

PNG = b"\x89PNG\r\n\x1a\n"
SPHERE = ["sphere", [150.0, 0.0, -40.0, 30.0]]
CYL_DICT = {"shape": "cyl", "params": [150.0, 0.0, 0.0, 10.0, -80.0, 0.0], "axis": "z"}


def synthetic_trace():
    """3 shape-description patterns, shape matching, then a grasp stage (23 cycles)."""
    agents = ["ep1", "post_shape", "ep1_set"] * 3                           # cycles 1-9
    agents += ["orientation", "ep3", "finger1", "finger2", "finger3", "wrist",
               "finger1", "ep3", "ep1", "post_shape"]                       # cycles 10-19
    grasp = ["finger1", "wrist", "tip", "end"]                             # cycles 20-23
    trace = []
    for i, agent in enumerate(agents + grasp, start=1):
        stage = "info" if i <= len(agents) else "grasp"
        closing = min(i, 19) * 3.0
        angles = {"1": [0.0, 360.0 - closing, 360.0], "2": [0.0, 360.0 - closing, 360.0],
                  "3": [0.0, closing, 0.0]}
        trace.append({"cycle": i, "stage": stage, "agent": agent, "ratings": {agent: 0.7},
                      "wrist": [0.5 * i, 0.0, 0.0], "angles": angles, "contacts": {},
                      "objects": [SPHERE, CYL_DICT] if i % 2 else [SPHERE]})
    return trace


def assert_png(path, min_bytes=5000):
    data = path.read_bytes()
    assert data[:8] == PNG and len(data) > min_bytes


# ---------------------------------------------------------------------------
# Data preparation
# ---------------------------------------------------------------------------


def test_one_mark_per_cycle_in_its_agents_row():
    trace = synthetic_trace()
    marks = plot.profile_marks(trace)
    assert len(marks.cycles) == len(marks.rows) == len(trace)
    assert marks.cycles == [e["cycle"] for e in trace]
    assert [PROFILE_ROWS[r] for r in marks.rows] == [e["agent"] for e in trace]
    assert marks.boundary == 19.5 and marks.span == (1, 23)


def test_rows_are_figure_24s_order():
    assert PROFILE_ROWS == ("ep1", "post_shape", "ep1_set", "ep3", "orientation", "finger1",
                            "finger2", "finger3", "wrist", "tip", "end")


def test_selecting_a_stage_or_a_range():
    trace = synthetic_trace()
    info = plot.profile_marks(trace, "info")
    assert len(info.cycles) == 19 and info.boundary is None
    grasp = plot.profile_marks(trace, "grasp")
    assert grasp.cycles == [20, 21, 22, 23]
    window = plot.profile_marks(trace, (18, 21))
    assert window.cycles == [18, 19, 20, 21] and window.boundary == 19.5


def test_an_unknown_agent_is_an_error():
    trace = synthetic_trace()
    trace[4]["agent"] = "mystery"
    with pytest.raises(ValueError, match="mystery"):
        plot.profile_marks(trace)
    with pytest.raises(ValueError, match="cycles"):
        plot.profile_marks(synthetic_trace(), cycles=5)
    with pytest.raises(ValueError, match="trace"):
        plot.profile_marks([{"agent": "ep1"}])


def test_snapshot_cycles_are_where_stage_or_subgoal_changes():
    # Figures 25 and 28: the first cycle, the start of shape matching, the stage
    # change, the last cycle.
    assert plot.snapshot_cycles(synthetic_trace()) == [
        (1, "start"), (10, "shape matching"), (19, "end of info"), (20, "grasp"), (23, "end")]
    assert plot.snapshot_cycles([]) == []


# ---------------------------------------------------------------------------
# Files
# ---------------------------------------------------------------------------


def test_execution_profile_is_a_png(tmp_path):
    path = plot.execution_profile(synthetic_trace(), tmp_path / "p.png", title="test")
    assert path == tmp_path / "p.png"
    assert_png(path)


def test_snapshots_are_pngs(tmp_path):
    paths = plot.snapshots(synthetic_trace(), tmp_path / "snaps")
    assert [p.name for p in paths] == [f"snapshot_cycle{c:04d}.png" for c in (1, 10, 19, 20, 23)]
    for p in paths:
        assert_png(p, 10000)


def test_plot_episode_writes_profiles_and_snapshots(tmp_path):
    episode = SimpleNamespace(trace=synthetic_trace(), objects=[SPHERE])
    paths = plot.plot_episode(episode, tmp_path / "out")
    names = [p.name for p in paths]
    assert names[:3] == ["profile.png", "profile_info.png", "profile_grasp.png"]
    assert len(names) == 3 + 5
    for p in paths:
        assert_png(p)


def test_entries_without_objects_use_the_episodes(tmp_path):
    trace = synthetic_trace()
    for entry in trace:
        del entry["objects"]
    paths = plot.snapshots(trace, tmp_path, objects=[SPHERE])
    assert len(paths) == 5


def test_contact_map_figure(tmp_path):
    path = plot.contact_map_figure(tmp_path / "map.png")
    assert_png(path, 20000)
