"""haptic_recognition.py: haptic models of three objects, one of them your own, and
an unfolding trace recognised against them (seed 002's control basis).

    .venv/bin/python examples/haptic_recognition.py [--out DIR]

What it shows: the control basis's Python API (:mod:`eos_bridge.haptic`).  An object
of our own, a 50 mm square with corners rounded to 10 mm, is made with
:func:`eos_bridge.haptic.rounded_polygon`; :func:`eos_bridge.haptic.build_models`
builds the haptic models of it, of the named ``square`` (62 mm) and of the ``circle``
(70 mm) from 30 two-contact trials each (random initial contacts, the seed's sensor
noise, Φ1 under the Prolog supervisor); a new trial on the circle (seed 1000, no
model holds it) is then matched probe by probe (:func:`eos_bridge.haptic.recognise`),
and the three models are drawn as phase planes (log ε_w against the signed log of
its rate, cells coloured by μ0, equilibria in black) into ``DIR/haptic-models.png``.

What it prints (the numbers are this machine's, bit for bit on each run):

    rounded-square: 30 trials, ... visited states, ... visits with eps_w rising
    square: 30 trials, ... visited states, ... visits with eps_w rising
    circle: 30 trials, ... visited states, ... visits with eps_w rising
    noiseless 3-contact trials with eps_w rising: square 0 of 10, rounded-square ... of 10
    circle trial (seed 1000): ... probes, mu0 ...; candidates after each probe: ...
    figure: DIR/haptic-models.png

Its own check (an AssertionError, exit status 1): without noise no square trial ever
raises ε_w (Figure 11's convex polygons), some rounded-square trial does; the circle
trial converges to a grasp needing μ0 < 0.3 and the circle is still a candidate at its
end; the similarity of a model with itself is 100%; the figure is a PNG.
"""

import argparse
import sys
from pathlib import Path

from eos_bridge import haptic


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="out/examples/haptic", help="where the figure goes")
    out = Path(parser.parse_args(argv).out)
    out.mkdir(parents=True, exist_ok=True)

    mine = haptic.rounded_polygon("rounded-square", [(-25, -25), (25, -25), (25, 25), (-25, 25)], 10.0)
    models = haptic.build_models([mine, "square", "circle"], [2], 30)
    for name, by_k in models.items():
        m = by_k[2]
        print(f"{name}: {m.trials} trials, {m.visited} visited states, "
              f"{m.upper_half()} visits with eps_w rising")

    def rising(obj):
        return sum(any(s[3] is not None and s[3] > 1e-12 for s in
                       haptic.grasp_trial(obj, 3, seed, noise=False).states) for seed in range(10))

    square_rising, mine_rising = rising("square"), rising(mine)
    print(f"noiseless 3-contact trials with eps_w rising: square {square_rising} of 10, "
          f"rounded-square {mine_rising} of 10")

    trial = haptic.grasp_trial("circle", 2, 1000)
    states = [(s[2], s[3]) for s in trial.states]
    steps = [haptic.recognise(states[:i], models, 2) for i in range(1, len(states) + 1)]
    shown = "; ".join(f"t={i}: {','.join(c)}" for i, c in enumerate(steps)
                      if i == 0 or c != steps[i - 1])
    print(f"circle trial (seed 1000): {trial.probes} probes, mu0 {trial.mu0:.3f}; "
          f"candidates after each probe: {shown}")

    figure = haptic.phase_planes([by_k[2] for by_k in models.values()], out / "haptic-models.png",
                                 [f"{name}, 2 contacts" for name in models], columns=3)
    print(f"figure: {figure}")

    assert square_rising == 0, square_rising
    assert mine_rising > 0, mine_rising
    assert trial.outcome == "converged" and trial.mu0 < 0.3, (trial.outcome, trial.mu0)
    assert "circle" in steps[-1], steps[-1]
    m = models["circle"][2]
    assert haptic.similarity(m, m) == (m.visited, 100.0)
    assert Path(figure).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    return 0


if __name__ == "__main__":
    sys.exit(main())
