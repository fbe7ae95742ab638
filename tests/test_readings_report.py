"""``eos reproduce --ablations readings``: issue 8's six readings, each reverted alone.

The section is a pure function of the ablations' findings, so it is tested here on
findings made up for it; the run itself (the five reverts at seed 0) is
``eos reproduce --seeds 1 --ablations readings`` (docs/fidelity-pass2.md).
"""

from eos_bridge.experiments import readings
from eos_bridge.experiments import reproduce as rp
from eos_bridge.cli import main
from eos_bridge.episode.overrides import setting_values
from eos_bridge.experiments.report import SECTIONS, Context, section_ablations


def _found(**verdicts):
    return [{"id": fid, "verdict": v, "claim": fid, "thesis": "", "ours": ""}
            for fid, v in verdicts.items()]


def _entry(name, found, versus):
    ab = next(a for a in rp.ABLATIONS if a["name"] == name)
    return {"name": name, "label": ab["label"], "params": ab["params"], "available": True,
            "seeds": [0], "group": ab.get("group"), "reason": ab["reason"],
            "found": found, "versus": versus}


def test_the_readings_are_opt_in_ablations_one_per_changed_reading():
    group = [a for a in rp.ABLATIONS if a.get("group") == readings.GROUP]
    assert [a["reading"] for a in group] == [1, 2, 3, 4, 5] + [
        ab["reading"] for ab in readings.PASS3]
    assert [list(a["params"]) for a in group[:5]] == [
        ["orientation_centre"], ["table6_turn"], ["idle_agents"], ["rating_clamp"],
        ["eq16_count"]]
    assert all(a["optional"] and a["seeds"] == 1 for a in group[:5])
    # the third pass's: one setting each reverted from the thesis's reading, at 3 seeds
    values = setting_values()
    for ab in group[5:]:
        (name, value), = ab["params"].items()
        assert ab["seeds"] == 3 and value == values[name][1] and ab["thesis"] == values[name][0]
    together = next(a for a in rp.ABLATIONS if a["name"] == "pass3_all")
    assert together["params"] == {k: v for ab in group[5:] for k, v in ab["params"].items()}
    default = [a["name"] for a in rp.ABLATIONS if not a.get("optional")]
    assert default == ["ep1_noise_0", "centre_estimate"]


def test_section_says_which_findings_moved(tmp_path):
    default = _found(F3="differs", F4="differs", F8="holds", F23="holds")
    ablations = [
        _entry("revert_idle", _found(F3="holds", F4="differs", F8="holds", F23="differs"),
               default),
        _entry("revert_clamp", _found(F3="differs", F4="differs", F8="holds", F23="holds"),
               default),
    ]
    ctx = Context(out=tmp_path, records=[], cells=[], found=default, ablations=ablations)
    text = "\n".join(readings.section_readings(ctx))
    assert "| 3. Listing 1: no agent acts when it has nothing to do (9b6dc65" in text
    assert "F3 radius ranges: differs → holds" in text
    assert "F23" not in text.split("Every finding")[0]        # seedless: cannot move
    assert "| 4. Listing 8's rates kept in [0, 1]" in text and "| none |" in text
    assert "6. Table 4's \"behind\" read as Table 5's (0615f18" in text
    assert "| F3 | radius ranges | differs | **holds** | differs |" in text
    # the generic ablation section leaves them to this one
    assert "no-op agents" not in "\n".join(section_ablations(ctx))
    assert SECTIONS.index(readings.section_readings) == SECTIONS.index(section_ablations) + 1


def test_section_is_empty_without_the_readings(tmp_path):
    ctx = Context(out=tmp_path, records=[], cells=[], found=[], ablations=[])
    assert readings.section_readings(ctx) == []


def test_bad_ablation_name_lists_readings(capsys):
    assert main(["reproduce", "--ablations", "readings,nosuch"]) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "readings, ep1_noise_0" in err


def test_section_gives_the_third_pass_beside_the_default(tmp_path):
    default = _found(F9="differs", F13="holds")
    ablations = [
        dict(_entry("r2_decrease_step", _found(F9="holds", F13="holds"), default), seeds=[0, 1, 2]),
        dict(_entry("pass3_all", _found(F9="holds", F13="differs"), default), seeds=[0, 1, 2]),
    ]
    ctx = Context(out=tmp_path, records=[], cells=[], found=default, ablations=ablations)
    text = "\n".join(readings.section_readings(ctx))
    assert "Issue 8's readings" not in text
    assert "## The third pass's readings, each reverted alone" in text
    assert "`decrease_rule` = factor (thesis: step; b3f3249" in text
    assert "F9 instability (23): differs → holds" in text
    assert "all together: `ep1_set_period` = info" in text
    assert "| F13 | sphere case III | holds | holds | **differs** |" in text
