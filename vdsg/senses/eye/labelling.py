"""Column labels: for every working column, the thing class that best explains the rows it occupies.

A column is read top to bottom as segments in a fixed order, each explained by one class model:

  structure (wall, door):  ceiling | X | floor
  sprites (enemy, pickup): ceiling | structure | floor | X | floor

The ceiling, floor and structure segments may be empty; X holds at least one row. A sprite stands
in front of the structure behind it and on the floor, so a pickup lying on the floor shows floor
both above and below it — hence the two floor segments. "Structure" explains a row by the better
of wall and door. For each candidate X the best split is found exactly, by running maxima over
cumulative log-likelihoods (linear in the rows); the column label is the X whose best split scores
highest with the column prior added, and its confidence comes from the margin over the runner-up:
confidence = 1 / (1 + e^−margin), the posterior of the winner against the runner-up alone.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vdsg.senses.eye.classes import SPRITES, STRUCTURE, THINGS, Seen

NONE = -1  # no class voted for this column
IMPOSSIBLE = -1.0e4  # log-likelihood of a pixel a class cannot explain (far below any real one)


@dataclass(frozen=True)
class ColumnLabels:
    """Per column: label (class index or NONE), thing rows [top, bottom), margin, confidence."""

    label: np.ndarray  # (C,) int
    top: np.ndarray  # (C,) int, first row of the thing
    bottom: np.ndarray  # (C,) int, one past its last row
    margin: np.ndarray  # (C,) log-likelihood margin over the runner-up (inf when unopposed)
    confidence: np.ndarray  # (C,) in [0.5, 1]
    scores: np.ndarray  # (len(THINGS), C) each thing class's best score, −inf where it does not vote

    @property
    def height_rows(self) -> np.ndarray:
        return self.bottom - self.top


def _running_max(a: np.ndarray) -> np.ndarray:
    """max over r' ≤ r, along rows."""
    return np.maximum.accumulate(a, axis=0)


def _cumulative(loglik: np.ndarray) -> np.ndarray:
    """S[r] = sum of rows < r; shape (R+1, C)."""
    out = np.zeros((loglik.shape[0] + 1, loglik.shape[1]))
    np.cumsum(loglik, axis=0, out=out[1:])
    return out


def pixel_evidence(
    bins: np.ndarray, evidence: np.ndarray, ignore: np.ndarray | None, extra: np.ndarray | None = None
) -> np.ndarray:
    """Per-pixel evidence for every class, shape (classes, R, C), from a (classes, bins) table,
    plus `extra` per-pixel evidence of the same shape when given (the texture model's).

    An ignored pixel (the pilot's own weapon) is evidence for no class, so it scores 0 everywhere.
    """
    loglik = evidence[:, bins]
    if extra is not None:
        loglik += extra
    if ignore is not None:
        loglik[:, ignore] = 0.0
    # With the eye level and between floor and ceiling, a ceiling is seen only above the horizon
    # and a floor only below it.
    # (A large finite penalty, not −inf: the cumulative sums subtract, and ∞ − ∞ is NaN.)
    horizon = bins.shape[0] // 2
    loglik[Seen.CEILING, horizon:] = IMPOSSIBLE
    loglik[Seen.FLOOR, :horizon] = IMPOSSIBLE
    return loglik


