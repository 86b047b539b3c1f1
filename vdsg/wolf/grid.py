"""The Wolfenstein rasteriser: the engine-neutral Grid filled from the 64×64 tile map, one cell a tile.

The rules, in Wolf3D's terms (WL_AGENT.C TryMove/ClipMove, WL_ACT1.C doors):
- a tile is free when it holds no wall (pushwalls included: they are walls until pushed, and the
  navigator never pushes one) and no blocking static; door tiles are free for planning;
- the player's box (half-width 0x5800, less than half a tile) fits in any free tile, so one-tile
  corridors are open; a diagonal move needs both tiles beside it free (the box cannot cut a wall
  corner) and never touches a door tile;
- a door is passed straight through its slab only: a "vertical" door (slab north-south) east-west,
  a horizontal one north-south. Door cells are protected (never learned as walls) and cost extra
  (the time the door takes to open); a locked door's cell carries its key's lock bit until the key
  is held (Wolf's keys: gold opens lock 1, silver lock 2; an elevator door needs no key).

Grid coordinates: the Grid's y grows north like the pose, so map row r is grid row 63 − r and a
tile (column c, row r) is the cell (ix c, iy 63 − r), covering x in [c, c+1), y in [−(r+1), −r).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Sequence

import numpy as np

from vdsg.engines.base import Units
from vdsg.wolf.engine.constants import (
    DOOR_OPEN_MAX, DOOR_STEP, FOCALLENGTH, MAPSIZE, MOVESCALE, RUNMOVE, STATICSIZE, TILEGLOBAL,
)
from vdsg.wolf.engine.detail import DoorInfo, TileGrid
from vdsg.navigator.grid import BASE_COST, DIRECTIONS, STRAIGHT_COST, Body, Cell, Grid

# Key names as WolfDetail.player.keys spells them → lock bits; a door's lock name → the bit it needs.
WOLF_KEY_BITS = {"gold": 1, "silver": 2, "key3": 4, "key4": 8}
LOCK_BITS = {"none": 0, "elevator": 0, **WOLF_KEY_BITS}

# How long a door takes to open (WL_ACT1.C: position += 1024 a tic up to 0xFFFF) and how far the
# pilot runs meanwhile (RUNMOVE × MOVESCALE global units a tic): the planning cost of a door.
DOOR_OPEN_TICS = -(-DOOR_OPEN_MAX // DOOR_STEP)
RUN_TILES_PER_TIC = RUNMOVE * MOVESCALE / TILEGLOBAL
DOOR_ENTER_COST = int(round(DOOR_OPEN_TICS * RUN_TILES_PER_TIC * STRAIGHT_COST))
# A bonus is grabbed once its tile centre is less than a tile (plus the static fudge) ahead of the
# eye, which sits FOCALLENGTH behind the player's centre (WL_DRAW.C TransformTile).
GRAB_REACH_TILES = (TILEGLOBAL + STATICSIZE - FOCALLENGTH) / TILEGLOBAL


def wolf_body(units: Units) -> Body:
    """The Wolf3D player as a Body: one tile a cell, the radius and the metre from the adapter's Units.

    Walls are one tile high and floors flat, so nothing is climbed; USE reaches the adjacent tile.
    """
    return Body(cell=1.0, radius=float(units.player_radius), climb=0.0, height=1.0, use_range=1.0,
                pickup_reach=GRAB_REACH_TILES, units_per_metre=float(units.units_per_metre))


def keys_to_bits(keys: Iterable[str]) -> int:
    """The lock bits opened by the keys held (names as WolfDetail.player.keys gives them)."""
    bits = 0
    for key in keys:
        bits |= WOLF_KEY_BITS[key]
    return bits


@dataclass(frozen=True)
class DoorCell:
    """A door as the grid knows it: its tile, its grid cell (flat), the axis it is passed along."""

    id: int
    tile: tuple[int, int]
    flat: int
    vertical: bool
    lock: str


class WolfGrid:
    """A Grid of the level's 64×64 tiles, rebuilt whenever the tile map changes (a pushwall moves)."""

    def __init__(self, tiles: TileGrid, doors: Sequence[DoorInfo], body: Body) -> None:
        if tiles.wall_code.shape != (MAPSIZE, MAPSIZE):
            raise ValueError(f"a Wolfenstein tile map is {MAPSIZE}x{MAPSIZE}, not {tiles.wall_code.shape}")
        self.body = body
        self.grid = Grid(origin=(0.0, -float(MAPSIZE)), cell=1.0, shape=(MAPSIZE, MAPSIZE))
        self.tiles: TileGrid | None = None
        self.doors: dict[int, DoorCell] = {}  # flat cell → door
        self.rebuild(tiles, doors)

    # ----- tiles and cells ---------------------------------------------------------------------

    @staticmethod
    def cell_of_tile(column: int, row: int) -> Cell:
        return Cell(column, MAPSIZE - 1 - row)

    @staticmethod
    def tile_of_cell(cell: Cell) -> tuple[int, int]:
        return cell.ix, MAPSIZE - 1 - cell.iy

    def flat_of_tile(self, column: int, row: int) -> int:
        return self.grid.flat(self.cell_of_tile(column, row))

    def tile_of_flat(self, flat: int) -> tuple[int, int]:
        return self.tile_of_cell(self.grid.unflat(flat))

    @staticmethod
    def tile_of_point(x: float, y: float) -> tuple[int, int]:
        """The tile holding a pose point, as the engine floors its global position (x >> 16, y >> 16)."""
        return int(np.floor(x)), int(np.floor(-y))

    def flat_of_point(self, x: float, y: float) -> int | None:
        column, row = self.tile_of_point(x, y)
        if 0 <= column < MAPSIZE and 0 <= row < MAPSIZE:
            return self.flat_of_tile(column, row)
        return None

    def door_at(self, flat: int) -> DoorCell | None:
        return self.doors.get(int(flat))

    # ----- rasterising -------------------------------------------------------------------------

    def rebuild(self, tiles: TileGrid, doors: Sequence[DoorInfo]) -> None:
        """Fill the grid from the tile map; routes cached on the old one go stale (version bump)."""
        self.tiles = tiles
        flip = slice(None, None, -1)  # map rows run south, grid rows north
        is_door = (tiles.door_id >= 0)[flip]
        free = ((tiles.wall_code == 0) & ~tiles.obstacle)[flip]
        vertical = np.zeros_like(is_door)
        lock = np.zeros(is_door.shape, np.uint8)
        self.doors = {}
        for door in doors:
            cell = self.cell_of_tile(*door.tile)
            vertical[cell.iy, cell.ix] = door.vertical
            lock[cell.iy, cell.ix] = LOCK_BITS[door.lock]
            flat = self.grid.flat(cell)
            self.doors[flat] = DoorCell(door.id, tuple(door.tile), flat, door.vertical, door.lock)
        grid = self.grid
        grid.free[:] = free
        grid.protected[:] = is_door
        grid.lock[:] = lock
        grid.edges[:] = _edges(free, is_door, vertical)
        grid.edge_cost[:] = np.array(BASE_COST, np.int64)[:, None, None]
        for d, (dx, dy) in enumerate(DIRECTIONS):
            grid.edge_cost[d] += np.where(_shifted(is_door, dx, dy), DOOR_ENTER_COST, 0)
        grid.seal_border()  # bumps the version: every cached route is re-searched


