"""jaw_face.py: a jaw-gripper face of your own, run by the jaw gripper's EOS.

    .venv/bin/python examples/jaw_face.py [--out DIR]

What it shows: adding a face to the jaw gripper (Chapter 6) from outside the package.
The face is a kite, the semi-regular shape of Listing 25 and Figure 54, with
sizes of our own: corners (0, -2.8), (2.2, 0), (0, 1.5), (-2.2, 0), counter-clockwise
round the disc's centre.  :func:`eos_bridge.jaw.faces.face_from_vertices` makes Listing 25's
edge list and ``object:shape`` of it (Section 6.2.1: semi-regular, as it is symmetric
with sides of two lengths; 4 sides, even), and :func:`eos_bridge.jaw.gripper.run_jaw` runs the
EOS of Section 6.2 on it: the discs' agents rate themselves by Tables 13 and 14 and
turn until the goal of 2 edge and 1 face contacts.  A vertex list that goes round
clockwise is refused with a message naming ``vertices``.  The figure, like Figures
57-65, goes into ``DIR/jaw-kite.png``.

What it prints:

    face kite: shape [1, 'even'] (semi-regular, even), 4 edges
    outcome: grasp after 250 cycles, discs tried A, C
    goal: disc C at 209.3 deg, 2 edge contacts on 2 edges, 2 face contacts
    clockwise: vertices must go round the face counter-clockwise (Listing 25), ...
    figure: DIR/jaw-kite.png

Its own check (an AssertionError, exit status 1): the shape is [1, 'even'], the run
reaches the goal (at least 2 edge contacts on 2 different edges and 1 face contact),
disc A is tried first (the highest default sub-rating, Table 13), and the clockwise
list is refused.
"""

import argparse
import sys
from pathlib import Path

from eos_bridge.jaw.faces import face_from_vertices
from eos_bridge.jaw.gripper import run_jaw

KITE = [[0.0, -2.8], [2.2, 0.0], [0.0, 1.5], [-2.2, 0.0]]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/examples/jaw_face")
    out = Path(parser.parse_args(argv).out)
    out.mkdir(parents=True, exist_ok=True)

    edges, shape = face_from_vertices(KITE)
    names = {0: "irregular", 1: "semi-regular", 2: "regular"}
    print(f"face kite: shape {shape} ({names[shape[0]]}, {shape[1]}), {len(edges)} edges")
    run = run_jaw("kite", vertices=KITE)
    print(f"outcome: {run.outcome} after {run.cycles} cycles, discs tried "
          f"{', '.join(run.discs_tried)}")
    print(f"goal: disc {run.disc} at {run.rotary_angle:.1f} deg, {run.edge_contacts} edge "
          f"contacts on {run.distinct_edges} edges, {run.face_contacts} face contacts")
    try:
        face_from_vertices(KITE[::-1])
        refused = None
    except ValueError as error:
        refused = str(error)
    print(f"clockwise: {refused}")
    (figure,) = run.plot(out)
    print(f"figure: {figure}")

    assert shape == [1, "even"] and run.shape == shape
    assert run.success and run.edge_contacts >= 2 and run.distinct_edges >= 2 \
        and run.face_contacts >= 1, run.to_json()
    assert run.discs_tried[0] == "A"
    assert refused and refused.startswith("vertices must go round the face counter-clockwise")
    assert Path(figure).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return 0


if __name__ == "__main__":
    sys.exit(main())
