"""The jaw gripper's EOS (Chapter 6): Tables 15-17, the ratings' order, the dual EOS,
``eos jaw``, and the ledger rows of issue 5.

The plunit units of prolog/jaw/jaw.plt (on_line of Listing 28 on hand-worked pins,
Listing 27, the agents, the controller) run from tests/test_plunit.py.
"""

import json
import re
from pathlib import Path

import pytest

from eos_bridge import cli
from eos_bridge.jaw.gripper import (ALL_FACES, FACES, JSON_KEYS, THESIS, jaw_tables, run_jaw,
                            tables_markdown)

LEDGER = Path(__file__).parents[1] / "docs" / "fidelity.md"


@pytest.fixture(scope="module")
def tables(eng):
    return jaw_tables()


@pytest.fixture(scope="module")
def quad1(eng):
    return run_jaw("quad1", dual=True)


# --- Tables 15-17 ----------------------------------------------------------------------


def test_nine_rows_beside_the_thesis(tables):
    assert [row["face"] for row in tables] == list(FACES)
    assert [row["table"] for row in tables] == [15] * 3 + [16] * 3 + [17] * 3
    for row in tables:
        assert row["thesis"] == {k: THESIS[row["face"]][k]
                                 for k in ("success", "cycles", "discs_tried")}


def test_success_and_discs_as_the_thesis(tables):
    # The faces were chosen to fit Section 6.3's words, which name who succeeds;
    # this guards that reading (docs/jaw.md).  The cycle counts are not asserted.
    for row in tables:
        assert row["agrees"]["success"], row
        assert row["agrees"]["discs_tried"], row


def test_failures_take_the_whole_cap(tables):
    for row in tables:
        if not row["ours"]["success"]:
            assert row["ours"]["cycles"] == 631


def test_figure_59_caveat(tables):
    by_face = {row["face"]: row["ours"] for row in tables}
    assert by_face["triangle3"]["distinct_edges"] == 1      # both pins on the base
    assert by_face["triangle2"]["edge_contacts"] == 3       # "three edge contacts" (4209)
    for face in ("square1", "square2", "pentagon2"):
        assert by_face[face]["distinct_edges"] == 2


def test_markdown_table(tables):
    text = tables_markdown(tables)
    assert text.count("\n") == 10
    assert "| 16 | square1 | yes / yes |" in text


# --- the order of the discs follows the ratings -----------------------------------------


def test_order_is_the_ratings_order(eng):
    run = run_jaw("square3")
    by_rating = sorted(run.ratings, key=lambda d: (-run.ratings[d], "ABCD".index(d)))
    assert run.discs_tried == by_rating == ["A", "C", "B", "D"]
    assert run.ratings["A"] == pytest.approx(0.4 * 0.8 + 0.6 * 0.55)


def test_other_weights_other_order(eng):
    # Opportunistic sub-ratings alone (Table 14, regular even faces): B leads.
    run = run_jaw("square3", weights=(0.0, 1.0))
    assert run.discs_tried[0] == "B"
    assert set(run.discs_tried) == set("ABCD")


def test_disc_windows(eng):
    run = run_jaw("square3")
    assert [(d["disc"], d["first_cycle"], d["last_cycle"], d["end"]) for d in run.discs] == [
        ("A", 1, 157, "dropped"), ("C", 159, 315, "dropped"),
        ("B", 317, 473, "dropped"), ("D", 475, 631, "cut")]


# --- the API and the JSON ---------------------------------------------------------------


def test_json_fields(eng):
    run = run_jaw("square1")
    out = run.to_json()
    assert tuple(out) == JSON_KEYS
    json.dumps(out)
    assert out["success"] is True
    assert out["discs_tried"] == ["A"]
    assert out["edge_contacts"] >= 2 and out["face_contacts"] >= 1
    assert out["thesis"]["cycles"] == 33
    assert len(out["contacts"]["edge"]) == out["edge_contacts"]


def test_faces_agree_with_prolog(eng):
    from eos_bridge.bridge import Var

    (names,) = eng.once("jaw_faces", "face_names", Var())
    assert tuple(names) == ALL_FACES


