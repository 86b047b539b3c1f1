"""The eye's working image: the 3-D view cropped, shrunk by nearest sample, quantised into 512 bins.

Eight levels per channel, placed non-uniformly toward the dark end: level edges follow
256·(k/8)^γ with γ = 2 by default, so the darkest levels are a few values wide and the brightest
one is sixty wide. Rendered game scenes (DOOM's especially) spend most of their pixels in the dark
third of the range, and a uniform quantiser would put them into one or two bins.
"""

from __future__ import annotations

import colorsys
from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from vdsg.errors import VdsgError

WORKING_ROWS = 40
WORKING_COLUMNS = 64
LEVELS = 8
BINS = LEVELS**3  # 512


class FrameError(VdsgError):
    """A frame the eye cannot read (wrong shape, or nothing left once the status bar is cut)."""


@lru_cache(maxsize=16)
def sample_indices(height: int, width: int, rows: int = WORKING_ROWS, columns: int = WORKING_COLUMNS) -> tuple[np.ndarray, np.ndarray]:
    """Nearest-sample source rows and columns: the pixel under each working pixel's centre."""
    r = ((np.arange(rows) + 0.5) * height / rows).astype(np.intp)
    c = ((np.arange(columns) + 0.5) * width / columns).astype(np.intp)
    return r, c


def view_region(height: int, status_bar_rows: int) -> int:
    """How many rows from the top are the 3-D view (the status bar, if any, is at the bottom)."""
    view = height - status_bar_rows
    if status_bar_rows < 0 or view <= 0:
        raise FrameError(f"a status bar of `{status_bar_rows}` rows leaves no view in a frame {height} rows high")
    return view


def shrink(image: np.ndarray, status_bar_rows: int = 0, rows: int = WORKING_ROWS, columns: int = WORKING_COLUMNS) -> np.ndarray:
    """The view part of `image` ((H, W) or (H, W, C)) shrunk to (rows, columns) by nearest sample."""
    if image.ndim not in (2, 3) or image.shape[0] < rows or image.shape[1] < columns:
        raise FrameError(f"a frame of shape {tuple(image.shape)} is not an (H, W[, 3]) image of at least {rows}×{columns}")
    r, c = sample_indices(view_region(image.shape[0], status_bar_rows), image.shape[1], rows, columns)
    return image[r[:, None], c[None, :]]


@dataclass(frozen=True)
class Quantiser:
    """Maps RGB to one of LEVELS³ bins: bin = 64·level(R) + 8·level(G) + level(B)."""

    exponent: float = 2.0

    @property
    def edges(self) -> np.ndarray:
        """The LEVELS+1 level edges in 0..256 (edge k is where level k starts)."""
        return _edges(self.exponent)

    @property
    def table(self) -> np.ndarray:
        """level of each byte value 0..255."""
        return _level_table(self.exponent)

    def bins(self, rgb: np.ndarray) -> np.ndarray:
        """Bin of every pixel of an (..., 3) uint8 image, as int16."""
        if rgb.shape[-1] != 3:
            raise FrameError(f"a frame with {rgb.shape[-1]} channels is not RGB")
        lv = self.table[rgb]
        return lv[..., 0] * (LEVELS * LEVELS) + lv[..., 1] * LEVELS + lv[..., 2]

    def colour(self, bin_index: int) -> tuple[int, int, int]:
        """The representative RGB of a bin: the middle of each channel's level."""
        mids = _level_middles(self.exponent)
        r, rest = divmod(int(bin_index), LEVELS * LEVELS)
        g, b = divmod(rest, LEVELS)
        return int(mids[r]), int(mids[g]), int(mids[b])

    def colour_name(self, bin_index: int) -> str:
        return _colour_names(self.exponent)[int(bin_index)]


@lru_cache(maxsize=8)
def _edges(exponent: float) -> np.ndarray:
    edges = 256.0 * (np.arange(LEVELS + 1) / LEVELS) ** exponent
    return np.round(edges).astype(np.int32)


@lru_cache(maxsize=8)
def _level_table(exponent: float) -> np.ndarray:
    edges = _edges(exponent)
    table = np.searchsorted(edges, np.arange(256), side="right") - 1
    return np.clip(table, 0, LEVELS - 1).astype(np.int16)


@lru_cache(maxsize=8)
def _colour_names(exponent: float) -> tuple[str, ...]:
    """The colour word of every bin (a card names one per run, every look)."""
    q = Quantiser(exponent)
    return tuple(colour_name(q.colour(b)) for b in range(BINS))


@lru_cache(maxsize=8)
def _level_middles(exponent: float) -> np.ndarray:
    edges = _edges(exponent).astype(float)
    return (edges[:-1] + np.minimum(edges[1:], 256) - 1) / 2.0


def colour_name(rgb: tuple[int, int, int]) -> str:
    """A plain colour word for an RGB triple (black, grey, white, brown, red, orange, ...)."""
    h, s, v = colorsys.rgb_to_hsv(*(c / 255.0 for c in rgb))
    if v < 0.12:
        return "black"
    if s < 0.25:
        return "white" if v > 0.8 else "grey"
    hue = h * 360.0
    if hue < 15 or hue >= 340:
        return "red"
    if hue < 45:
        return "brown" if v < 0.6 else "orange"
    if hue < 70:
        return "olive" if v < 0.5 else "yellow"
    if hue < 165:
        return "green"
    if hue < 200:
        return "cyan"
    if hue < 260:
        return "blue"
    return "purple"
