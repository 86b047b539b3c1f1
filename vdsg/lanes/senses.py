"""The senses the runtime owns, wired for any engine: the odometer with the stuck rule, and the eye.

`MotionSense` measures the pilot's own pace and turn gain from what it asked and where it went,
runs the stuck rule on the same evidence, and — through the actuator's Escape protocol — takes
over the movement while an escape is on. `EyeSense` looks at every frame, is taught by the
engine's own buffers (a Teacher), and reports its agreement and ranging error as numbers.
"""

from __future__ import annotations

import math
from typing import Any, Callable, Protocol

import numpy as np

from vdsg.actuator import Motion
from vdsg.engines.base import Observation, Pose, Units
from vdsg.facts import Facts
from vdsg.senses.eye import Eye
from vdsg.senses.lesson import Lesson
from vdsg.senses.odometer import Odometer
from vdsg.senses.ranging import RangeProfile
from vdsg.stuck import BlockLearner, StuckGuard


class BodyAwareBlocks:
    """The navigator's learn_blocked, minus points beside an enemy: a body in the way is not a wall."""

    def __init__(self, navigator: BlockLearner, clearance: float) -> None:
        self.navigator = navigator
        self.clearance = clearance
        self.enemies: tuple[tuple[float, float], ...] = ()

    def learn_blocked(self, points) -> None:
        free = [p for p in points
                if all(math.hypot(p[0] - x, p[1] - y) > self.clearance for x, y in self.enemies)]
        if free:
            self.navigator.learn_blocked(free)

    def forget_route(self) -> None:
        self.navigator.forget_route()


class MotionSense:
    """Odometer + stuck guard. The actuator calls `motion` every decision and `executed` after it.

    The odometer learns from every decision. The stuck rule judges only the route's own movement
    (EXPLORE, HEAL, RESUPPLY and the escape itself): a strafe against a wall in a fight, or a
    monster standing in the way, is not the map refusing the pilot, so those decisions count as
    "chose not to move", and no cell beside an enemy is ever learned as a wall.
    """

    name = "odometer"

    def __init__(self, units: Units, navigator: BlockLearner | None = None) -> None:
        self.units = units
        self.blocks = BodyAwareBlocks(navigator, 3 * units.player_radius) if navigator is not None else None
        self.reset()

    def reset(self) -> None:
        """A new episode: the pace is measured afresh (a new map may differ), no escape is on."""
        self.odometer = Odometer(self.units)
        self.guard = StuckGuard(self.units, self.odometer, self.blocks)
        self._asked: Motion | None = None
        self._judged = False
        self._from: Pose | None = None
        self._sentence = ""

    def motion(self, facts: Facts, allowed: bool) -> tuple[Motion, str] | None:
        """Account for the last decision, then (when allowed) the escape's movement, if one is on."""
        if self.blocks is not None:
            self.blocks.enemies = tuple((e.x, e.y) for e in facts.enemies)
        if self._asked is not None and self._from is not None:
            a = self._asked
            turn = max(-180.0, min(180.0, a.turn_deg))
            self.odometer.observe(a.forward, a.strafe, turn, self._from, facts.pose)
            forward, strafe = (a.forward, -a.strafe) if self._judged else (0.0, 0.0)
            plan = self.guard.observe(forward, strafe, self._from, facts.pose, profile_of(facts, self.units))
            if plan is not None:
                self._sentence = plan.sentence
        command = self.guard.command()
        if command is None or not allowed:
            return None
        return Motion(command.forward, -command.strafe, command.turn_deg), self._sentence

    def executed(self, motion: Motion, facts: Facts, judged: bool = True) -> None:
        """What was asked this decision, and whether the stuck rule should judge its outcome."""
        self._asked = motion
        self._judged = judged
        self._from = facts.pose

    def observe(self, obs: Observation, facts: Facts, motion: Any) -> dict | None:
        o = self.odometer
        return {
            "pace": None if o.pace is None else round(o.pace, 2),
            "turn_gain": None if o.turn_gain is None else round(o.turn_gain, 3),
            "settled_after": o.settled_after,
            "stuck_events": len(self.guard.events),
            "escaping": self.guard.active,
        }


def profile_of(facts: Facts, units: Units) -> RangeProfile:
    distances = np.asarray(facts.range_profile or (), dtype=float)
    if distances.size == 0:
        distances = np.full(1, np.nan)
    return RangeProfile.from_columns(distances, units.fov_deg)


class Teacher(Protocol):
    """An engine's own buffers turned into a lesson for the eye (vdsg/senses/teacher_*.py)."""

    def lesson(self, obs: Observation) -> Lesson | None: ...


class EyeSense:
    """The eye as a sense: look, be taught, and say how well it sees every `speak_every_s`."""

    name = "eye"

    def __init__(self, units: Units, teacher: Teacher, *, status_bar_rows: int = 0, speak_every_s: float = 10.0,
                 odometer: Odometer | None = None) -> None:
        self.units = units
        self.teacher = teacher
        self.eye = Eye(units, status_bar_rows=status_bar_rows, odometer=odometer)
        self.speak_every = max(1, round(speak_every_s / units.seconds_per_decision))
        self._n = 0

    def observe(self, obs: Observation, facts: Facts, motion: Any) -> dict | None:
        if obs.frame is None:
            return None
        look = self.eye.look_and_learn(obs.frame, self.teacher.lesson(obs))
        self._n += 1
        score = self.eye.score
        out: dict[str, Any] = {"agreement": _rounded(score.agreement)}
        cards = [c for c in look.cards if c.kind.word in ("enemy", "pickup", "door")]
        if cards:
            out["cards"] = [c.sentence(self.units) for c in cards[:4]]
        if self._n % self.speak_every == 0:
            out["say"] = self.eye.describe()
        return out


def _rounded(x: float | None) -> float | None:
    return None if x is None or (isinstance(x, float) and math.isnan(x)) else round(float(x), 4)


class DoomTeacherAdapter:
    """DOOM's teacher: the labels and depth buffers, with doors from the navigator's map."""

    def __init__(self, units: Units, door_rays: Callable[[Pose], Callable[[float, float], bool]] | None) -> None:
        from vdsg.senses.teacher_doom import DoomTeacher

        self.teacher = DoomTeacher(units)
        self.door_rays = door_rays

    def lesson(self, obs: Observation) -> Lesson | None:
        d = obs.detail
        if d is None:
            return None
        along = self.door_rays(obs.pose) if self.door_rays is not None else None
        return self.teacher.teach(d.depth, d.labels_buffer, d.labels, along)
