"""The Wolfenstein navigator facade: the same `Plan` as DOOM's, from the tile map WolfDetail reports.

It composes the tile grid (wolf_grid), the route cache and target priority (route.py: a wanted
pickup, the elevator, a key the elevator needs, the nearest unvisited tile, coverage laps), the
give-up memory (pickups.py), the door look-ahead (wolf_ahead) and engine-exact USE (wolf_use).
Positions are tiles, right-handed (x east, y north); angles degrees counter-clockwise from east.
Everything it knows comes from WolfDetail: the tiles, the doors as they stand, the keys held.
"""

from __future__ import annotations

import math
from typing import Hashable, Iterable, Sequence

import numpy as np

from vdsg.engines.base import Units
from vdsg.wolf.engine.detail import DoorInfo, WolfDetail
from vdsg.navigator.coverage import Coverage
from vdsg.navigator.explore import Explorer
from vdsg.navigator.geometry import angle_difference_deg
from vdsg.navigator.grid import Body, Cell
from vdsg.doom.navigator import ExitCheck, Plan
from vdsg.navigator.pickups import GiveUp, GiveUpMemory, Pickup
from vdsg.navigator.route import Choice, Router, Target, choose, cost_to_length, keys_the_exit_needs
from vdsg.wolf.ahead import Ahead, look_ahead
from vdsg.wolf.grid import DOOR_ENTER_COST, WOLF_KEY_BITS, WolfGrid, keys_to_bits, wolf_body
from vdsg.wolf.sentences import describe, locked_door_near
from vdsg.wolf.targets import exit_targets, key_targets, map_keys, pickup_target
from vdsg.wolf.use import UseButton

HORIZON_CELLS = 48  # path cells extracted per decision (longer than any straight line on a 64-tile map)
VISIT_RADIUS_TILES = 1.5  # the visited disc around the pilot
START_SEARCH_CELLS = 1  # how far (tiles) to look for another start tile when the pilot's is blocked


