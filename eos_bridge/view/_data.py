"""What a viewer page shows of a hand episode, as one compact JSON-ready document.

:func:`hand_document` turns trace entries (``eos run --trace`` lines, or
``Episode.trace``) into columns: one value per shown cycle, repeated values
(a finger's pose, the objects, the ratings) kept once in a table and referred
to by index.  The links are drawn from joint positions computed here with the
project's own kinematics (:func:`eos_bridge.sim.fingertip`), and the grasp
triangle's angles with :func:`eos_bridge.sim.grasp_triangle`; the page only
draws.
"""

from __future__ import annotations

import json
import math
from typing import Optional

from .. import sim
from ..plot.episode import PROFILE_ROWS, trace_object_term

__all__ = ["TraceError", "check_entries", "hand_document", "DIGITS"]

#: Decimals kept of a coordinate on the page (the scene's unit is about a
#: millimetre: 0.01 is far below a pixel).
DIGITS = 2

#: Decimals kept of a rating or sub-rating (the page shows four).
RATING_DIGITS = 6

_REQUIRED = ("cycle", "stage", "agent", "wrist", "angles")


class TraceError(ValueError):
    """The input is not a trace of hand episodes; the message says where and why."""


def check_entries(entries, where: str = "trace") -> list:
    """``entries`` as a list of trace entries, or :class:`TraceError` naming the first bad one."""
    if not isinstance(entries, list) or not entries:
        raise TraceError(f"{where} holds no cycle entries")
    for i, entry in enumerate(entries):
        if not isinstance(entry, dict):
            raise TraceError(f"{where}: entry {i + 1} is not a JSON object")
        missing = [k for k in _REQUIRED if k not in entry]
        if missing:
            raise TraceError(f"{where}: entry {i + 1} is not a cycle of a hand episode "
                             f"(no {', '.join(missing)})")
        if not isinstance(entry["cycle"], int) or isinstance(entry["cycle"], bool):
            raise TraceError(f"{where}: entry {i + 1} has a cycle that is not an integer")
        if i and entry["cycle"] <= entries[i - 1]["cycle"]:
            raise TraceError(f"{where}: entry {i + 1} (cycle {entry['cycle']}) does not "
                             f"follow cycle {entries[i - 1]['cycle']}")
        angles = entry["angles"]
        if not isinstance(angles, dict) or any(str(f) not in angles for f in (1, 2, 3)):
            raise TraceError(f"{where}: entry {i + 1} lacks the three fingers' angles")
    return entries


class _Table:
    """Distinct values, each kept once; :meth:`index` gives a value's row."""

    def __init__(self) -> None:
        self.rows: list = []
        self._seen: dict = {}

    def index(self, value) -> int:
        key = json.dumps(value, separators=(",", ":"))
        row = self._seen.get(key)
        if row is None:
            row = self._seen[key] = len(self.rows)
            self.rows.append(value)
        return row


def _r(value: float, digits: int = DIGITS) -> float:
    out = round(float(value), digits)
    return 0.0 if out == 0 else out  # no "-0" on the page


def _point(p) -> list:
    return [_r(v) for v in p]


def _object(obj) -> Optional[dict]:
    """A true object term as the page draws it (sphere or finite cylinder)."""
    try:
        s = sim._parse_object(trace_object_term(obj))  # the package's own parser, as plot.py draws
    except (TypeError, ValueError):
        return None
    if s.axis < 0:
        return {"kind": "sphere", "c": _point(s.centre), "r": _r(s.radius)}
    return {"kind": "cylinder", "c": _point(s.centre), "r": _r(s.radius), "axis": s.axis,
            "lo": _r(s.lo), "hi": _r(s.hi)}


def _estimate(shape) -> Optional[dict]:
    """An estimated shape (``{"shape", "params", "confidence"}``) as the page draws it.

    An estimated cylinder has no length (Equations (8) give its axis and radius):
    it is drawn three radii long about its centre.
    """
    if not isinstance(shape, dict):
        return None
    params = shape.get("params") or []
    kind = shape.get("shape")
    try:
        centre = [float(v) for v in params[:3]]
        radius = float(params[3])
    except (TypeError, ValueError, IndexError):
        return None
    out = {"kind": kind, "c": _point(centre), "r": _r(radius),
           "conf": _r(shape.get("confidence") or 0.0, 3)}
    if kind == "cylinder":
        axis = "xyz".index(params[4]) if len(params) > 4 and params[4] in ("x", "y", "z") else 2
        out.update(axis=axis, lo=_r(centre[axis] - 1.5 * radius),
                   hi=_r(centre[axis] + 1.5 * radius))
    elif kind != "sphere":
        return None
    return out