def _shifted(a: np.ndarray, dx: int, dy: int) -> np.ndarray:
    """b[iy, ix] = a[iy + dy, ix + dx], False outside the array."""
    out = np.zeros_like(a)
    (src_y, dst_y), (src_x, dst_x) = _window(dy, a.shape[0]), _window(dx, a.shape[1])
    out[dst_y, dst_x] = a[src_y, src_x]
    return out


def _window(d: int, n: int) -> tuple[slice, slice]:
    """(source, destination) slices of a shift by d along an axis of length n."""
    return (slice(d, n), slice(0, n - d)) if d >= 0 else (slice(0, n + d), slice(-d, n))


def _edges(free: np.ndarray, is_door: np.ndarray, vertical: np.ndarray) -> np.ndarray:
    """(8, ny, nx) moves: both ends free; doors passed straight along their axis; diagonals clear."""
    edges = np.zeros((8, *free.shape), bool)
    across_x = is_door & ~vertical  # horizontal doors: passed north-south only
    across_y = is_door & vertical  # vertical doors: passed east-west only
    for d, (dx, dy) in enumerate(DIRECTIONS):
        ok = free & _shifted(free, dx, dy)
        if dx and dy:
            side_x, side_y = _shifted(free, dx, 0), _shifted(free, 0, dy)
            doors = is_door | _shifted(is_door, dx, dy) | _shifted(is_door, dx, 0) | _shifted(is_door, 0, dy)
            ok &= side_x & side_y & ~doors
        elif dx:
            ok &= ~across_x & ~_shifted(across_x, dx, 0)
        else:
            ok &= ~across_y & ~_shifted(across_y, 0, dy)
        edges[d] = ok
    return edges
