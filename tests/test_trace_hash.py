"""Speed work must not change an episode: the baseline's trace and result, pinned by hash.

The hash is SHA-256 of the canonical JSON (sorted keys, no spaces) of
``{"result": Episode.to_json() without wall_s, "trace": Episode.trace}``.  A commit that
only makes the cycle cheaper leaves every hash here as it is.  A fidelity change may
move them, but only in a commit that says why (issue 10).

Besides the baseline (seed 0), three more episodes guard the paths the speed work
touches: the cylinder (its contact kernel), weights 1,0 (ep1 acting every cycle, the
growing ``pshape`` of Listing 21) and composite case sphere-IV (several objects, the
orientation agent moving them).

Main's result has since gained fields that p10's pins predate: ``final.objects``,
``final.estimated`` and ``final.quality`` (issue 12), ``config.extra_agents`` (issue 13)
and ``config.learned_unseen`` (Equation 24).  So each episode is pinned twice: PINNED, as
p10 pinned it, hashes the document without those fields (the speed work's episodes, bit
for bit); FULL hashes the whole document, its values computed by main's code at b4488d2
alone (without the speed work), so the lean path also gives main's new fields exactly.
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

#: the whole document (``episode_hash(episode, full=True)``), from main's code at b4488d2.
FULL = {
    "baseline": "a00fa6b9b7443aaf21fca9f08f7dcc2c05364d36dc52ecee6d141bfdbcfa4cdf",
    "cylinder": "1348697be35416ef01737b3ec2f78f43658d673d9b9486876592ec3b1fbe2119",
    "weights_1_0": "83493b2f9107d924e38754e1a0b9c8ed51dd7b7a7270f9d9bae0d1a7742314fa",
    "sphere_IV": "a2e2e944b19c6cfe9cfc7d32f5ff4e523922b6ad5f8fb6d058638ee84f7eff9c",
}

#: the result's fields that main added after PINNED's values were taken.
LATER_FIELDS = {"final": ("objects", "estimated", "quality"),
                "config": ("extra_agents", "learned_unseen")}


def episode_hash(episode, full=False) -> str:
    doc = episode.to_json()
    doc.pop("wall_s")
    if not full:
        for key, fields in LATER_FIELDS.items():
            doc[key] = {k: v for k, v in doc[key].items() if k not in fields}
    text = json.dumps({"result": doc, "trace": episode.trace}, sort_keys=True,
                      separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


@pytest.mark.parametrize("name", sorted(PINNED))
def test_episode_is_pinned_by_hash(name):
    kwargs, expected = PINNED[name]
    episode = run_episode(seed=0, trace=True, **kwargs)
    assert len(episode.trace) == episode.cycles["total"] > 0
    assert episode_hash(episode) == expected
    assert episode_hash(episode, full=True) == FULL[name]
