"""The engine-neutral occupancy grid: free cells, directed 8-neighbour edges, locks and learned blocks.

A rasteriser for one engine (vdsg/doom/grid.py for DOOM's linedefs, vdsg/wolf/grid.py for Wolfenstein's 64×64
tiles) fills the arrays; the planner only reads `passable_edges`. Edges are directed, so a ledge
that can be dropped from but not climbed is one edge, not two. Every change that could alter a
route bumps `version`, which is what cached routes are keyed on.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Iterable, NamedTuple

import numpy as np

# Neighbour directions (dx, dy) in cells, counter-clockwise from east; odd indices are diagonals.
DIRECTIONS = ((1, 0), (1, 1), (0, 1), (-1, 1), (-1, 0), (-1, -1), (0, -1), (1, -1))
OPPOSITE = (4, 5, 6, 7, 0, 1, 2, 3)

# Planning cost of one move, in integer cost units: straight 2, diagonal 3 (within 6 % of the
# true length). A rasteriser adds penalties on top (a door to open, a lift to wait for).
STRAIGHT_COST = 2
DIAGONAL_COST = 3
BASE_COST = tuple(DIAGONAL_COST if dx and dy else STRAIGHT_COST for dx, dy in DIRECTIONS)

# Key colours as bits of a lock mask (a lock opens with any key whose bit it carries).
KEY_BITS = {"blue": 1, "yellow": 2, "red": 4}


class Cell(NamedTuple):
    """A grid cell by column (x) and row (y) index."""

    ix: int
    iy: int


@dataclass(frozen=True)
class Body:
    """The player's size and reach in the engine's length unit; every grid threshold comes from it.

    cell: grid spacing; radius: the body's half-width; climb: the highest step walked up;
    height: the headroom needed; use_range: how far USE reaches; pickup_reach: how close (per axis)
    a cell centre must be to an item for the body standing there to take it; units_per_metre: for
    sentences.
    """

    cell: float
    radius: float
    climb: float
    height: float
    use_range: float
    pickup_reach: float
    units_per_metre: float

    def metres(self, length: float) -> float:
        return length / self.units_per_metre


def key_mask(colours: Iterable[str]) -> int:
    """The lock bits opened by a set of key colours."""
    mask = 0
    for colour in colours:
        mask |= KEY_BITS[colour]
    return mask


class Grid:
    """Cells of side `cell` whose (0, 0) corner sits at `origin`; arrays are indexed [row, column].

    free[r, c]      the body fits with its centre at this cell's centre
    edges[d, r, c]  the body may move from this cell to its neighbour in DIRECTIONS[d]
    protected[r, c] a door or lift cell: passable for planning and never learned as a wall
    lock[r, c]      key bits of which one must be held to enter (0: no key needed)
    edge_cost[d,r,c] planning cost of that move (BASE_COST plus the rasteriser's penalties)
    learned[r, c]   blocked because the pilot could not make progress into it (evidence)
    hurts[r, c]     the floor there hurts the body standing on it (the map source says so; the
                    route pays more to enter it, and exploring never chooses it as a target)
    """

    def __init__(self, origin: tuple[float, float], cell: float, shape: tuple[int, int]):
        self.origin = (float(origin[0]), float(origin[1]))
        self.cell = float(cell)
        self.ny, self.nx = int(shape[0]), int(shape[1])
        self.free = np.zeros(shape, dtype=bool)
        self.edges = np.zeros((8, *shape), dtype=bool)
        self.protected = np.zeros(shape, dtype=bool)
        self.lock = np.zeros(shape, dtype=np.uint8)
        self.edge_cost = np.broadcast_to(np.array(BASE_COST, dtype=np.int64)[:, None, None],
                                         (8, *shape)).copy()
        self.learned = np.zeros(shape, dtype=bool)
        self.hurts = np.zeros(shape, dtype=bool)
        self.version = 0
        self.loosened_at = 0  # the last version at which an edge appeared or got cheaper
        self._passable_cache: tuple[tuple[int, int], np.ndarray] | None = None
        self.offsets = np.array([dy * self.nx + dx for dx, dy in DIRECTIONS], dtype=np.int64)

    # ----- coordinates -------------------------------------------------------------------------

    @property
    def size(self) -> int:
        return self.nx * self.ny

    def centres_x(self) -> np.ndarray:
        return self.origin[0] + (np.arange(self.nx) + 0.5) * self.cell

    def centres_y(self) -> np.ndarray:
        return self.origin[1] + (np.arange(self.ny) + 0.5) * self.cell

    def cell_of(self, x: float, y: float) -> Cell | None:
        """The cell containing a world point, or None outside the grid."""
        ix = int(math.floor((x - self.origin[0]) / self.cell))
        iy = int(math.floor((y - self.origin[1]) / self.cell))
        if 0 <= ix < self.nx and 0 <= iy < self.ny:
            return Cell(ix, iy)
        return None

    def centre(self, cell: Cell | int) -> tuple[float, float]:
        """World coordinates of a cell's centre (a Cell or a flat index)."""
        if not isinstance(cell, Cell):
            cell = self.unflat(int(cell))
        return (self.origin[0] + (cell.ix + 0.5) * self.cell,
                self.origin[1] + (cell.iy + 0.5) * self.cell)

    def flat(self, cell: Cell) -> int:
        return cell.iy * self.nx + cell.ix

    def unflat(self, index: int) -> Cell:
        return Cell(index % self.nx, index // self.nx)

    def inside(self, ix: int, iy: int) -> bool:
        return 0 <= ix < self.nx and 0 <= iy < self.ny

    # ----- changes -----------------------------------------------------------------------------

    def touch(self, loosened: bool = True) -> None:
        """Something that routes depend on changed: cached routes are stale. `loosened`: an edge
        may have appeared or got cheaper (else routes can only have got longer, and a cached field
        can be repaired instead of searched again)."""
        self.version += 1
        self._passable_cache = None
        if loosened:
            self.loosened_at = self.version

    def seal_border(self) -> None:
        """No edge leaves the grid (so flat-index neighbours never wrap round a row)."""
        self.edges[:, 0, :] &= False
        self.edges[:, -1, :] &= False
        self.edges[:, :, 0] &= False
        self.edges[:, :, -1] &= False
        self.touch()

    def replace_edges(self, rows: np.ndarray, cols: np.ndarray, edges: np.ndarray,
                      costs: np.ndarray | None = None) -> bool:
        """Set edges[:, rows, cols] (and their costs), shape (8, k); bump the version on a change."""
        border = (rows == 0) | (rows == self.ny - 1) | (cols == 0) | (cols == self.nx - 1)
        edges = edges & ~border[None, :]
        before = self.edges[:, rows, cols]
        loosened = bool((edges & ~before).any())
        same = np.array_equal(before, edges)
        if costs is not None:
            old_costs = self.edge_cost[:, rows, cols]
            loosened |= bool((edges & (costs < old_costs)).any())
            same = same and np.array_equal(old_costs, costs)
            self.edge_cost[:, rows, cols] = costs
        if same:
            return False
        self.edges[:, rows, cols] = edges
        self.touch(loosened)
        return True

    def learn_blocked(self, cells: Iterable[Cell], protected_too: bool = False) -> list[Cell]:
        """Block open cells as evidence; protected (door/lift) cells are refused unless
        `protected_too` (a door or lift waited for a whole cycle in vain), and cells that are not
        free need no evidence. Returns the cells newly blocked."""
        new = []
        for cell in cells:
            if not self.inside(cell.ix, cell.iy) or not self.free[cell.iy, cell.ix]:
                continue
            if (self.protected[cell.iy, cell.ix] and not protected_too) or self.learned[cell.iy, cell.ix]:
                continue
            self.learned[cell.iy, cell.ix] = True
            new.append(Cell(cell.ix, cell.iy))
        if new:
            self.touch(loosened=False)  # a block only removes edges
        return new

    def forget_blocked(self, cells: Iterable[Cell]) -> list[Cell]:
        """Unblock learned cells (the evidence against them is gone); returns the cells unblocked."""
        gone = [Cell(c.ix, c.iy) for c in cells if self.inside(c.ix, c.iy) and self.learned[c.iy, c.ix]]
        for cell in gone:
            self.learned[cell.iy, cell.ix] = False
        if gone:
            self.touch(loosened=True)  # edges come back
        return gone

    # ----- what the planner reads --------------------------------------------------------------

    def open_cells(self, keys: int) -> np.ndarray:
        """Cells (flat, bool) the body may stand in given the held key bits."""
        lock_ok = (self.lock & ~np.uint8(keys)) == 0
        return (self.free & ~self.learned & lock_ok).reshape(-1)

    def passable_edges(self, keys: int) -> np.ndarray:
        """(8, N) flat bool: edge from cell along each direction allowed, both ends open."""
        key = (self.version, keys)
        if self._passable_cache is not None and self._passable_cache[0] == key:
            return self._passable_cache[1]
        open_ = self.open_cells(keys)
        border = np.zeros((self.ny, self.nx), dtype=bool)
        border[0, :] = border[-1, :] = border[:, 0] = border[:, -1] = True
        open_ = open_ & ~border.reshape(-1)  # INVARIANT: no edge enters or leaves the border
        out = self.edges.reshape(8, -1) & open_[None, :]
        for d, offset in enumerate(self.offsets):
            # The destination must be open too; the border is sealed, so no index wraps.
            dest_open = np.zeros_like(open_)
            if offset >= 0:
                dest_open[: open_.size - offset] = open_[offset:]
            else:
                dest_open[-offset:] = open_[: open_.size + offset]
            out[d] &= dest_open
        self._passable_cache = (key, out)
        return out
