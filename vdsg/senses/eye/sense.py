"""The eye as a sense: it looks at every frame, is taught by the engine's own buffers (a Teacher,
one per engine package), and reports its agreement and ranging error as numbers."""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Protocol

from vdsg.engines.base import Observation, Units
from vdsg.facts import Facts
from vdsg.senses.base import Reading
from vdsg.senses.eye.lesson import Lesson
from vdsg.senses.eye.model import Eye
from vdsg.senses.odometer import Odometer


class Teacher(Protocol):
    """An engine's own buffers turned into a lesson for the eye (vdsg/senses/teacher_*.py)."""

    def lesson(self, obs: Observation) -> Lesson | None: ...


@dataclass(frozen=True, kw_only=True)
class EyeReading(Reading):
    """The cards the eye reads now (value: their sentences), its ranging error and its agreement.

    `agreement` is the fraction of columns the teacher agreed with over every look (the record's
    figure); `teacher_agreement` the recent one.
    """

    agreement: float | None = None

    def record(self) -> dict[str, Any]:
        out: dict[str, Any] = {"agreement": _rounded(self.agreement)}
        if self.value:
            out["cards"] = list(self.value)
        return out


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

    def observe(self, obs: Observation, facts: Facts, motion: Any) -> EyeReading | None:
        if obs.frame is None:
            return None
        look = self.eye.look_and_learn(obs.frame, self.teacher.lesson(obs))
        self._n += 1
        score = self.eye.score
        cards = [c for c in look.cards if c.kind.word in ("enemy", "pickup", "door")]
        return EyeReading(
            value=tuple(c.sentence(self.units) for c in cards[:4]), error=score.epsilon(),
            teacher_agreement=score.recent_agreement, samples=score.frames, agreement=score.agreement,
            say=self.eye.describe() if self._n % self.speak_every == 0 else None,
        )


def _rounded(x: float | None) -> float | None:
    return None if x is None or (isinstance(x, float) and math.isnan(x)) else round(float(x), 4)
