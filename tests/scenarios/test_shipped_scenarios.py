"""Every scenario the vizdoom package ships loads and plays a short episode: its own reward is in
every decision line and in the summary, the record audits, and no button the scenario lacks is
ever sent to the engine (the commands are caught on their way into ViZDoom)."""

from __future__ import annotations

import io
import json
import math

import pytest

from vdsg.audit import audit
from vdsg.commands.bench import RAN
from vdsg.console import Console
from vdsg.doom.scenario import shipped_scenarios
from vdsg.session import RunConfig, build_run

pytestmark = pytest.mark.engine

SHORT_S = 1.0  # game seconds: enough for a few decisions, short enough for the whole set


@pytest.mark.parametrize("name", shipped_scenarios())
def test_a_shipped_scenario_plays_with_its_own_reward(name, tmp_path):
    record = tmp_path / "record.jsonl"
    built = build_run(RunConfig(scenario=name, timeout_s=SHORT_S, eye=False, seed=3), record_path=record,
                      console=Console("quiet", io.StringIO()))
    engine = built.engine
    available = [b.name for b in engine._game.get_available_buttons()]
    sent: list[list[float]] = []
    to_action = engine._action

    def witness(command, tics):  # the action vector exactly as it goes to DoomGame.make_action
        action = to_action(command, tics)
        sent.append(list(action))
        return action

    engine._action = witness
    summary = built.play()
    assert summary["outcome"] in RAN, summary
    assert summary["decisions"] >= 1
    lines = [json.loads(x) for x in record.read_text().splitlines()]
    header, decisions = lines[0], [x for x in lines if x["type"] == "decision"]
    scenario = header["engine"]["scenario"]
    assert scenario["name"] == name and scenario["buttons"] == available
    assert all(isinstance(d["reward"], (int, float)) for d in decisions)
    # The lines' rewards add up to the summary's return up to the reward after the last decision.
    assert math.isfinite(summary["return"]) and lines[-1]["return"] == summary["return"]
    assert len(sent) == len(decisions) and all(len(a) == len(available) for a in sent)
    assert audit(record).passed
