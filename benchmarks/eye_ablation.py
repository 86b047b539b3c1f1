"""The DOOM eye's parts, ablated: each variant of the eye replayed over the same recorded E1M1 walks.

The scripted walker of tests/senses/doom_walk.py steers by the teacher's lessons, never by the eye,
so a walk is the same whatever eye rides along. Each seed is walked once (120 s of game time, as
benchmarks/senses_eye.py), its working images and lessons are kept, and every variant below is a
fresh eye that looks, is scored, and learns over that same sequence — side by side, one process.

  old          no veil, no texture cue (the eye before both)
  veil         the screen flash lifted (vdsg/senses/eye/veil.py)
  texture      the texture cue (vdsg/senses/eye/texture.py)
  both         the eye as shipped
  temper-8     the shipped eye with evidence tempered by 8 instead of 5 (more prior, fewer minorities)
  pairs        tried and not kept: colour pairs (a pixel's and the one below's, 4 levels per channel)
               as the second code instead of the change levels
  mixture-K    tried and not kept: K colour histograms per structure class, each taught run of
               columns added to the one that explains it best, a column scored by the best one

Prints, per variant: agreement pooled and per seed, recall per class, and the median look time.
Run from the checkout:  .venv/bin/python benchmarks/eye_ablation.py [--seeds 1 2 3 4 5 6] [--variants …]
"""

from __future__ import annotations

import argparse
import math
import sys
import time
from dataclasses import replace
from pathlib import Path
from typing import Callable

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from benchmarks.eye_report import machine, pct  # noqa: E402
from vdsg.doom.walk import DOOM_UNITS, walk  # noqa: E402
from vdsg.senses.eye.classes import CLASSES, STRUCTURE, THINGS, ModelSettings, Seen  # noqa: E402
from vdsg.senses.eye.model import Eye, EyeSettings, Look  # noqa: E402
from vdsg.senses.eye.labelling import NONE, label_columns, runs  # noqa: E402
from vdsg.senses.eye.quantiser import BINS, LEVELS, shrink  # noqa: E402
from vdsg.senses.eye.texture import TextureModel  # noqa: E402


class RecordingEye(Eye):
    """The shipped eye, keeping every working image it looked at and every lesson it was scored on."""

    def __init__(self, *args, **kwargs) -> None:
        super().__init__(*args, **kwargs)
        self.images: list[np.ndarray] = []
        self.lessons: list = []

    def look(self, frame: np.ndarray) -> Look:
        self.images.append(shrink(frame, self.status_bar_rows).copy())
        return super().look(frame)

    def compare(self, look, lesson):
        self.lessons.append(lesson)
        return super().compare(look, lesson)


PAIR_LEVELS = LEVELS // 2  # 4 levels per channel: 64 colours, 4,096 pairs