def _contacts(entry) -> list:
    """``[finger, link, x, y, z]`` for every contact point of the cycle."""
    out = []
    for finger in (1, 2, 3):
        status = (entry.get("contacts") or {}).get(str(finger))
        if not isinstance(status, list):
            continue
        for link, points in enumerate(status[1:4], start=1):
            for item in points or []:
                if isinstance(item, list) and len(item) == 2 and isinstance(item[1], list):
                    out.append([finger, link, *_point(item[1])])
    return out


def _pose(finger: int, entry):
    """The finger's joints (link-1 origin, joint 2, joint 3, tip), by the package's kinematics."""
    return sim.fingertip(finger, entry["wrist"], entry["angles"][str(finger)])


def _triangle(tips) -> Optional[list]:
    """The grasp triangle's angles at fingertips 1, 2, 3, or None if they are collinear."""
    try:
        return [_r(a, 1) for a in sim.grasp_triangle(*tips)]
    except ValueError:
        return None


def _ratings_row(entry, agents: list) -> list:
    ratings = entry.get("ratings") or {}
    return [[agents.index(a), _r(r, RATING_DIGITS)] for a, r in ratings.items() if a in agents]


def _subratings_row(entry, agents: list):
    subs = entry.get("subratings")
    if not isinstance(subs, dict):
        return None
    row = []
    for agent in agents:
        pair = subs.get(agent)
        if isinstance(pair, list) and len(pair) == 2 and all(
                isinstance(v, (int, float)) for v in pair):
            row.append([_r(pair[0], RATING_DIGITS), _r(pair[1], RATING_DIGITS)])
        else:
            row.append(None)
    return row


def _changed(before, after) -> list:
    """What differs between two entries' end-of-cycle states, as the trace shows it."""
    out = []
    if before is None:
        return out
    if before.get("wrist") != after.get("wrist"):
        out.append("wrist_coord")
    for f in (1, 2, 3):
        if before["angles"].get(str(f)) != after["angles"].get(str(f)):
            out.append(f"f{f}_angles")
    if "estimated" in after and before.get("estimated") != after.get("estimated"):
        out.append("est_shape")
    if before.get("objects") != after.get("objects"):
        out.append("env (the objects moved)")
    return out


def _sub_changes(now, following) -> list:
    """The sub-ratings that changed during a cycle: its own against the next cycle's."""
    if not isinstance(now, dict) or not isinstance(following, dict):
        return []
    out = []
    for agent in now:
        a, b = now.get(agent), following.get(agent)
        if a is not None and b is not None and a != b:
            if a[0] != b[0]:
                out.append(f"{agent}:default")
            if a[1] != b[1]:
                out.append(f"{agent}:opportunistic")
    return out


def stride_for(count: int, max_frames: Optional[int]) -> int:
    """Every how many cycles a frame is kept so that at most ``max_frames`` are."""
    if not max_frames or count <= max_frames:
        return 1
    return math.ceil(count / max_frames)


