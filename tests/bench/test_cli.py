"""`vdsg bench` from the command line: bad arguments are one line and exit 2; a real short bench."""

from __future__ import annotations

import json
import re

import pytest

from vdsg.audit import audit
from vdsg.cli import main


def refused(capsys, argv) -> str:
    try:
        code = main(["bench", *argv])
    except SystemExit as exc:  # argparse's own usage errors
        code = exc.code
    err = capsys.readouterr().err.strip()
    assert code == 2, err
    assert len(err.splitlines()) == 1 and err.startswith("vdsg: "), err
    return err


def test_no_seeds_is_refused(capsys, tmp_path):
    assert "--seeds must be at least 1, not `0`" in refused(capsys, ["--seeds", "0", "--out", str(tmp_path)])


def test_map_and_maps_together_are_refused(capsys, tmp_path):
    assert "either --map or --maps" in refused(capsys, ["--map", "E1M1", "--maps", "E1M2", "--out", str(tmp_path)])


def test_an_unknown_map_among_several_is_refused_before_any_episode(capsys, tmp_path):
    assert "E9M9" in refused(capsys, ["--maps", "E1M1", "E9M9", "--out", str(tmp_path)])
    assert not list(tmp_path.glob("*.jsonl"))


def test_no_workers_is_refused(capsys, tmp_path):
    assert "--workers must be at least 1" in refused(capsys, ["--workers", "0", "--out", str(tmp_path)])


def test_an_unknown_actor_is_refused(capsys, tmp_path):
    assert "invalid choice: 'genius'" in refused(capsys, ["--actor", "genius", "--out", str(tmp_path)])


def test_a_refused_order_is_refused_before_any_episode(capsys, tmp_path):
    err = refused(capsys, ["--order", "dance wildly", "--out", str(tmp_path)])
    assert err.startswith("vdsg: --order `dance wildly` refused")
    assert not any(tmp_path.iterdir())


def test_a_skill_outside_the_engine_range_is_refused_once(capsys, tmp_path):
    err = refused(capsys, ["--engine", "doom", "--skill", "9", "--seeds", "3", "--out", str(tmp_path)])
    assert "skill `9` is outside 1..5" in err
    assert not any(tmp_path.iterdir())


@pytest.mark.engine
def test_a_short_real_bench_on_e1m1(capsys, tmp_path):
    out = tmp_path / "bench"
    code = main(["bench", "--engine", "doom", "--map", "E1M1", "--seeds", "2", "--timeout", "5", "--workers", "2",
                 "--out", str(out)])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    records = sorted(out.glob("seed-*.jsonl"))
    assert [p.name for p in records] == ["seed-1.jsonl", "seed-2.jsonl"]
    for path in records:
        report = audit(path)
        assert report.passed and report.has_summary and report.decisions > 0
    rows = [line for line in captured.out.splitlines() if re.match(r"\s*[12]\s{2}", line)]
    assert len(rows) == 2 and all("passed" in line for line in rows)
    assert re.search(r"^\[1/2\] seed [12]: ", captured.err, re.M) and re.search(r"^\[2/2\] seed [12]: ", captured.err, re.M)
    assert "cleared " in captured.out and "audit: 2/2 records passed" in captured.out
    saved = json.loads((out / "bench.json").read_text())
    assert sorted(r["seed"] for r in saved["rows"]) == [1, 2] and saved["summary"]["episodes"] == 2
    # the same bench again into the same folder would overwrite its records: refused
    assert main(["bench", "--seeds", "2", "--timeout", "5", "--out", str(out)]) == 2
    assert "already exists" in capsys.readouterr().err


@pytest.mark.engine
def test_json_is_one_object_with_a_row_per_episode(capsys, tmp_path):
    code = main(["bench", "--seeds", "1", "--seed-base", "7", "--timeout", "3", "--workers", "1", "--json",
                 "--order", "hold fire", "--out", str(tmp_path)])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    report = json.loads(captured.out)  # stdout holds the JSON object and nothing else
    assert [r["seed"] for r in report["rows"]] == [7] and report["seeds"] == [7]
    row = report["rows"][0]
    assert row["outcome"] == "timed out" and row["audit_passed"] and row["damage_dealt"] == 0
    assert report["config"]["orders"] == ["hold fire"] and report["summary"]["episodes"] == 1
    assert "[1/1] seed 7: timed out after" in captured.err


@pytest.mark.engine
def test_a_short_real_bench_over_several_wolf_maps(capsys, tmp_path):
    code = main(["bench", "--engine", "wolf", "--maps", "1", "2", "--seeds", "2", "--timeout", "3", "--workers", "2",
                 "--json", "--out", str(tmp_path)])
    captured = capsys.readouterr()
    assert code == 0, captured.err
    report = json.loads(captured.out)
    assert report["maps"] == ["1", "2"]
    assert [(r["map"], r["seed"]) for r in report["rows"]] == [("1", 1), ("1", 2), ("2", 1), ("2", 2)]
    assert all(r["audit_passed"] for r in report["rows"])
    assert set(report["summary"]["by_map"]) == {"1", "2"}
    assert sorted(p.name for p in tmp_path.glob("*.jsonl")) == ["1-seed-1.jsonl", "1-seed-2.jsonl",
                                                               "2-seed-1.jsonl", "2-seed-2.jsonl"]
    assert re.search(r"^\[\d/4\] 2 seed 1: ", captured.err, re.M)
