"""Cards: runs of adjacent columns with the same label, described the way the console says them.

A card carries its kind, the dominant colour's name, its bearing (from the field of view), the
mean confidence of its columns and, once the eye can range that class, its distance and ETA.
When a teacher is present the card also carries the teacher's distance, so the console can show
both witnesses ("enemy 12° left, 4.1 m — eye says 3.8 m").
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Callable

import numpy as np

from vdsg.engines.base import Units
from vdsg.senses.eye.classes import Seen
from vdsg.senses.eye.labelling import ColumnLabels, runs
from vdsg.senses.eye.lesson import Lesson
from vdsg.senses.eye.quantiser import BINS, Quantiser
from vdsg.senses.eye.ranging import bearing_at_deg


@dataclass(frozen=True)
class Card:
    kind: Seen
    first_column: int
    end_column: int  # one past the last column
    colour: str
    bearing_deg: float  # left positive
    width_deg: float
    confidence: float
    distance: float | None  # the eye's own euclidean distance, engine length units
    eta_s: float | None
    teacher_distance: float | None = None

    @property
    def columns(self) -> int:
        return self.end_column - self.first_column

    def sentence(self, units: Units) -> str:
        """e.g. `enemy (brown) 12° left, eye says 3.8 m, ETA 0.4 s, confidence 87%`."""
        side = "ahead" if abs(self.bearing_deg) < 0.5 else f"{abs(self.bearing_deg):.0f}° {'left' if self.bearing_deg > 0 else 'right'}"
        parts = [f"{self.kind.word} ({self.colour}) {side}"]
        if self.teacher_distance is not None:
            parts.append(f"{units.metres(self.teacher_distance):.1f} m")
        if self.distance is not None:
            parts.append(f"eye says {units.metres(self.distance):.1f} m")
        if self.eta_s is not None:
            parts.append(f"ETA {self.eta_s:.1f} s")
        parts.append(f"confidence {100 * self.confidence:.0f}%")
        return ", ".join(parts)


def dominant_bins(labels: ColumnLabels, bins: np.ndarray, starts: np.ndarray, ends: np.ndarray) -> np.ndarray:
    """The most frequent colour bin among each run's thing pixels (one bincount for all runs)."""
    rows = np.arange(bins.shape[0])[:, None]
    inside = (rows >= labels.top[None, :]) & (rows < labels.bottom[None, :])
    run_of_column = np.full(bins.shape[1], -1)
    for i, (a, b) in enumerate(zip(starts, ends)):
        run_of_column[a:b] = i
    inside &= run_of_column[None, :] >= 0
    keys = run_of_column[None, :].repeat(bins.shape[0], 0)[inside] * BINS + bins[inside]
    counts = np.bincount(keys, minlength=len(starts) * BINS).reshape(len(starts), BINS)
    return counts.argmax(axis=1)


def make_cards(
    labels: ColumnLabels,
    bins: np.ndarray,
    distance_perp: np.ndarray,
    fov_deg: float,
    quantiser: Quantiser,
    eta_s: Callable[[float], float | None] | None = None,
) -> tuple[Card, ...]:
    """One card per run of equal column labels."""
    starts, ends = runs(labels.label)
    if starts.size == 0:
        return ()
    columns = labels.label.size
    edges = np.degrees(np.arctan((np.arange(columns + 1) / columns * 2.0 - 1.0) * math.tan(math.radians(fov_deg) / 2.0)))
    colours = dominant_bins(labels, bins, starts, ends)
    confidence = np.add.reduceat(labels.confidence, starts) / (ends - starts)
    cards = []
    for i, (a, b) in enumerate(zip(starts.tolist(), ends.tolist())):
        bearing = bearing_at_deg((a + b) / 2.0, columns, fov_deg)
        perp = np.sort(distance_perp[a:b][np.isfinite(distance_perp[a:b])])
        n = perp.size  # the median by hand: np.median costs more than the rest of a card
        distance = float(perp[(n - 1) // 2] + perp[n // 2]) / 2.0 / math.cos(math.radians(bearing)) if n else None
        eta = eta_s(distance) if (eta_s is not None and distance is not None) else None
        cards.append(Card(Seen(int(labels.label[a])), a, b, quantiser.colour_name(int(colours[i])), bearing,
                          float(edges[b] - edges[a]), float(confidence[i]), distance, eta))
    return tuple(cards)


def with_teacher(cards: tuple[Card, ...], lesson: Lesson) -> tuple[Card, ...]:
    """The same cards, each carrying the teacher's distance where the teacher saw the same kind.

    Measured the way the card's own distance is: the median d⊥ over the card's columns, along the
    ray of the card's bearing.
    """
    out = []
    for card in cards:
        span = slice(card.first_column, card.end_column)
        same = (lesson.column_label[span] == int(card.kind)) & np.isfinite(lesson.distance_perp[span])
        teacher = None
        if same.any():
            teacher = float(np.median(lesson.distance_perp[span][same])) / math.cos(math.radians(card.bearing_deg))
        out.append(replace(card, teacher_distance=teacher))
    return tuple(out)
