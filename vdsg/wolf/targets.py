"""The targets a Wolfenstein route can go to: the elevator switch, the keys on the map, wanted pickups.

Each becomes a `route.Target` whose cells are where the body must stand:
- the elevator: the tile beside the switch wall to its west (face east) or east (face west), since
  Cmd_Use throws the switch only when it is faced east or west; the aim is the switch itself
  (normal elevators before secret ones); an exit tile (episode ends) is walked onto;
- a key or a pickup: the free tiles beside it from which a straight step enters its tile, aiming at
  it — walking at a bonus from the next tile brings it into the grab window (less than a tile ahead
  of the eye), whereas arriving on its tile from the side may not.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Sequence

import numpy as np

from vdsg.wolf.engine.constants import ALTELEVATORTILE, AREATILE, ELEVATORTILE
from vdsg.wolf.engine.detail import StaticInfo, TileGrid, tile_centre
from vdsg.navigator.grid import DIRECTIONS
from vdsg.navigator.pickups import Pickup
from vdsg.navigator.route import Target
from vdsg.wolf.grid import WolfGrid

KEY_ITEMS = {"gold_key": "gold", "silver_key": "silver"}
SECRET_AREA = ALTELEVATORTILE - AREATILE  # the area number TileGrid gives the secret elevator's floor


@dataclass(frozen=True)
class ElevatorStand:
    """An elevator switch and where to stand to throw it: (tile, the heading to face in degrees).

    `secret`: those stand tiles are the secret elevator's floor (plane-0 code 107, area 0), so
    throwing the switch from there leaves for the secret level (WL_AGENT.C Cmd_Use).
    """

    switch: tuple[int, int]
    stands: tuple[tuple[tuple[int, int], float], ...]
    secret: bool = False


@dataclass(frozen=True)
class MapKey:
    """A key lying on the map: its colour, the static's id, its tile."""

    colour: str
    static_id: int
    tile: tuple[int, int]


@dataclass(frozen=True)
class ExitTile:
    """A plane-1 exit tile: stepping on it ends the episode (the last floor of an episode)."""

    tile: tuple[int, int]


def exit_targets(wg: WolfGrid, tiles: TileGrid) -> list[Target]:
    """The ways out, normal elevators first: one target per unthrown switch (and per kind of stand
    beside it, normal or secret) with a free tile to its west or east, then the exit tiles."""
    normal, secret = [], []
    for column, row in tiles.elevator_switches:
        if int(tiles.wall_code[row, column]) != ELEVATORTILE:
            continue  # thrown already
        stands = [((column + side, row), heading) for side, heading in ((-1, 0.0), (1, 180.0))
                  if _standable(wg, column + side, row)]
        for is_secret, found in ((False, normal), (True, secret)):
            mine = tuple(s for s in stands if (int(tiles.area[s[0][1], s[0][0]]) == SECRET_AREA) == is_secret)
            if mine:
                found.append(_elevator(wg, ElevatorStand((column, row), mine, is_secret)))
    walk_over = [Target("exit", ("exit", tile), np.array([wg.flat_of_tile(*tile)], dtype=np.int64), "the exit",
                        tile_centre(*tile), payload=ExitTile(tile))
                 for tile in tiles.exit_tiles if _standable(wg, *tile)]
    return normal + secret + walk_over


def _elevator(wg: WolfGrid, stand: ElevatorStand) -> Target:
    cells = np.array([wg.flat_of_tile(*tile) for tile, _ in stand.stands], dtype=np.int64)
    point = tile_centre(*stand.switch)
    label = "the secret elevator" if stand.secret else "the elevator"
    return Target("exit", ("exit", stand.switch, stand.secret), cells, label, point, aim=point, payload=stand)


def map_keys(statics: Sequence[StaticInfo]) -> list[MapKey]:
    """The keys lying on the map (not taken), in the engine's order."""
    return [MapKey(KEY_ITEMS[s.item], s.id, s.tile) for s in statics if s.item in KEY_ITEMS and not s.taken]


def key_targets(wg: WolfGrid, keys: Sequence[MapKey]) -> dict[str, Target]:
    """One target per key colour (the first key of that colour)."""
    targets: dict[str, Target] = {}
    for key in keys:
        if key.colour not in targets:
            point = tile_centre(*key.tile)
            targets[key.colour] = Target("key", ("key", key.colour, key.static_id), cells_to_take(wg, *key.tile),
                                         f"the {key.colour} key", point, aim=point, payload=key)
    return targets


def pickup_target(wg: WolfGrid, pickup: Pickup) -> Target:
    """A wanted pickup; its cache key includes its tile, so a moved (re-dropped) item gets a new route."""
    column, row = wg.tile_of_point(pickup.x, pickup.y)
    where = wg.flat_of_point(pickup.x, pickup.y)
    cells = cells_to_take(wg, column, row) if where is not None else np.zeros(0, np.int64)
    point = (float(pickup.x), float(pickup.y))
    return Target("pickup", ("pickup", pickup.id, where), cells, f"the {pickup.name}", point, aim=point,
                  payload=pickup)


def cells_to_take(wg: WolfGrid, column: int, row: int) -> np.ndarray:
    """Free, non-door tiles beside (column, row) with a straight move into it (flat cells)."""
    grid = wg.grid
    into = grid.flat(wg.cell_of_tile(column, row))
    cells = []
    for d, (dx, dy) in enumerate(DIRECTIONS):
        if dx and dy:
            continue
        here = into - int(grid.offsets[d])  # the neighbour from which direction d enters the item's tile
        c = grid.unflat(here)
        if grid.inside(c.ix, c.iy) and grid.edges[d, c.iy, c.ix] and wg.door_at(here) is None:
            cells.append(here)
    return np.array(sorted(cells), dtype=np.int64)


def _standable(wg: WolfGrid, column: int, row: int) -> bool:
    if not (0 <= column < wg.grid.nx and 0 <= row < wg.grid.ny):
        return False
    cell = wg.cell_of_tile(column, row)
    return bool(wg.grid.free[cell.iy, cell.ix]) and wg.door_at(wg.grid.flat(cell)) is None