def hand_document(entries: list, *, title: str = "EOS episode", config: Optional[dict] = None,
                  objects=None, stride: int = 1) -> dict:
    """The page's data for a hand episode.

    Parameters
    ----------
    entries : list of dict
        Trace entries (checked with :func:`check_entries`).
    title : str
    config : dict, optional
        The run's ``config`` (weights, scene), when known (an :class:`Episode`).
    objects : list, optional
        Object terms for entries without ``objects``.
    stride : int
        Keep every ``stride``-th cycle as a frame (with the first, the last and
        the first of each stage); the execution profile keeps every cycle.

    Returns
    -------
    dict
        JSON-ready; the page's script reads it (``_page.py``).
    """
    entries = check_entries(entries)
    extra = [e["agent"] for e in entries if e["agent"] not in PROFILE_ROWS]
    for e in entries:
        extra += [a for a in (e.get("ratings") or {}) if a not in PROFILE_ROWS]
        extra += [a for a in (e.get("subratings") or {}) if a not in PROFILE_ROWS]
    agents = list(PROFILE_ROWS) + [a for a in dict.fromkeys(extra) if a != "none"]
    if any(e["agent"] == "none" for e in entries):  # a cycle in which no agent passed pre
        agents.append("none")
    stages = list(dict.fromkeys(str(e["stage"]) for e in entries))
    keep = set(range(0, len(entries), max(1, int(stride))))
    keep.add(len(entries) - 1)
    for i in range(1, len(entries)):
        if entries[i]["stage"] != entries[i - 1]["stage"]:
            keep.add(i)
    shown = sorted(keep)

    poses, objs, ests, contacts, ratings, subs = (_Table() for _ in range(6))
    cols = {k: [] for k in ("cycle", "stage", "agent", "changes", "wrist", "pose", "objects",
                            "estimated", "contacts", "tips", "ratings", "subratings",
                            "triangle", "changed")}
    lo = [math.inf] * 3
    hi = [-math.inf] * 3
    has_sub = any(isinstance(e.get("subratings"), dict) for e in entries)
    has_est = any("estimated" in e for e in entries)
    for i in shown:
        entry = entries[i]
        pose_rows, tips = [], []
        for f in (1, 2, 3):
            joints = _pose(f, entry)
            tips.append(joints[3])
            pose_rows.append(poses.index([_point(p) for p in joints]))
            for p in joints:
                for k in range(3):
                    lo[k], hi[k] = min(lo[k], p[k]), max(hi[k], p[k])
        terms = entry.get("objects")
        if terms is None:
            terms = objects or []
        drawn = [d for d in (_object(o) for o in terms) if d is not None]
        for d in drawn:
            span = [d["r"]] * 3
            for k in range(3):
                if d["kind"] == "cylinder" and k == d["axis"]:
                    lo[k], hi[k] = min(lo[k], d["lo"]), max(hi[k], d["hi"])
                else:
                    lo[k], hi[k] = min(lo[k], d["c"][k] - span[k]), max(hi[k], d["c"][k] + span[k])
        w = entry["wrist"]
        r = sim.WRIST_RADIUS  # the wrist square, drawn about its centre in y and z
        for k, half_side in ((0, 0.0), (1, r), (2, r)):
            lo[k], hi[k] = min(lo[k], w[k] - half_side), max(hi[k], w[k] + half_side)
        est = [d for d in (_estimate(s) for s in entry.get("estimated") or []) if d is not None]
        cols["cycle"].append(entry["cycle"])
        cols["stage"].append(stages.index(str(entry["stage"])))
        cols["agent"].append(agents.index(entry["agent"]) if entry["agent"] in agents else -1)
        cols["changes"].append(entry.get("changes"))
        cols["wrist"].append(_point(w))
        cols["pose"].append(pose_rows)
        cols["objects"].append(objs.index(drawn))
        cols["estimated"].append(ests.index(est))
        cols["contacts"].append(contacts.index(_contacts(entry)))
        tip_values = entry.get("tips") or {}
        cols["tips"].append([tip_values.get(str(f)) for f in (1, 2, 3)])
        cols["ratings"].append(ratings.index(_ratings_row(entry, agents)))
        row = _subratings_row(entry, agents)
        cols["subratings"].append(-1 if row is None else subs.index(row))
        cols["triangle"].append(_triangle(tips) if entry["stage"] == "grasp" else None)
        following = entries[i + 1] if i + 1 < len(entries) else None
        changed = _changed(entries[i - 1] if i else None, entry)
        if following is not None:
            changed += _sub_changes(entry.get("subratings"), following.get("subratings"))
        cols["changed"].append(changed)
    profile_rows = [agents.index(e["agent"]) if e["agent"] in agents else -1 for e in entries]
    boundary = None
    for before, after in zip(entries, entries[1:]):
        if before["stage"] != after["stage"]:
            boundary = (before["cycle"] + after["cycle"]) / 2.0
            break
    centre = [(a + b) / 2.0 for a, b in zip(lo, hi)]
    half = max(max(b - a for a, b in zip(lo, hi)) / 2.0 * 1.08, 1.0)
    config = config or {}
    weights = config.get("weights")
    return {
        "kind": "hand",
        "title": title,
        "agents": agents,
        "stages": stages,
        "weights": weights,
        "has_subratings": has_sub,
        "has_estimated": has_est,
        "cycles_total": len(entries),
        "frames_shown": len(shown),
        "stride": max(1, int(stride)),
        "profile": {"cycle": [e["cycle"] for e in entries], "row": profile_rows,
                    "boundary": boundary},
        "range": [[_r(c - half), _r(c + half)] for c in centre],
        "wrist_radius": sim.WRIST_RADIUS,
        "frames": cols,
        "tables": {"pose": poses.rows, "objects": objs.rows, "estimated": ests.rows,
                   "contacts": contacts.rows, "ratings": ratings.rows,
                   "subratings": subs.rows},
    }
