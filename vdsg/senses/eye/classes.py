"""The eye's class models: one Laplace-smoothed colour-bin histogram per class, and a column prior.

p(bin | class) = (n_bin + α) / (N + α·B) with α = 1 and B = 512 bins. A class votes only once it
holds `min_samples` pixels, so a class seen twice does not win columns on luck. Past `cap` pixels
a histogram is halved, so the counts of an old level fade and a new level's lighting is learned
within a few caps' worth of frames.

Two corrections make the naive-Bayes column scores usable, both measured on E1M1 against the
teacher (benchmarks/senses_eye.py):
- evidence tempering: neighbouring pixels of a magnified texture are far from independent, so a
  segment's summed log-likelihood is divided by `evidence_temper` (≈ pixels per independent
  observation); without it a long wall segment of a brown texture "proves" an imp;
- prior calibration: the column prior log P(class) learned from the teacher's column labels gets an
  offset per class, fitted online by logistic regression of the teacher's labels on the eye's
  column scores (`calibrate`), so the scores mean what they say.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum

import numpy as np

from vdsg.senses.eye.quantiser import BINS


class Seen(IntEnum):
    """What the eye can name. The order is the row order of every per-class array."""

    CEILING = 0
    FLOOR = 1
    WALL = 2
    DOOR = 3
    ENEMY = 4
    PICKUP = 5

    @property
    def word(self) -> str:
        return self.name.lower()


CLASSES: tuple[Seen, ...] = tuple(Seen)
STRUCTURE: tuple[Seen, ...] = (Seen.WALL, Seen.DOOR)  # things that stop a ray and frame a view
SPRITES: tuple[Seen, ...] = (Seen.ENEMY, Seen.PICKUP)  # things standing in front of structure
THINGS: tuple[Seen, ...] = STRUCTURE + SPRITES  # what a column label can be


@dataclass(frozen=True)
class ModelSettings:
    alpha: float = 1.0  # Laplace smoothing
    min_samples: int = 200  # pixels a class needs before it votes
    cap: float = 20_000.0  # pixels past which a histogram is halved (≈ 15 frames of walls)
    prior_cap: float = 20_000.0  # columns past which the column prior is halved
    evidence_temper: float = 5.0  # pixels per independent observation
    calibration_rate: float = 5.0  # step size of the online logistic fit of the prior offsets


class ClassModels:
    """Histograms per class and the column-label prior, learned from a teacher's pixels."""

    def __init__(self, settings: ModelSettings = ModelSettings(), bins: int = BINS) -> None:
        self.settings = settings
        self.bins = bins
        self.counts = np.zeros((len(CLASSES), bins), dtype=np.float64)
        self.column_counts = np.zeros(len(CLASSES), dtype=np.float64)
        self.calibration = np.zeros(len(CLASSES), dtype=np.float64)
        self._log_p: np.ndarray | None = None

    # --- learning ----------------------------------------------------------------------------

    def add(self, cls: Seen, bins: np.ndarray) -> None:
        """Count the given pixel bins for `cls`; halve the histogram once past the cap."""
        if bins.size == 0:
            return
        self.counts[cls] += np.bincount(bins.ravel(), minlength=self.bins)
        while self.counts[cls].sum() > self.settings.cap:
            self.counts[cls] *= 0.5
        self._log_p = None

    def add_columns(self, labels: np.ndarray) -> None:
        """Count teacher column labels (class indices; negative = none) for the column prior."""
        labels = labels[labels >= 0]
        self.column_counts += np.bincount(labels, minlength=len(CLASSES))
        while self.column_counts.sum() > self.settings.prior_cap:
            self.column_counts *= 0.5

    def calibrate(self, teacher_labels: np.ndarray, scores: np.ndarray) -> None:
        """One step of fitting the prior offsets to the teacher by logistic regression.

        scores: (len(THINGS), C) the column scores the eye chose from (they already include the
        offsets). Over the columns the teacher names, p = softmax of the scores; the offsets move
        along the gradient of the teacher's log-likelihood, Σ (1[teacher = c] − p_c) / C. A class
        the eye can never tell apart ends up rarely chosen, instead of being chosen as often as
        the teacher sees it and being wrong every time.
        """
        named = teacher_labels >= 0
        voting = np.isfinite(scores).all(axis=1)  # only classes that vote have an offset to fit
        if not named.any() or not voting.any():
            return
        classes = np.array([int(c) for c in THINGS])[voting]
        s = scores[voting][:, named]
        p = np.exp(s - s.max(axis=0, keepdims=True))
        p /= p.sum(axis=0, keepdims=True)
        target = teacher_labels[named][None, :] == classes[:, None]
        step = (target - p).sum(axis=1) / teacher_labels.size
        self.calibration[classes] += self.settings.calibration_rate * step

    # --- reading -----------------------------------------------------------------------------

    def samples(self, cls: Seen) -> float:
        return float(self.counts[cls].sum())

    def votes(self) -> np.ndarray:
        """Which classes hold enough samples to vote (a bool per class)."""
        return self.counts.sum(axis=1) >= self.settings.min_samples

    def probability(self, cls: Seen) -> np.ndarray:
        """p(bin | cls) for every bin, Laplace-smoothed."""
        a = self.settings.alpha
        return (self.counts[cls] + a) / (self.counts[cls].sum() + a * self.bins)

    def log_likelihood(self) -> np.ndarray:
        """log p(bin | class), shape (classes, bins); cached until the next `add`."""
        if self._log_p is None:
            a = self.settings.alpha
            totals = self.counts.sum(axis=1, keepdims=True)
            self._log_p = np.log(self.counts + a) - np.log(totals + a * self.bins)
        return self._log_p

    def evidence(self) -> np.ndarray:
        """What the labelling sums per pixel: log p(bin | class) / evidence_temper.

        A class that does not vote yet explains every bin uniformly (it knows nothing yet).
        """
        evidence = self.log_likelihood() / self.settings.evidence_temper
        evidence[~self.votes()] = -np.log(self.bins) / self.settings.evidence_temper
        return evidence

    def log_prior(self) -> np.ndarray:
        """log P(column label = class), Laplace-smoothed over the things a column can be."""
        things = np.array([int(c) for c in THINGS])
        prior = np.full(len(CLASSES), -np.inf)
        counts = self.column_counts[things] + self.settings.alpha
        prior[things] = np.log(counts) - np.log(counts.sum())
        return prior

    def column_prior(self) -> np.ndarray:
        """The learned prior plus its calibration offsets: what a column label starts from."""
        return self.log_prior() + self.calibration

    def dominant_bin(self, cls: Seen) -> int:
        return int(np.argmax(self.counts[cls]))
