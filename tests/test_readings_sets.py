"""Each finding is marked "training" or "held out" (design.md §8).

The training set is the baseline's 471 + 208 (F0), Table 8's grasped ranges (F3) and
Table 12's boundary, optimum, 932 at the lowest stable Wo and fall to Wo 0.75 (F9-F12);
every other finding is held out.  The report says which is which, in its findings table,
its counts and the details.
"""

from eos_bridge.experiments import findings as fd
from eos_bridge.experiments.report import Context, section_details, section_header


def test_the_training_set_is_design_8s():
    assert sorted(fd.TRAINING, key=lambda f: int(f[1:])) == ["F0", "F3", "F9", "F10", "F11",
                                                             "F12"]
    assert fd.TITLES["F11"] == "total at lowest stable Wo" and "932" in fd.TRAINING["F11"]
    assert fd.TITLES["F3"] == "radius ranges" and "Table 8" in fd.TRAINING["F3"]


def test_every_finding_carries_its_set():
    found = fd.findings([])
    sets = {f["id"]: f["set"] for f in found}
    assert {fid for fid, s in sets.items() if s == "training"} == set(fd.TRAINING)
    assert sets["F8"] == sets["F21"] == sets["F23"] == "held out"
    assert len(sets) == 26


def test_the_report_marks_each_finding(tmp_path):
    found = fd.findings([])
    for f, verdict in zip(found, ["holds", "differs"] * 13):
        f["verdict"] = verdict
    ctx = Context(out=tmp_path, records=[], cells=[], found=found, ablations=[])
    text = "\n".join(section_header(ctx))
    assert "| id | set | claim |" in text
    assert "| F9 | training |" in text and "| F8 | held out |" in text
    assert "F0" not in [row.split("|")[1].strip() for row in text.splitlines()
                        if row.startswith("| F")]            # by construction: not here
    # alternating from F0: F3, F9, F11 differ, F10, F12 hold (F0 by construction)
    assert "(training: 3 differs, 2 holds; held out:" in text
    details = "\n".join(section_details(ctx))
    assert "- set: training (Table 12's 932 cycles at the lowest stable Wo" in details
    assert "- set: held out" in details
