"""`vdsg play --engine wolf` in a subprocess for about a hundred decisions, its audit, `vdsg bench
--engine wolf`, and bad Wolfenstein arguments as one line and exit 2."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from vdsg.audit import audit
from vdsg.cli import main

DECISION_S = 8 / 70


def vdsg(*argv: str, timeout: float = 120) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "vdsg.cli", *argv], capture_output=True, text=True, timeout=timeout)


def test_play_for_about_a_hundred_decisions_then_audit_the_record(tmp_path):
    record = tmp_path / "play.jsonl"
    done = vdsg("play", "--engine", "wolf", "--map", "2", "--seed", "3", "--timeout", f"{100 * DECISION_S:.3f}",
                "--order", "don't use the knife", "--record", str(record))
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert "order `don't use the knife` in force" in out
    assert "EXPLORE: " in out or "RESUPPLY: " in out
    assert f"record: {record}" in out and "outcome: " in out
    lines = [json.loads(t) for t in record.read_text().splitlines()]
    decisions = [l for l in lines if l["type"] == "decision"]
    assert 90 <= len(decisions) <= 100
    assert lines[0]["config"]["engine"] == "wolf" and lines[-1]["type"] == "summary"
    assert all(r["status"] == "in force" for l in decisions for r in l["receipts"])
    checked = vdsg("audit", str(record))
    assert checked.returncode == 0 and "passed" in checked.stdout, checked.stdout + checked.stderr


def test_bench_on_wolf_writes_audited_records(tmp_path, capsys):
    out = tmp_path / "bench"
    code = main(["bench", "--engine", "wolf", "--map", "1", "--seeds", "2", "--workers", "1", "--timeout", "3",
                 "--out", str(out)])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    assert "audit: 2/2 records passed" in captured.out
    for path in sorted(out.glob("seed-*.jsonl")):
        assert audit(path).passed


@pytest.mark.parametrize("argv, message", [
    (["--map", "E1M1"], "map `E1M1` is not a Wolfenstein map number"),
    (["--map", "9"], "map `9` is not in the map file"),
    (["--skill", "7"], "difficulty `7` is not one of 0, 1, 2, 3"),
    (["--iwad", "DOOM.WAD"], "--iwad and --wad are DOOM options"),
    (["--data", "/nonexistent/wolf"], "data directory `/nonexistent/wolf` does not exist"),
    (["--resolution", "640x480"], "--resolution is a DOOM option"),
])
def test_bad_wolfenstein_arguments_are_one_line_and_exit_two(tmp_path, capsys, argv, message):
    code = main(["play", "--engine", "wolf", *argv, "--record", str(tmp_path / "r.jsonl")])
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1 and err.startswith("vdsg: ") and message in err
    assert not (tmp_path / "r.jsonl").exists()
