"""`--actor memory --memory PATH` from the command line: the file is created, learned into after
each run (play) or once in the driver from every record (bench), and its SHA-256 as the run found
it is in the record's header. Short deathmatch episodes, whose own reward the memory learns."""

from __future__ import annotations

import hashlib
import json

import pytest

from vdsg.actors.memory import RETURN_REWARD, EvidenceMemory
from vdsg.cli import main

pytestmark = pytest.mark.engine

SHORT = ["--scenario", "deathmatch", "--timeout", "1.5", "--no-eye"]


def header(path) -> dict:
    with open(path) as f:
        return json.loads(f.readline())


def test_play_learns_into_the_memory_and_the_next_run_names_its_hash(tmp_path, capsys):
    memory = tmp_path / "memory.json"
    first, second = tmp_path / "a.jsonl", tmp_path / "b.jsonl"
    assert main(["play", *SHORT, "--actor", "memory", "--memory", str(memory), "--quiet", "--record", str(first)]) == 0
    assert header(first)["config"]["memory_sha256"] is None  # no file yet: an empty memory
    learned = EvidenceMemory.load(memory)
    assert learned.return_kind == RETURN_REWARD and [e["record"] for e in learned.learned] == [str(first)]
    digest = hashlib.sha256(memory.read_bytes()).hexdigest()
    assert main(["play", *SHORT, "--actor", "memory", "--memory", str(memory), "--quiet", "--record", str(second),
                 "--seed", "2"]) == 0
    assert header(second)["config"]["memory_sha256"] == digest
    assert header(second)["actor"] == "memory"
    assert len(EvidenceMemory.load(memory).learned) == 2
    assert "memory: learned" in capsys.readouterr().err


def test_bench_learns_in_the_driver_from_every_record(tmp_path, capsys):
    memory = tmp_path / "memory.json"
    out = tmp_path / "bench"
    code = main(["bench", *SHORT, "--actor", "memory", "--memory", str(memory), "--seeds", "2", "--workers", "2",
                 "--out", str(out)])
    assert code == 0, capsys.readouterr().err
    learned = EvidenceMemory.load(memory).learned
    assert sorted(e["record"] for e in learned) == sorted(str(p) for p in out.glob("seed-*.jsonl"))
    report = json.loads((out / "bench.json").read_text())
    assert report["summary"]["return"]["n"] == 2


@pytest.mark.parametrize("argv, said", [
    (["--actor", "memory"], "--actor memory needs --memory PATH"),
    (["--memory", "m.json"], "--memory is for --actor memory"),
])
def test_memory_arguments_are_checked(argv, said, capsys):
    assert main(["play", *SHORT, *argv, "--quiet"]) == 2
    assert said in capsys.readouterr().err
