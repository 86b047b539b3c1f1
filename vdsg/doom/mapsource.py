"""DOOM's map source for the navigator: the WAD's own geometry and the live sector heights.

It composes the map (WAD → doors/keys/exits → grid), the look-ahead through doors and lifts, USE
on switches and doors, and the targets, behind the engine-neutral `MapSource` protocol
(vdsg/navigator/mapsource.py). Positions are DOOM map units; angles are degrees counter-clockwise
from east, as ViZDoom reports them.
"""

from __future__ import annotations

import math
import pickle
from collections import OrderedDict
from typing import Iterable, Sequence

import numpy as np

from vdsg.doom.ahead import Ahead, look_ahead
from vdsg.doom.adapter import UNITS
from vdsg.doom.doors import Features, analyse, key_colour
from vdsg.doom.grid import DoomGrid, doom_body
from vdsg.doom.levelplan import RUN_UNITS_PER_TIC, fitting_time_limit_s, plan_walk_length, precheck
from vdsg.doom.progress import PlanProgress
from vdsg.doom.sentences import locked_door_near, way
from vdsg.doom.targets import exit_targets, key_targets, pickup_target
from vdsg.doom.use import UseButton
from vdsg.doom.wad import DoomMap, load_map
from vdsg.errors import EngineError, WadError
from vdsg.navigator.grid import Body, Cell, key_mask
from vdsg.navigator.mapsource import Observed
from vdsg.navigator.navigator import Navigator
from vdsg.navigator.pickups import Pickup
from vdsg.navigator.route import Target

VISIT_RADIUS_CELLS = 4  # the visited disc around the pilot
HEIGHTS_EVERY = 4  # decisions between two looks at the live sector heights
START_SEARCH_CELLS = 2  # how far (cells) to look for another start cell when the pilot's fails
NOTHING_NEW = Observed()
# Maps whose source this process has built, newest last, as the bytes of the source before any
# episode touched it: reading a map, its grid and its level plan costs about a second of CPU on
# E1M1 and three on E1M2, unpickling a copy about 10 ms. A bench worker or a test process plays
# one map many times; each episode still gets a source of its own (live heights, USE, progress).
BUILT_KEEP = 4
_built: OrderedDict[tuple, bytes] = OrderedDict()


