"""The record's survey: the longest idle run (apart under a hold-position order) and the explored
share of the reachable area on a DOOM map, from the WAD alone."""

from __future__ import annotations

import json

import pytest

from vdsg.bench.survey import survey


def _decision(n, pressed=(), turn=None, orders=(), x=0.0, y=0.0):
    masked = {"pressed": list(pressed)} | ({"turn_deg": turn} if turn is not None else {})
    return {"type": "decision", "n": n, "masked": masked, "orders": [{"text": o} for o in orders],
            "pose": {"x": x, "y": y, "angle_deg": 0.0}}


def _record(tmp_path, decisions, engine=None):
    path = tmp_path / "record.jsonl"
    lines = [{"type": "header", "engine": engine or {"engine": "fake"}}, *decisions, {"type": "summary"}]
    path.write_text("".join(json.dumps(line) + "\n" for line in lines) + '{"type": "decis', encoding="utf-8")
    return path


def test_idle_runs_count_decisions_that_pressed_and_turned_nothing(tmp_path):
    d = ([_decision(i) for i in range(3)] + [_decision(3, turn=10.0)] + [_decision(4 + i) for i in range(5)]
         + [_decision(9, ["forward"])] + [_decision(10 + i, orders=["hold position"]) for i in range(7)])
    found = survey(_record(tmp_path, d))
    assert (found.decisions, found.longest_idle, found.longest_idle_holding) == (17, 5, 7)
    assert found.explored is None  # the fake engine has no map to explore


@pytest.fixture(scope="module")
def e1m1():
    from vdsg.doom.adapter import embedded_iwad
    from vdsg.doom.explored import reachable_area

    engine = {"engine": "doom", "iwad": str(embedded_iwad()), "map": "E1M1", "skill": 3}
    return engine, reachable_area(engine["iwad"], "E1M1", (), 3)


def test_the_explored_share_grows_from_the_start_to_the_whole_reachable_area(tmp_path, e1m1):
    from vdsg.doom.wad import load_map

    engine, (grid, reach) = e1m1
    spawn = load_map(engine["iwad"], "E1M1").spawn_start()
    start = survey(_record(tmp_path, [_decision(0, x=spawn.x, y=spawn.y)], engine)).explored
    assert 0.0 < start < 0.05
    everywhere = [_decision(i, x=grid.centre(int(c))[0], y=grid.centre(int(c))[1])
                  for i, c in enumerate(reach.reshape(-1).nonzero()[0])]
    assert survey(_record(tmp_path, everywhere, engine)).explored == 1.0
