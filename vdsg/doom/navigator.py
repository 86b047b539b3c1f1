"""The navigator facade: what the runtime calls once per decision to get a Plan.

It composes the map's own geometry (WAD → doors/keys/exits → grid), the live sector heights,
the route cache and target priority, exploration, USE, and the pickup give-up memory. Positions
are DOOM map units; angles are degrees counter-clockwise from east, as ViZDoom reports them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Hashable, Iterable, Sequence

import numpy as np

from vdsg.errors import EngineError, WadError
from vdsg.doom.ahead import Ahead, look_ahead
from vdsg.navigator.coverage import Coverage
from vdsg.doom.grid import DoomGrid, doom_body
from vdsg.doom.doors import Features, StandPlace, analyse, key_colour
from vdsg.navigator.explore import Explorer
from vdsg.navigator.geometry import angle_difference_deg
from vdsg.navigator.grid import KEY_BITS, Body, Cell, key_mask
from vdsg.navigator.pickups import GiveUp, GiveUpMemory, Pickup
from vdsg.navigator.route import Choice, Router, Target, choose, cost_to_length, keys_the_exit_needs
from vdsg.doom.sentences import describe, locked_door_near
from vdsg.doom.targets import exit_targets, key_targets, pickup_target
from vdsg.doom.use import UseButton
from vdsg.doom.wad import DoomMap, load_map

HORIZON_CELLS = 48  # path cells extracted per decision (768 map units: beyond any straight line)
VISIT_RADIUS_CELLS = 4  # the visited disc around the pilot
HEIGHTS_EVERY = 4  # decisions between two looks at the live sector heights
START_SEARCH_CELLS = 2  # how far (cells) to look for another start cell when the pilot's fails


@dataclass(frozen=True)
class Plan:
    """One decision's answer.

    waypoint: (x, y) to steer for, in a straight walkable line from the pose; None: nowhere to go.
    target_kind: "pickup", "exit", "key", "unvisited", "coverage", "door", "lift" or "none"
      ("door"/"lift": the route's next step is opening a door or calling/boarding/riding a lift).
    reason: the sentence for the console (notes first, e.g. "picked up the blue key; ...").
    use_now: press USE this decision (facing a closed door, an exit or lift switch in range);
      never two decisions running, as DOOM's USE acts on the press.
    wait: hold position (riding a lift, or a lift is on its way); brake if still moving.
    distance: map units along the route to the target (inf when there is no route).
    heading_error_deg: turn this much counter-clockwise (negative: clockwise) to face the waypoint.
    waypoint_distance: straight-line map units from the pose to the waypoint.
    target / target_label / target_id: the target's point, its words, and a stable id (the
      pickup's id, the key colour, the exit's linedef index, the coverage lap when exploring).
    path: the cell centres of the route ahead (up to HORIZON_CELLS), for drawing.
    cell: the grid cell planned from; decision: the navigator's decision count.
    notes: what happened at this decision (a key picked up, a pickup given up, blocks forgotten).
    given_up: the give-ups decided at this decision.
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
    stand: tuple[StandPlace, ...]  # where to stand (and face) for each routable exit
    reachable_without_keys: bool
    reachable_with_map_keys: bool  # with every key placed on the map at this skill
    keys_on_map: tuple[str, ...]