class DoomMapSource:
    """One DOOM map at one skill, as the navigator plans over it."""

    start_search_cells = START_SEARCH_CELLS
    route_cells = None  # the route's cost is its length: no cells to read
    arrive_in_line = True  # a pickup in a straight walkable line is stepped on, not routed to
    tics_per_decision = UNITS.tics_per_decision  # the lane sets the running engine's own

    def __init__(self, doom_map: DoomMap, skill: int = 3, body: Body | None = None) -> None:
        self.map = doom_map
        self.skill = skill
        self.body = body or doom_body()
        self.features: Features = analyse(doom_map, skill)
        self.doom_grid = DoomGrid(doom_map, self.features, self.body, skill)
        self.grid = self.doom_grid.grid
        self.exit_targets: list[Target] = exit_targets(self.doom_grid, self.features)
        self.key_targets: dict[str, Target] = key_targets(self.doom_grid, self.features)
        self.keys_on_map = tuple(sorted(self.key_targets))
        self.exit_ids = tuple(ex.line for ex in self.features.exits)
        start = doom_map.spawn_start()
        self.spawn = (start.x, start.y)
        self.visit_radius = VISIT_RADIUS_CELLS * self.grid.cell
        self.level_plan, planner = precheck(doom_map, skill, self.body)
        self.machinery = planner.machinery
        self.use = UseButton(self.doom_grid, self.features)
        self.progress = PlanProgress(self.level_plan, self.machinery, self.doom_grid, self.answer_within())

    @classmethod
    def from_wad(cls, iwad: str, map_name: str, pwads: Sequence[str] = (), skill: int = 3,
                 body: Body | None = None) -> "DoomMapSource":
        """Read the map from the IWAD (and PWADs, later ones overriding); see `map_source`."""
        if not 1 <= int(skill) <= 5:
            raise EngineError(f"skill `{skill}` is not between 1 and 5")
        return map_source(load_map(iwad, map_name, pwads), int(skill), body)

    # ----- the episode and its observations ----------------------------------------------------

    def reset(self) -> None:
        """A fresh USE state and the map's own sector heights."""
        self.use = UseButton(self.doom_grid, self.features)
        self.update_heights((s.index, s.floor, s.ceiling) for s in self.map.sectors)
        self.progress = PlanProgress(self.level_plan, self.machinery, self.doom_grid, self.answer_within())

    def observe(self, detail, decision: int) -> Observed:
        """The live sector heights of DoomDetail, looked at every HEIGHTS_EVERY decisions."""
        if detail is not None:
            self.observe_heights(detail.sector_heights, decision)
        return NOTHING_NEW

    def observe_heights(self, sector_heights: Iterable[tuple[int, float, float]], decision: int) -> bool:
        """`update_heights` when decision `decision` is one to look at them; True when any moved."""
        return decision % HEIGHTS_EVERY == 0 and self.update_heights(sector_heights)

    def update_heights(self, sector_heights: Iterable[tuple[int, float, float]]) -> bool:
        """Live (sector index, floor, ceiling) triples (ViZDoom: `state.sectors` id, floor_height,
        ceiling_height); True when any height moved since the last look."""
        return self.doom_grid.update_heights(sector_heights)

    # ----- what the plan loop asks -------------------------------------------------------------

    def plan_targets(self, x: float, y: float, keys_held: frozenset[str]) -> list[Target]:
        """The level plan's pending steps that set off a line (a switch, a line to cross, a
        teleporter, a wall to shoot), in plan order, after taking in what the pilot did since."""
        self.progress.observe(x, y, keys_held, self.use.take_pressed_line())
        self.use.wanted_lines = frozenset(s.step.line for s in self.progress.pending()
                                          if s.step.kind in ("switch", "push") and s.step.line is not None)
        return self.progress.targets(x, y, keys_held, self.key_targets.get)

    def plan_notes(self) -> list[str]:
        """What happened to the level plan since the last call (steps done or skipped)."""
        return self.progress.take_notes()

    def cells_set_off(self) -> np.ndarray:
        """The cells (flat) touching a door or lift a plan step set off since the last call: what
        was learned blocked there (a wait for it in vain, a door met from behind) may pass now."""
        return self.doom_grid.cells_touching(self.progress.take_set_off())

    def plan_progress(self) -> str:
        return self.progress.progress_words()

    def give_up_step(self, target: Target, why: str) -> None:
        if target.kind == "step":
            self.progress.skip(target.payload.index, why)

    def answer_within(self) -> int:
        """Observations after a press within which a sector it moves must have moved: a second of
        the engine's game time, in decisions, plus the interval between two looks at the heights."""
        return math.ceil(UNITS.tics_per_second / self.tics_per_decision) + HEIGHTS_EVERY

    def wait_limit(self, ahead: Ahead) -> int | None:
        """How many decisions holding position for the door or lift ahead may last: its
        mechanism's own cycle (travel at the special's speed both ways plus its wait,
        `Machinery.cycle_tics`, the slowest of the lines that move it), in decisions; a sector no
        line moves with a cycle (a one-way move), one travel of the slowest cycle on the map."""
        sector = ahead.holds_for
        if sector is None:
            return None
        cycles = [self.machinery.cycle_tics(line) for line in self.machinery.movers.get(sector, ())]
        tics = max((c for c in cycles if c is not None), default=0) or self.slowest_cycle_tics()
        return max(1, math.ceil(tics / self.tics_per_decision))

    def mechanism_moving(self, ahead: Ahead) -> bool:
        """The door or lift ahead moved between the last two looks at the live heights."""
        sector = ahead.holds_for
        if sector is None:
            return False
        dg = self.doom_grid
        return bool(dg.floors[sector] != dg.previous_floors[sector]
                    or dg.ceilings[sector] != dg.previous_ceilings[sector])

    def passage_open(self, ahead: Ahead) -> bool:
        """The door of `ahead` stands open: its live headroom lets the body through."""
        sector = ahead.holds_for
        if sector is None:
            return False
        dg = self.doom_grid
        return bool(dg.ceilings[sector] - dg.floors[sector] >= dg.body.height)

    def time_limit(self, units) -> dict:
        """The game-time limit that fits this map's plan (levelplan.fitting_time_limit_s: its walk
        at the player's top running speed and one of the map's slowest door or lift cycles per
        step, times a factor, never below a floor), with what it was reckoned from."""
        pace = RUN_UNITS_PER_TIC * units.tics_per_decision
        seconds = fitting_time_limit_s(self.level_plan, self.spawn, pace, units.tics_per_decision,
                                       units.tics_per_second, self.slowest_cycle_tics())
        return {"seconds": seconds, "plan_reachable": self.level_plan.reachable,
                "plan_steps": len(self.level_plan.steps),
                "plan_walk_m": round(plan_walk_length(self.level_plan, self.spawn) / units.units_per_metre, 1)}

    def slowest_cycle_tics(self) -> int:
        """The longest go-and-come-back of any door or lift on the map, in tics (0: none)."""
        cycles = (self.machinery.cycle_tics(line) for line in self.machinery.mechanisms)
        return max((c for c in cycles if c is not None), default=0)

    def plan_account(self) -> dict:
        """The level plan for the record header: reachable, secret, relaxed, missing, sentences."""
        plan = self.level_plan
        return {"reachable": plan.reachable, "secret": plan.secret, "relaxed": plan.relaxed,
                "missing": plan.missing, "sentences": self.progress.sentences()}

    def key_name(self, key) -> str:
        """A key colour, or a ViZDoom key class name or editor number, as its colour."""
        colour = key_colour(key)
        if colour is None:
            raise WadError(f"`{key}` is not a key colour or key name")
        return colour

    def key_bits(self, keys: Iterable[str]) -> int:
        return key_mask(keys)

    def cell_of(self, x: float, y: float) -> Cell | None:
        return self.grid.cell_of(x, y)

    def heading(self, angle_deg: float) -> float:
        return angle_deg

    def pickup_target(self, pickup: Pickup) -> Target:
        return pickup_target(self.doom_grid, pickup)

    def look_ahead(self, edges, path: list[int], x: float, y: float, angle_deg: float) -> Ahead:
        return look_ahead(self.doom_grid, self.features, edges, path, (x, y))

    def arrive(self, point: tuple[float, float], index: int) -> Ahead:
        return Ahead(point, index, "arrive", False)

    def walked_cost(self, cost: float, path: Sequence[int]) -> float:
        return cost

    def way(self, ahead: Ahead) -> tuple[str, str] | None:
        return way(ahead)

    def locked_door_near(self, x: float, y: float, keys: int) -> str | None:
        return locked_door_near(self.doom_grid, self.features, x, y, keys)

    def use_now(self, x: float, y: float, angle_deg: float, keys_held: frozenset[str], ahead) -> bool:
        return self.use.decide(x, y, angle_deg, keys_held)


def map_source(doom_map: DoomMap, skill: int = 3, body: Body | None = None) -> DoomMapSource:
    """A fresh source for the map, built once per process for each (map, skill, body) and copied
    after that. The key is the map's content (DoomMap is a frozen record of tuples), so a WAD
    edited between two runs is built again."""
    key = (doom_map, int(skill), body or doom_body())
    blob = _built.get(key)
    if blob is not None:
        _built.move_to_end(key)
        return pickle.loads(blob)
    source = DoomMapSource(doom_map, skill, body)
    _built[key] = pickle.dumps(source, protocol=pickle.HIGHEST_PROTOCOL)
    while len(_built) > BUILT_KEEP:
        _built.popitem(last=False)
    return source


def doom_navigator(doom_map: DoomMap, skill: int = 3, body: Body | None = None) -> Navigator:
    """The navigator of one DOOM map."""
    return Navigator(map_source(doom_map, skill, body))


def navigator_from_wad(iwad: str, map_name: str, pwads: Sequence[str] = (), skill: int = 3,
                       body: Body | None = None) -> Navigator:
    """The navigator of a map read from the IWAD (and PWADs, later ones overriding)."""
    return Navigator(DoomMapSource.from_wad(iwad, map_name, pwads, skill, body))
