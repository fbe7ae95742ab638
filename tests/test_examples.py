"""The examples: every one is run by ``make examples`` (and so by ``make test``).

Each example checks its own printed result and exits non-zero when it does not hold;
these tests check what an example alone cannot: that the Makefile runs all of them,
that the Prolog baseline is the Python API's baseline, and that the new agent lives
outside the package.
"""

import re
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"


def test_make_examples_runs_every_example():
    recipe = (ROOT / "Makefile").read_text().split("\nexamples:", 1)[1].split("\n\n", 1)[0]
    scripts = sorted(str(p.relative_to(ROOT)) for p in EXAMPLES.rglob("*")
                     if p.suffix in (".pl", ".py") and p.name != "palm.pl")
    run = sorted(re.findall(r"(examples/\S+\.(?:pl|py))", recipe))
    assert run == scripts
    # and make test calls it
    test_recipe = (ROOT / "Makefile").read_text().split("\ntest:", 1)[1].split("\n\n", 1)[0]
    assert "examples" in test_recipe


def test_every_example_says_what_it_shows_and_prints():
    for path in EXAMPLES.rglob("*"):
        if path.suffix in (".pl", ".py"):
            head = path.read_text()[:3000]
            assert "What it shows" in head or "<module>" in head, path
            if path.name != "palm.pl":
                assert "What it prints" in head and "check" in head, path


def test_the_prolog_baseline_is_the_apis_baseline(eng):
    from eos_bridge import run_episode

    done = subprocess.run([sys.executable, "-m", "eos_bridge.cli", "prolog",
                           str(EXAMPLES / "baseline.pl")], capture_output=True, text=True,
                          timeout=120)
    assert done.returncode == 0, done.stderr
    ep = run_episode()
    c = ep.cycles
    assert f"cycles: info {c['info']}, grasp {c['grasp']}, total {c['total']}" in done.stdout
    assert f"outcome: {ep.outcome}" in done.stdout
    tips = [line for line in done.stdout.splitlines() if "fingertip contact at" in line]
    assert len(tips) == 3


def test_the_new_agent_is_unknown_to_the_package():
    assert (EXAMPLES / "new_agent" / "palm.pl").is_file()
    for folder in ("prolog", "eos_bridge"):
        for path in (ROOT / folder).rglob("*"):
            if path.is_file() and path.suffix in (".pl", ".plt", ".py"):
                assert "palm" not in path.read_text(), path