class Navigator:
    """Routes for one map and one episode (call `reset` between episodes)."""

    def __init__(self, doom_map: DoomMap, skill: int = 3, body: Body | None = None):
        self.map = doom_map
        self.skill = skill
        self.body = body or doom_body()
        self.features: Features = analyse(doom_map, skill)
        self.doom_grid = DoomGrid(doom_map, self.features, self.body, skill)
        self.grid = self.doom_grid.grid
        self.router = Router(self.grid)
        self.exit_targets = exit_targets(self.doom_grid, self.features)
        self.key_targets = key_targets(self.doom_grid, self.features)
        self.spawn = doom_map.player_start(1)
        self.exit_check = self._check_exits()
        self.reset()

    @classmethod
    def from_wad(cls, iwad: str, map_name: str, pwads: Sequence[str] = (), skill: int = 3,
                 body: Body | None = None) -> "Navigator":
        """Read the map from the IWAD (and PWADs, later ones overriding) and build its navigator."""
        if not 1 <= int(skill) <= 5:
            raise EngineError(f"skill `{skill}` is not between 1 and 5")
        return cls(load_map(iwad, map_name, pwads), int(skill), body)

    def reset(self) -> None:
        """Forget the episode: keys, visits, learned blocks, give-ups, live heights, USE state."""
        self.decision = 0
        self.keys_held_set: set[str] = set()
        self._new_keys: list[str] = []
        self.coverage = Coverage(self.grid, VISIT_RADIUS_CELLS * self.grid.cell)
        self.explorer = Explorer(self.grid, self.router, self.coverage)
        self.memory = GiveUpMemory(beside_distance=self.body.radius * 2 + self.body.pickup_reach)
        self.use = UseButton(self.doom_grid, self.features)
        self._last_path: list[int] = []
        self._last_start: int | None = None
        if self.grid.learned.any():
            self.grid.learned[:] = False
            self.grid.touch()
        self.update_heights((s.index, s.floor, s.ceiling) for s in self.map.sectors)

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
        """Whether the live sector heights should be passed in before this decision's plan."""
        return self.decision % HEIGHTS_EVERY == 0

    def update_heights(self, sector_heights: Iterable[tuple[int, float, float]]) -> bool:
        """Live (sector index, floor, ceiling) triples (ViZDoom: `state.sectors` id, floor_height,
        ceiling_height); True when any height moved since the last look."""
        return self.doom_grid.update_heights(sector_heights)

    def learn_blocked(self, cells_or_points: Iterable) -> list[Cell]:
        """Block cells (Cell values, or (x, y) map points) the pilot could not get into.

        Door and lift cells are never blocked, nor the cell planned from; the cells returned are
        the ones newly blocked. Cached routes are repaired, not searched again.
        """
        cells = []
        for item in cells_or_points:
            cell = item if isinstance(item, Cell) else self.grid.cell_of(float(item[0]), float(item[1]))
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
        """Block the next `cells` cells of the last plan's path (what the pilot failed to enter)."""
        return self.learn_blocked([self.grid.unflat(c) for c in self._last_path[1:1 + cells]])

    def forget_route(self) -> None:
        """Drop the current exploration target, so the next plan chooses afresh.

        Cached cost fields are kept: they are functions of the grid version (which every learned
        block bumps), the held keys and the target, so a stale one is never used as it is.
        """
        self.explorer.forget()

    # ----- the decision ------------------------------------------------------------------------

    def plan(self, x: float, y: float, angle_deg: float, wanted: Sequence[Pickup] = (),
             now_tic: int | None = None) -> Plan:
        """The plan for this decision from the pilot's pose and the pickups the runtime wants
        (nearest first). `now_tic` is accepted for the record and not needed by the route."""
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
        # The give-up memory counts one decision of pursuit, once the choice is final.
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
        pickups = [pickup_target(self.doom_grid, p) for p in self.memory.filter(wanted)]
        needed = []
        if self.exit_targets and not any(self.router.route(t, start, keys) for t in self.exit_targets):
            available = {c: KEY_BITS[c] for c in self.key_targets}
            for colour in keys_the_exit_needs(self.router, start, keys, self.exit_targets, available):
                needed.append(self.key_targets[colour])
        return choose(self.router, start, keys, pickups, self.exit_targets, needed,
                      lambda: self.explorer.choose(start, keys, self.decision))

    def _plan_along(self, choice: Choice, start, x, y, angle_deg, keys, notes, given_up) -> Plan:
        target, route = choice.target, choice.route
        path = self.router.path(route, start, HORIZON_CELLS)
        if path and path[0] != start:  # a fixed route picked up a few cells off the pilot
            path = [start] + path[:HORIZON_CELLS - 1]
        self._last_path = path
        ahead = look_ahead(self.doom_grid, self.features, self.grid.passable_edges(keys), path, (x, y))
        if route.cost(start) == 0 or (ahead.mode == "walk" and ahead.index == len(path) - 1
                                       and target.kind == "pickup" and route.cost(path[-1]) == 0):
            # At the target (or a pickup in a straight line): look at the switch, step on the item.
            ahead = Ahead(target.aim or target.point, len(path) - 1, "arrive", False)
        distance = cost_to_length(route.cost(start), self.grid.cell)
        distance += math.hypot(*np.subtract(self.grid.centre(start), (x, y)))
        kind, reason = describe(target, ahead, self.body.metres(distance), x, y, self.coverage.lap,
                                bool(self.exit_targets))
        locked = locked_door_near(self.doom_grid, self.features, x, y, keys)
        if locked:
            reason = f"{locked}; {reason}"
        use = self.use.decide(x, y, angle_deg, self.keys_held)
        return self._make_plan(ahead.waypoint, kind, reason, use, ahead.wait, distance, x, y,
                               angle_deg, target, path, start, notes, given_up)

    # ----- helpers -----------------------------------------------------------------------------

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
        colours = tuple(sorted(self.key_targets))

        def reachable(keys: int) -> bool:
            return bool(starts) and any(self.router.route(t, starts[0], keys) is not None
                                        for t in self.exit_targets)
        return ExitCheck(tuple(ex.line for ex in self.features.exits),
                         tuple(t.payload for t in self.exit_targets), reachable(0),
                         reachable(key_mask(colours)), colours)

    def _nowhere(self, x, y, angle_deg, notes, reason, given_up=()) -> Plan:
        self._last_path = []
        return Plan(None, "none", "; ".join([*notes, reason]),
                    self.use.decide(x, y, angle_deg, self.keys_held), False, math.inf, 0.0, 0.0,
                    None, "", None, (), self.grid.cell_of(x, y), self.decision, tuple(notes),
                    tuple(given_up))

    def _make_plan(self, waypoint, kind, reason, use, wait, distance, x, y, angle_deg, target, path,
                   start, notes, given_up) -> Plan:
        wx, wy = waypoint
        heading = math.degrees(math.atan2(wy - y, wx - x))
        error = angle_difference_deg(heading, angle_deg) if (wx, wy) != (x, y) else 0.0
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
