"""Speed work must not change an episode: the baseline's trace and result, pinned by hash.

The hash is SHA-256 of the canonical JSON (sorted keys, no spaces) of
``{"result": Episode.to_json() without wall_s, "trace": Episode.trace}``.  A commit that
only makes the cycle cheaper leaves every hash here as it is.  A fidelity change may
move them, but only in a commit that says why (issue 10).

Besides the baseline (seed 0), three more episodes guard the paths the speed work
touches: the cylinder (its contact kernel), weights 1,0 (ep1 acting every cycle, the
growing ``pshape`` of Listing 21) and composite case sphere-IV (several objects, the
orientation agent moving them).
"""

import hashlib
import json

import pytest

from eos_bridge import run_episode

PINNED = {
    "baseline": ({}, "d2c119c61e847fabcd8d56ded537b241b7aedf87a79cad0b08c4bf373450a268"),
    "cylinder": ({"shape": "cylinder"},
                 "d8833c4ebf6012670ec054328797e30d2c6dd6c16d13c1d261a3a3f1aeb70779"),
    "weights_1_0": ({"weights": (1, 0), "max_cycles": 400},
                    "390b30495333d51f5cc0a0abedbf86c34ce0f76d20850d3985591f89e425a91d"),
    "sphere_IV": ({"case": "sphere-IV"},
                  "da50366bcb83fff61f060a3b954f6b79976132959dec7fd9dd279870fc3e1d73"),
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
