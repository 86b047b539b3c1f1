"""Running jumps: crossing a gap from one ledge to another by running off the edge.

The engine gives a body in the air no thrust and no friction, and pulls it down 2 units in its
first tic off the ground, then one more each tic (2, 3, 4 ...: after n tics it has fallen
n(n+3)/2). Its box keeps standing on a ledge while any part of it overlaps that ledge, and it
steps up onto a floor at most `climb` above it. So a body running at speed v off a ledge lands on
the far side of a gap when its box reaches the far ledge before it has fallen more than `climb`
below that ledge's floor: at full speed (about 16.7 units per tic) the box crosses some 100
units of open gap between two ledges of the same height. Freedoom builds ways that need it (a
ledge beyond a trench with no stair; a raised walkway pointing at a ledge across a pit).

`find_jumps` looks for them on the planner's grid in two passes. A coarse one over cells in the
eight grid directions: a cell whose next cell is lower (the edge), a run of lower cells, and a
cell beyond the run too high to climb to from the gap but not more than `climb` above the
takeoff. A fine one checks each such candidate tic by tic as the engine moves a player running
straight from rest along that line from as far back as the ledge allows: thrust while on the
ground, friction after each move on the ground, the move split in two above 15 units, the box's
support and headroom from every sector it overlaps, walls stopping it. Only jumps that land are
kept. The navigator's own grid has no such move: a plan that needs one says so.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vdsg.doom.grid import DOOM_FRICTION, DOOM_GRAVITY, DOOM_MAX_MOVE, DOOM_RUN_THRUST
from vdsg.navigator.grid import DIRECTIONS

MAX_RUN_UP_CELLS = 40  # straight run-up looked for behind the edge (the speed is ~99% of top after it)
MAX_GAP_CELLS = 12  # cells looked across: longer than any jump the fall allows (12 tics of flight)
MAX_FLIGHT_TICS = 40
TRIES_PER_PAIR = 24  # candidates checked tic by tic per pair of regions


@dataclass(frozen=True)
class Jump:
    """A running jump: run from `run_up` through `takeoff` (a cell) to land on `landing` (a cell)."""

    takeoff: int
    landing: int
    run_up: tuple[float, float]
    takeoff_point: tuple[float, float]
    landing_point: tuple[float, float]
    needs: tuple[tuple[int, float], ...] = ()  # (sector, floor) the takeoff stands on, if moved

    def words(self) -> str:
        (x0, y0), (x1, y1) = self.takeoff_point, self.landing_point
        return f"a running jump from ({x0:.0f}, {y0:.0f}) to ({x1:.0f}, {y1:.0f})"


class JumpFinder:
    """The jumps on one map, at the heights given per sector (floors, ceilings arrays)."""

    def __init__(self, doom_map, grid, free: np.ndarray, body, centre_sector: np.ndarray):
        self.map = doom_map
        self.grid = grid
        self.centre_sector = centre_sector.reshape(-1)
        self.free = free
        self.body = body
        self.segments = doom_map.segments()
        lines = doom_map.linedefs
        self.wall = np.array([(not ln.two_sided) or ln.impassable for ln in lines], dtype=bool)
        self.front = np.array([-1 if ln.front is None else ln.front for ln in lines], dtype=np.int64)
        self.back = np.array([-1 if ln.back is None else ln.back for ln in lines], dtype=np.int64)

    # ----- the coarse pass over cells -----------------------------------------------------------

    def candidates(self, floor: np.ndarray, ceiling: np.ndarray, takeoff_mask: np.ndarray):
        """(takeoff cell, direction, landing cell) triples worth checking; `floor`/`ceiling` are
        per cell (the grid's own heights), `takeoff_mask` the cells to jump from."""
        grid, free, climb = self.grid, self.free, self.body.climb
        nx, ny = grid.nx, grid.ny
        rows, cols = np.divmod(np.arange(grid.size), nx)
        out = []
        with np.errstate(invalid="ignore"):
            room = ceiling - floor >= self.body.height
        standable = free & np.isfinite(floor) & room
        for d, (dx, dy) in enumerate(DIRECTIONS):
            start = np.flatnonzero(standable & takeoff_mask)
            if start.size == 0:
                continue
            h = floor[start]
            r, c = rows[start], cols[start]
            alive = np.ones(start.size, dtype=bool)
            lowest = np.full(start.size, np.inf)
            for i in range(1, MAX_GAP_CELLS + 1):
                rr, cc = r + i * dy, c + i * dx
                inside = (rr >= 0) & (rr < ny) & (cc >= 0) & (cc < nx)
                alive &= inside
                cell = np.where(inside, rr * nx + cc, 0)
                alive &= free[cell]
                if dx and dy:  # a diagonal step needs both cells beside it clear
                    alive &= free[np.where(inside, (rr - dy) * nx + cc, 0)]
                    alive &= free[np.where(inside, rr * nx + cc - dx, 0)]
                f = floor[cell]
                if i == 1:
                    alive &= f < h  # the edge: the next cell is lower
                    lowest = np.where(alive, f, lowest)
                    continue
                with np.errstate(invalid="ignore"):
                    lands = alive & standable[cell] & (f > lowest + climb) & (f <= h + climb)
                for k in np.flatnonzero(lands):
                    out.append((int(start[k]), d, int(cell[k])))
                with np.errstate(invalid="ignore"):
                    alive &= ~lands & (f < h)  # still over the gap
                lowest = np.minimum(lowest, np.where(alive, f, np.inf))
                if not alive.any():
                    break
        return out

    # ----- the fine pass: the engine's moves --------------------------------------------------------

    def run_up_start(self, takeoff: int, d: int, floor: np.ndarray, ceiling: np.ndarray) -> int:
        """The farthest cell behind `takeoff` (against direction d) from which a straight line of
        cells, each a step of at most `climb` up or down from the next, leads to it (stairs
        included, no drop): the run-up, at the heights of the jump."""
        grid, climb, height = self.grid, self.body.climb, self.body.height
        offset = int(grid.offsets[d])
        dx, dy = DIRECTIONS[d]
        best = takeoff
        for _ in range(MAX_RUN_UP_CELLS):
            back = best - offset
            if not (0 <= back < grid.size) or not self.free[back]:
                break
            if abs(int(back % grid.nx) - int(best % grid.nx)) > 1:
                break  # wrapped round the grid's edge
            if dx and dy and not (self.free[back + dx] and self.free[back + dy * grid.nx]):
                break
            if not (abs(floor[back] - floor[best]) <= climb and ceiling[back] - floor[back] >= height):
                break
            best = back
        return best

    def lands(self, start: tuple[float, float], d: int, target: tuple[float, float],
              floors: np.ndarray, ceilings: np.ndarray) -> bool:
        """Whether a player running straight from rest at `start` in direction d reaches `target`
        standing on the floor there (having left the ground on the way)."""
        dx, dy = DIRECTIONS[d]
        norm = math.hypot(dx, dy)
        ux, uy = dx / norm, dy / norm
        length = (target[0] - start[0]) * ux + (target[1] - start[1]) * uy
        radius = self.body.radius
        box = self._local_segments(start, target, radius)
        x, y = start
        got = self._support(x, y, box, floors, ceilings)
        end = self._support(*target, box, floors, ceilings)
        if got is None or end is None:
            return False
        floorz = got[0]
        z, speed, momz, flew, travelled = floorz, 0.0, 0.0, False, 0.0
        split = max(abs(ux), abs(uy))
        for _ in range(MAX_FLIGHT_TICS * 3):
            if z <= floorz:  # thrust only on the ground
                speed += DOOM_RUN_THRUST
            move = min(speed, DOOM_MAX_MOVE)
            parts = 2 if move * split > DOOM_MAX_MOVE / 2 else 1
            for _ in range(parts):
                px, py = x + ux * move / parts, y + uy * move / parts
                got = self._support(px, py, box, floors, ceilings)
                if got is None:
                    return False  # a wall
                floor, ceiling = got
                if floor - z > self.body.climb or ceiling - floor < self.body.height \
                        or ceiling - z < self.body.height:
                    return False  # a step too high, or no room: the move fails
                x, y, floorz = px, py, floor
                travelled += move / parts
            if z <= floorz:
                speed *= DOOM_FRICTION  # no friction in the air
            z += momz
            if z <= floorz:
                z, momz = floorz, 0.0
            else:
                momz = -2.0 * DOOM_GRAVITY if momz == 0.0 else momz - DOOM_GRAVITY
                flew = True
            if travelled >= length:
                return flew and z <= floorz and floorz >= end[0] - 1e-6
        return False

    def _local_segments(self, a, b, radius):
        reach = radius + 1.0
        x0, x1 = min(a[0], b[0]) - reach, max(a[0], b[0]) + reach
        y0, y1 = min(a[1], b[1]) - reach, max(a[1], b[1]) + reach
        s = self.segments
        near = ((np.maximum(s[:, 0], s[:, 2]) >= x0) & (np.minimum(s[:, 0], s[:, 2]) <= x1)
                & (np.maximum(s[:, 1], s[:, 3]) >= y0) & (np.minimum(s[:, 1], s[:, 3]) <= y1))
        return np.flatnonzero(near)

    def _support(self, x, y, box, floors, ceilings):
        """(highest floor, lowest ceiling) under the body's box at (x, y): both sides of every line
        crossing the box, and the sector of the cell centre nearest (x, y) (inside the box, so in
        the box's one sector when no line crosses it); None when a wall crosses the box or the box
        is outside the map."""
        cell = self.grid.cell_of(x, y)
        if cell is None:
            return None
        centre = int(self.centre_sector[cell.iy * self.grid.nx + cell.ix])
        if centre < 0:
            return None
        r = self.body.radius
        s = self.segments[box]
        hit = _segments_cross_box(s, x - r, y - r, x + r, y + r)
        if (hit & self.wall[box]).any():
            return None
        sectors = {centre}
        for i in np.flatnonzero(hit):
            line = box[i]
            sectors.update(int(v) for v in (self.front[line], self.back[line]) if v >= 0)
        sectors = list(sectors)
        return float(floors[sectors].max()), float(ceilings[sectors].min())


def _segments_cross_box(s: np.ndarray, x0, y0, x1, y1) -> np.ndarray:
    """Which segments pass through the open box (x0, x1) × (y0, y1) (Liang–Barsky clipping)."""
    px, py = s[:, 0], s[:, 1]
    dx, dy = s[:, 2] - px, s[:, 3] - py
    t0 = np.zeros(len(s))
    t1 = np.ones(len(s))
    ok = np.ones(len(s), dtype=bool)
    for p, q in ((-dx, px - x0), (dx, x1 - px), (-dy, py - y0), (dy, y1 - py)):
        with np.errstate(divide="ignore", invalid="ignore"):
            parallel = p == 0
            ok &= ~(parallel & (q <= 0))
            t = np.where(parallel, 0.0, q / np.where(parallel, 1.0, p))
            entering = (p < 0) & ~parallel
            leaving = (p > 0) & ~parallel
            t0 = np.where(entering, np.maximum(t0, t), t0)
            t1 = np.where(leaving, np.minimum(t1, t), t1)
    return ok & (t0 < t1)


def find_jumps(doom_map, grid, free, body, centre_sector, cell_floor, cell_ceiling, floors, ceilings,
               takeoff_mask=None, needs=(), pair_of=None, known=frozenset()) -> list[Jump]:
    """The running jumps on the grid at these heights (per cell for the coarse pass, per sector
    for the fine one), from the cells in `takeoff_mask` (all free cells by default).

    `pair_of(takeoff, landing)` names what a jump joins (two regions; None: nothing worth a
    jump); one jump per pair is kept, pairs in `known` (already joined) are not looked at, and at most TRIES_PER_PAIR candidates of
    a pair are checked tic by tic, nearest the middle of the ledge's run first."""
    finder = JumpFinder(doom_map, grid, free, body, centre_sector)
    mask = free if takeoff_mask is None else takeoff_mask
    pair_of = pair_of or (lambda a, b: (a, b))
    by_pair: dict = {}
    for takeoff, d, landing in finder.candidates(cell_floor, cell_ceiling, mask):
        pair = pair_of(takeoff, landing)
        if pair is None or pair in known:
            continue
        by_pair.setdefault(pair, []).append((takeoff, d, landing))
    found = []
    for pair, tries in by_pair.items():
        # shortest flights first (fewest cells between), then spread along the edge
        tries.sort(key=lambda t: _gap_cells(grid, t[0], t[2]))
        for takeoff, d, landing in tries[:TRIES_PER_PAIR]:
            start = finder.run_up_start(takeoff, d, cell_floor, cell_ceiling)
            if finder.lands(grid.centre(start), d, grid.centre(landing), floors, ceilings):
                found.append(Jump(takeoff, landing, grid.centre(start), grid.centre(takeoff),
                                  grid.centre(landing), tuple(needs)))
                break
    return found


def _gap_cells(grid, a: int, b: int) -> int:
    ra, ca = divmod(a, grid.nx)
    rb, cb = divmod(b, grid.nx)
    return max(abs(ra - rb), abs(ca - cb))
