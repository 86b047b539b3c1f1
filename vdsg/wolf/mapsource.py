"""Wolfenstein's map source for the navigator: the tile map WolfDetail reports, doors as they stand.

It composes the tile grid (vdsg/wolf/grid.py), the door look-ahead (ahead.py), engine-exact USE
(use.py) and the targets (targets.py: the elevator, the keys, the pickups) behind the
engine-neutral `MapSource` protocol (vdsg/navigator/mapsource.py). Positions are tiles,
right-handed (x east, y north); angles degrees counter-clockwise from east. Everything it knows
comes from WolfDetail: the tiles, the doors as they stand, the player's tile, angle and keys.
"""

from __future__ import annotations

from typing import Iterable, Sequence

from vdsg.engines.base import Units
from vdsg.navigator.grid import Body, Cell
from vdsg.navigator.mapsource import Observed
from vdsg.navigator.navigator import Navigator
from vdsg.navigator.pickups import Pickup
from vdsg.navigator.route import Target
from vdsg.wolf.ahead import Ahead, look_ahead
from vdsg.wolf.engine.detail import DoorInfo, WolfDetail
from vdsg.wolf.grid import DOOR_ENTER_COST, WOLF_KEY_BITS, WolfGrid, keys_to_bits, wolf_body
from vdsg.wolf.sentences import locked_door_near, way
from vdsg.wolf.targets import exit_targets, key_targets, map_keys, pickup_target
from vdsg.wolf.use import UseButton

VISIT_RADIUS_TILES = 1.5  # the visited disc around the pilot
START_SEARCH_CELLS = 1  # how far (tiles) to look for another start tile when the pilot's is blocked


class WolfMapSource:
    """One Wolfenstein level, as the navigator plans over it (`observe` each WolfDetail)."""

    start_search_cells = START_SEARCH_CELLS
    arrive_in_line = False  # a Wolf pickup is taken on its tile: the route goes all the way

    def __init__(self, detail: WolfDetail, body: Body) -> None:
        self.body = body
        self.map_name = detail.map_name
        self.wolf_grid = WolfGrid(detail.grid, detail.doors, body)
        self.grid = self.wolf_grid.grid
        self.route_cells = self.grid.size  # the whole route: its doors are counted off its cost
        self.doors: dict[int, DoorInfo] = {d.id: d for d in detail.doors}
        self.tiles = detail.grid
        self.map_keys = map_keys(detail.statics)
        self.keys_on_map = tuple(sorted({k.colour for k in self.map_keys}))
        self.exit_targets: list[Target] = exit_targets(self.wolf_grid, detail.grid)
        self.key_targets: dict[str, Target] = key_targets(self.wolf_grid, self.map_keys)
        self.spawn = (detail.player.x, detail.player.y)
        self.visit_radius = VISIT_RADIUS_TILES * self.grid.cell
        self.use = UseButton()
        self.reset()

    @property
    def exit_ids(self) -> tuple[tuple[int, int], ...]:
        """The switch's or the exit tile's (column, row) of each exit."""
        return tuple(t.key[1] for t in self.exit_targets)

    # ----- the episode and its observations ----------------------------------------------------

    def reset(self) -> None:
        """A fresh USE state and door count; the player's tile and angle unknown until observed."""
        self.use = UseButton()
        self.door_decisions = 0  # plans whose next step was a door not yet open
        self._tile: tuple[int, int] | None = None
        self._angle: float | None = None

    def observe(self, detail: WolfDetail, decision: int) -> Observed:
        """The observation's doors, tiles, the player's tile, angle and keys (the engine's words)."""
        reshaped = detail.grid is not self.wolf_grid.tiles
        if reshaped:
            self.wolf_grid.rebuild(detail.grid, detail.doors)
            self.exit_targets = exit_targets(self.wolf_grid, detail.grid)
            self.key_targets = key_targets(self.wolf_grid, self.map_keys)
        self.tiles = detail.grid
        self.doors = {d.id: d for d in detail.doors}
        self._tile = tuple(detail.player.tile)
        self._angle = float(detail.player.angle_deg)
        return Observed(reshaped, tuple(detail.player.keys))

    # ----- what the plan loop asks -------------------------------------------------------------

    def key_name(self, key: str) -> str:
        if key not in WOLF_KEY_BITS:
            raise ValueError(f"`{key}` is not a Wolfenstein key")
        return key

    def key_bits(self, keys: Iterable[str]) -> int:
        return keys_to_bits(keys)

    def cell_of(self, x: float, y: float) -> Cell | None:
        flat = self.wolf_grid.flat_of_point(x, y)
        return None if flat is None else self.grid.unflat(flat)

    def heading(self, angle_deg: float) -> float:
        return self._angle if self._angle is not None else angle_deg

    def _tile_at(self, x: float, y: float) -> tuple[int, int]:
        return self._tile if self._tile is not None else self.wolf_grid.tile_of_point(x, y)

    def pickup_target(self, pickup: Pickup) -> Target:
        return pickup_target(self.wolf_grid, pickup)

    def look_ahead(self, edges, path: list[int], x: float, y: float, angle_deg: float) -> Ahead:
        return look_ahead(self.wolf_grid, self.doors, edges, path, (x, y), self._tile_at(x, y), angle_deg)

    def arrive(self, point: tuple[float, float], index: int) -> Ahead:
        return Ahead(point, index, "arrive", False)

    def walked_cost(self, cost: float, path: Sequence[int]) -> float:
        """The route's length, not its cost: a door's planning penalty is time, not tiles."""
        doors_on_way = sum(1 for c in path[1:] if self.wolf_grid.door_at(c) is not None)
        return max(cost - DOOR_ENTER_COST * doors_on_way, 0)

    def way(self, ahead: Ahead) -> tuple[str, str] | None:
        return way(ahead)

    def locked_door_near(self, x: float, y: float, keys: int) -> str | None:
        return locked_door_near(self.doors, x, y, keys)

    def use_now(self, x: float, y: float, angle_deg: float, keys_held: frozenset[str],
                ahead: Ahead | None) -> bool:
        """USE on the elevator switch faced, or on the route's shut door faced (the engine's rule)."""
        route_door = ahead.door.id if ahead is not None and ahead.at_door else None
        if route_door is not None:
            self.door_decisions += 1
        return self.use.decide(self.tiles, self.doors, self._tile_at(x, y), angle_deg, route_door).press

    # Wolfenstein's maps have no machinery beyond doors, keys and push-walls: no level plan.

    def plan_targets(self, x: float, y: float, keys_held: frozenset[str]) -> list[Target]:
        return []

    def plan_notes(self) -> list[str]:
        return []

    def plan_progress(self) -> str:
        return ""

    def give_up_step(self, target: Target, why: str) -> None:
        raise ValueError("a Wolfenstein map has no level plan to give up a step of")

    def plan_account(self) -> dict | None:
        return None


def wolf_navigator(detail: WolfDetail, units: Units) -> Navigator:
    """The navigator of the level `detail` reports, for a body in the engine's `units`; the
    detail is also the episode's first observation."""
    source = WolfMapSource(detail, wolf_body(units))
    nav = Navigator(source)
    nav.reset(detail)
    return nav
