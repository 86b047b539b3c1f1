"""The navigator facade: what the runtime calls once per decision to get a Plan.

It composes the map's own geometry (WAD → doors/keys/exits → grid), the live sector heights,
the route cache and target priority, the visited mask, and the pickup give-up memory. Positions
are DOOM map units; angles are degrees counter-clockwise from east, as ViZDoom reports them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Hashable, Iterable, Sequence

import numpy as np

from vdsg.errors import WadError
from vdsg.navigator.ahead import Ahead, look_ahead
from vdsg.navigator.coverage import Coverage
from vdsg.navigator.doom_grid import DoomGrid, doom_body
from vdsg.navigator.doors import (EXITS, SWITCH_LIFTS, Features, StandPlace, analyse, key_colour,
                                  stand_place, use_target)
from vdsg.navigator.geometry import angle_difference_deg, compass, point_segment_distance
from vdsg.navigator.grid import KEY_BITS, Body, Cell, key_mask
from vdsg.navigator.pickups import GiveUp, GiveUpMemory, Pickup
from vdsg.navigator.route import Choice, Router, Target, choose, cost_to_length, keys_the_exit_needs
from vdsg.navigator.wad import DoomMap, load_map

HORIZON_CELLS = 48  # path cells extracted per decision (768 map units: beyond any straight line)
EXPLORE_PATIENCE = 60  # decisions to reach an unvisited target before marking it visited anyway
VISIT_RADIUS_CELLS = 4  # the visited disc around the pilot
HEIGHTS_EVERY = 4  # decisions between two looks at the live sector heights
NEAR_LOCKED = 1.5  # × use range: "at a door" when this close to a locked door's line
FAR_EXPLORE_COST = 64  # an unvisited target further than this (cost units) is committed to
POCKET_CELLS = 64  # a start reaching fewer cells than this is a misplaced start, not a level
START_SEARCH_CELLS = 2  # how far (cells) to look for another start cell when the pilot's fails


@dataclass(frozen=True)
class Plan:
    """One decision's answer.

    waypoint: (x, y) to steer for, in a straight walkable line from the pose; None: nowhere to go.
    target_kind: "pickup", "exit", "key", "unvisited", "coverage", "door", "lift" or "none"
      ("door"/"lift": the route's next step is opening a door or using/riding a lift).
    reason: a sentence for the console.
    use_now: press USE this decision (facing a closed door, a switch or a lift switch in range).
    wait: hold position (riding a lift, or a lift is on its way).
    distance: map units along the route to the target (inf when there is no route).
    heading_error_deg: turn this much counter-clockwise (negative: clockwise) to face the waypoint.
    waypoint_distance: straight-line map units from the pose to the waypoint.
    target / target_label / target_id: the target's point, its words, its id (pickup id, key
      colour, exit line index, cell index).
    path: the cell centres of the route ahead (up to HORIZON_CELLS), for drawing.
    notes: sentences about what happened at this decision (a key picked up, a pickup given up).
    """

    waypoint: tuple[float, float] | None
    target_kind: str
    reason: str
    use_now: bool
    wait: bool
    distance: float
    heading_error_deg: float
    waypoint_distance: float
    target: tuple[float, float] | None
    target_label: str
    target_id: Hashable | None
    path: tuple[tuple[float, float], ...]
    cell: Cell | None
    decision: int
    notes: tuple[str, ...] = ()
    given_up: tuple[GiveUp, ...] = ()


@dataclass(frozen=True)
class ExitCheck:
    """The exits found in the WAD, checked from the player 1 start."""

    exits: tuple[int, ...]  # exit linedef indices
    stand: tuple[StandPlace, ...]
    reachable_without_keys: bool
    reachable_with_map_keys: bool
    keys_on_map: tuple[str, ...]


class Navigator:
    """Routes for one map and one episode (build a new one, or call `reset`, per episode)."""

    def __init__(self, doom_map: DoomMap, skill: int = 3, body: Body | None = None):
        self.map = doom_map
        self.skill = skill
        self.body = body or doom_body()
        self.features: Features = analyse(doom_map, skill)
        self.doom_grid = DoomGrid(doom_map, self.features, self.body)
        self.grid = self.doom_grid.grid
        self.router = Router(self.grid)
        self.exit_targets = self._exit_targets()
        self.key_targets = self._key_targets()
        self.spawn = doom_map.player_start(1)
        self.exit_check = self._check_exits()
        self.reset()

    @classmethod
    def from_wad(cls, iwad: str, map_name: str, pwads: Sequence[str] = (), skill: int = 3,
                 body: Body | None = None) -> "Navigator":
        """Read the map from the IWAD (and PWADs, later ones overriding) and build its navigator."""
        if not 1 <= int(skill) <= 5:
            raise WadError(f"skill `{skill}` is not between 1 and 5")
        return cls(load_map(iwad, map_name, pwads), int(skill), body)

    def reset(self) -> None:
        """Forget the episode: keys, visits, learned blocks, give-ups, live heights."""
        self.decision = 0
        self.keys_held_set: set[str] = set()
        self._new_keys: list[str] = []
        self.coverage = Coverage(self.grid, VISIT_RADIUS_CELLS * self.grid.cell)
        self.memory = GiveUpMemory(beside_distance=self.body.radius * 2 + self.body.pickup_reach)
        self._explore: tuple[Target, int] | None = None
        self._last_path: list[int] = []
        self._last_start: int | None = None
        self._used_last = False
        self._pressed: dict[int, int] = {}  # line → the height look it was last pressed at
        if self.grid.learned.any():
            self.grid.learned[:] = False
            self.grid.touch()
        self.update_heights((s.index, s.floor, s.ceiling) for s in self.map.sectors)
        self.router.forget()

    # ----- what the runtime tells the navigator ------------------------------------------------

    @property
    def keys_held(self) -> frozenset[str]:
        return frozenset(self.keys_held_set)

    def key_taken(self, colour_or_name) -> None:
        """The runtime inferred a key picked up (a colour, or a ViZDoom key class name)."""
        colour = key_colour(colour_or_name)
        if colour is None:
            raise WadError(f"`{colour_or_name}` is not a key colour or key name")
        if colour not in self.keys_held_set:
            self.keys_held_set.add(colour)
            self._new_keys.append(colour)

    @property
    def wants_heights(self) -> bool:
        """Whether this decision is one on which the live sector heights should be passed in."""
        return self.decision % HEIGHTS_EVERY == 0

    def update_heights(self, sector_heights: Iterable[tuple[int, float, float]]) -> bool:
        """Live (sector index, floor, ceiling) triples (ViZDoom: `state.sectors` id, floor_height,
        ceiling_height); True when any height moved since the last look."""
        return self.doom_grid.update_heights(sector_heights)

    def learn_blocked(self, cells_or_points: Iterable) -> list[Cell]:
        """Block cells (Cell values, or (x, y) map points) the pilot could not get into.

        Door and lift cells are never blocked; the cells returned are the ones newly blocked.
        """
        cells = []
        for item in cells_or_points:
            if isinstance(item, Cell):
                cells.append(item)
                continue
            cell = self.grid.cell_of(float(item[0]), float(item[1]))
            if cell is not None:
                cells.append(cell)
        if self._last_start is not None:
            own = self.grid.unflat(self._last_start)
            cells = [c for c in cells if c != own]
        new = self.grid.learn_blocked(cells)
        if new:
            self._explore = None
        return new

    def learn_blocked_ahead(self, cells: int = 1) -> list[Cell]:
        """Block the next `cells` cells of the last plan's path (what the pilot failed to enter)."""
        ahead = [self.grid.unflat(c) for c in self._last_path[1:1 + cells]]
        return self.learn_blocked(ahead)

    def forget_route(self) -> None:
        """Drop the current exploration target, so the next plan chooses afresh.

        Cached cost fields are kept: they are functions of the grid version (which every learned
        block bumps), the held keys and the target, so a stale one is never used.
        """
        self._explore = None

    # ----- the decision ------------------------------------------------------------------------

    def plan(self, x: float, y: float, angle_deg: float, wanted: Sequence[Pickup] = (),
             now_tic: int | None = None) -> Plan:
        """The plan for this decision from the pilot's pose and the pickups the runtime wants."""
        self.decision += 1
        notes = [f"picked up the {c} key" for c in self._new_keys]
        self._new_keys = []
        keys = key_mask(self.keys_held_set)
        starts = self._start_cells(x, y, keys)
        if not starts:
            return self._nowhere(x, y, angle_deg, notes, "off the map: no open cell near the pilot")
        here = self.grid.cell_of(x, y)
        self.coverage.visit(here.ix, here.iy)
        given_up: list[GiveUp] = []
        start, choice = self._choose_from(starts, keys, wanted, given_up)
        if choice is None and self.grid.learned.any():
            notes.append(f"forgot {int(self.grid.learned.sum())} learned blocks: nothing was reachable")
            self.grid.learned[:] = False
            self.grid.touch()
            start, choice = self._choose_from(starts, keys, wanted, given_up)
        # The give-up memory counts one decision of pursuit, after the choice is final.
        while choice is not None and choice.target.kind == "pickup":
            gave = self.memory.pursue(choice.target.payload, self.decision, x, y)
            if gave is None:
                break
            given_up.append(gave)
            start, choice = self._choose_from(starts, keys, wanted, given_up)
        self._last_start = start
        notes += [g.reason for g in given_up]
        if choice is None:
            return self._nowhere(x, y, angle_deg, notes, "nowhere left to go", given_up)
        return self._plan_along(choice, start, x, y, angle_deg, keys, notes, given_up)

    def _choose_from(self, starts: list[int], keys: int, wanted, given_up: list[GiveUp]):
        """The first start cell (the pilot's own first) from which some target is routable, and
        that choice; pickups unroutable from it are given up."""
        for start in starts:
            choice, unroutable = self._choose(start, keys, wanted)
            if choice is not None:
                for target in unroutable:
                    given_up.append(self.memory.unroutable(target.payload, self.decision))
                return start, choice
        return starts[0], None

    def _choose(self, start: int, keys: int, wanted) -> tuple[Choice | None, list[Target]]:
        pickups = [self._pickup_target(p) for p in self.memory.filter(wanted)]
        needed = []
        if self.exit_targets and not any(self.router.route(t, start, keys) for t in self.exit_targets):
            available = {c: KEY_BITS[c] for c in self.key_targets}
            for colour in keys_the_exit_needs(self.router, start, keys, self.exit_targets, available):
                needed.append(self.key_targets[colour])
        return choose(self.router, start, keys, pickups, self.exit_targets, needed,
                      lambda: self._explore_choice(start, keys))

    def _plan_along(self, choice: Choice, start, x, y, angle_deg, keys, notes, given_up) -> Plan:
        target, route = choice.target, choice.route
        path = self.router.path(route, start, HORIZON_CELLS)
        self._last_path = path
        edges = self.grid.passable_edges(keys)
        ahead = look_ahead(self.doom_grid, self.features, edges, path, (x, y))
        if route.cost(start) == 0 or (ahead.mode == "walk" and ahead.index == len(path) - 1
                                       and target.kind == "pickup" and route.cost(path[-1]) == 0):
            # At the target (or a pickup in a straight line): look at the switch, step on the item.
            ahead = Ahead(target.aim or target.point, len(path) - 1, "arrive", False)
        distance = cost_to_length(route.cost(start), self.grid.cell)
        distance += math.hypot(*(np.subtract(self.grid.centre(start), (x, y))))
        use = self._press_use(self._use_now(x, y, angle_deg))
        kind, reason = self._describe(target, ahead, distance, x, y)
        if self._near_locked_door(x, y, keys):
            reason = self._near_locked_door(x, y, keys) + "; " + reason
        return self._make_plan(ahead.waypoint, kind, reason, use, ahead.wait, distance, x, y,
                               angle_deg, target, path, start, notes, given_up)

    # ----- targets -----------------------------------------------------------------------------

    def _exit_targets(self) -> list[Target]:
        targets = []
        for ex in sorted(self.features.exits, key=lambda e: e.secret):
            line = self.map.linedefs[ex.line]
            if ex.trigger == "shoot":
                continue  # a shot exit needs aiming, which the route does not do
            place = stand_place(self.grid, line, self.body, ex.trigger)
            cells = np.array([self.grid.flat(c) for c in place.cells], dtype=np.int64)
            words = "the exit switch" if ex.trigger == "switch" else "the exit line"
            if ex.secret:
                words = words.replace("exit", "secret exit")
            targets.append(Target("exit", ("exit", ex.line), cells, words, line.midpoint,
                                  aim=line.midpoint if ex.trigger == "switch" else None,
                                  payload=place))
        return targets

    def _key_targets(self) -> dict[str, Target]:
        targets: dict[str, Target] = {}
        for key in self.features.keys:
            if key.colour in targets:
                continue
            cells = self._cells_to_take(key.x, key.y)
            targets[key.colour] = Target("key", ("key", key.colour, key.thing), cells,
                                         f"the {key.colour} key", (key.x, key.y), payload=key)
        return targets

    def _pickup_target(self, pickup: Pickup) -> Target:
        cells = self._cells_to_take(pickup.x, pickup.y)
        cell = self.grid.cell_of(pickup.x, pickup.y)
        where = self.grid.flat(cell) if cell is not None else -1
        return Target("pickup", ("pickup", pickup.id, where), cells, f"the {pickup.name}",
                      (pickup.x, pickup.y), payload=pickup)

    def _cells_to_take(self, x: float, y: float) -> np.ndarray:
        """Open cells from which the body takes an item at (x, y): within reach per axis, and at a
        height the engine allows (the item at most `height` above the feet, 8 below)."""
        grid, reach = self.grid, self.body.pickup_reach
        gx, gy = np.meshgrid(grid.centres_x(), grid.centres_y())
        near = (np.abs(gx - x) <= reach) & (np.abs(gy - y) <= reach) & grid.free
        flat = np.flatnonzero(near.reshape(-1))
        sector = self.doom_grid.sector_at(x, y)
        if sector is None:
            return flat
        item_z = self.doom_grid.floors[sector]
        floors = np.array([self.doom_grid.floor_of(int(c)) for c in flat])
        ok = (item_z - floors <= self.body.height) & (item_z - floors >= -8.0)
        return flat[ok]

    def _explore_choice(self, start: int, keys: int) -> Choice | None:
        """The nearest unvisited cell (a new lap when none is left). A far one is committed to,
        with a cached route, until it is visited or its patience runs out."""
        visited = self.coverage.visited.reshape(-1)
        if self._explore is not None:
            target, since = self._explore
            cell = int(target.cells[0])
            if not visited[cell] and self.decision - since < EXPLORE_PATIENCE:
                route = self.router.route(target, start, keys)
                if route is not None:
                    return Choice(target, route)
            if not visited[cell]:  # not reached in time: count it as seen and move on
                c = self.grid.unflat(cell)
                self.coverage.visit(c.ix, c.iy)
            self._explore = None
        open_cells = self.grid.open_cells(keys)
        for attempt in range(2):
            found = self.router.nearest(start, self.coverage.unvisited(open_cells), keys)
            if found is not None:
                return self._explore_target(start, keys, *found)
            # Nothing unvisited is reachable: a new lap, unless the start is a misplaced pocket.
            if attempt == 0 and self.router.last_reached >= POCKET_CELLS:
                here = self.grid.unflat(start)
                self.coverage.new_lap(here.ix, here.iy)
            else:
                return None
        return None

    def _explore_target(self, start: int, keys: int, cell: int, cost: int, found) -> Choice | None:
        kind = "unvisited" if self.coverage.lap == 1 else "coverage"
        target = Target(kind, ("cell", cell), np.array([cell]), "the nearest unvisited area",
                        self.grid.centre(cell))
        if cost <= FAR_EXPLORE_COST:
            return Choice(target, self.router.forward_route(target, start, found, keys))
        route = self.router.route(target, start, keys)
        if route is None:
            return None
        self._explore = (target, self.decision)
        return Choice(target, route)

    # ----- USE, sentences, checks --------------------------------------------------------------

    def _press_use(self, wanted: bool) -> bool:
        """USE is edge-triggered in DOOM (held down, it acts once): after a decision with USE
        pressed, the next one releases it, so a held button never swallows the second press."""
        press = wanted and not self._used_last
        self._used_last = press
        return press

    def _use_now(self, x: float, y: float, angle_deg: float) -> bool:
        """Facing, within the use range, the front of a closed door, a lift switch or an exit."""
        dg = self.doom_grid
        hit = use_target(self.map, dg.segments, x, y, angle_deg, self.body.use_range,
                         dg.floors, dg.ceilings)
        if hit is None or not hit.from_front:
            return False
        if hit.special in EXITS and EXITS[hit.special][0] == "switch":
            return True
        # A second press before the heights show the first one's effect could undo it (a rising
        # door pressed again goes back down), so a line is pressed again only after a fresh look.
        if self._pressed.get(hit.line, -1) >= dg.height_looks:
            return False
        wanted = False
        for sector in self.features.line_doors.get(hit.line, ()):
            door = self.features.doors[sector]
            if door.key and door.key not in self.keys_held_set:
                continue
            wanted |= dg.door_closed(sector)
        if hit.special in SWITCH_LIFTS:
            for sector in self.features.line_lifts.get(hit.line, ()):
                wanted |= dg.lift_waiting_up(sector, self.features.lifts[sector].high)
        if wanted:
            self._pressed[hit.line] = dg.height_looks
        return wanted

    def _describe(self, target: Target, ahead: Ahead, distance: float, x, y) -> tuple[str, str]:
        metres = self.body.metres(distance)
        where = compass(target.point[0] - x, target.point[1] - y)
        goal = target.label
        if target.kind == "key" and self.exit_targets:
            goal = f"{target.label} the exit needs"
        if ahead.mode == "door":
            colour = f"the {ahead.door.key} door" if ahead.door.key else "a door"
            return "door", f"opening {colour} on the way to {goal}"
        if ahead.mode == "lift-call":
            return "lift", f"calling the lift on the way to {goal}"
        if ahead.mode == "lift-ride":
            return "lift", f"riding the lift on the way to {goal}"
        if ahead.mode == "lift-wait":
            return "lift", f"waiting for the lift on the way to {goal}"
        if target.kind == "unvisited":
            return "unvisited", f"exploring: nearest unvisited area {metres:.0f} m {where}"
        if target.kind == "coverage":
            return "coverage", (f"coverage lap {self.coverage.lap}: nearest unvisited area "
                                f"{metres:.0f} m {where}")
        if ahead.mode == "arrive" and target.kind == "exit":
            return "exit", f"at {goal}: using it"
        return target.kind, f"to {goal}, {metres:.0f} m {where}"

    def _near_locked_door(self, x: float, y: float, keys: int) -> str | None:
        for door in self.features.doors.values():
            if not door.key or KEY_BITS[door.key] & keys:
                continue
            for index in door.use_lines or door.trigger_lines:
                line = self.map.linedefs[index]
                seg = np.array([*line.v1, *line.v2])
                if point_segment_distance(np.array(x), np.array(y), seg) <= self.body.use_range * NEAR_LOCKED:
                    return f"at a {door.key} door without the {door.key} key"
        return None

    def _start_cells(self, x: float, y: float, keys: int) -> list[int]:
        """Open cells to plan from, nearest first: the pilot's own cell if open, then the open
        cells within START_SEARCH_CELLS (the body near a wall or a ledge edge can stand where a
        cell centre could not)."""
        cell = self.grid.cell_of(x, y)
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
        starts = self._start_cells(self.spawn.x, self.spawn.y, 0)
        spawn = starts[0] if starts else None
        colours = tuple(sorted(self.key_targets))
        all_keys = key_mask(colours)

        def reachable(keys: int) -> bool:
            return spawn is not None and any(self.router.route(t, spawn, keys) is not None
                                             for t in self.exit_targets)
        return ExitCheck(tuple(ex.line for ex in self.features.exits),
                         tuple(t.payload for t in self.exit_targets), reachable(0),
                         reachable(all_keys), colours)

    def _nowhere(self, x, y, angle_deg, notes, reason, given_up=()) -> Plan:
        cell = self.grid.cell_of(x, y)
        self._last_path = []
        return Plan(None, "none", "; ".join([*notes, reason]),
                    self._press_use(self._use_now(x, y, angle_deg)), False,
                    math.inf, 0.0, 0.0, None, "", None, (), cell, self.decision, tuple(notes),
                    tuple(given_up))

    def _make_plan(self, waypoint, kind, reason, use, wait, distance, x, y, angle_deg, target, path,
                   start, notes, given_up) -> Plan:
        wx, wy = waypoint
        heading = math.degrees(math.atan2(wy - y, wx - x))
        error = angle_difference_deg(heading, angle_deg) if (wx, wy) != (x, y) else 0.0
        sentence = "; ".join([*notes, reason])
        target_id = _target_id(target)
        return Plan((float(wx), float(wy)), kind, sentence, use, wait, float(distance), float(error),
                    float(math.hypot(wx - x, wy - y)), target.point, target.label, target_id,
                    tuple(self.grid.centre(c) for c in path), self.grid.unflat(start),
                    self.decision, tuple(notes), tuple(given_up))


def _target_id(target: Target) -> Hashable:
    if target.kind == "pickup":
        return target.payload.id
    if target.kind == "key":
        return target.payload.colour
    return target.key[1]
