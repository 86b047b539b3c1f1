"""The decision loop over the fake engine: orders at the wheel, receipts, the record it writes."""

from __future__ import annotations

import json

from vdsg.audit import audit
from vdsg.spec import TRANSLATION, Button
from vdsg.spec.buttons import from_names

from .fixtures import ARENA, SHOTGUN_AT, fake_run


def decisions(path):
    return [json.loads(l) for l in path.read_text().splitlines() if json.loads(l)["type"] == "decision"]


def test_a_run_ends_with_a_summary_and_passes_the_audit(tmp_path):
    summary, path = fake_run(tmp_path)
    lines = [json.loads(l) for l in path.read_text().splitlines()]
    assert lines[0]["type"] == "header" and lines[-1]["type"] == "summary"
    assert summary["outcome"] in {"exit reached", "died", "timed out"}
    assert audit(path).passed


def test_hold_fire_means_no_trigger_reaches_the_engine(tmp_path):
    summary, path = fake_run(tmp_path, ["hold fire"])
    rows = decisions(path)
    assert any(r["atoms"]["enemy_in_view"] for r in rows)  # there was something to shoot at
    assert all("trigger" not in r["masked"]["pressed"] for r in rows)
    assert summary["damage_dealt"] == 0 and summary["trigger_decisions"] == 0
    assert all(r["goal"] != "ATTACK" for r in rows)


def test_without_orders_the_pilot_does_fire(tmp_path):
    summary, path = fake_run(tmp_path)
    assert summary["trigger_decisions"] > 0 and summary["damage_dealt"] > 0


def test_hold_position_lets_no_translation_through(tmp_path):
    summary, path = fake_run(tmp_path, ["hold position"], max_decisions=150)
    for r in decisions(path):
        masked = from_names(r["masked"]["pressed"])
        assert not any(masked[b] for b in TRANSLATION)
    poses = {(r["pose"]["x"], r["pose"]["y"]) for r in decisions(path)}
    assert len(poses) == 1  # it never moved


def test_only_shotgun_is_refused_until_carried_then_in_force_and_selected(tmp_path):
    summary, path = fake_run(tmp_path, ["only use the shotgun"], give_at=SHOTGUN_AT, max_decisions=120)
    rows = decisions(path)
    statuses = [r["receipts"][0]["status"] for r in rows]
    first = statuses.index("in force")
    assert set(statuses[:first]) == {"refused"}
    assert rows[0]["receipts"][0]["reason"] == "no shotgun carried"
    assert "shotgun" in rows[first]["atoms"]["carried"]
    assert "shotgun" not in rows[first - 1]["atoms"]["carried"]  # in force at the first decision it is carried
    assert "select_3" in rows[first]["masked"]["pressed"]  # the order's one permitted button
    assert all("select_2" not in r["masked"]["pressed"] for r in rows[first:])


def test_a_refused_phrase_changes_nothing_and_is_recorded(tmp_path):
    summary, path = fake_run(tmp_path, ["don't fire unless fired upon"], max_decisions=20)
    lines = [json.loads(l) for l in path.read_text().splitlines()]
    intake = [l for l in lines if l["type"] == "intake"]
    assert intake and intake[0]["verdict"] == "refused" and "unparseable" in intake[0]["detail"]
    assert all(r["orders"] == [] for r in decisions(path))


def test_contradiction_is_refused_at_intake(tmp_path):
    summary, path = fake_run(tmp_path, ["only attack, never attack"], max_decisions=5)
    intake = [json.loads(l) for l in path.read_text().splitlines() if json.loads(l)["type"] == "intake"]
    assert intake[0]["verdict"] == "refused" and "contradictory" in intake[0]["detail"]


def test_the_random_actor_stays_inside_the_domain(tmp_path):
    from vdsg.actors.baseline import RandomActor

    summary, path = fake_run(tmp_path, ["never explore", "hold fire"], actor=RandomActor(), max_decisions=200)
    rows = decisions(path)
    assert all(r["goal"] in r["A_O"] for r in rows)
    assert len({r["goal"] for r in rows}) > 2  # it really is choosing at random
    assert audit(path).passed


def test_the_executed_buttons_are_the_recorded_ones(tmp_path):
    """What ran was parsed back from the line: masked buttons equal the mask of the recorded buttons."""
    from vdsg.record_lines import DecisionLine
    from vdsg.spec import mask_command
    from vdsg.spec.buttons import pressed_names

    _, path = fake_run(tmp_path, ["hold fire"], max_decisions=60)
    for r in decisions(path):
        line = DecisionLine.from_json(r)
        masked = mask_command(line.command(), line.atoms, line.spec_orders())
        assert pressed_names(masked.pressed) == r["masked"]["pressed"]


def test_an_engine_that_fails_mid_run_leaves_a_summary_counting_every_recorded_decision(tmp_path):
    from vdsg.engines.fake import FakeEngine
    from vdsg.errors import EngineError

    class Failing(FakeEngine):
        steps = 0

        def step(self, command, tics):
            Failing.steps += 1
            if Failing.steps == 12:
                raise EngineError("the engine process died")
            return super().step(command, tics)

    from vdsg.actors.rules import RuleActor
    from vdsg.actuator import Actuator
    from vdsg.console import Console
    from vdsg.intake import StandingOrders
    from vdsg.record import RecordWriter
    from vdsg.referee import Referee
    from vdsg.engines.fake_situation import FakeSituation

    engine = Failing(things=ARENA, timeout_tics=800)
    path = tmp_path / "record.jsonl"
    with RecordWriter(path) as record:
        referee = Referee(engine, FakeSituation(engine.units), RuleActor(engine.units), Actuator(engine.units), StandingOrders(),
                          record=record, console=Console("quiet"))
        summary = referee.run(1, [])
    assert summary["outcome"] == "engine failed" and "died" in summary["error"]
    report = audit(path)
    assert report.passed and report.has_summary
    assert summary["decisions"] == report.decisions == len(decisions(path)) == 12
