"""Rasterising a DOOM map into the engine-neutral Grid, and keeping it in step with live heights.

The rules, in DOOM's terms (every threshold comes from a Body, see `doom_body`):
- a one-sided or impassable line is a wall; a cell is not free when its centre lies strictly within
  the body's radius of a wall (exact point-to-segment distance, so a 48-unit passage stays open);
- a solid thing (a column, a lamp, a barrel...) blocks the cells whose centre is closer than the sum
  of the two radii on both axes (the engine collides actors as boxes);
- the body standing at a cell touches every sector within its radius; its floor there is the
  highest of their floors and its ceiling the lowest of their ceilings (as the engine does with
  the player's box). With `touch_edge` (the level planner's second look) a line exactly a radius
  away counts too: the body never rests exactly on a cell centre, and a strip exactly two radii
  wide between two higher floors (a stair of alternating heights) is bridged in the engine, the
  box always overlapping a higher neighbour;
- a move may climb at most `climb` and needs `height` of headroom, so a high step is a one-way
  edge (dropping is always allowed) and a low gap is closed;
- a door sector is planned as open (ceiling at its open height) and its cells are protected: a
  keyed door's cells are locked until the key is held; a lift's cells are protected and an edge
  that is walkable with the lift up or down is passable.
Live geometry: `update_heights` takes the engine's (sector, floor, ceiling) list, keeps its
signature, and re-derives only the cells touching sectors whose heights changed.
"""

from __future__ import annotations

import math
from typing import Iterable

import numpy as np

from vdsg.doom.floors import floor_damage
from vdsg.doom.doors import DOOM_USE_RANGE, Features
from vdsg.navigator.geometry import points_near_segments, scanline_crossings
from vdsg.navigator.grid import BASE_COST, DIRECTIONS, KEY_BITS, Body, Grid
from vdsg.doom.wad import DoomMap

# DOOM's player (vizdoom.pk3 DoomPlayer and the vanilla movement code; docs/doom.md §2).
DOOM_CELL = 16.0
DOOM_RADIUS = 16.0
DOOM_CLIMB = 24.0
DOOM_HEIGHT = 56.0
DOOM_UNITS_PER_METRE = 32.0
# How the engine moves a running player, per tic (p_user.c, p_mobj.c): the run's thrust
# (forwardmove 50 × 2048 / 65536), the friction on the ground (0xE800 / 0x10000; none in the air),
# the longest move tried in one piece (MAXMOVE 30: above half of it a move is tried in two
# halves) and the gravity (1 unit per tic each tic; the first tic off the ground falls 2).
DOOM_RUN_THRUST = 50 * 2048 / 65536
DOOM_FRICTION = 0xE800 / 0x10000
DOOM_MAX_MOVE = 30.0
DOOM_GRAVITY = 1.0
# An item is taken when the player's box overlaps the item's (radius 20 for DOOM's pickups): a
# centre within 24 per axis overlaps from anywhere in a 16-unit cell (24 + 8 < 16 + 20).
DOOM_ITEM_RADIUS = 20.0

# Planning penalties in cost units (a straight step is 2): entering a door cell (a door takes
# about a second to open), entering a lift cell, and a move that is walkable only with a lift at
# one end of its travel (it needs the lift called, or a ride: about 3 s of waiting).
DOOR_ENTER_COST = 3
LIFT_ENTER_COST = 2
LIFT_DEPENDENT_COST = 48
# Entering a cell whose floor hurts costs one straight step more per 5 points of its beat's damage
# (nukage's 10: a route up to three times as long stays dry, rather than wade).
HURTING_FLOOR_COST_PER_5 = 2
PAD_CELLS = 2

# Solid things that stand on the floor, by editor number → radius (from vizdoom.pk3's
# actors/doom/doomdecorations.txt and doommisc.txt: the +SOLID actors of mapinfo/doomitems.txt).
# The hanging bodies (49-53, 73-78) are solid too, but hang from the ceiling and ZDoom gives actors
# their real height, so the player walks under them; they are left out.
SOLID_THINGS = {25: 16, 26: 16, 27: 16, 28: 16, 29: 16, 30: 16, 31: 16, 32: 16, 33: 16, 35: 16,
                36: 16, 37: 16, 41: 16, 42: 16, 43: 16, 44: 16, 45: 16, 46: 16, 47: 16, 48: 16,
                54: 32, 55: 16, 56: 16, 57: 16, 70: 16, 72: 16, 85: 16, 86: 16, 2028: 16,
                2035: 10, 5050: 16}


