"""`vdsg compare`: bad arguments are one line and exit 2; a tiny comparison on the deathmatch arena
trains the memory on its own seeds, plays every actor on the same evaluation seeds, audits every
record and writes the paired statistics and the plot."""

from __future__ import annotations

import json

import pytest

from vdsg.actors.memory import EvidenceMemory
from vdsg.cli import main


def refused(capsys, argv) -> str:
    try:
        code = main(["compare", *argv])
    except SystemExit as exc:
        code = exc.code
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1 and err.startswith("vdsg: "), err
    return err


def test_overlapping_training_seeds_are_refused(capsys, tmp_path):
    err = refused(capsys, ["--scenario", "deathmatch", "--seeds", "4", "--train-seed-base", "3", "--out", str(tmp_path / "c")])
    assert "overlap" in err


def test_actor_is_not_how_compare_takes_its_actors(capsys, tmp_path):
    assert "--actors" in refused(capsys, ["--actor", "random", "--out", str(tmp_path / "c")])


@pytest.mark.engine
def test_a_tiny_comparison_is_paired_and_audited(tmp_path, capsys):
    out, png = tmp_path / "c", tmp_path / "returns.png"
    code = main(["compare", "--scenario", "deathmatch", "--timeout", "1.5", "--no-eye", "--actors", "rules", "memory",
                 "--seeds", "2", "--train-seeds", "1", "--no-decompose", "--workers", "2", "--out", str(out),
                 "--png", str(png)])
    printed = capsys.readouterr().out
    assert code == 0, printed
    report = json.loads((out / "compare.json").read_text())
    assert report["evaluation_seeds"] == [1, 2] and report["training_seeds"] == [3]
    assert set(report["returns"]) == {"rules", "memory"}
    assert all(set(r) == {"1", "2"} for r in report["returns"].values())
    assert report["paired"][0]["a"] == "memory" and report["paired"][0]["n"] == 2
    assert report["audit"]["failed"] == [] and report["audit"]["audited"] == 5
    assert [e["record"].rsplit("/", 1)[-1] for e in EvidenceMemory.load(out / "memory.json").learned] == ["seed-3.jsonl"]
    assert png.read_bytes()[:4] == b"\x89PNG"
    assert "memory − rules" in printed
