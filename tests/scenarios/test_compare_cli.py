"""`vdsg compare`: bad arguments are one line and exit 2; a tiny comparison on the deathmatch arena
trains the memory on its own seeds, plays every actor on the same evaluation seeds, audits every
record and writes the paired statistics and the plot."""

from __future__ import annotations

import json

import pytest

from vdsg import session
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


def test_overlapping_training_seeds_are_refused(capsys, tmp_path, monkeypatch):
    def no_engine(*_a, **_k):
        raise AssertionError("an engine was started before the seeds were checked")

    monkeypatch.setattr(session, "build_engine", no_engine)
    err = refused(capsys, ["--scenario", "deathmatch", "--seeds", "4", "--train-seed-base", "3", "--out", str(tmp_path / "c")])
    assert "overlap" in err
    assert not (tmp_path / "c").exists()  # refused before the folder was made


def test_actor_is_not_how_compare_takes_its_actors(capsys, tmp_path):
    assert "--actors" in refused(capsys, ["--actor", "random", "--out", str(tmp_path / "c")])


def test_overrides_are_counted_from_the_reasons(tmp_path):
    from vdsg.commands.compare import overrides_in

    reasons = ["memory: EXPLORE here returned +4.0 over 28 encounters (8 failed); the rules chose RESUPPLY (+1.7 over 14, 4 failed)",
               "the rules: an enemy in view", "memory: ATTACK here returned +2.0 over 10 encounters (0 failed); "
               "the rules chose HEAL (-1.0 over 12, 0 failed)"]
    record = tmp_path / "r.jsonl"
    record.write_text("".join(json.dumps(line) + "\n" for line in
                              [{"type": "header"}, *({"type": "decision", "reason": r} for r in reasons), {"type": "summary"}]))
    count = overrides_in([str(record)])
    assert (count.decisions, count.overrides) == (3, 2)
    assert count.swaps == {"RESUPPLY -> EXPLORE": 1, "HEAL -> ATTACK": 1}
    assert "overrode the rules in 2 of 3 evaluation decisions" in count.sentence()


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
    assert report["overrides"]["decisions"] > 0 and "the memory overrode the rules in" in printed
