"""Speed work must not change an episode: the baseline's trace and result, pinned by hash.

The hash is SHA-256 of the canonical JSON (sorted keys, no spaces) of
``{"result": Episode.to_json() without wall_s, "trace": Episode.trace}``.  A commit that
only makes the cycle cheaper leaves every hash here as it is.  A fidelity change may
move them, but only in a commit that says why (issue 10).

Besides the baseline (seed 0), three more episodes guard the paths the speed work
touches: the cylinder (its contact kernel), weights 1,0 (ep1 acting every cycle, the
growing ``pshape`` of Listing 21) and composite case sphere-IV (several objects, the
orientation agent moving them).

Issue 8's readings (a fidelity change) moved every episode and added ``changes`` to the
trace, so the hashes were taken again, from main's code at 1455424 alone (without the speed
work), and the lean path reproduces them bit for bit.
"""

import hashlib
import json

import pytest

from eos_bridge import run_episode

PINNED = {
    "baseline": ({}, "55d46581c332e7241914fc7c24872b099292a4d83bd6d835c9c8a38ae555c130"),
    "cylinder": ({"shape": "cylinder"},
                 "f4f71a56c65b3a09c775c302078b69f8baa64187517008a47cdb477e92b84a50"),
    "weights_1_0": ({"weights": (1, 0), "max_cycles": 400},
                    "6399b6899c8f6ecbd94000d392a5e6af095015b5249733496942c8590b4a56ac"),
    "sphere_IV": ({"case": "sphere-IV"},
                  "5f00f9e008164ffdb7fc243f709acf00a27ad78839779eda94b9a779acced0a5"),
}


def episode_hash(episode) -> str:
    doc = episode.to_json()
    doc.pop("wall_s")
    text = json.dumps({"result": doc, "trace": episode.trace}, sort_keys=True,
                      separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


@pytest.mark.parametrize("name", sorted(PINNED))
def test_episode_is_pinned_by_hash(name):
    kwargs, expected = PINNED[name]
    episode = run_episode(seed=0, trace=True, **kwargs)
    assert len(episode.trace) == episode.cycles["total"] > 0
    assert episode_hash(episode) == expected