def label_columns(
    bins: np.ndarray,
    evidence: np.ndarray,
    votes: np.ndarray,
    log_prior: np.ndarray,
    ignore: np.ndarray | None = None,
    boundary: np.ndarray | None = None,
    texture: np.ndarray | None = None,
) -> ColumnLabels:
    """Label every column of a working image of bins (R, C).

    evidence: (classes, bins) per-pixel log-likelihoods (ClassModels.evidence); votes: which classes
    may be a column's label; log_prior: per class, added once per column; boundary: (R+1, C)
    evidence for a segment boundary just above each row (EdgeModel), added at the thing's two ends;
    texture: (classes, R, C) per-pixel evidence added to the colour's (TextureModel.evidence).
    """
    rows, columns = bins.shape
    loglik = pixel_evidence(bins, evidence, ignore, texture)
    cum = np.zeros((loglik.shape[0], rows + 1, columns))
    np.cumsum(loglik, axis=1, out=cum[:, 1:])  # cum[k, r] = sum of rows < r
    ceiling, floor = cum[Seen.CEILING], cum[Seen.FLOOR]
    structure_voters = [c for c in STRUCTURE if votes[c]] or [Seen.WALL]
    structure = _cumulative(np.max(loglik[structure_voters], axis=0))
    floor_total = floor[rows]

    # ceiling | structure | floor, each possibly empty: the best score of such a prefix ending at r.
    before_sprite = _running_max(_running_max(ceiling - structure) + structure - floor) + floor

    candidates = [c for c in THINGS if votes[c]]
    if not candidates:
        empty = np.full(columns, NONE)
        return ColumnLabels(empty, np.zeros(columns, int), np.zeros(columns, int), np.zeros(columns),
                            np.full(columns, 0.5), np.full((len(THINGS), columns), -np.inf))
    edge = 0.0 if boundary is None else boundary
    # All candidates at once, stacked on a first axis (K, R+1, C): numpy calls, not rows, cost here.
    prefix = np.stack([ceiling if cls in STRUCTURE else before_sprite for cls in candidates])
    thing = cum[[int(c) for c in candidates]]
    entry = prefix - thing + edge  # choose the thing's first row t: the prefix ends at t
    best_start = np.full_like(entry, -np.inf)
    best_start[:, 1:] = np.maximum.accumulate(entry[:, :-1], axis=1)  # best t < b
    prior = np.array([log_prior[c] for c in candidates])[:, None, None]
    ends = best_start + thing - floor + floor_total + edge + prior  # the thing ends at b
    return _decode(candidates, entry, ends, ends.max(axis=1))


def _decode(candidates: list[Seen], entry: np.ndarray, ends: np.ndarray, score: np.ndarray) -> ColumnLabels:
    """Pick the winning class per column, recover its rows, and turn the margin into confidence."""
    columns = score.shape[1]
    order = np.argsort(-score, axis=0)
    winner = order[0]
    cols = np.arange(columns)
    best = score[winner, cols]
    runner_up = score[order[1], cols] if len(candidates) > 1 else np.full(columns, -np.inf)
    margin = best - runner_up
    bottom = np.argmax(ends[winner, :, cols], axis=1)  # (C,)
    starts = entry[winner, :, cols].copy()  # (C, R+1)
    starts[np.arange(starts.shape[1])[None, :] >= bottom[:, None]] = -np.inf
    top = np.argmax(starts, axis=1)
    with np.errstate(over="ignore"):
        confidence = 1.0 / (1.0 + np.exp(-margin))
    labels = np.array([int(c) for c in candidates])[winner]
    scores = np.full((len(THINGS), columns), -np.inf)
    scores[[THINGS.index(c) for c in candidates]] = score
    return ColumnLabels(labels, top, bottom, margin, confidence, scores)


def runs(labels: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Starts and ends [start, end) of each run of equal, named labels."""
    change = np.flatnonzero(np.diff(labels)) + 1
    starts = np.concatenate(([0], change))
    ends = np.concatenate((change, [labels.size]))
    named = labels[starts] != NONE
    return starts[named], ends[named]


def thing_heights(labels: ColumnLabels) -> np.ndarray:
    """Apparent height in rows of the thing each column shows.

    A wall's height is its own column's: every column of a wall is at its own distance. A sprite is
    one thing at one distance whose columns are cut by its outline (an arm is shorter than the
    body), so every column of a run of a sprite class gets the run's tallest column.
    """
    heights = labels.height_rows.astype(float)
    starts, ends = runs(labels.label)
    for a, b in zip(starts.tolist(), ends.tolist()):
        if Seen(int(labels.label[a])) in SPRITES:
            heights[a:b] = heights[a:b].max()
    return heights
