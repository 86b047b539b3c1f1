"""Ranging from apparent height, and the per-column range profile the stuck escape reads.

For a thing of fixed true height seen at perpendicular distance d⊥, its apparent height h (as a
fraction of the view's height) obeys h·d⊥ = k, a constant of the class and the projection. The
teacher supplies pairs (h, d⊥) where the depth buffer gives the distance and the thing's whole
extent is in view; k̂ is the median of h·d⊥ per class over a recent window. The eye then ranges a
thing it sees at height h as d̂⊥ = k̂ / h and, along the column's ray at bearing θ, d̂ = d̂⊥ / cos θ.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from vdsg.senses.eye.classes import CLASSES, Seen


def column_bearings_deg(columns: int, fov_deg: float) -> np.ndarray:
    """Bearing of each column's centre ray, degrees, left (counter-clockwise) positive.

    A perspective view spaces columns evenly in tan(bearing), not in bearing.
    """
    x = (np.arange(columns) + 0.5) / columns * 2.0 - 1.0  # -1 at the left edge, +1 at the right
    return -np.degrees(np.arctan(x * math.tan(math.radians(fov_deg) / 2.0)))


def bearing_at_deg(position: float, columns: int, fov_deg: float) -> float:
    """Bearing of a fractional column position (0 = left edge of the view, `columns` = right edge)."""
    x = position / columns * 2.0 - 1.0
    return -math.degrees(math.atan(x * math.tan(math.radians(fov_deg) / 2.0)))


@dataclass(frozen=True)
class RangeProfile:
    """Distance to the first obstacle along each of a fan of rays, in the engine's length unit.

    bearings_deg: the rays, left positive, in increasing column order; distances: NaN where
    unknown. A profile may span the view (one ray per column) or more (a map-derived fan).
    """

    bearings_deg: np.ndarray
    distances: np.ndarray

    def __post_init__(self) -> None:
        if self.bearings_deg.shape != self.distances.shape or self.distances.ndim != 1:
            raise ValueError("a range profile needs one distance per bearing")

    @classmethod
    def from_columns(cls, distances: np.ndarray, fov_deg: float) -> "RangeProfile":
        distances = np.asarray(distances, dtype=float)
        return cls(column_bearings_deg(distances.size, fov_deg), distances)


@dataclass(frozen=True)
class RangingSettings:
    window: int = 4000  # recent (h, d⊥) pairs per class that k̂ is the median of
    min_pairs: int = 30  # pairs a class needs before it can range


class Ranger:
    """k̂ per class from teacher pairs; d̂⊥ = k̂ / h for the eye's own apparent heights."""

    def __init__(self, settings: RangingSettings = RangingSettings()) -> None:
        self.settings = settings
        self._products: list[deque[float]] = [deque(maxlen=settings.window) for _ in CLASSES]
        self._k: list[float | None] = [None] * len(CLASSES)

    def add(self, cls: Seen, heights: np.ndarray, distances_perp: np.ndarray) -> None:
        """Learn from pairs of apparent height (fraction of the view) and true d⊥."""
        products = np.asarray(heights, float) * np.asarray(distances_perp, float)
        products = products[np.isfinite(products) & (products > 0)]
        if products.size:
            self._products[cls].extend(products.tolist())
            self._k[cls] = None

    def pairs(self, cls: Seen) -> int:
        return len(self._products[cls])

    def k(self, cls: Seen) -> float | None:
        """k̂ for the class, None until it has `min_pairs` pairs."""
        if self.pairs(cls) < self.settings.min_pairs:
            return None
        if self._k[cls] is None:
            self._k[cls] = float(np.median(np.fromiter(self._products[cls], float)))
        return self._k[cls]

    def k_table(self) -> np.ndarray:
        """k̂ for every class (NaN where it cannot range yet)."""
        return np.array([np.nan if self.k(c) is None else self.k(c) for c in CLASSES])

    def perpendicular(self, labels: np.ndarray, heights: np.ndarray) -> np.ndarray:
        """d̂⊥ per column from the column labels and apparent heights (NaN where it cannot range)."""
        k = self.k_table()
        safe = np.where(labels >= 0, labels, 0)
        with np.errstate(divide="ignore", invalid="ignore"):
            d = np.where((labels >= 0) & (heights > 0), k[safe] / heights, np.nan)
        return d
