"""The eye as a sense: it looks at every frame, is taught by the engine's own buffers (a Teacher,
one per engine package), and reports its agreement and ranging error as numbers."""

from __future__ import annotations

import math
from typing import Any, Protocol

from vdsg.engines.base import Observation, Units
from vdsg.facts import Facts
from vdsg.senses.eye.lesson import Lesson
from vdsg.senses.eye.model import Eye
from vdsg.senses.odometer import Odometer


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
