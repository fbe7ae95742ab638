"""The open constants: each "assumed" entry of params.pl a hand run reaches, with its range."""

from __future__ import annotations

from typing import Mapping

#: ``name -> (low, high, why the text allows this range)``.  A cell of a constant that
#: is a list of ``Key-Value`` pairs is ``name.key`` (``default_sub_rating.wrist``).
#: Sub-ratings lie in [0, 1] (Equation II-3, seed lines 4888-4890); finger1's default
#: 0.60 is printed (seed line 1642), so it is not open.
OPEN_CONSTANTS = {
    **{f"default_sub_rating.{agent}": (0.05, 0.95, "Table 7's lost cell; a sub-rating "
                                                   "lies in [0, 1] (II-3)")
       for agent in ("finger2", "finger3", "wrist", "ep3", "tip", "ep1_set", "ep1",
                     "post_shape", "orientation")},
    "default_sub_rating.end": (0.0, 0.3, "Table 7's lost cell; end acts when no other agent "
                                         "can (Section 2.3.2), so it stays low"),
    "finger_decay": (0.5, 0.99, "decrease(FingerO) of Listings 2-3: a factor in (0, 1)"),
    "wrist_raise": (0.1, 0.5, "increase(WristO) of Listings 2-3: a step within [0, 1]"),
    "wrist_decay": (0.2, 0.9, "the wrist's own decrease: a factor in (0, 1)"),
    "ep3_start": (0.0, 1.0, "NewEP3OppRate of Listing 22 (line 2375): a sub-rating"),
    "tip_decay": (0.5, 0.99, "tip's own decrease: a factor in (0, 1)"),
    "tip_start": (0.0, 1.0, "tip's sub-rating when the grasp stage begins: a sub-rating"),
    "joint_step": (2.0, 10.0, "degrees per joint move (Listings 2-3); about a twentieth of "
                              "the joint's range"),
    "grasp_joint_step": (1.0, 4.0, "degrees per joint move in the grasp stage, finer than "
                                   "the info stage's"),
    "joint_back_step": (0.5, 2.0, "degrees of joint 2's back-off (Listing 3), smaller than "
                                  "a step"),
    "wrist_step": (0.4, 1.6, "the wrist's move in the info stage (Table 3)"),
    "grasp_wrist_step": (1.0, 5.0, "the wrist's move in the grasp stage (Table 4)"),
    "much_more": (10.0, 40.0, "'much more actuated' of Table 3, degrees"),
    "centre_tolerance": (1.0, 4.0, "'off-center' of Table 4, units (the fingertip radius is "
                                   "1)"),
    "ep1_step": (2.5, 10.0, "the arc from one EP1 contact to the next (Listing 9)"),
    "max_overlap": (5.0, 15.0, "MaxDOverlap of Listing 19: under a link's length"),
    "ep1_noise": (0.0, 0.002, "EP1's error is 'constant, low' (Section 4.1.1)"),
    "ep1_roll": (0.25, 1.0, "a short local roll (Section 4.1.1)"),
    "confidence_contact": (0.1, 0.5, "c_d of Equation (16): a confidence"),
    "radius_match": (0.2, 0.6, "a reading matches a shape of about its radius (Section "
                               "2.3.2)"),
    "foreign_tolerance": (0.05, 0.3, "a point satisfies a shape's equation (Listing 24)"),
    "mu": (0.2, 1.0, "a hard fingertip with a thin rubber skin (Section 1): no value given"),
}


def open_overrides(values: Mapping[str, float], defaults: Mapping) -> dict:
    """``{name.key or name: value}`` as ``params=`` overrides: cells merged into their
    constant's whole dict of pairs (``defaults`` from :func:`eos_bridge.episode.overrides.param_defaults`)."""
    out: dict = {}
    for name, value in values.items():
        base, _, key = name.partition(".")
        if key:
            cell = dict(out.get(base) or defaults[base])
            cell[key] = float(value)
            out[base] = cell
        else:
            default = defaults[base]
            out[base] = float(value) if not isinstance(default, int) or \
                isinstance(default, bool) else int(round(value))
    return out
