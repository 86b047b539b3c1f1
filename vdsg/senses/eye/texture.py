"""The texture model: how a class's pixels differ from their neighbours, beside what colour they are.

Every working pixel gets a texture code from two change levels (edges.change_levels, 0…3): the
larger one to the pixel above or below it, and the larger one to the pixel left or right of it,
code = 4·vertical + horizontal (16 codes). A door's panels, a brick wall's courses, a sprite's
outline against what stands behind it and a flat's smooth shading differ in these codes even where
their colours overlap. Per class, a Laplace-smoothed histogram of codes is learned from the
teacher's pixels like the colour histograms (classes.py): halved past a cap, no vote below a
minimum, tempered by the same number of pixels per independent observation. The labelling adds
its per-pixel evidence to the colour's (naive Bayes over the pair: colour, texture).
Measured on E1M1 by benchmarks/senses_eye.py (docs/measurements.md).
"""

from __future__ import annotations

import numpy as np

from vdsg.senses.eye.classes import CLASSES, ModelSettings
from vdsg.senses.eye.edges import MAX_LEVEL, change_levels
from vdsg.senses.eye.lesson import NOT_TAUGHT

CODES = (MAX_LEVEL + 1) ** 2


def _both_ways(levels: np.ndarray, axis: int) -> np.ndarray:
    """Per pixel, the larger change level to its two neighbours along `axis` (levels lie between them)."""
    shape = list(levels.shape)
    shape[axis] += 1
    out = np.zeros(shape, dtype=levels.dtype)
    head = [slice(None)] * 2
    tail = [slice(None)] * 2
    head[axis], tail[axis] = slice(None, -1), slice(1, None)
    out[tuple(head)] = levels
    out[tuple(tail)] = np.maximum(out[tuple(tail)], levels)
    return out


def texture_codes(bins: np.ndarray, vertical: np.ndarray | None = None) -> np.ndarray:
    """(R, C) texture code of every pixel of a working image of bins (needs R, C ≥ 2).

    vertical: change_levels(bins) when the caller has it already (the edge model's)."""
    if vertical is None:
        vertical = change_levels(bins)
    horizontal = change_levels(bins.T).T
    return (MAX_LEVEL + 1) * _both_ways(vertical, 0) + _both_ways(horizontal, 1)


class TextureModel:
    """Counts of texture codes per class; per-pixel evidence (classes, R, C) for the labelling."""

    def __init__(self, settings: ModelSettings = ModelSettings(), codes: int = CODES) -> None:
        self.settings = settings
        self.codes = codes
        self.counts = np.zeros((len(CLASSES), codes))
        self._evidence: np.ndarray | None = None

    def add(self, codes: np.ndarray, pixel_class: np.ndarray) -> None:
        """Learn the codes of one image from its teacher's pixel classes (NOT_TAUGHT skipped)."""
        taught = pixel_class != NOT_TAUGHT
        if not taught.any():
            return
        keys = pixel_class[taught].astype(np.int64) * self.codes + codes[taught]
        self.counts += np.bincount(keys, minlength=len(CLASSES) * self.codes).reshape(len(CLASSES), self.codes)
        totals = self.counts.sum(axis=1)
        for cls in np.flatnonzero(totals > self.settings.cap):
            while self.counts[cls].sum() > self.settings.cap:
                self.counts[cls] *= 0.5
        self._evidence = None

    def table(self) -> np.ndarray:
        """(classes, codes): log p(code | class) / evidence_temper; uniform for a class without a vote."""
        if self._evidence is None:
            s = self.settings
            totals = self.counts.sum(axis=1, keepdims=True)
            table = (np.log(self.counts + s.alpha) - np.log(totals + s.alpha * self.codes)) / s.evidence_temper
            table[totals[:, 0] < s.min_samples] = -np.log(self.codes) / s.evidence_temper
            self._evidence = table
        return self._evidence

    def evidence(self, codes: np.ndarray) -> np.ndarray:
        """(classes, R, C) per-pixel texture evidence for an image's codes."""
        return self.table()[:, codes]