class WolfNavigator:
    """Routes for one Wolfenstein level and one episode (call `reset` between episodes).

    Per decision: `update(detail)` with the observation's WolfDetail, then `plan(x, y, angle)`.
    """

    def __init__(self, detail: WolfDetail, body: Body) -> None:
        self.body = body
        self.map_name = detail.map_name
        self.wolf_grid = WolfGrid(detail.grid, detail.doors, body)
        self.grid = self.wolf_grid.grid
        self.router = Router(self.grid)
        self.doors: dict[int, DoorInfo] = {d.id: d for d in detail.doors}
        self.tiles = detail.grid
        self.exit_targets = exit_targets(self.wolf_grid, detail.grid)
        self.keys_on_map = map_keys(detail.statics)
        self.key_targets = key_targets(self.wolf_grid, self.keys_on_map)
        self.spawn = (detail.player.x, detail.player.y)
        self.exit_check = self._check_exits()
        self.reset(detail)

    @classmethod
    def from_detail(cls, detail: WolfDetail, units: Units) -> "WolfNavigator":
        return cls(detail, wolf_body(units))

    def reset(self, detail: WolfDetail | None = None) -> None:
        """Forget the episode: keys, visits, learned blocks, give-ups, USE state, door counts."""
        self.decision = 0
        self.keys_held_set: set[str] = set()
        self._new_keys: list[str] = []
        self.coverage = Coverage(self.grid, VISIT_RADIUS_TILES * self.grid.cell)
        self.explorer = Explorer(self.grid, self.router, self.coverage)
        self.memory = GiveUpMemory(beside_distance=self.body.radius * 2 + self.body.pickup_reach)
        self.use = UseButton()
        self.door_decisions = 0  # plans whose next step was a door not yet open
        self._last_path: list[int] = []
        self._last_start: int | None = None
        self._tile: tuple[int, int] | None = None
        self._angle: float | None = None
        if self.grid.learned.any():
            self.grid.learned[:] = False
            self.grid.touch()
        if detail is not None:
            self.update(detail)

    # ----- what the runtime tells the navigator ------------------------------------------------

    def update(self, detail: WolfDetail) -> None:
        """The observation's doors, tiles and keys (the engine's own word for each)."""
        if detail.grid is not self.wolf_grid.tiles:
            self.wolf_grid.rebuild(detail.grid, detail.doors)
            self.exit_targets = exit_targets(self.wolf_grid, detail.grid)
            self.key_targets = key_targets(self.wolf_grid, self.keys_on_map)
            self.explorer.forget()
        self.tiles = detail.grid
        self.doors = {d.id: d for d in detail.doors}
        self._tile = tuple(detail.player.tile)
        self._angle = float(detail.player.angle_deg)
        for key in detail.player.keys:
            self.key_taken(key)

    @property
    def keys_held(self) -> frozenset[str]:
        return frozenset(self.keys_held_set)

    def key_taken(self, key: str) -> None:
        if key not in WOLF_KEY_BITS:
            raise ValueError(f"`{key}` is not a Wolfenstein key")
        if key not in self.keys_held_set:
            self.keys_held_set.add(key)
            self._new_keys.append(key)

    def learn_blocked(self, cells_or_points: Iterable) -> list[Cell]:
        """Block tiles (Cell values, or (x, y) points) the pilot could not get into; doors are
        refused, as is the tile planned from."""
        cells = []
        for item in cells_or_points:
            cell = item if isinstance(item, Cell) else self._cell_of_point(float(item[0]), float(item[1]))
            if cell is not None:
                cells.append(cell)
        if self._last_start is not None:
            own = self.grid.unflat(self._last_start)
            cells = [c for c in cells if c != own]
        new = self.grid.learn_blocked(cells)
        if new:
            self.explorer.forget()
        return new

    def learn_blocked_ahead(self, cells: int = 1) -> list[Cell]:
        """Block the next `cells` tiles of the last plan's path (what the pilot failed to enter)."""
        return self.learn_blocked([self.grid.unflat(c) for c in self._last_path[1:1 + cells]])

    def forget_route(self) -> None:
        """Drop the current exploration target; cached fields are keyed by the grid version."""
        self.explorer.forget()

    # ----- the decision ------------------------------------------------------------------------

    def plan(self, x: float, y: float, angle_deg: float, wanted: Sequence[Pickup] = (),
             now_tic: int | None = None) -> Plan:
        """The plan for this decision from the pilot's pose and the pickups the runtime wants
        (nearest first). `now_tic` is accepted for symmetry with DOOM's navigator."""
        self.decision += 1
        notes = [f"picked up the {c} key" for c in self._new_keys]
        self._new_keys = []
        keys = keys_to_bits(self.keys_held_set)
        tile = self._tile if self._tile is not None else self.wolf_grid.tile_of_point(x, y)
        angle = self._angle if self._angle is not None else angle_deg
        starts = self._start_cells(x, y, keys)
        if not starts:
            return self._nowhere(x, y, angle, tile, notes, "off the map: no open tile near the pilot")
        here = self._cell_of_point(x, y)
        if here is not None:
            self.coverage.visit(here.ix, here.iy)
        given_up: list[GiveUp] = []
        start, choice = self._choose_from(starts, keys, wanted, given_up)
        if choice is None and self.grid.learned.any():
            notes.append(f"forgot {int(self.grid.learned.sum())} learned blocks: nothing was reachable")
            self.grid.learned[:] = False
            self.grid.touch()
            start, choice = self._choose_from(starts, keys, wanted, given_up)
        while choice is not None and choice.target.kind == "pickup":
            gave = self.memory.pursue(choice.target.payload, self.decision, x, y)
            if gave is None:
                break
            given_up.append(gave)
            start, choice = self._choose_from(starts, keys, wanted, given_up)
        self._last_start = start
        notes += [g.reason for g in given_up]
        if choice is None:
            return self._nowhere(x, y, angle, tile, notes, "nowhere left to go", given_up)
        return self._plan_along(choice, start, x, y, angle, tile, keys, notes, given_up)

    def _choose_from(self, starts: list[int], keys: int, wanted, given_up: list[GiveUp]):
        for start in starts:
            choice, unroutable = self._choose(start, keys, wanted)
            if choice is not None:
                for target in unroutable:
                    given_up.append(self.memory.unroutable(target.payload, self.decision))
                return start, choice
        return starts[0], None

    def _choose(self, start: int, keys: int, wanted) -> tuple[Choice | None, list[Target]]:
        pickups = [pickup_target(self.wolf_grid, p) for p in self.memory.filter(wanted)]
        needed = []
        if self.exit_targets and not any(self.router.route(t, start, keys) for t in self.exit_targets):
            available = {c: WOLF_KEY_BITS[c] for c in self.key_targets}
            for colour in keys_the_exit_needs(self.router, start, keys, self.exit_targets, available):
                needed.append(self.key_targets[colour])
        return choose(self.router, start, keys, pickups, self.exit_targets, needed,
                      lambda: self.explorer.choose(start, keys, self.decision))

    def _plan_along(self, choice: Choice, start: int, x, y, angle, tile, keys, notes, given_up) -> Plan:
        target, route = choice.target, choice.route
        whole = self.router.path(route, start, self.grid.size)
        if whole and whole[0] != start:  # a fixed route picked up a tile or so off the pilot
            whole = [start] + whole
        path = whole[:HORIZON_CELLS]
        self._last_path = path
        ahead = look_ahead(self.wolf_grid, self.doors, self.grid.passable_edges(keys), path, (x, y), tile, angle)
        if route.cost(start) == 0:
            ahead = Ahead(target.aim or target.point, len(path) - 1, "arrive", False)
        # The route's length, not its cost: a door's planning penalty is time, not tiles.
        doors_on_way = sum(1 for c in whole[1:] if self.wolf_grid.door_at(c) is not None)
        distance = cost_to_length(max(route.cost(start) - DOOR_ENTER_COST * doors_on_way, 0), self.grid.cell)
        distance += math.hypot(*np.subtract(self.grid.centre(start), (x, y)))
        kind, reason = describe(target, ahead, self.body.metres(distance), x, y, self.coverage.lap,
                                bool(self.exit_targets))
        locked = locked_door_near(self.doors, x, y, keys)
        if locked:
            reason = f"{locked}; {reason}"
        route_door = ahead.door.id if ahead.at_door else None
        if ahead.at_door:
            self.door_decisions += 1
        use = self.use.decide(self.tiles, self.doors, tile, angle, route_door)
        return self._make_plan(ahead.waypoint, kind, reason, use.press, ahead.wait, distance, x, y,
                               angle, target, path, start, notes, given_up)

    # ----- helpers -----------------------------------------------------------------------------

    def _cell_of_point(self, x: float, y: float) -> Cell | None:
        flat = self.wolf_grid.flat_of_point(x, y)
        return None if flat is None else self.grid.unflat(flat)

    def _start_cells(self, x: float, y: float, keys: int) -> list[int]:
        """Open tiles to plan from, nearest first: the pilot's own tile if open, then its neighbours."""
        cell = self._cell_of_point(x, y)
        if cell is None:
            return []
        open_cells = self.grid.open_cells(keys)
        r = START_SEARCH_CELLS
        found = []
        for dy in range(-r, r + 1):
            for dx in range(-r, r + 1):
                ix, iy = cell.ix + dx, cell.iy + dy
                if self.grid.inside(ix, iy) and open_cells[iy * self.grid.nx + ix]:
                    cx, cy = self.grid.centre(Cell(ix, iy))
                    found.append((math.hypot(cx - x, cy - y), iy * self.grid.nx + ix))
        return [flat for _, flat in sorted(found)]

    def _check_exits(self) -> ExitCheck:
        starts = self._start_cells(*self.spawn, 0)
        colours = tuple(sorted({k.colour for k in self.keys_on_map}))

        def reachable(keys: int) -> bool:
            return bool(starts) and any(self.router.route(t, starts[0], keys) is not None for t in self.exit_targets)
        where = tuple(t.key[1] for t in self.exit_targets)  # the switch's or the exit tile's (column, row)
        return ExitCheck(where, tuple(t.payload for t in self.exit_targets), reachable(0),
                         reachable(keys_to_bits(colours)), colours)

    def _nowhere(self, x, y, angle, tile, notes, reason, given_up=()) -> Plan:
        self._last_path = []
        use = self.use.decide(self.tiles, self.doors, tile, angle, None)
        return Plan(None, "none", "; ".join([*notes, reason]), use.press, False, math.inf, 0.0, 0.0,
                    None, "", None, (), self._cell_of_point(x, y), self.decision, tuple(notes), tuple(given_up))

    def _make_plan(self, waypoint, kind, reason, use, wait, distance, x, y, angle, target, path,
                   start, notes, given_up) -> Plan:
        wx, wy = waypoint
        heading = math.degrees(math.atan2(wy - y, wx - x))
        error = angle_difference_deg(heading, angle) if (wx, wy) != (x, y) else 0.0
        return Plan((float(wx), float(wy)), kind, "; ".join([*notes, reason]), use, wait,
                    float(distance), float(error), float(math.hypot(wx - x, wy - y)), target.point,
                    target.label, _target_id(target), tuple(self.grid.centre(c) for c in path),
                    self.grid.unflat(start), self.decision, tuple(notes), tuple(given_up))


def _target_id(target: Target) -> Hashable:
    if target.kind == "pickup":
        return target.payload.id
    if target.kind == "key":
        return target.payload.colour
    return target.key[1]
