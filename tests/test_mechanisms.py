"""Every finding that can differ from the thesis names why: its category and mechanism.

``eos_bridge.experiments.findings.MECHANISMS`` holds one line per finding (category, mechanism, the
thesis's seed lines); the report prints it under every finding that differs or is mixed,
in the details and in a section of its own, and never under one that holds.
"""

import re

from eos_bridge.experiments import findings as fd
from eos_bridge.experiments.report import SECTIONS, Context, section_details, section_mechanisms


def test_every_finding_that_can_differ_has_its_line():
    ids = [f["id"] for f in fd.findings([])]
    judged = [i for i in ids if i not in ("F23", "F24")]   # the jaw's, by construction
    assert [i for i in judged if i not in fd.MECHANISMS] == []
    assert set(fd.MECHANISMS) <= set(ids)


def test_the_categories_are_the_four_or_not_traced():
    assert fd.CATEGORIES == ("reading", "open constant", "lost scene", "irreducible",
                             "not traced")
    for fid, (category, mechanism, seed_lines) in fd.MECHANISMS.items():
        assert category in fd.CATEGORIES, fid
        # "not traced" is said, never guessed: the category and the mechanism agree
        assert (category == "not traced") == mechanism.startswith("not traced"), fid
        assert re.fullmatch(r"\d{3,4}(-\d{3,4})?(, \d{3,4}(-\d{3,4})?)*", seed_lines), fid
    # today's differing findings (docs/results.md) are traced to a cause, not "not traced"
    for fid in ("F0", "F3", "F6", "F7", "F8", "F10", "F11", "F12", "F16", "F17", "F19", "F21",
                "F22", "F25"):
        assert fd.MECHANISMS[fid][0] != "not traced", fid
    assert fd.MECHANISMS["F3"][0] == "open constant" and "ep1_noise" in fd.MECHANISMS["F3"][1]
    assert fd.MECHANISMS["F7"][0] == "irreducible" and fd.MECHANISMS["F17"][0] == "lost scene"


def test_the_report_prints_the_line_under_each_differing_finding(tmp_path):
    found = fd.findings([])
    verdicts = {}
    for f, verdict in zip(found, ["differs", "mixed", "holds"] * 9):
        f["verdict"] = verdicts[f["id"]] = verdict
    ctx = Context(out=tmp_path, records=[], cells=[], found=found, ablations=[])
    details = "\n".join(section_details(ctx)).split("**F")
    for block in details[1:]:
        fid = "F" + block.split(" ", 1)[0]
        has = "- why it differs: " in block
        assert has == (verdicts[fid] != "holds"), fid
        if has and fid in fd.MECHANISMS:
            category, mechanism, seed_lines = fd.MECHANISMS[fid]
            said = mechanism if category == "not traced" else f"{category}: {mechanism}"
            assert f"- why it differs: {said} (seed lines {seed_lines})" in block
    table = "\n".join(section_mechanisms(ctx))
    rows = [row.split("|")[1].strip() for row in table.splitlines() if row.startswith("| F")]
    assert rows == [fid for fid, v in verdicts.items() if v != "holds"]
    assert section_mechanisms in SECTIONS


def test_nothing_to_explain_when_every_finding_holds(tmp_path):
    found = fd.findings([])
    for f in found:
        f["verdict"] = "holds"
    ctx = Context(out=tmp_path, records=[], cells=[], found=found, ablations=[])
    assert section_mechanisms(ctx) == []
    assert "why it differs" not in "\n".join(section_details(ctx))
