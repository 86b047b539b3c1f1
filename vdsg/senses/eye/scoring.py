"""How well the eye sees: agreement with its teacher per column and ranging error per class.

Agreement = the fraction of the columns the teacher names where the eye gave the same label
(a column the eye could not label counts as a disagreement). The ranging error of a class is
ε = median |d̂⊥ − d⊥| / d⊥ over the columns where eye and teacher agree on that class, the eye
could range, and the teacher's distance is known with the thing's whole extent in view. The same
error is also kept for the teacher's own apparent heights (the "law" error): it says how much of
ε is the height law itself and how much is the eye's segmentation.
"""

from __future__ import annotations

from collections import deque
from dataclasses import dataclass

import numpy as np

from vdsg.senses.eye.classes import CLASSES, Seen
from vdsg.senses.eye.labelling import NONE
from vdsg.senses.eye.lesson import Lesson


@dataclass(frozen=True)
class Comparison:
    """One look against one lesson."""

    labelled: int  # columns the teacher names
    agreed: int
    confusion: np.ndarray  # (classes, classes + 1): teacher class × eye class, last column = eye had none
    eye_errors: dict[Seen, np.ndarray]  # relative ranging errors with the eye's own heights
    law_errors: dict[Seen, np.ndarray]  # relative ranging errors with the teacher's heights

    @property
    def agreement(self) -> float | None:
        return self.agreed / self.labelled if self.labelled else None


def compare(
    eye_label: np.ndarray,
    eye_perp: np.ndarray,
    lesson: Lesson,
    k_table: np.ndarray,
) -> Comparison:
    """Score one look's labels and distances against the teacher's lesson."""
    named = lesson.labelled
    teacher = lesson.column_label
    confusion = np.zeros((len(CLASSES), len(CLASSES) + 1), dtype=np.int64)
    eye_index = np.where(eye_label == NONE, len(CLASSES), eye_label)
    np.add.at(confusion, (teacher[named], eye_index[named]), 1)
    agree = named & (eye_label == teacher)
    truth = lesson.distance_perp
    usable = agree & lesson.rangeable & np.isfinite(truth) & (truth > 0)
    eye_err, law_err = {}, {}
    with np.errstate(divide="ignore", invalid="ignore"):
        law_perp = k_table[np.where(teacher >= 0, teacher, 0)] / lesson.heights
    for cls in CLASSES:
        cols = usable & (teacher == cls)
        eye_ok = cols & np.isfinite(eye_perp)
        eye_err[cls] = np.abs(eye_perp[eye_ok] - truth[eye_ok]) / truth[eye_ok]
        law_ok = cols & np.isfinite(law_perp)
        law_err[cls] = np.abs(law_perp[law_ok] - truth[law_ok]) / truth[law_ok]
    return Comparison(int(named.sum()), int(agree.sum()), confusion, eye_err, law_err)


class EyeScore:
    """Running totals of comparisons: overall and recent agreement, confusion, ε per class."""

    def __init__(self, recent_frames: int = 100, error_window: int = 20_000) -> None:
        self.labelled = 0
        self.agreed = 0
        self.frames = 0
        self.confusion = np.zeros((len(CLASSES), len(CLASSES) + 1), dtype=np.int64)
        self._recent: deque[tuple[int, int]] = deque(maxlen=recent_frames)
        self._eye_errors = [deque(maxlen=error_window) for _ in CLASSES]
        self._law_errors = [deque(maxlen=error_window) for _ in CLASSES]

    def add(self, c: Comparison) -> None:
        self.frames += 1
        self.labelled += c.labelled
        self.agreed += c.agreed
        self.confusion += c.confusion
        self._recent.append((c.labelled, c.agreed))
        for cls in CLASSES:
            self._eye_errors[cls].extend(c.eye_errors[cls].tolist())
            self._law_errors[cls].extend(c.law_errors[cls].tolist())

    @property
    def agreement(self) -> float | None:
        return self.agreed / self.labelled if self.labelled else None

    @property
    def recent_agreement(self) -> float | None:
        labelled = sum(n for n, _ in self._recent)
        return sum(a for _, a in self._recent) / labelled if labelled else None

    def epsilon(self, cls: Seen | None = None, law: bool = False) -> float | None:
        """Median relative ranging error of a class (or of all classes pooled), None if unmeasured."""
        source = self._law_errors if law else self._eye_errors
        pools = [source[cls]] if cls is not None else source
        values = [v for pool in pools for v in pool]
        return float(np.median(values)) if values else None

    def ranged(self, cls: Seen) -> int:
        return len(self._eye_errors[cls])

    def class_agreement(self, cls: Seen) -> float | None:
        """Of the columns the teacher gave this class, the fraction the eye also gave it (recall)."""
        total = self.confusion[cls].sum()
        return float(self.confusion[cls, cls] / total) if total else None
