"""The veil: a screen-wide colour flash (DOOM's red when the pilot is hit, gold on a pickup), lifted.

A flash blends every pixel toward one colour B by a fraction a: shown = (1 − a)·c + a·B. The
darkest pixels of a scene are near black in every channel, so under a flash they show a·B — a
colour cast in the frame's darkest pixels that an unflashed scene does not have (the "dark
channel" of haze removal). The veil is estimated per frame as the excess of each channel's
low percentile over the smallest channel's, v = p_c − min_c p_c, and when it is larger than an
unflashed scene shows, it is lifted: c = (shown − v) / (1 − a) with a = max_c v / 255 (the
flash colour's strongest channel taken as full). Exact for a pure red flash over a scene with
black in it; an under-correction for a gold one.

Why the eye needs it: a hit tints the whole view for a few decisions, which is exactly when enemies
are in view; without the lift, every tinted wall reads as an imp and the red pixels it learns
there blur its models. Measured on E1M1 by benchmarks/senses_eye.py (docs/measurements.md).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class Veil:
    """Per-frame flash lifting: `percentile` of each channel, lifted past `least` (byte values)."""

    percentile: float = 1.0
    # A cast of 16 of 255 (a 6% blend): past what 90% of unflashed E1M1 views show in their darkest
    # pixels, and below the weakest DOOM damage palette (1/9 of the way to red, 28 of 255).
    least: float = 16.0

    def cast(self, rgb: np.ndarray) -> np.ndarray:
        """The veil v of an (..., 3) image: per channel, its low percentile above the lowest channel's."""
        pixels = rgb.reshape(-1, 3)
        k = min(pixels.shape[0] - 1, int(self.percentile / 100.0 * (pixels.shape[0] - 1)))
        low = np.partition(pixels, k, axis=0)[k].astype(np.float64)  # the k-th smallest, per channel
        return low - low.min()

    def lift(self, rgb: np.ndarray) -> np.ndarray:
        """The image with its veil lifted (unchanged, the same array, when there is none to lift)."""
        v = self.cast(rgb)
        strongest = float(v.max())
        if strongest <= self.least or strongest >= 255.0:  # nothing to lift, or nothing left under it
            return rgb
        lifted = (rgb.astype(np.float32) - v.astype(np.float32)) / (1.0 - strongest / 255.0)
        return np.clip(lifted, 0.0, 255.0).astype(np.uint8)
