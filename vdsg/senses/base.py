"""The Sense protocol and the Reading it returns: a value that always carries its own error.

docs/design.md §3: "senses report their own error". A Reading is what the console shows for a sense, so
the error and the agreement with a teacher live in the type rather than in a log line.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Protocol, runtime_checkable


@dataclass(frozen=True)
class Reading:
    """What a sense reports now.

    value: the sense's estimate (a number or a record), None while it has nothing to say.
    error: its own error in the value's units (a spread, or a relative error; the sense documents
        which), None while unmeasured.
    teacher_agreement: fraction in [0, 1] of recent judgements a teacher agreed with, None when the
        sense has no teacher or has not been compared yet.
    samples: how many observations the value rests on.
    """

    value: Any
    error: float | None
    teacher_agreement: float | None = None
    samples: int = 0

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
    """A sense is read once per decision after it has observed that decision."""

    name: str

    def reading(self) -> Reading: ...
