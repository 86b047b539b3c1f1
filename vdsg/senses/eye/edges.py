"""The edge model: how much a colour change between two rows says "a segment boundary is here".

Each pair of vertically adjacent working pixels gets a change level: the largest difference, in
quantiser levels, of any channel between their bins, capped at MAX_LEVEL. From the teacher's pixel
classes the model counts change levels at boundaries (the two pixels teach different classes) and
inside segments (the same class); the evidence for a boundary between rows r−1 and r is the
log-odds log P(level | boundary) − log P(level | inside), Laplace-smoothed. It places the ends of a
thing where the colour changes, which a sum of colour likelihoods alone places poorly when the
wall and the floor share their colours.
"""

from __future__ import annotations

import numpy as np

from vdsg.senses.eye.lesson import NOT_TAUGHT
from vdsg.senses.eye.quantiser import LEVELS

MAX_LEVEL = 3  # change levels 0, 1, 2, ≥3


def change_levels(bins: np.ndarray) -> np.ndarray:
    """(R−1, C) change level between rows r−1 and r of a working image of bins."""
    a, b = bins[:-1].astype(np.int32), bins[1:].astype(np.int32)
    square = LEVELS * LEVELS
    diff = np.maximum.reduce([
        np.abs(a // square - b // square),
        np.abs((a // LEVELS) % LEVELS - (b // LEVELS) % LEVELS),
        np.abs(a % LEVELS - b % LEVELS),
    ])
    return np.minimum(diff, MAX_LEVEL)


class EdgeModel:
    """Counts of change levels at boundaries and inside segments; boundary evidence per row."""

    def __init__(self, alpha: float = 1.0, cap: float = 50_000.0) -> None:
        self.alpha = alpha
        self.cap = cap
        self.counts = np.zeros((2, MAX_LEVEL + 1))  # row 0: inside a segment, row 1: at a boundary

    def add(self, bins: np.ndarray, pixel_class: np.ndarray) -> None:
        """Learn from one image and its teacher's pixel classes (NOT_TAUGHT pixels are skipped)."""
        levels = change_levels(bins)
        upper, lower = pixel_class[:-1], pixel_class[1:]
        taught = (upper != NOT_TAUGHT) & (lower != NOT_TAUGHT)
        boundary = upper != lower
        for side in (0, 1):
            chosen = taught & (boundary if side else ~boundary)
            self.counts[side] += np.bincount(levels[chosen], minlength=MAX_LEVEL + 1)
            while self.counts[side].sum() > self.cap:
                self.counts[side] *= 0.5

    def log_odds(self) -> np.ndarray:
        """log P(level | boundary) − log P(level | inside) for each change level."""
        p = (self.counts + self.alpha) / (self.counts + self.alpha).sum(axis=1, keepdims=True)
        return np.log(p[1]) - np.log(p[0])

    def boundary_evidence(self, bins: np.ndarray, levels: np.ndarray | None = None) -> np.ndarray:
        """(R+1, C): evidence for a segment boundary just above row r; 0 at the view's edges.

        levels: change_levels(bins) when the caller has it already."""
        rows, columns = bins.shape
        out = np.zeros((rows + 1, columns))
        out[1:rows] = self.log_odds()[change_levels(bins) if levels is None else levels]
        return out
