"""Short real episodes through the whole runtime on every shipped map: record written, audit passes."""

from __future__ import annotations

import io
import json

import pytest

from vdsg.audit import audit
from vdsg.console import Console
from vdsg.engines.base import Outcome
from vdsg.wolf.lane import door_tally_of_record
from vdsg.session import RunConfig, build_run

RAN = {Outcome.EXIT_REACHED.value, Outcome.TIMED_OUT.value, Outcome.DIED.value}


def play(tmp_path, map_number: int, seed: int, timeout_s: float):
    record = tmp_path / f"map{map_number}-seed{seed}.jsonl"
    config = RunConfig(engine="wolf", map=str(map_number), seed=seed, timeout_s=timeout_s)
    run = build_run(config, record_path=record, console=Console("quiet", io.StringIO()))
    return run, run.play(), record


@pytest.mark.parametrize("map_number", [1, 2, 3])
def test_a_short_episode_on_each_shipped_map_is_recorded_and_audited(tmp_path, map_number):
    run, summary, record = play(tmp_path, map_number, seed=map_number, timeout_s=6.0)
    assert summary["outcome"] in RAN and summary["error"] is None
    report = audit(record)
    assert report.passed and report.has_summary and report.decisions == summary["decisions"] > 0
    lines = [json.loads(t) for t in record.read_text().splitlines()]
    header = lines[0]
    assert header["engine"]["map_number"] == map_number and header["units"]["length_unit"] == "tile"
    assert "WolfLaneSituation" in header["stages"]
    nav = header["navigator"]
    assert nav["exit_reachable_with_map_keys"] and nav["doors"] > 0
    assert [e["what"] for e in nav["exits"]] == ["the elevator"]
    assert door_tally_of_record(record) == run.extras["doors"]
    decisions = [l for l in lines if l["type"] == "decision"]
    assert all(l["facts"]["in_hand"] in ("knife", "pistol", "machine_gun", "chaingun") for l in decisions)
    assert any(l["route"] for l in decisions)


def test_map_one_is_cleared_through_its_doors_and_the_gold_door(tmp_path):
    run, summary, record = play(tmp_path, 1, seed=1, timeout_s=180.0)
    assert summary["outcome"] == Outcome.EXIT_REACHED.value
    routes = [json.loads(t).get("route", "") for t in record.read_text().splitlines()]
    assert any("picked up the gold key" in r for r in routes)
    assert any(r.startswith("opening the door at (18, 3)") for r in routes)  # the gold door
    assert any(r.startswith("at the elevator: using it") for r in routes)
    ledger = run.extras["doors"]
    assert ledger.door_presses >= 3 and 0 < ledger.share < 0.5
    assert audit(record).passed


def test_the_same_senses_run_on_wolf_in_tiles(tmp_path):
    """The odometer, the stuck rule and the eye ride the Wolf lane as they ride DOOM's; the pace the
    odometer settles at is the engine's own run thrust (RUNMOVE · MOVESCALE per tic, 8 tics, in tiles)."""
    from vdsg.wolf.engine.constants import MOVESCALE, RUNMOVE, TILEGLOBAL
    from vdsg.senses.motion import MotionSense

    run, summary, record = play(tmp_path, 1, seed=1, timeout_s=20.0)
    assert isinstance(run.referee.actuator.escape, MotionSense)
    last = [json.loads(t) for t in record.read_text().splitlines() if '"decision"' in t][-1]
    odometer = last["senses"]["odometer"]
    run_thrust = RUNMOVE * MOVESCALE * run.engine.units.tics_per_decision / TILEGLOBAL
    assert odometer["settled_after"] is not None
    assert odometer["pace"] == pytest.approx(run_thrust, rel=0.05)
    assert 0.0 <= last["senses"]["eye"]["agreement"] <= 1.0