def doom_body(units=None) -> Body:
    """DOOM's player as a Body; the radius and the metre come from the adapter's Units if given."""
    radius = float(getattr(units, "player_radius", DOOM_RADIUS) or DOOM_RADIUS)
    per_metre = float(getattr(units, "units_per_metre", DOOM_UNITS_PER_METRE) or DOOM_UNITS_PER_METRE)
    reach = radius + DOOM_ITEM_RADIUS - DOOM_CELL / 2.0 - 4.0
    return Body(cell=DOOM_CELL, radius=radius, climb=DOOM_CLIMB, height=DOOM_HEIGHT,
                use_range=DOOM_USE_RANGE, pickup_reach=reach, units_per_metre=per_metre)


class DoomGrid:
    """A Grid built from a DoomMap plus the per-cell sector facts needed to re-derive it live."""

    def __init__(self, doom_map: DoomMap, features: Features, body: Body, skill: int = 3,
                 touch_edge: bool = False):
        self.map = doom_map
        self.touch_edge = touch_edge  # count the sectors exactly a radius away as touched
        self.skill = skill
        self.features = features
        self.body = body
        self.segments = doom_map.segments()
        self.grid = _empty_grid(doom_map, body.cell)
        self.sector_count = len(doom_map.sectors)
        self.floor_wad = np.array([s.floor for s in doom_map.sectors], dtype=np.float64)
        self.ceiling_wad = np.array([s.ceiling for s in doom_map.sectors], dtype=np.float64)
        self.floors = self.floor_wad.copy()
        self.ceilings = self.ceiling_wad.copy()
        self.previous_ceilings = self.ceilings.copy()
        self.previous_floors = self.floors.copy()
        self.height_looks = 0  # how many times live heights were passed in
        self._signature = self._height_signature()
        self.centre_sector = self._centre_sectors()
        self._rasterise_walls()
        self._build_incidence()
        self._mark_features()
        self._derive(np.arange(self.grid.size))
        self.grid.seal_border()

    # ----- static rasterisation ----------------------------------------------------------------

    def _centre_sectors(self) -> np.ndarray:
        """The sector containing each cell centre (-1 outside the map), by horizontal scanlines."""
        grid = self.grid
        xs = grid.centres_x()
        out = np.full((grid.ny, grid.nx), -1, dtype=np.int32)
        for row, y in enumerate(grid.centres_y()):
            out[row] = self._sectors_on_row(xs, float(y))
        return out

    def _sectors_on_row(self, xs: np.ndarray, y: float) -> np.ndarray:
        return sectors_on_row(self.map, self.segments, xs, y)

    def sector_at(self, x: float, y: float) -> int | None:
        """The sector containing a world point, or None outside the map."""
        sector = int(self._sectors_on_row(np.array([float(x)]), float(y))[0])
        return None if sector < 0 else sector

    def _rasterise_walls(self) -> None:
        grid, radius = self.grid, self.body.radius
        wall = np.array([(not ln.two_sided) or ln.impassable for ln in self.map.linedefs], dtype=bool)
        near_wall = np.zeros((grid.ny, grid.nx), dtype=bool)
        for _, rows, cols in points_near_segments(grid.centres_x(), grid.centres_y(), grid.origin,
                                                  grid.cell, self.segments[wall], radius):
            near_wall[rows, cols] = True
        grid.free = (self.centre_sector >= 0) & ~near_wall & ~self._near_solid_things()

    def _near_solid_things(self) -> np.ndarray:
        grid = self.grid
        xs, ys = grid.centres_x(), grid.centres_y()
        blocked = np.zeros((grid.ny, grid.nx), dtype=bool)
        for thing in self.map.things:
            radius = SOLID_THINGS.get(thing.type)
            if radius is None or not thing.present_at(self.skill):
                continue
            reach = radius + self.body.radius
            cols = np.flatnonzero(np.abs(xs - thing.x) < reach)
            rows = np.flatnonzero(np.abs(ys - thing.y) < reach)
            blocked[np.ix_(rows, cols)] = True
        return blocked

    def _build_incidence(self) -> None:
        """(cell, sector) pairs: every sector within the body's radius of each free cell centre
        (at most the radius away with `touch_edge`)."""
        grid = self.grid
        cells = [np.flatnonzero(grid.free)]
        sectors = [self.centre_sector.reshape(-1)[cells[0]]]
        passable = [ln for ln in self.map.linedefs if ln.two_sided and ln.front != ln.back
                    and not ln.impassable]
        segs = np.array([(*ln.v1, *ln.v2) for ln in passable], dtype=float).reshape(-1, 4)
        for index, rows, cols in points_near_segments(grid.centres_x(), grid.centres_y(),
                                                      grid.origin, grid.cell, segs, self.body.radius,
                                                      inclusive=self.touch_edge):
            flat = rows * grid.nx + cols
            flat = flat[grid.free.reshape(-1)[flat]]
            for sector in (passable[index].front, passable[index].back):
                cells.append(flat)
                sectors.append(np.full(flat.size, sector, dtype=np.int64))
        pair = np.unique(np.concatenate(cells).astype(np.int64) * self.sector_count
                         + np.concatenate(sectors).astype(np.int64))
        self.inc_cell = pair // self.sector_count
        self.inc_sector = pair % self.sector_count
        # Entries are sorted by cell: segment starts for reduceat.
        self.inc_cells, self.inc_starts = np.unique(self.inc_cell, return_index=True)
        self.inc_ends = np.append(self.inc_starts[1:], self.inc_cell.size)

    def _mark_features(self) -> None:
        grid, features = self.grid, self.features
        n = self.sector_count
        self.door_sector = np.zeros(n, dtype=bool)
        self.plan_open_ceiling = np.full(n, np.nan)
        door_bits = np.zeros(n, dtype=np.uint8)
        for sector, door in features.doors.items():
            self.door_sector[sector] = True
            if door.assumed_passable:
                self.plan_open_ceiling[sector] = door.open_ceiling
            if door.key:
                door_bits[sector] = KEY_BITS[door.key]
        self.lift_sector = np.zeros(n, dtype=bool)
        self.lift_low = self.floor_wad.copy()
        self.lift_high = self.floor_wad.copy()
        for sector, lift in features.lifts.items():
            self.lift_sector[sector] = True
            self.lift_low[sector], self.lift_high[sector] = lift.low, lift.high
        protected_sector = (self.door_sector & ~np.isnan(self.plan_open_ceiling)) | self.lift_sector
        flat_protected = np.zeros(grid.size, dtype=bool)
        flat_protected[self.inc_cell[protected_sector[self.inc_sector]]] = True
        grid.protected = flat_protected.reshape(grid.ny, grid.nx)
        lock = np.zeros(grid.size, dtype=np.uint8)
        np.bitwise_or.at(lock, self.inc_cell, door_bits[self.inc_sector])
        grid.lock = lock.reshape(grid.ny, grid.nx)
        touches_lift = np.zeros(grid.size, dtype=bool)
        touches_lift[self.inc_cell[self.lift_sector[self.inc_sector]]] = True
        self.touches_lift = touches_lift
        touches_door = np.zeros(grid.size, dtype=bool)
        touches_door[self.inc_cell[self.door_sector[self.inc_sector]]] = True
        self.touches_door = touches_door
        # A floor hurts the player whose centre stands on it (vdsg/doom/floors.py): the cell's centre sector.
        hurts = np.array([floor_damage(s.special) for s in self.map.sectors] + [0], dtype=np.int64)
        hurting = hurts[self.centre_sector.reshape(-1)]  # index -1 (no sector): the appended 0
        grid.hurts = (hurting > 0).reshape(grid.ny, grid.nx)
        self.enter_cost = (np.where(touches_door, DOOR_ENTER_COST, 0)
                           + np.where(touches_lift, LIFT_ENTER_COST, 0)
                           + HURTING_FLOOR_COST_PER_5 * (hurting // 5)).astype(np.int64)

    # ----- heights per cell and edges ----------------------------------------------------------

    def _cell_extreme(self, per_sector: np.ndarray, highest: bool) -> np.ndarray:
        """Per cell (flat), the max (or min) of a per-sector value over the sectors it touches."""
        values = per_sector[self.inc_sector]
        out = np.full(self.grid.size, -np.inf if highest else np.inf)
        reduce = np.maximum.reduceat if highest else np.minimum.reduceat
        out[self.inc_cells] = reduce(values, self.inc_starts)
        return out

    def _plan_ceilings(self) -> np.ndarray:
        return np.where(np.isnan(self.plan_open_ceiling), self.ceilings, self.plan_open_ceiling)

    def _lift_floors(self, lifted: np.ndarray) -> np.ndarray:
        return np.where(self.lift_sector, lifted, self.floors)

    def _sector_heights(self) -> dict[str, tuple[np.ndarray, bool]]:
        """Per height kind, the per-sector value a cell takes the max (True) or min (False) of."""
        return {
            "live": (self.floors, True),
            "low": (self._lift_floors(self.lift_low), True),
            "high": (self._lift_floors(self.lift_high), True),
            "plan_ceiling": (self._plan_ceilings(), False),
            "live_ceiling": (self.ceilings, False),
        }

    def _cell_heights(self) -> dict[str, np.ndarray]:
        return {name: self._cell_extreme(values, highest)
                for name, (values, highest) in self._sector_heights().items()}

    def _cell_heights_at(self, cells: np.ndarray) -> None:
        """Recompute the per-cell heights of `cells` only (sorted flat cells that touch a sector):
        a cell's heights are functions of the sectors it touches alone, so the others stand."""
        at = np.searchsorted(self.inc_cells, cells)
        starts, lengths = self.inc_starts[at], self.inc_ends[at] - self.inc_starts[at]
        segments = np.cumsum(lengths) - lengths  # where each cell's entries start in `entries`
        entries = np.repeat(starts - segments, lengths) + np.arange(int(lengths.sum()))
        sectors = self.inc_sector[entries]
        for name, (values, highest) in self._sector_heights().items():
            reduce = np.maximum.reduceat if highest else np.minimum.reduceat
            self._heights[name][cells] = reduce(values[sectors], segments)

    def _derive(self, flat: np.ndarray) -> bool:
        """Recompute every cell's heights and the edges leaving the given cells; True when any
        edge changed."""
        self._heights = self._cell_heights()
        return self._derive_edges(flat)

    def _derive_edges(self, flat: np.ndarray) -> bool:
        """Recompute the edges leaving the given cells from the heights as they stand."""
        heights = self._heights
        edges, costs = self._edges_from(flat, heights)
        rows, cols = flat // self.grid.nx, flat % self.grid.nx
        return self.grid.replace_edges(rows, cols, edges, costs)

    def _edges_from(self, flat: np.ndarray, heights: dict[str, np.ndarray]):
        """Edges leaving `flat` cells and their costs, each (8, k)."""
        grid = self.grid
        free = grid.free.reshape(-1)
        size = grid.size
        ceiling = heights["plan_ceiling"]
        out = np.zeros((8, flat.size), dtype=bool)
        costs = np.zeros((8, flat.size), dtype=np.int64)
        for d, (dx, dy) in enumerate(DIRECTIONS):
            dest = np.clip(flat + dy * grid.nx + dx, 0, size - 1)
            ok = free[flat] & free[dest]
            sides = ()
            if dx and dy:
                sides = (np.clip(flat + dx, 0, size - 1), np.clip(flat + dy * grid.nx, 0, size - 1))
                ok &= free[sides[0]] & free[sides[1]]
            fits = {}
            for config in ("live", "low", "high"):
                floor = heights[config]
                fits[config] = self._fits(floor, ceiling, flat, dest)
                for side in sides:
                    fits[config] &= self._fits(floor, ceiling, flat, side)
            lift = self.touches_lift[flat] | self.touches_lift[dest]
            out[d] = ok & (fits["live"] | (lift & (fits["low"] | fits["high"])))
            # A move that holds only with the lift at one end of its travel waits for the lift.
            dependent = lift & ~(fits["low"] & fits["high"])
            costs[d] = BASE_COST[d] + self.enter_cost[dest] + np.where(dependent, LIFT_DEPENDENT_COST, 0)
        return out, costs

    def _fits(self, floor, ceiling, src, dest) -> np.ndarray:
        """The engine's move test: climb at most `climb`; room for `height` at the destination,
        measured from the higher of the two floors (a body dropping down still needs the room)."""
        with np.errstate(invalid="ignore"):  # cells touching no sector carry -inf floors
            step_ok = floor[dest] - floor[src] <= self.body.climb
            room = ceiling[dest] - np.maximum(floor[src], floor[dest]) >= self.body.height
        return step_ok & room & np.isfinite(floor[dest]) & np.isfinite(floor[src])

    # ----- live geometry -----------------------------------------------------------------------

    def _height_signature(self) -> bytes:
        return self.floors.tobytes() + self.ceilings.tobytes()

    def update_heights(self, sector_heights: Iterable[tuple[int, float, float]]) -> bool:
        """Take the engine's live (sector index, floor, ceiling) list; True when any height moved.

        Unchanged heights cost one comparison; changed ones re-derive only the cells touching the
        changed sectors and their neighbours, and the grid's version moves only if a planned edge
        changed (a door or a lift moving does not change the plan, a floor rising into a wall does).
        """
        floors, ceilings = self.floors.copy(), self.ceilings.copy()
        live = np.array([(s, f, c) for s, f, c in sector_heights], dtype=np.float64).reshape(-1, 3)
        index = live[:, 0].astype(np.int64)
        known = (index >= 0) & (index < self.sector_count)
        floors[index[known]] = live[known, 1]
        ceilings[index[known]] = live[known, 2]
        changed = (floors != self.floors) | (ceilings != self.ceilings)
        self.previous_ceilings, self.previous_floors = self.ceilings, self.floors
        self.height_looks += 1
        if not changed.any():
            return False
        self.floors, self.ceilings = floors, ceilings
        self._signature = self._height_signature()
        touched = np.unique(self.inc_cell[changed[self.inc_sector]])
        if touched.size:
            self._cell_heights_at(touched)
            around = np.unique((touched[None, :] - self.grid.offsets[:, None]).reshape(-1))
            around = around[(around >= 0) & (around < self.grid.size)]
            self._derive_edges(np.union1d(touched, around))
        return True

    @property
    def signature(self) -> bytes:
        return self._signature

    def walkable_now(self, src: int, dest: int) -> bool:
        """Whether the move src→dest fits with every sector as it is now (doors as they stand)."""
        return bool(self.walkable_now_along([src, dest])[0])

    def walkable_now_along(self, path) -> np.ndarray:
        """For each move of a cell path, whether it fits with the sectors as they are now."""
        cells = np.asarray(path, dtype=np.int64)
        heights = self._heights
        return self._fits(heights["live"], heights["live_ceiling"], cells[:-1], cells[1:])

    def door_closed(self, sector: int) -> bool:
        """Too low to pass and not rising: a USE is what it needs (a USE on a rising door shuts it)."""
        room = self.ceilings[sector] - self.floors[sector]
        rising = self.ceilings[sector] > self.previous_ceilings[sector]
        return bool(room < self.body.height and not rising)

    def lift_waiting_up(self, sector: int, high: float) -> bool:
        """A lift at rest at its top: a switch press now calls it (a moving one ignores it)."""
        floor = self.floors[sector]
        return bool(floor >= high - 1.0 and floor == self.previous_floors[sector])

    def floor_of(self, flat: int) -> float:
        return float(self._heights["live"][flat])

    def cells_touching(self, sectors) -> np.ndarray:
        """The cells (flat, ascending) in which the body overlaps any of `sectors`."""
        return np.unique(self.inc_cell[np.isin(self.inc_sector, list(sectors))])

    def sectors_of(self, flat: int) -> np.ndarray:
        lo = np.searchsorted(self.inc_cell, flat, side="left")
        hi = np.searchsorted(self.inc_cell, flat, side="right")
        return self.inc_sector[lo:hi]


def sectors_on_row(doom_map: DoomMap, segments: np.ndarray, xs: np.ndarray, y: float) -> np.ndarray:
    """The sector containing each point (x, y) of one row (-1 outside the map): the side facing it
    of the nearest line crossed to its west.

    The crossings are half-open in y, so the row is read as lying just above `y`; where several
    lines cross at one x (the row passes through a vertex they share) they are ordered as they lie
    just above it, by how far each runs east per unit of height. Ordering such ties any other way
    gives a whole row east of the vertex the sector of whichever line comes last in the WAD.
    """
    idx, x_cross, upward = scanline_crossings(segments, y)
    result = np.full(xs.shape, -1, dtype=np.int32)
    if idx.size == 0:
        return result
    seg = segments[idx]
    run = (seg[:, 2] - seg[:, 0]) / (seg[:, 3] - seg[:, 1])  # never 0/0: a crossing line is not level
    order = np.lexsort((run, x_cross))
    idx, x_cross, upward = idx[order], x_cross[order], upward[order]
    # The sector just east of each crossing: the front (right-hand) side of an upward line.
    east = np.array([_side_sector(doom_map.linedefs[i], up) for i, up in zip(idx, upward)],
                    dtype=np.int32)
    where = np.searchsorted(x_cross, xs, side="right") - 1
    has = where >= 0
    result[has] = east[where[has]]
    return result


def _side_sector(line, upward: bool) -> int:
    sector = line.front if upward else line.back
    return -1 if sector is None else int(sector)


def _empty_grid(doom_map: DoomMap, cell: float) -> Grid:
    x0, y0, x1, y1 = doom_map.bounds()
    ox = math.floor(x0 / cell) * cell - PAD_CELLS * cell
    oy = math.floor(y0 / cell) * cell - PAD_CELLS * cell
    nx = int(math.ceil((x1 - ox) / cell)) + PAD_CELLS
    ny = int(math.ceil((y1 - oy) / cell)) + PAD_CELLS
    return Grid((ox, oy), cell, (ny, nx))

