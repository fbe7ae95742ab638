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
trace, and issue 15's constants joined the result's ``config``, so the hashes were taken
again, from main's code (1455424) with issue 15 merged but without the speed work; the lean
path reproduces them bit for bit.
"""

import hashlib
import json

import pytest

from eos_bridge import run_episode

PINNED = {
    "baseline": ({}, "25ef66c2ffac9a27e7fb5c3ed93f92fb3957a839cbbcb1814b5cbe2132960c6e"),
    "cylinder": ({"shape": "cylinder"},
                 "1f524dd934109fa9a34668a1eb3ef3d1d329ace938660f9ffd937653236d12da"),
    "weights_1_0": ({"weights": (1, 0), "max_cycles": 400},
                    "e928f3cd0b03299555a95128875c9758de6b2046b04f29047432f6a1e2412c39"),
    "sphere_IV": ({"case": "sphere-IV"},
                  "0facfd319d43be89fb75bdea25323617e1003615452dfb2b1aa2b34db59b376e"),
}


def episode_hash(episode) -> str:
    doc = episode.to_json()
    doc.pop("wall_s")
    text = json.dumps({"result": doc, "trace": episode.trace}, sort_keys=True,
                      separators=(",", ":"))
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


#: The third pass's readings (docs/fidelity-pass3.md) moved these episodes: the pins are
#: the second pass's (the baseline then 475 + 188 at seed 0, now 500 + 150); they are not
#: taken again here, the pinned hashes giving way to tolerance checks.
MOVED_BY_PASS3 = pytest.mark.xfail(
    strict=True, reason="pins the second pass's episode; the third pass's readings moved it "
                        "(docs/fidelity-pass3.md); to be replaced by a tolerance check")


@pytest.mark.parametrize("name", [pytest.param(n, marks=MOVED_BY_PASS3)
                                  if n in ("baseline", "cylinder", "sphere_IV") else n
                                  for n in sorted(PINNED)])
def test_episode_is_pinned_by_hash(name):
    kwargs, expected = PINNED[name]
    episode = run_episode(seed=0, trace=True, **kwargs)
    assert len(episode.trace) == episode.cycles["total"] > 0
    assert episode_hash(episode) == expected