@pytest.mark.parametrize("kwargs,argument", [
    ({"face": "hexagon"}, "face"),
    ({"face": "square1", "weights": (0.5, 0.6)}, "weights"),
    ({"face": "square1", "max_cycles": 0}, "max_cycles"),
])
def test_bad_arguments(kwargs, argument):
    with pytest.raises(ValueError) as info:
        run_jaw(**kwargs)
    assert info.value.argument == argument


def test_plot(eng, tmp_path):
    run = run_jaw("triangle1")
    (path,) = run.plot(tmp_path)
    assert path.name == "jaw-triangle1.png" and path.stat().st_size > 1000
    assert [d["disc"] for d in run.discs] == ["A", "C", "B", "D"]


# --- the dual EOS (Section 6.5.1, Figure 66) ----------------------------------------------


def test_dual_grasps_where_the_shortcut_fails(quad1):
    assert quad1.verified and quad1.success
    assert quad1.left.success and quad1.right.success
    assert not quad1.shortcut_holds                          # -phi is wrong here
    assert quad1.shortcut["disc"] == quad1.left.disc
    assert quad1.shortcut["rotary_angle"] == quad1.left.rotary_angle
    assert quad1.right.rotary_angle != quad1.left.rotary_angle
    assert len(quad1.combined_edges) >= 2


def test_symmetric_face_shortcut_holds(eng):
    run = run_jaw("square2", dual=True)
    assert run.verified and run.shortcut_holds
    assert run.right.rotary_angle == run.left.rotary_angle
    assert run.right.discs_tried == run.left.discs_tried


def test_dual_json_and_plot(quad1, tmp_path):
    out = quad1.to_json()
    json.dumps(out)
    assert out["dual"] is True and out["shortcut_holds"] is False
    assert out["left"]["side"] == "left" and out["right"]["side"] == "right"
    (path,) = quad1.plot(tmp_path)
    assert path.name == "jaw-dual-quad1.png"


# --- eos jaw ------------------------------------------------------------------------------


def test_cli_json(eng, capsys):
    assert cli.main(["jaw", "--face", "triangle3", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    for key in ("success", "cycles", "discs_tried", "edge_contacts", "face_contacts",
                "distinct_edges"):
        assert key in out
    assert out["discs_tried"] == ["A", "C", "B"] and out["distinct_edges"] == 1


def test_cli_summary_and_plot(eng, capsys, tmp_path):
    assert cli.main(["jaw", "--face", "square1", "--plot", str(tmp_path)]) == 0
    out = capsys.readouterr().out
    assert "thesis (Table 16): yes, 33 cycles" in out
    assert (tmp_path / "jaw-square1.png").is_file()


def test_cli_dual(eng, capsys):
    assert cli.main(["jaw", "--face", "quad1", "--dual", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert out["verified"] is True and out["shortcut_holds"] is False


def test_cli_bad_face(capsys):
    assert cli.main(["jaw", "--face", "hexagon"]) == 2
    captured = capsys.readouterr()
    assert captured.out == ""
    lines = captured.err.strip().splitlines()
    assert len(lines) == 1 and "--face" in lines[0] and "hexagon" in lines[0]


def test_cli_missing_face(capsys):
    with pytest.raises(SystemExit) as info:
        cli.main(["jaw"])
    assert info.value.code == 2
    assert "--face" in capsys.readouterr().err


def test_cli_plot_is_a_file(capsys, tmp_path):
    target = tmp_path / "file.png"
    target.write_text("x")
    assert cli.main(["jaw", "--face", "square1", "--plot", str(target)]) == 2
    assert "--plot" in capsys.readouterr().err


# --- the ledger ---------------------------------------------------------------------------


@pytest.mark.parametrize("item", [f"Listing {n}" for n in range(25, 31)]
                         + [f"Table {n}" for n in range(13, 18)] + ["Figure 66"])
def test_ledger_rows_filled(item):
    rows = [line for line in LEDGER.read_text().splitlines()
            if re.match(rf"\| {item} \|", line)]
    assert len(rows) == 1, item
    cells = [c.strip() for c in rows[0].split("|")[1:-1]]
    assert cells[3], f"{item}: no 'Here'"
    assert cells[4] in ("faithful", "adapted", "assumed"), f"{item}: status {cells[4]!r}"
