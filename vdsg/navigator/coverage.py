"""The visited mask: which cells the pilot has been near, and coverage laps once all are visited.

Each pose marks the cells within `radius` of it as visited (a disc, so a corridor is covered in
one pass without stepping on every cell). When no open cell is left unvisited the mask is cleared
and a new lap begins, so a pilot with nothing else to do keeps sweeping the level.
"""

from __future__ import annotations

import math

import numpy as np

from vdsg.navigator.grid import Grid


class Coverage:
    """Visited cells of one grid, and the number of the current lap (1 for the first)."""

    def __init__(self, grid: Grid, radius: float):
        self.grid = grid
        self.radius_cells = max(int(math.ceil(radius / grid.cell)), 0)
        r = self.radius_cells
        dy, dx = np.mgrid[-r:r + 1, -r:r + 1]
        self._disc = (dx * dx + dy * dy) <= (radius / grid.cell) ** 2 + 0.5
        self.visited = np.zeros((grid.ny, grid.nx), dtype=bool)
        self.lap = 1

    def visit(self, ix: int, iy: int) -> None:
        """Mark the disc around a cell as visited."""
        r, grid = self.radius_cells, self.grid
        x0, x1 = max(ix - r, 0), min(ix + r + 1, grid.nx)
        y0, y1 = max(iy - r, 0), min(iy + r + 1, grid.ny)
        if x0 >= x1 or y0 >= y1:
            return
        disc = self._disc[y0 - (iy - r):y1 - (iy - r), x0 - (ix - r):x1 - (ix - r)]
        self.visited[y0:y1, x0:x1] |= disc

    def unvisited(self, open_cells: np.ndarray) -> np.ndarray:
        """Flat bool: open cells not yet visited in this lap."""
        return open_cells & ~self.visited.reshape(-1)

    def new_lap(self, ix: int, iy: int) -> None:
        """Forget the lap's visits (keeping the pilot's own surroundings) and count a new lap."""
        self.visited[:] = False
        self.lap += 1
        self.visit(ix, iy)

    def fraction(self, open_cells: np.ndarray) -> float:
        total = int(open_cells.sum())
        return float((self.visited.reshape(-1) & open_cells).sum()) / total if total else 1.0
