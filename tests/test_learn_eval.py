"""The evaluation of the learned sub-rating (eos_bridge/learning/evaluate.py): the split above all.

No held-out scene may feed the table: the two sets share no radius, no contact
position and no seed, a store's held-out episodes are dropped, and check_split refuses
training records that break the rule.  One tiny end-to-end run (short episodes) checks
that the report is written and says so.
"""

import json

import pytest

from eos_bridge.learning.evaluate import (Plan, check_split, draw_scenes, evaluate, learned_weights,
                                   paired, role, split_sets, training_records)
from eos_bridge.learning.credit import EpisodeRecord, LearnError, write_episodes
from eos_bridge.episode.scene import positions


def test_the_sets_share_no_radius_position_or_seed():
    sets = split_sets()
    train, held = sets["train"], sets["heldout"]
    assert not set(train["radius"]) & set(held["radius"])
    assert not set(train["position"]) & set(held["position"])
    assert set(train["position"]) | set(held["position"]) == set(positions())
    assert train["seed_parity"] != held["seed_parity"]
    assert "1" in held["position"] and "2a" in train["position"]


def test_drawn_scenes_are_in_their_set_and_disjoint():
    tr = draw_scenes("train", 150)
    ho = draw_scenes("heldout", 150)
    assert all(role(s, s["seed"]) == "train" for s in tr)
    assert all(role(s, s["seed"]) == "heldout" for s in ho)
    for key in ("radius", "position", "seed"):
        assert not {s[key] for s in tr} & {s[key] for s in ho}, key
    assert len({tuple(sorted(s.items())) for s in tr}) == 150
    assert draw_scenes("train", 5) == tr[:5]            # the draw is fixed


def test_role_of_mixed_and_other_scenes():
    assert role({"radius": 22.5, "position": "2a"}, 3) == "train"
    assert role({"radius": 22.5, "position": "2a"}, 4) is None      # an even seed
    assert role({"radius": 25.0, "position": "2a"}, 3) is None      # a held-out radius
    assert role({"radius": 25.0, "position": "1"}, 0) == "heldout"
    assert role({"radius": 25.0, "position": "1", "case": "sphere-II"}, 0) is None


def _record(radius, position, seed):
    return EpisodeRecord({"radius": radius, "position": position, "max_cycles": 10}, seed,
                         {"outcome": "tip_grasp", "cycles": {"total": 1}},
                         [{"cycle": 1, "agent": "end",
                           "context": {"stage": "grasp", "shape": "sphere",
                                       "contacts": ["tip", "tip", "tip"], "verified": True}}])


def test_check_split_refuses_a_held_out_scene_in_training():
    held = [{"radius": 25.0, "position": "1", "seed": 0}]
    ok = check_split([_record(22.5, "2a", 1)], held)
    assert ok["overlap"] == {"radius": [], "position": [], "seed": [], "scene": []}
    with pytest.raises(LearnError, match="not training scenes"):
        check_split([_record(25.0, "1", 0)], held)
    with pytest.raises(LearnError, match="overlap"):
        check_split([_record(22.5, "2a", 1)], [{"radius": 22.5, "position": "1", "seed": 0}])


def test_a_store_feeds_only_its_training_scenes(tmp_path):
    store = write_episodes([_record(22.5, "2a", 1), _record(25.0, "1", 0),
                            _record(22.5, "1", 1)], tmp_path / "s.jsonl")
    records, source = training_records(Plan(train=10), tmp_path, store)
    assert [(r.params["radius"], r.params["position"], r.seed) for r in records] == \
        [(22.5, "2a", 1)]
    assert source["dropped"] == {"heldout": 1, "neither": 1}
    only_held = write_episodes([_record(25.0, "1", 0)], tmp_path / "h.jsonl")
    with pytest.raises(LearnError, match="no training scenes"):
        training_records(Plan(), tmp_path, only_held)


def test_paired_comparison_by_hand():
    def run(total, outcome="tip_grasp"):
        return {"outcome": outcome, "cycles": {"total": total}}

    base = [run(100), run(200), run(300), run(50, "ended")]
    learned = [run(90), run(200), run(320), run(400)]
    c = paired(base, learned, max_cycles=1000)
    assert c["deltas"] == [-10, 0, 20, 400 - 1000]
    assert (c["better"], c["worse"], c["same"]) == (2, 1, 1)
    assert c["grasped_only_by_learned"] == 1 and c["grasped_only_by_base"] == 0
    assert 0 < c["wilcoxon_p"] <= 1


def test_learned_weights_take_from_both_in_proportion():
    for wl in (0.1, 0.2, 0.3):
        wd, wo, w = learned_weights(wl)
        assert w == wl and abs(wd + wo + wl - 1) < 1e-9
        assert wd / wo == pytest.approx(0.3 / 0.7)


def test_a_tiny_evaluation_end_to_end(tmp_path):
    plan = Plan(train=2, heldout=1, wl=(0.2,), curve=(1,), stability_wd=(0.3,),
                stability_seeds=(0,),
                max_cycles=40, jobs=1)
    summary = evaluate(plan, tmp_path)
    for name in ("report.md", "evaluation.json", "table.pl", "table_1.pl", "table_shuffled.pl",
                 "train.jsonl.gz",
                 "fig_cycles.png", "fig_paired.png", "fig_curve.png", "fig_stability.png"):
        assert (tmp_path / name).is_file(), name
    doc = json.loads((tmp_path / "evaluation.json").read_text())
    assert set(doc["heldout"]) == {"base", "wl=0.2", "curve n=1", "shuffled wl=0.2"}
    assert all(len(runs) == 1 for runs in doc["heldout"].values())
    scene = doc["heldout"]["base"][0]["scene"]
    assert role(scene, scene["seed"]) == "heldout"
    assert summary["split"]["training_episodes"] == 2
    assert [st["variant"] for st in doc["stability"]] == ["none", "from Wd", "from Wo"]
    assert doc["stability"][1]["weights"] == [0.1, 0.7, 0.2]
    report = (tmp_path / "report.md").read_text()
    assert "the evaluation set never fed the table" in report
    assert "overlap of the held-out scenes with the training episodes in radius, position or " \
           "seed: none" in report