class PairsEye(Eye):
    """Colour pairs (this pixel, the one below) as the second code, instead of the change levels."""

    def __init__(self, units, **kwargs) -> None:
        super().__init__(units, **kwargs)
        self.texture = TextureModel(self.settings.models, codes=(PAIR_LEVELS ** 3) ** 2)

    def codes(self, bins: np.ndarray, vertical: np.ndarray) -> np.ndarray:
        b = bins.astype(np.int64)
        step = LEVELS // PAIR_LEVELS
        colour = ((b // 64) // step) * PAIR_LEVELS ** 2 + (((b // 8) % 8) // step) * PAIR_LEVELS + (b % 8) // step
        below = np.vstack([colour[1:], colour[-1:]])
        return colour * PAIR_LEVELS ** 3 + below


class MixtureEye(Eye):
    """K colour histograms per structure class; a column's structure scored by the best of them."""

    def __init__(self, units, components: int, **kwargs) -> None:
        super().__init__(units, **kwargs)
        self.k = components
        self.parts = {c: np.zeros((components, BINS)) for c in STRUCTURE}
        self.taught = {c: np.zeros(components) for c in STRUCTURE}

    def look(self, frame: np.ndarray) -> Look:
        look = super().look(frame)  # the one-histogram labelling, for everything but the label
        m = self.settings.models
        evidence, votes, prior = self.models.evidence(), self.models.votes(), self.models.column_prior()
        mask = self.self_mask if self.self_mask.any() else None
        edge = self.edges.boundary_evidence(look.bins)
        texture = self.texture.evidence(look.codes) if self.texture is not None else None
        best = None
        for k in range(self.k):
            table, offset = evidence.copy(), np.zeros(len(CLASSES))
            for c in STRUCTURE:
                counts = self.parts[c]
                usable = counts.sum(axis=1) >= m.min_samples
                if not usable.any():
                    continue
                j = k if usable[k] else int(np.flatnonzero(usable)[0])
                table[c] = (np.log(counts[j] + m.alpha) - np.log(counts[j].sum() + m.alpha * BINS)) / m.evidence_temper
                weights = self.taught[c] + 1.0
                offset[c] = math.log(weights[j] / weights.sum())
            scores = label_columns(look.bins, table, votes, prior + np.where(np.isfinite(prior), offset, 0.0),
                                   mask, edge, texture).scores
            best = scores if best is None else np.maximum(best, scores)
        label = np.where(np.isfinite(best).any(axis=0), np.array([int(c) for c in THINGS])[best.argmax(axis=0)], NONE)
        return replace(look, labels=replace(look.labels, label=label, scores=best))

    def learn(self, look: Look, lesson) -> None:
        super().learn(look, lesson)
        structure = np.where(np.isin(lesson.column_label, [int(c) for c in STRUCTURE]), lesson.column_label, NONE)
        for a, b in zip(*runs(structure)):
            c = Seen(int(structure[a]))
            pixels = look.bins[:, a:b][lesson.pixel_class[:, a:b] == c]
            if pixels.size < 10:
                continue
            counts = self.parts[c]
            histogram = np.bincount(pixels, minlength=BINS)
            j = int(np.argmax((np.log(counts + 1) - np.log(counts.sum(axis=1, keepdims=True) + BINS)) @ histogram))
            counts[j] += histogram
            self.taught[c][j] += 1
            while counts[j].sum() > self.settings.models.cap:
                counts[j] *= 0.5


def variants() -> dict[str, Callable[[], Eye]]:
    u = DOOM_UNITS
    return {
        "old": lambda: Eye(u, settings=EyeSettings(veil=None, texture=False)),
        "veil": lambda: Eye(u, settings=EyeSettings(texture=False)),
        "texture": lambda: Eye(u, settings=EyeSettings(veil=None)),
        "both": lambda: Eye(u),
        "temper-8": lambda: Eye(u, settings=EyeSettings(models=ModelSettings(evidence_temper=8.0))),
        "pairs": lambda: PairsEye(u),
        "mixture-2": lambda: MixtureEye(u, 2),
        "mixture-3": lambda: MixtureEye(u, 3),
    }


def replay(make: Callable[[], Eye], images: list[np.ndarray], lessons: list) -> tuple[np.ndarray, float, list[float]]:
    """A fresh eye over one recorded walk: its confusion, agreement and look times."""
    eye = make()
    times = []
    for image, lesson in zip(images, lessons):
        t = time.perf_counter()
        look = eye.look(image)
        times.append(1e3 * (time.perf_counter() - t))
        eye.compare(look, lesson)
        eye.learn(look, lesson)
    return eye.score.confusion, eye.score.agreement, times


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5, 6])
    parser.add_argument("--seconds", type=float, default=120.0)
    parser.add_argument("--variants", nargs="+", default=list(variants()), choices=list(variants()))
    args = parser.parse_args()
    decisions = math.ceil(args.seconds / DOOM_UNITS.seconds_per_decision)
    print(f"machine: {machine()}; E1M1 skill 3, {args.seconds:.0f} s = {decisions} decisions per seed, seeds {args.seeds}")
    walks = []
    for seed in args.seeds:
        recorder = RecordingEye(DOOM_UNITS)
        walk(seed, decisions, eye=recorder)
        walks.append((recorder.images, recorder.lessons))
    made = variants()
    for name in args.variants:
        confusion, per_seed, times = 0, [], []
        for images, lessons in walks:
            c, agreement, t = replay(made[name], images, lessons)
            confusion = confusion + c
            per_seed.append(agreement)
            times += t
        agreed = sum(confusion[c, c] for c in THINGS)
        recall = ", ".join(f"{c.word} {pct(confusion[c, c] / confusion[c].sum()).strip()}" for c in THINGS)
        print(f"{name:10s} agreement {pct(agreed / confusion.sum())} pooled (per seed "
              f"{', '.join(pct(a).strip() for a in per_seed)}); recall {recall}; look median {np.median(times):.2f} ms")
    return 0


if __name__ == "__main__":
    sys.exit(main())
