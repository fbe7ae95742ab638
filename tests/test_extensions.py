"""Extending the EOS from outside the package (design.md section 11).

Agent files from a directory of the user's own (``agents_dir``, ``--agents-dir``), a
parameter overridden for one run (``params``, ``--param``), and the agent protocol's
errors, each naming the agent.  Every agent file here is written into a temporary
directory: nothing under ``prolog/`` or ``eos_bridge/`` is touched.
"""

import json
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest

from eos_bridge import run_episode
from eos_bridge.bridge import PrologError
from eos_bridge.episode.scene import ArgumentError

ROOT = Path(__file__).resolve().parents[1]
PALM = ROOT / "examples" / "new_agent"

HEADER = """\
:- module({name}_agent, []).
:- use_module(eos(ib)).
:- use_module(eos(agents)).
agents:extra_agent({name}, 0.50, 1.00).
"""


def agent_dir(tmp_path, name, clauses, declare=True):
    directory = tmp_path / name
    directory.mkdir()
    header = HEADER.format(name=name)
    if not declare:
        header = "\n".join(line for line in header.splitlines() if "extra_agent" not in line)
    (directory / f"{name}.pl").write_text(header + "\n" + textwrap.dedent(clauses))
    return directory


#   An agent that passes its pre-condition from the first cycle, and wins it
#   (0.3 * 0.5 + 0.7 * 1.0 = 0.85 against ep1's 0.3 * 0.7 + 0.7 * 1.0 = 0.91: it
#   loses to ep1, so it must be rated, and with ep1's decay it wins soon after).
PRE = "{name}:pre :- bb_get(stage, info).\n"
RATE = "{name}:rating(R) :- agent_rating({name}, R).\n"
BODY = "{name}:body :- bb_put({name}:opportunistic, 0.0).\n"


def test_the_palm_agent_from_outside_changes_only_the_grasp_stage(eng):
    plain = run_episode(max_cycles=2000, trace=True)
    palm = run_episode(max_cycles=2000, agents_dir=PALM, trace=True)
    assert palm.config["extra_agents"] == ["palm"]
    # palm acts only in the grasp stage: the info stage is the baseline's, cycle by cycle.
    assert palm.cycles["info"] == plain.cycles["info"]
    assert [e["agent"] for e in palm.trace if e["stage"] == "info"] == \
        [e["agent"] for e in plain.trace if e["stage"] == "info"]
    acts = [e for e in palm.trace if e["agent"] == "palm"]
    assert palm.executions["palm"] == len(acts) >= 1
    assert {e["stage"] for e in acts} == {"grasp"}
    assert palm.cycles["grasp"] != plain.cycles["grasp"]
    # ...and it is on the list for that run only.
    again = run_episode(max_cycles=2000)
    assert "palm" not in again.executions and again.cycles == plain.cycles


def test_a_protocol_break_at_load_names_the_agent(tmp_path, eng):
    norating = agent_dir(tmp_path, "norating", (PRE + BODY).format(name="norating"))
    with pytest.raises(ArgumentError, match=r"agents_dir EOS: agent norating breaks the agent "
                                            r"protocol \(Listing 1\): it has no norating:rating/1"):
        run_episode(agents_dir=norating)
    nopre = agent_dir(tmp_path, "nopre", (RATE + BODY).format(name="nopre"))
    with pytest.raises(ArgumentError, match="agent nopre .* no nopre:pre/0"):
        run_episode(agents_dir=nopre)
    undeclared = agent_dir(tmp_path, "undeclared", (PRE + RATE + BODY).format(name="undeclared"),
                           declare=False)
    with pytest.raises(ArgumentError, match="declares an agent"):
        run_episode(agents_dir=undeclared)
    broken = tmp_path / "broken"
    broken.mkdir()
    (broken / "b.pl").write_text("broken( :- .\n")
    with pytest.raises(ArgumentError, match="b.pl did not load cleanly"):
        run_episode(agents_dir=broken)
    with pytest.raises(ArgumentError, match="agents_dir must be an existing directory"):
        run_episode(agents_dir=tmp_path / "nowhere")


@pytest.mark.parametrize("name, clauses, message", [
    ("failbody", PRE + RATE + "{name}:body :- fail.\n", "the body of agent failbody failed"),
    ("failrate", PRE + "{name}:rating(_) :- fail.\n" + BODY,
     "the rating/1 of agent failrate failed"),
    ("highrate", PRE + "{name}:rating(1.5).\n" + BODY,
     r"agent highrate rated itself 1.5, not a number in \[0, 1\]"),
    ("atomrate", PRE + "{name}:rating(high).\n" + BODY,
     r"agent atomrate rated itself high, not a number in \[0, 1\]"),
])
def test_a_protocol_break_while_running_is_an_error_naming_the_agent(tmp_path, eng, name,
                                                                      clauses, message):
    directory = agent_dir(tmp_path, name, clauses.format(name=name))
    with pytest.raises(PrologError, match=message):
        run_episode(agents_dir=directory, max_cycles=60)


def test_a_sub_rating_outside_the_range_is_refused(tmp_path, eng):
    directory = tmp_path / "big"
    directory.mkdir()
    (directory / "big.pl").write_text(
        HEADER.format(name="big").replace("0.50, 1.00", "0.50, 2.0")
        + (PRE + RATE + BODY).format(name="big"))
    with pytest.raises(PrologError, match="big declares the opportunistic sub-rating 2.0"):
        run_episode(agents_dir=directory, max_cycles=5)


def eos(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "eos_bridge.cli", *args], capture_output=True,
                          text=True, timeout=120, cwd=cwd)


def test_eos_run_agents_dir_and_param_from_another_directory(tmp_path):
    # A user's own directory, not the repository: the package's Prolog is installed.
    done = eos("run", "--json", "--max-cycles", "30", "--agents-dir", str(PALM),
               "--param", "ep1_noise=0", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout)
    assert result["config"]["extra_agents"] == ["palm"]
    assert result["config"]["ep1_noise"] == 0 and result["config"]["overrides"] == \
        {"ep1_noise": 0.0}
    assert result["executions"]["palm"] == 0       # 30 cycles are all info stage
    done = eos("run", "--agents-dir", str(tmp_path / "nowhere"), cwd=tmp_path)
    assert done.returncode == 2
    assert done.stderr.startswith("eos: error: --agents-dir must be an existing directory")
    done = eos("run", "--param", "no_such_constant=1", cwd=tmp_path)
    assert done.returncode == 2
    assert "--param" in done.stderr and "no_such_constant" in done.stderr
    assert "Traceback" not in done.stderr


def test_the_profile_has_a_row_for_an_agent_from_outside(tmp_path, eng):
    from eos_bridge.plot import episode as plot

    palm = run_episode(agents_dir=PALM, trace=True)
    marks = plot.profile_marks(palm.trace, "grasp", extra_agents=["palm"])
    rows = plot.PROFILE_ROWS + ("palm",)
    assert [rows[r] for r in marks.rows].count("palm") == palm.executions["palm"]
    with pytest.raises(ValueError, match="unknown agent 'palm'"):
        plot.profile_marks(palm.trace)
    figures = palm.plot(tmp_path)
    assert (tmp_path / "profile_grasp.png") in figures
