"""No agent acts when it has nothing to do (Listing 1, seed lines 1043-1052).

An agent's pre-condition is `if(<triggering condition>, true, fail)`: it
passes only when the agent has something to do.  Before issue 8 the wrist
passed its pre-condition when no row of Table 4 held, ran a body that moved
nothing and, with its 0.70 default sub-rating, won every cycle: spheres of
r 17.5 and 20 and cylinders of r 10-17.5 ended at the cycle limit.  Each
trace entry now carries `changes`, the number of IB values the executed
agent's body changed besides its own opportunistic sub-rating (ib:ib_changes/1,
counted only when bb_put/2 really changes a value).  In every cycle of these
runs, shapes, radii, cases and weights of the reproduction, it is positive.
"""

import pytest

from eos_bridge import run_episode

RUNS = [
    dict(),                                            # the baseline
    dict(radius=17.5), dict(radius=20), dict(radius=37.5),
    dict(shape="cylinder", radius=10), dict(shape="cylinder", radius=15),
    dict(shape="cylinder", radius=30, finger=1),
    dict(case="sphere-IV"), dict(case="sphere-V"),
    dict(case="cylinder-III"), dict(case="cylinder-V"),
    dict(weights=(0.6, 0.4)), dict(weights=(0.1, 0.9)),
    dict(position="3c"),
]


@pytest.mark.parametrize("kwargs", RUNS, ids=[",".join(f"{k}={v}" for k, v in r.items()) or "baseline"
                                              for r in RUNS])
def test_every_executed_body_changes_the_ib(kwargs):
    episode = run_episode(max_cycles=800, **kwargs)
    idle = [(e["cycle"], e["agent"]) for e in episode.trace
            if e["agent"] != "none" and e["changes"] < 1]
    assert idle == [], idle[:10]
    assert all(isinstance(e["changes"], int) for e in episode.trace)


def test_the_counter_sees_a_body_that_does_nothing():
    # the same runs' counts are not vacuous: the baseline's bodies change several
    # values in the cycles that move the hand (ep1 writes pshape, post_shape
    # ep1_set's sub-rating, orientation the objects' move and more)
    episode = run_episode(max_cycles=50)
    by_agent = {}
    for e in episode.trace:
        by_agent.setdefault(e["agent"], []).append(e["changes"])
    assert min(by_agent["orientation"]) >= 5
    assert min(by_agent["ep1"]) >= 2
