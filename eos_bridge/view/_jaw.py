"""What a viewer page shows of a jaw-gripper run (thesis Chapter 6), in 2D.

:func:`jaw_document` turns a :class:`eos_bridge.jaw.gripper.JawRun` into the page's
columns: per shown cycle the acting disc, its rotary angle, which of its pins
touch an edge or the face, and every disc's rating; the face's polygon and each
disc's pins once.  The pins are placed on the page from their ``[phi, d]`` and
the rotary angle, as :func:`eos_bridge.jaw.gripper._pin_points` places them.
"""

from __future__ import annotations

from ..jaw.gripper import disc_radius, mirror_edges
from ._data import _r, _Table

__all__ = ["jaw_document"]


def _pin_index(pins: list, pin) -> int:
    for k, p in enumerate(pins):
        if list(p) == list(pin):
            return k
    return -1


def jaw_document(run, *, stride: int = 1, title: str = "") -> dict:
    """The page's data for one jaw EOS run (a :class:`eos_bridge.jaw.gripper.JawRun`)."""
    trace = run.trace
    discs = sorted(run.config["jaw_pins"], key=lambda k: k[-1])
    agents = [d[len("config"):] for d in discs]
    pins = [[[_r(v, 3) for v in p] for p in run.config["jaw_pins"][d]] for d in discs]
    keep = set(range(0, len(trace), max(1, int(stride))))
    keep.add(len(trace) - 1)
    for i in range(1, len(trace)):
        if trace[i]["disc"] != trace[i - 1]["disc"] or trace[i]["action"] != "run":
            keep.add(i)
    shown = sorted(keep)
    contacts, ratings = _Table(), _Table()
    cols = {k: [] for k in ("cycle", "action", "agent", "disc", "angle", "contacts", "ratings",
                            "changes", "changed", "summary")}
    for i in shown:
        entry = trace[i]
        disc = agents.index(entry["disc"])
        own = pins[disc]
        edge = sorted({_pin_index(own, c["pin"]) for c in entry["contacts"]["edge"]})
        face = sorted({_pin_index(own, c["pin"]) for c in entry["contacts"]["face"]})
        cols["cycle"].append(entry["cycle"])
        cols["action"].append(entry["action"])
        cols["agent"].append(disc)
        cols["disc"].append(disc)
        cols["angle"].append(_r(entry["rotary_angle"], 2))
        cols["contacts"].append(contacts.index({"edge": edge, "face": face}))
        cols["ratings"].append(ratings.index(
            [[agents.index(a), _r(v, 6)] for a, v in entry["ratings"].items() if a in agents]))
        cols["changes"].append(None)
        cols["changed"].append(["rotary_angle"] if entry["action"] == "run" else
                               [f"disc {entry['disc']} dropped"])
        cols["summary"].append(f"{len(edge)} edge, {len(face)} face contacts")
    edges = run.edges if run.side == "left" else mirror_edges(run.edges)
    face_pts = [[_r(e[0][0], 4), _r(e[0][1], 4)] for e in edges] + \
        [[_r(edges[0][0][0], 4), _r(edges[0][0][1], 4)]]
    radius = disc_radius(run.config)
    lim = max(3.0, max(abs(v) for e in edges for p in e for v in p) + 0.3, radius + 0.2)
    verdict = "grasp" if run.success else run.outcome
    return {
        "kind": "jaw",
        "title": title or f"jaw gripper on {run.face} ({run.side} disc): {verdict} after "
                          f"{run.cycles} cycles, discs {', '.join(run.discs_tried)}",
        "agents": agents,
        "stages": [],
        "weights": run.config.get("weights"),
        "sub_note": "The jaw's trace records each disc's rating (Equation 2), not its "
                    "sub-ratings; the discs not rated are those whose pre-condition failed "
                    "(dropped).",
        "has_subratings": False,
        "cycles_total": len(trace),
        "frames_shown": len(shown),
        "stride": max(1, int(stride)),
        "profile": {"cycle": [e["cycle"] for e in trace],
                    "row": [agents.index(e["disc"]) for e in trace], "boundary": None},
        "range": [-lim, lim],
        "radius": radius,
        "face": face_pts,
        "frames": cols,
        "tables": {"pins": pins, "contacts": contacts.rows, "ratings": ratings.rows},
    }
