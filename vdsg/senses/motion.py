"""The motion sense: the odometer and the stuck rule, on any engine.

`MotionSense` measures the pilot's own pace and turn gain from what it asked and where it went,
runs the stuck rule on the same evidence, and — through the actuator's EscapeControl protocol — takes
over the movement while an escape is on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from vdsg.actuator import Motion
from vdsg.engines.base import Observation, Pose, Units
from vdsg.facts import Facts
from vdsg.senses.base import Reading
from vdsg.senses.eye.ranging import RangeProfile
from vdsg.senses.odometer import Odometer
from vdsg.stuck import BlockLearner, StuckGuard


@dataclass(frozen=True, kw_only=True)
class MotionReading(Reading):
    """The odometer's pace (value, with its spread as error) and the stuck rule's state."""

    turn_gain: float | None = None
    settled_after: int | None = None
    stuck_events: int = 0
    escaping: bool = False

    def record(self) -> dict[str, Any]:
        return {
            "pace": None if self.value is None else round(self.value, 2),
            "turn_gain": None if self.turn_gain is None else round(self.turn_gain, 3),
            "settled_after": self.settled_after,
            "stuck_events": self.stuck_events,
            "escaping": self.escaping,
        }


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

    def observe(self, obs: Observation, facts: Facts, motion: Any) -> MotionReading:
        o = self.odometer
        pace = o.reading()
        return MotionReading(
            value=pace.value, error=pace.error, samples=pace.samples, turn_gain=o.turn_gain,
            settled_after=o.settled_after, stuck_events=len(self.guard.events), escaping=self.guard.active,
        )


def profile_of(facts: Facts, units: Units) -> RangeProfile:
    distances = np.asarray(facts.range_profile or (), dtype=float)
    if distances.size == 0:
        distances = np.full(1, np.nan)
    return RangeProfile.from_columns(distances, units.fov_deg)
