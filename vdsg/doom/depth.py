"""DOOM's depth buffer as a range sensor: its linear scale, its saturation, and fitting that scale.

ViZDoom's depth buffer is 8-bit with no documented unit (docs/doom.md §5). Along the view axis it is
close to linear in the perpendicular distance, depth ≈ slope·d⊥ + intercept, and it saturates at
⌊255·H/480⌋. `fit_depth` fits that line robustly from (d⊥, depth) pairs; `sprite_pairs` collects
the pairs for the sprites in one state against their known positions (ViZDoom's objects list).

Walls and sprites go through slightly different lines (walls ≈ 7.14 map units per step, sprites
≈ 7.34); the scales below were measured here by `benchmarks/senses_depth.py`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable

import numpy as np

from vdsg.engines.base import Pose

ROWS_AT_FULL_SCALE = 480  # the buffer's values are rescaled by H / 480


def saturation(height: int) -> int:
    """The value the depth buffer saturates at for a screen `height` rows high."""
    return (255 * height) // ROWS_AT_FULL_SCALE


@dataclass(frozen=True)
class DepthScale:
    """depth ≈ slope·d⊥ + intercept, below saturation; d⊥ in map units."""

    slope: float
    intercept: float
    height: int

    @property
    def units_per_step(self) -> float:
        return 1.0 / self.slope

    @property
    def saturation(self) -> int:
        return saturation(self.height)

    @property
    def max_distance(self) -> float:
        """The distance at which the buffer saturates: anything read there is at least this far."""
        return (self.saturation - self.intercept) / self.slope

    def perpendicular(self, depth: np.ndarray) -> np.ndarray:
        """d⊥ for each depth value, NaN where the buffer saturated (the distance is unknown)."""
        d = (np.asarray(depth, dtype=float) - self.intercept) / self.slope
        return np.where(np.asarray(depth) >= self.saturation, np.nan, np.maximum(d, 0.0))


@dataclass(frozen=True)
class SurfaceScales:
    """The buffer maps each kind of surface through its own line (docs/doom.md §5): walls and sprites."""

    walls: DepthScale
    sprites: DepthScale


# Measured with `benchmarks/senses_depth.py` (E1M1, skill 3, seeds 1–3, 1 200 decisions each of
# the `vdsg calibrate depth` walk): walls along clean rays against their perpendicular distance,
# sprites against ViZDoom's object positions; robust fits, median residuals 0.23–0.25 steps.
# 320×240: walls 15 659 pairs, sprites 9 044; 640×480: walls 15 621, sprites 12 766.
MEASURED: dict[int, SurfaceScales] = {
    240: SurfaceScales(DepthScale(0.1400, -1.25, 240), DepthScale(0.1362, -0.70, 240)),
    480: SurfaceScales(DepthScale(0.1402, -2.04, 480), DepthScale(0.1362, -0.89, 480)),
}


def scales_for(height: int) -> SurfaceScales:
    """The measured scales for a screen height (the nearest measured one; the slopes barely move)."""
    m = MEASURED[min(MEASURED, key=lambda h: abs(h - height))]
    return SurfaceScales(DepthScale(m.walls.slope, m.walls.intercept, height),
                         DepthScale(m.sprites.slope, m.sprites.intercept, height))


@dataclass(frozen=True)
class DepthFit:
    slope: float
    intercept: float
    samples: int
    median_residual: float  # in depth steps

    @property
    def units_per_step(self) -> float:
        return 1.0 / self.slope

    def describe(self, what: str) -> str:
        return (f"{what}: depth = {self.slope:.4f}·d⊥ {'+' if self.intercept >= 0 else '−'} "
                f"{abs(self.intercept):.2f}, {self.units_per_step:.2f} map units per step, "
                f"{self.samples} samples, median residual {self.median_residual:.2f} steps")


def fit_depth(distance_perp: np.ndarray, depth: np.ndarray, rounds: int = 3) -> DepthFit:
    """Least squares of depth on d⊥, refitted without points beyond 3 robust sigmas each round.

    Callers drop saturated readings first. The trimming is there because a sprite half hidden
    behind a nearer one reads the nearer one's depth: a real outlier, not noise.
    """
    d = np.asarray(distance_perp, float)
    v = np.asarray(depth, float)
    keep = np.isfinite(d) & np.isfinite(v)
    if keep.sum() < 2:
        raise ValueError("fitting a depth scale needs at least two pairs")
    for _ in range(rounds):
        slope, intercept = np.polyfit(d[keep], v[keep], 1)
        residual = v - (slope * d + intercept)
        sigma = 1.4826 * np.median(np.abs(residual[keep])) or 1.0
        keep = keep & (np.abs(residual) <= 3 * sigma)
    slope, intercept = np.polyfit(d[keep], v[keep], 1)
    residual = np.abs(v[keep] - (slope * d[keep] + intercept))
    return DepthFit(float(slope), float(intercept), int(keep.sum()), float(np.median(residual)))


def sprite_pairs(
    depth: np.ndarray,
    labels_buffer: np.ndarray,
    sprites: Iterable[tuple[int, float, float]],
    pose: Pose,
    min_pixels: int = 4,
) -> list[tuple[float, float]]:
    """(d⊥, median depth) for each visible sprite (label value, map x, map y) below saturation."""
    heading = math.radians(pose.angle_deg)
    ax, ay = math.cos(heading), math.sin(heading)
    top = saturation(depth.shape[0])
    pairs = []
    for value, x, y in sprites:
        if value in (0, 1, 255):
            continue
        values = depth[labels_buffer == value]
        if values.size < min_pixels:
            continue
        reading = float(np.median(values))
        if reading >= top:
            continue
        pairs.append(((x - pose.x) * ax + (y - pose.y) * ay, reading))
    return pairs
