"""custom_object.py: the Python API on a scene of your own.

    .venv/bin/python examples/custom_object.py [--out DIR]

What it shows: :func:`eos_bridge.run_episode` on two objects that no experiment of the
thesis uses: a sphere of radius 27 (the thesis's spheres are 17.5-37.5 in steps of
2.5 around the baseline's 30) centred at (140, 6, -30), fused with a cylinder of radius
10 that sticks out behind it (the arrangement of sphere case II, Figure 33, moved and
resized).  Finger 2 starts touching the sphere (the composite objects' finger, at the
centre of its y-z plane, position 1); the wrist is placed so that it does.  Then the
result as ``eos run`` reports it, and the figures (``Episode.plot``): the agent
execution profile and the 3D snapshots.

What it prints:

    objects: sphere r=27 at [140.0, 6.0, -30.0]; cylinder r=10 ...
    outcome: tip_grasp after 524 + 167 = 691 cycles
    executions: end 1, ep1 ..., wrist ...
    finger 1: link 3 at [...] (fingertip)
    ...
    estimated: sphere r=..., confidence ...
    figure: DIR/...png
    ...

Its own check (an AssertionError, exit status 1): the scene is the one asked for, the
stages add up to the total, the executions add up to the cycles, the estimated shape
is a sphere within 20% of radius 27, and every figure is a PNG file.
"""

import argparse
import sys
from pathlib import Path

from eos_bridge import run_episode

RADIUS = 27.0
CENTRE = [140.0, 6.0, -30.0]


def describe(term) -> str:
    shape, params = term
    if shape == "sphere":
        return f"sphere r={params[3]:g} at {params[:3]}"
    return f"cylinder r={params[3]:g} along x from {params[4]:.1f} to {params[5]:.1f}" \
        if len(params) == 6 else f"{shape} {params}"


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/examples/custom_object",
                        help="where to write the figures (default out/examples/custom_object)")
    out = Path(parser.parse_args(argv).out)
    out.mkdir(parents=True, exist_ok=True)

    ep = run_episode(case="sphere-II", radius=RADIUS, center=CENTRE, trace=True)  # plotted

    print("objects: " + "; ".join(describe(term) for term in ep.objects))
    c = ep.cycles
    print(f"outcome: {ep.outcome} after {c['info']} + {c['grasp']} = {c['total']} cycles")
    print("executions: " + ", ".join(f"{a} {n}" for a, n in ep.executions.items()))
    for contact in ep.final["contacts"]:
        point = [round(v, 1) for v in contact["point"]]
        print(f"finger {contact['finger']}: link {contact['link']} at {point}"
              + (" (fingertip)" if contact["tip"] else ""))
    best = max(ep.estimated_shapes, key=lambda s: s["confidence"])
    print(f"estimated: {best['shape']} r={best['params'][3]:.1f}, "
          f"confidence {best['confidence']:.2f}")
    figures = ep.plot(out)
    for path in figures:
        print(f"figure: {path}")

    sphere, cylinder = ep.objects
    assert sphere == ["sphere", CENTRE + [RADIUS]], sphere
    assert cylinder[0] == "cyl" and cylinder[1][3] == 10.0, cylinder
    assert c["info"] + c["grasp"] == c["total"]
    assert sum(ep.executions.values()) == c["total"]
    assert best["shape"] == "sphere" and abs(best["params"][3] - RADIUS) <= 0.2 * RADIUS, best
    assert figures and all(Path(p).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n" for p in figures)
    return 0


if __name__ == "__main__":
    sys.exit(main())
