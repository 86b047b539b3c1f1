"""Every example runs, says what it shows, and is indexed in examples/README.md (and nothing else is)."""

from __future__ import annotations

import ast
import re
import subprocess
import sys
from pathlib import Path

import pytest

EXAMPLES = Path(__file__).resolve().parents[2] / "examples"
SCRIPTS = sorted(p.name for p in EXAMPLES.glob("*.py"))
# Examples on ViZDoom's own Gymnasium environments, not on a vdsg run: each has its own test below.
GYMNASIUM = {"gymnasium_random.py"}


def run_example(name: str, *args: str, cwd: Path) -> subprocess.CompletedProcess:
    result = subprocess.run([sys.executable, str(EXAMPLES / name), *args], cwd=cwd, capture_output=True, text=True,
                            timeout=120)
    assert result.returncode == 0, result.stdout[-2000:] + result.stderr[-2000:]
    assert "Traceback" not in result.stderr
    return result


def number(pattern: str, text: str) -> int:
    found = re.search(pattern, text)
    assert found, (pattern, text[-1500:])
    return int(found.group(1))


# --- the index -------------------------------------------------------------------------------------


def test_the_readme_lists_every_example_and_nothing_else():
    readme = (EXAMPLES / "README.md").read_text()
    listed = sorted(set(re.findall(r"\[`([\w-]+\.py)`\]\(\1\)", readme)))
    assert listed == SCRIPTS
    mentioned = set(re.findall(r"[\w-]+\.py", readme)) - {"test_examples.py"}
    assert mentioned == set(SCRIPTS)


@pytest.mark.parametrize("name", SCRIPTS)
def test_each_example_opens_with_what_it_shows(name):
    doc = ast.get_docstring(ast.parse((EXAMPLES / name).read_text()))
    assert doc and doc.splitlines()[0].strip()
    assert "What it shows" in doc and "--engine fake" in doc


# --- each example on the fake engine ---------------------------------------------------------------


def test_orders_on_the_fake_engine(tmp_path):
    out = run_example("orders.py", "--engine", "fake", cwd=tmp_path).stdout
    assert "order `hold fire` in force" in out
    assert "order `hold fire` cancelled" in out
    held = r"while `hold fire` stood: (\d+) decisions, an enemy in view in (\d+), trigger pressed in (\d+)"
    free = r"after `cancel hold fire`: (\d+) decisions, an enemy in view in (\d+), trigger pressed in (\d+)"
    h, f = re.search(held, out), re.search(free, out)
    assert h and f, out[-1500:]
    assert int(h.group(1)) > 0 and int(h.group(2)) > 0 and int(h.group(3)) == 0
    assert int(f.group(1)) > 0 and int(f.group(3)) > 0  # free to fire again once cancelled


def test_own_actor_on_the_fake_engine(tmp_path):
    out = run_example("own_actor.py", "--engine", "fake", cwd=tmp_path).stdout
    assert "`wish-list` is a vdsg Actor: True" in out
    assert number(r"wished for a goal outside A_O\(s\) in (\d+) of them", out) > 0
    assert re.search(r"wished ATTACK, executed (?!ATTACK)\w+ instead: \d+", out)
    assert number(r"executed goals outside A_O\(s\): (\d+)", out) == 0


def test_record_audit_on_the_fake_engine(tmp_path):
    record = tmp_path / "kept" / "record.jsonl"
    out = run_example("record_audit.py", "--engine", "fake", "--record", str(record), cwd=tmp_path).stdout
    assert record.is_file()
    assert "audit of the record as written: passed" in out
    changed = number(r"one byte changed on line (\d+)", out)
    assert f"FAILED at line {changed}:" in out


# --- each example on DOOM, briefly -----------------------------------------------------------------


@pytest.mark.engine
@pytest.mark.parametrize("name", [n for n in SCRIPTS if n not in GYMNASIUM])
def test_each_example_runs_on_doom(tmp_path, name):
    out = run_example(name, "--timeout", "4", cwd=tmp_path).stdout
    assert "outcome: " in out
    if name == "orders.py":
        assert re.search(r"while `hold fire` stood: \d+ decisions, an enemy in view in \d+, trigger pressed in 0", out)
    if name == "own_actor.py":
        assert "executed goals outside A_O(s): 0" in out
    if name == "record_audit.py":
        assert "audit of the record as written: passed" in out and "FAILED at line" in out


@pytest.mark.engine
def test_gymnasium_random_on_vizdoom_basic(tmp_path):
    out = run_example("gymnasium_random.py", "--steps", "90", "--record", str(tmp_path / "r.jsonl"), cwd=tmp_path).stdout
    assert number(r"trigger sent while `hold fire` stood: (\d+)", out) == 0
    assert number(r"asked for a removed action (\d+) times", out) > 0
    assert "passed: 0 decisions, 90 button-level steps" in out
