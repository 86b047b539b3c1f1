"""Walkable straight lines on the grid, and string-pulling a cell path into a waypoint.

A straight segment is walkable when every consecutive pair of cells it passes through (sampled at
half a cell) is joined by a passable directed edge, so a straight line never climbs a ledge the
path went round or cuts a corner the grid forbids. String-pulling picks the farthest cell of the
path ahead that is reachable in a straight line, so the pilot runs straight instead of zig-zagging
from cell to cell.
"""

from __future__ import annotations

import math

import numpy as np

from vdsg.navigator.grid import DIRECTIONS, Grid

# Direction index by (dy + 1) * 3 + (dx + 1); -1 for "same cell".
_DIR_OF_STEP = np.full(9, -1, dtype=np.int64)
for _d, (_dx, _dy) in enumerate(DIRECTIONS):
    _DIR_OF_STEP[(_dy + 1) * 3 + (_dx + 1)] = _d


def walkable_lines(grid: Grid, edges: np.ndarray, start, ends: np.ndarray) -> np.ndarray:
    """For each end point (k, 2), whether the straight line from `start` to it is walkable.

    `start` is one point (x, y), or one start per end (k, 2). `edges` is the planner's (8, N)
    passable-edge array.
    """
    ends = np.asarray(ends, dtype=np.float64).reshape(-1, 2)
    if ends.shape[0] == 0:
        return np.zeros(0, dtype=bool)
    starts = np.broadcast_to(np.asarray(start, dtype=np.float64).reshape(-1, 2), ends.shape)
    sx, sy = starts[:, 0:1], starts[:, 1:2]
    spacing = grid.cell / 2.0
    lengths = np.hypot(ends[:, 0] - starts[:, 0], ends[:, 1] - starts[:, 1])
    samples = int(math.ceil(float(lengths.max()) / spacing)) + 1
    t = np.minimum(np.arange(samples + 1)[None, :] * spacing / np.maximum(lengths, 1e-9)[:, None], 1.0)
    px = sx + t * (ends[:, 0:1] - sx)
    py = sy + t * (ends[:, 1:2] - sy)
    ix = np.floor((px - grid.origin[0]) / grid.cell).astype(np.int64)
    iy = np.floor((py - grid.origin[1]) / grid.cell).astype(np.int64)
    inside = (ix >= 0) & (ix < grid.nx) & (iy >= 0) & (iy < grid.ny)
    flat = np.where(inside, iy * grid.nx + ix, 0)
    dx = np.clip(np.diff(ix, axis=1), -1, 1)
    dy = np.clip(np.diff(iy, axis=1), -1, 1)
    direction = _DIR_OF_STEP[(dy + 1) * 3 + (dx + 1)]
    moved = direction >= 0
    ok = np.where(moved, edges[np.where(moved, direction, 0), flat[:, :-1]], True)
    ok &= inside[:, :-1] & inside[:, 1:]
    return ok.all(axis=1)


def pull_string(grid: Grid, edges: np.ndarray, start: tuple[float, float], path: list[int],
                stop_at: int | None = None) -> int:
    """Index of the farthest cell of `path` such that it and every cell before it is reachable in
    a straight line from `start`; never beyond `stop_at` (a door or lift the pilot must stop at)."""
    last = len(path) - 1 if stop_at is None else min(stop_at, len(path) - 1)
    if last <= 0:
        return 0
    centres = np.array([grid.centre(c) for c in path[1:last + 1]])
    ok = walkable_lines(grid, edges, start, centres)
    blocked = np.flatnonzero(~ok)
    return int(last if blocked.size == 0 else blocked[0])  # ok[i] is path[i + 1]
