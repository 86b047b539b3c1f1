"""The bench runner over the fake engine, through real spawned worker processes: a row for every
episode — when the engine refuses, when a worker dies, when the bench is stopped with Ctrl-C."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

from vdsg.audit import audit
from vdsg.bench.runner import episodes_for, run_bench
from vdsg.session import RunConfig

from . import players

ROOT = Path(__file__).resolve().parents[2]


def bench(tmp_path: Path, play, seeds=4, workers=2):
    episodes = episodes_for(RunConfig(engine="fake"), range(1, seeds + 1), tmp_path)
    seen = []
    result = run_bench(episodes, workers=workers, play=play, on_row=seen.append)
    assert seen == result.rows  # progress is reported once per row, as each one finishes
    return {r.seed: r for r in result.rows}, result


def test_every_episode_is_a_row_and_every_record_passes_the_audit(tmp_path):
    rows, result = bench(tmp_path, players.play_fake)
    assert sorted(rows) == [1, 2, 3, 4] and not result.interrupted
    assert [rows[s].outcome for s in (1, 2, 3, 4)] == ["exit reached", "died", "exit reached", "died"]
    assert rows[2].death is not None and rows[2].death.source == "target" and rows[2].death.in_view
    for s, row in rows.items():
        assert row.record == str(tmp_path / f"seed-{s}.jsonl")
        assert row.audit_passed and audit(row.record).passed and audit(row.record).has_summary


def test_an_engine_that_refuses_to_start_is_an_engine_failed_row(tmp_path):
    rows, _ = bench(tmp_path, players.play_raising)
    assert rows[2].outcome == "engine failed" and rows[2].error == "the fake engine refused to start"
    assert rows[2].record is None and rows[2].audit_passed is None
    assert all(rows[s].outcome in ("exit reached", "died") for s in (1, 3, 4))


def test_a_worker_that_dies_is_a_row_and_its_neighbours_are_played_again(tmp_path):
    rows, _ = bench(tmp_path, players.play_dying_worker)
    assert sorted(rows) == [1, 2, 3, 4]
    assert rows[2].outcome == "engine failed" and "exit code 7" in rows[2].error
    assert rows[2].audit_passed  # its header was written and is intact
    assert all(rows[s].outcome in ("exit reached", "died") and rows[s].audit_passed for s in (1, 3, 4))


def test_a_worker_that_dies_before_writing_anything_is_still_a_row(tmp_path):
    rows, _ = bench(tmp_path, players.play_dying_at_start)
    assert rows[2].outcome == "engine failed" and "exit code 7" in rows[2].error and rows[2].record is None
    assert all(rows[s].outcome in ("exit reached", "died") for s in (1, 3, 4))
    for stopped in tmp_path.glob("seed-*.stopped-*.jsonl"):  # a neighbour stopped by the break, kept aside
        assert audit(stopped).passed


def test_ctrl_c_stops_the_pool_and_returns_the_rows_so_far(tmp_path):
    driver = subprocess.Popen(
        [sys.executable, "-m", "tests.bench.interrupt_driver", str(tmp_path), "4"],
        cwd=ROOT, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    deadline = time.monotonic() + 30
    while not all((tmp_path / f"seed-{s}.jsonl").exists() for s in (1, 2)):
        assert time.monotonic() < deadline and driver.poll() is None, driver.stderr.read() if driver.poll() else ""
        time.sleep(0.1)
    time.sleep(0.3)  # a few decisions into both episodes
    driver.send_signal(signal.SIGINT)
    out, err = driver.communicate(timeout=30)
    assert driver.returncode == 130, err
    report = json.loads(out)
    assert report["interrupted"]
    assert sorted(r["seed"] for r in report["rows"]) == [1, 2]  # seeds 3 and 4 never started: no rows
    for r in report["rows"]:
        assert r["outcome"] == "interrupted" and r["audit_passed"] and audit(r["record"]).has_summary
    assert not (tmp_path / "seed-3.jsonl").exists()


def test_several_maps_give_one_episode_per_map_and_seed_each_named_apart(tmp_path):
    episodes = episodes_for(RunConfig(engine="wolf"), [1, 2], tmp_path, maps=["1", "3"])
    assert [(e.map, e.seed, e.config.map, e.config.seed) for e in episodes] == [
        ("1", 1, "1", 1), ("1", 2, "1", 2), ("3", 1, "3", 1), ("3", 2, "3", 2)]
    assert len({e.key for e in episodes}) == 4 and episodes[2].record_path == str(tmp_path / "3-seed-1.jsonl")
    one = episodes_for(RunConfig(engine="wolf"), [1], tmp_path, maps=["2"])
    assert one[0].map is None and one[0].config.map == "2" and one[0].key == "seed-1"


def test_a_record_whose_last_line_changed_after_the_run_fails_the_bench_audit(tmp_path):
    """The worker keeps the head its referee wrote; a summary line edited on disk no longer has it."""
    from dataclasses import replace

    from vdsg.bench.worker import audit_row

    rows, _ = bench(tmp_path, players.play_fake, seeds=1, workers=1)
    row = rows[1]
    assert row.record_head is not None and row.audit_passed
    path = Path(row.record)
    raw = path.read_bytes().split(b"\n")[:-1]
    last = json.loads(raw[-1])
    last["kills_map"] = (last["kills_map"] or 0) + 1  # the engine's count: no decision shows it, only the head
    raw[-1] = json.dumps(last, separators=(",", ":")).encode()
    path.write_bytes(b"\n".join(raw) + b"\n")
    again = audit_row(replace(row, audit_passed=None, audit=None), row.record)
    assert not again.audit_passed
    assert "the last line is not the one written" in again.audit
