"""The Sense protocol and the Reading it returns: a value that always carries its own error.

docs/design.md §3: "senses report their own error". Every sense is observed once per decision by
the referee and returns a Reading (or None while it has nothing to report). The reading keeps
apart what goes into the record (`record()`, the decision line's `senses.<name>` entry) and what
the console hears (`say`, a sentence only when the sense speaks now); its error and its agreement
with a teacher are numbers, in the type, not in a log line.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable

from vdsg.engines.base import Observation
from vdsg.facts import Facts


@dataclass(frozen=True)
class Reading:
    """What a sense reports now.

    value: the sense's estimate (a number or a record), None while it has nothing to say.
    error: its own error in the value's units (a spread, or a relative error; the sense documents
        which), None while unmeasured.
    teacher_agreement: fraction in [0, 1] of recent judgements a teacher agreed with, None when the
        sense has no teacher or has not been compared yet.
    samples: how many observations the value rests on.
    say: a sentence for the console when the sense speaks this decision, else None (never recorded).
    """

    value: Any
    error: float | None
    teacher_agreement: float | None = None
    samples: int = 0
    say: str | None = None

    def record(self) -> dict[str, Any]:
        """The fields the decision line keeps for this sense (plain JSON values)."""
        return {"value": self.value, "error": self.error, "teacher_agreement": self.teacher_agreement,
                "samples": self.samples}

    def describe(self, unit: str = "") -> str:
        """One short phrase for the console, e.g. `66.3 ± 1.2 map unit (n=40)`."""
        if self.value is None:
            return "not measured yet"
        if isinstance(self.value, (int, float)):
            text = f"{self.value:.1f}"
        else:
            text = str(self.value)
        if self.error is not None:
            text += f" ± {self.error:.2g}"
        if unit:
            text += f" {unit}"
        text += f" (n={self.samples})"
        if self.teacher_agreement is not None:
            text += f", teacher agrees {100 * self.teacher_agreement:.0f}%"
        return text


@runtime_checkable
class Sense(Protocol):
    """A sense run once per decision; `name` keys its entry in the record's `senses`.

    `motion` is the movement the actuator chose this decision (vdsg.actuator.Motion).
    """

    name: str

    def observe(self, obs: Observation, facts: Facts, motion: Any) -> Reading | None: ...
