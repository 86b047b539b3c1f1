"""One Sense protocol: each sense returns a typed Reading; the record keeps `record()`, the console `say`."""

from __future__ import annotations

import io
import json

import numpy as np

from vdsg.actors.rules import RuleActor
from vdsg.actuator import Actuator, Motion
from vdsg.console import Console
from vdsg.engines.base import Pose, Units
from vdsg.engines.fake import FakeEngine, Thing
from vdsg.engines.fake_situation import FakeSituation
from vdsg.facts import Facts
from vdsg.intake import StandingOrders
from vdsg.referee import Referee
from vdsg.senses.base import Reading, Sense
from vdsg.senses.eye.classes import Seen
from vdsg.senses.eye.sense import EyeReading, EyeSense
from vdsg.senses.motion import MotionReading, MotionSense

from tests.senses import synthetic

UNITS = Units("map unit", 32.0, 35.0, 4, 16.0, 90.0)


def at(x: float) -> Facts:
    return Facts(tic=0, pose=Pose(x, 0.0, 0.0), health=100.0, armour=0.0, in_hand=None, arms=(),
                 weapon_ready=True, enemies=(), pickups=(), threats=(), damage_taken=0.0, ground_behind=False,
                 keys_held=frozenset(), range_profile=None)


def test_motion_sense_reads_pace_as_a_number_and_records_its_fields():
    sense = MotionSense(UNITS)
    assert isinstance(sense, Sense)
    facts = at(0.0)
    for i in range(12):
        sense.motion(facts, allowed=True)
        sense.executed(Motion(1.0, 0.0, 0.0), facts)
        facts = at(10.0 * (i + 1))
    sense.motion(facts, allowed=True)
    reading = sense.observe(None, facts, None)
    assert isinstance(reading, MotionReading) and reading.say is None
    assert reading.value == sense.odometer.pace and isinstance(reading.value, float)
    assert reading.error == sense.odometer.reading().error and reading.samples == sense.odometer.reading().samples
    assert reading.record() == {"pace": round(sense.odometer.pace, 2), "turn_gain": sense.odometer.turn_gain,
                                "settled_after": sense.odometer.settled_after, "stuck_events": 0, "escaping": False}


class PerfectTeacher:
    def __init__(self, scene, distances):
        self.scene, self.distances = scene, distances

    def lesson(self, obs):
        return synthetic.lesson(self.scene, self.distances)


class Framed:
    def __init__(self, frame):
        self.frame = frame


def test_eye_sense_agreement_is_a_number_and_it_speaks_only_every_so_often():
    scene = synthetic.wall_scene(40, Seen.WALL)
    distances = np.full(len(scene), 200.0)
    sense = EyeSense(UNITS, PerfectTeacher(scene, distances), speak_every_s=3 * UNITS.seconds_per_decision)
    assert isinstance(sense, Sense)
    assert sense.observe(Framed(None), at(0.0), None) is None  # no frame, nothing to report
    readings = [sense.observe(Framed(synthetic.render(scene)), at(0.0), None) for _ in range(3)]
    assert all(isinstance(r, EyeReading) for r in readings)
    assert [r.say is not None for r in readings] == [False, False, True]
    last = readings[-1]
    assert isinstance(last.agreement, float) and 0.0 <= last.agreement <= 1.0
    assert last.samples == 3 and last.record()["agreement"] == round(last.agreement, 4)
    assert "say" not in last.record()


class Speaker:
    """A sense that reports a number every decision and speaks on the second."""

    name = "speaker"

    def __init__(self):
        self.n = 0

    def observe(self, obs, facts, motion):
        self.n += 1
        return Reading(float(self.n), 0.5, samples=self.n, say="second" if self.n == 2 else None)


def test_referee_records_the_reading_and_speaks_its_sentence_apart(tmp_path):
    engine = FakeEngine(things=(Thing(1, "enemy", 100, 0),), timeout_tics=800)
    out = io.StringIO()
    referee = Referee(engine, FakeSituation(engine.units), RuleActor(engine.units), Actuator(engine.units),
                      StandingOrders(), console=Console("json", out), senses=[Speaker()], max_decisions=3)
    lines = []
    referee.hooks.on_decision.append(lambda obs, facts, line: lines.append(line))
    referee.run(1)
    assert [line["senses"]["speaker"] for line in lines] == [
        {"value": float(n), "error": 0.5, "teacher_agreement": None, "samples": n} for n in (1, 2, 3)]
    events = [json.loads(e) for e in out.getvalue().splitlines()]
    spoken = [e for e in events if e.get("event") == "sense"]
    assert [(e["say"], e["sense"]) for e in spoken] == [("second", "speaker")]
