"""The navigator: what the runtime calls once per decision to get a Plan, for any engine.

It composes a level's `MapSource` (the engine's grid, targets, look-ahead and USE) with the
engine-neutral route cache and target priority (route.py: a wanted pickup, the exit, a key the
exit needs, the nearest unvisited cell, coverage laps), exploration and the pickup give-up memory.
Positions are in the engine's own length unit; angles degrees counter-clockwise from east.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Hashable, Iterable, Sequence

import numpy as np

from vdsg.navigator.coverage import Coverage
from vdsg.navigator.explore import TOWARD_WORDS, Explorer
from vdsg.navigator.geometry import angle_difference_deg
from vdsg.navigator.grid import STRAIGHT_COST, Cell
from vdsg.navigator.mapsource import MapSource
from vdsg.navigator.pickups import GiveUp, GiveUpMemory, Pickup
from vdsg.navigator.route import Choice, Router, Target, choose, cost_to_length, keys_the_exit_needs
from vdsg.navigator.sentences import describe

# The no-progress watchdog: a target whose route has not shortened by a cell within the window
# (decisions; the runtime sets it from the engine's units and the map's slowest machinery) is given
# up on: a plan step is skipped, a route's next cell is learned blocked, exploration chooses anew.
DEFAULT_WATCH_DECISIONS = 70
HORIZON_CELLS = 48  # path cells extracted per decision (beyond any straight line on either engine's grid)
MOVING_CYCLES = 3  # a hold whose mechanism keeps moving lasts at most this many of its cycles


@dataclass(frozen=True)
class Plan:
    """One decision's answer.

    waypoint: (x, y) to steer for, in a straight walkable line from the pose; None: nowhere to go.
    target_kind: "pickup", "exit", "key", "step" (of the level plan), "unvisited", "coverage",
      "door", "lift" or "none"
      ("door"/"lift": the route's next step is opening a door or calling/boarding/riding a lift).
    reason: the sentence for the console (notes first, e.g. "picked up the blue key; ...").
    use_now: press USE this decision (the map source decides: facing a door, a switch in range);
      never two decisions running, as USE acts on the press.
    wait: hold position (riding a lift, a lift on its way, a door opening); brake if still moving.
    distance: length units along the route to the target (inf when there is no route).
    heading_error_deg: turn this much counter-clockwise (negative: clockwise) to face the waypoint.
    waypoint_distance: straight-line length units from the pose to the waypoint.
    target / target_label / target_id: the target's point, its words, and a stable id (the
      pickup's id, the key's name, the exit's own identity, the coverage lap when exploring).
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
    """The level's exits, checked from the player's start."""

    exits: tuple[Hashable, ...]  # the exits' own identities (the map source's exit_ids)
    stand: tuple[Any, ...]  # where to stand (and face) for each routable exit
    reachable_without_keys: bool
    reachable_with_map_keys: bool  # with every key placed on the map
    keys_on_map: tuple[str, ...]


class Navigator:
    """Routes for one level and one episode (call `reset` between episodes).

    Per decision: `update(detail)` with the observation's engine detail, then `plan(x, y, angle)`.
    """

    def __init__(self, source: MapSource) -> None:
        self.source = source
        self.body = source.body
        self.grid = source.grid
        self.router = Router(self.grid)
        self.watch_decisions = DEFAULT_WATCH_DECISIONS
        self.exit_check = self._check_exits()
        self.reset()

    def reset(self, detail: Any = None) -> None:
        """Forget the episode: keys, visits, learned blocks, give-ups, the source's live state;
        then take `detail` (the new episode's first observation) when given."""
        self.decision = 0
        self.keys_held_set: set[str] = set()
        self._new_keys: list[str] = []
        self.coverage = Coverage(self.grid, self.source.visit_radius)
        self.explorer = Explorer(self.grid, self.router, self.coverage)
        self.memory = GiveUpMemory(beside_distance=self.body.radius * 2 + self.body.pickup_reach)
        self._last_path: list[int] = []
        self._last_start: int | None = None
        self._steps: list[Target] = []
        self._last_ahead = None
        self._toward: list[tuple[Hashable, str]] = []  # the plan steps exploration heads toward
        self._watch: tuple[Hashable, float, int] | None = None  # (target key, best distance, since)
        self._holding: tuple[Hashable, int, int] | None = None  # (what the pilot holds for, since, last moved)
        self._shut: dict[Hashable, tuple[Any, list[Cell]]] = {}  # door → (its look-ahead, the cells learned blocked)
        self._set_aside: dict[Hashable, int] = {}  # target key → the decision it may be chosen again
        self._overran: dict[Hashable, int] = {}  # door or lift → the decision its wait last overran
        self.waits_given_up = 0
        self.watchdog_fired = 0
        if self.grid.learned.any():
            self.grid.learned[:] = False
            self.grid.touch()
        self._shut.clear()
        self.source.reset()
        if detail is not None:
            self.update(detail)

    # ----- what the runtime tells the navigator ------------------------------------------------

    def update(self, detail: Any) -> None:
        """The observation's engine detail (live heights, doors, keys: the source reads its own)."""
        observed = self.source.observe(detail, self.decision)
        if observed.reshaped:
            self.explorer.forget()
        for key in observed.keys:
            self.key_taken(key)

    @property
    def keys_held(self) -> frozenset[str]:
        return frozenset(self.keys_held_set)

    def key_taken(self, key) -> None:
        """The runtime inferred a key picked up (any name the map source's `key_name` accepts)."""
        name = self.source.key_name(key)
        if name not in self.keys_held_set:
            self.keys_held_set.add(name)
            self._new_keys.append(name)

    def learn_blocked(self, cells_or_points: Iterable, protected_too: bool = False) -> list[Cell]:
        """Block cells (Cell values, or (x, y) points) the pilot could not get into.

        Door and lift cells are not blocked (unless `protected_too`), nor the cell planned from; the cells returned are
        the ones newly blocked. Cached routes are repaired, not searched again.
        """
        cells = []
        for item in cells_or_points:
            cell = item if isinstance(item, Cell) else self.source.cell_of(float(item[0]), float(item[1]))
            if cell is not None:
                cells.append(cell)
        if self._last_start is not None:
            own = self.grid.unflat(self._last_start)
            cells = [c for c in cells if c != own]
        new = self.grid.learn_blocked(cells, protected_too)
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
        self._steps = self.source.plan_targets(x, y, self.keys_held)
        notes += self.source.plan_notes()
        keys = self.source.key_bits(self.keys_held_set)
        angle = self.source.heading(angle_deg)
        starts = self._start_cells(x, y, keys)
        if not starts:
            return self._nowhere(x, y, angle, notes, "off the map: no open cell near the pilot")
        here = self.source.cell_of(x, y)
        if here is not None:
            self.coverage.visit(here.ix, here.iy)
        given_up: list[GiveUp] = []
        self._reopened(notes)
        self._set_off(notes)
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
        if choice is not None and self._no_progress(choice, start, notes):
            start, choice = self._choose_from(starts, keys, wanted, given_up)
        self._last_start = start
        notes += [g.reason for g in given_up]
        if choice is None:
            return self._nowhere(x, y, angle, notes, "nowhere left to go", given_up)
        plan = self._plan_along(choice, start, x, y, angle, keys, notes, given_up)
        if self._shut_from_here(notes):
            start, choice = self._choose_from(starts, keys, wanted, given_up)
            if choice is None:
                return self._nowhere(x, y, angle, notes, "nowhere left to go", given_up)
            plan = self._plan_along(choice, start, x, y, angle, keys, notes, given_up)
        if self._waited_too_long(choice, notes):
            start, choice = self._choose_from(starts, keys, wanted, given_up)
            if choice is None:
                return self._nowhere(x, y, angle, notes, "nowhere left to go", given_up)
            plan = self._plan_along(choice, start, x, y, angle, keys, notes, given_up)
        return plan

    def _shut_from_here(self, notes: list[str]) -> bool:
        """True (after learning the way through it blocked, with a note) when the look-ahead met a
        door that cannot be opened from the pilot's side (`shut_cells`, where the source says)."""
        ahead = self._last_ahead
        cells = getattr(ahead, "shut_cells", ())
        if not cells:
            return False
        blocked = self.learn_blocked([self.grid.unflat(c) for c in cells], protected_too=True)
        if not blocked:
            return False
        held = self._shut.get(ahead.holds_for)
        self._shut[ahead.holds_for] = (ahead, blocked + (held[1] if held else []))
        way = self.source.way(ahead)
        notes.append(f"{way[1] if way else 'at a door that opens only from its other side'}: "
                     f"the way through it learned blocked")
        self.explorer.forget()
        return True

    def _reopened(self, notes: list[str]) -> None:
        """A door learned blocked because it opened only from its other side is open again to the
        route once it stands open (another line opened it, or someone from the other side):
        `passage_open`, where the source says."""
        is_open = getattr(self.source, "passage_open", None)
        if not self._shut or is_open is None:
            return
        for door, (ahead, cells) in list(self._shut.items()):
            if is_open(ahead):
                del self._shut[door]
                if self.grid.forget_blocked(cells):
                    self.explorer.forget()
                    notes.append("the door that opened only from its other side stands open: "
                                 "the way through it open again")

    def _set_off(self, notes: list[str]) -> None:
        """A plan step that set off a door or lift (a switch pressed, a line crossed) unblocks the
        cells learned blocked at it (`cells_set_off`, where the source says) and ends every
        set-aside: a lift waited for in vain may come now that its switch is pressed."""
        cells_of = getattr(self.source, "cells_set_off", None)
        cells = cells_of() if cells_of is not None else ()
        if len(cells) and self.grid.forget_blocked([self.grid.unflat(int(c)) for c in cells]):
            self._set_aside.clear()
            self.explorer.forget()
            notes.append("the door or lift that step set off is open to the route again")

    def _waited_too_long(self, choice: Choice, notes: list[str]) -> bool:
        """The wait bound: True (after giving the target up and learning the way blocked, with a
        note why) when the plan has held position for the same door or lift longer than the map
        source says its mechanism's cycle can take (`wait_limit`, in decisions; a source without
        one is bounded by the watchdog alone) since it last saw it move (`mechanism_moving`, where
        the source says), or for MOVING_CYCLES of its cycles in all."""
        ahead = self._last_ahead
        limit_of = getattr(self.source, "wait_limit", None)
        if ahead is None or not ahead.wait or limit_of is None:
            self._holding = None
            return False
        holds_for = getattr(ahead, "holds_for", None)
        what = (ahead.mode, holds_for)
        again = self.decision - self._overran.get(holds_for, -self.watch_decisions) < self.watch_decisions
        if (self._holding is None or self._holding[0] != what) and not again:
            self._holding = (what, self.decision, self.decision)
            return False
        held = self._holding is not None and self._holding[0] == what
        # A mechanism still moving is still coming (the pilot may begin holding part-way through
        # its cycle; a lift something blocks goes back down and comes again): its cycle is counted
        # from the last look that saw it move, within MOVING_CYCLES of its cycles in all.
        moving = getattr(self.source, "mechanism_moving", None)
        if held and moving is not None and moving(ahead):
            self._holding = (what, self._holding[1], self.decision)
        limit = limit_of(ahead)
        waited = self.decision - self._holding[1] if held else 0
        still = self.decision - self._holding[2] if held else 0
        if limit is None or (still < limit and waited < MOVING_CYCLES * limit and not again):
            return False
        # The same door or lift overran within the watchdog's window: no second full wait.
        self._holding = None
        overran_before = self._overran.get(holds_for, self.decision)
        self._overran[holds_for] = self.decision
        self.waits_given_up += 1
        doing = self.source.way(ahead)[1] if self.source.way(ahead) else ahead.mode
        since = f", still for the last {still}" if still < waited else ""
        why = (f"held position {waited} decisions {doing} (its cycle: {limit}{since})" if waited >= limit else
               f"{doing} again, {self.decision - overran_before} decisions after it last overran")
        beyond = getattr(ahead, "beyond", None)
        # The cell past the move that did not come true is blocked even on a door or a lift: it
        # was waited for a whole cycle (forgotten, as every learned block, when nothing is left).
        cells = [beyond] if beyond is not None else []
        cells += list(getattr(ahead, "mechanism_cells", ()))  # a lift that never came: routes avoid it
        blocked = self.learn_blocked([self.grid.unflat(c) for c in cells], protected_too=True)
        target = choice.target
        if target.kind in ("unvisited", "coverage"):  # no more exploring toward that place for now
            for key, label in self._toward:
                if target.label == f"{TOWARD_WORDS}{label}":
                    self._set_aside[("toward", key)] = self.decision + self.watch_decisions
        if target.kind in ("step", "unvisited", "coverage"):
            self._give_up(target, why, notes, "the way past it learned blocked" if blocked else "")
        else:  # an exit, a key, a pickup: chosen again only after the watchdog's window
            self._set_aside[target.key] = self.decision + self.watch_decisions
            self.explorer.forget()
            notes.append(f"{why}: {'the way past it learned blocked; ' if blocked else ''}"
                         f"{target.label} set aside for {self.watch_decisions} decisions")
        return True

    def _no_progress(self, choice: Choice, start: int, notes: list[str]) -> bool:
        """The watchdog: True (after giving the target up, with a note why) when the route to the
        chosen target has not shortened by a cell within `watch_decisions` decisions."""
        target = choice.target
        distance = float(choice.route.cost(start))
        watch, key = self._watch, (target.key, int(target.cells[0]) if target.cells.size else -1)
        if watch is None or watch[0] != key or distance < watch[1] - STRAIGHT_COST:
            self._watch = (key, distance, self.decision)
            return False
        if self.decision - watch[2] < self.watch_decisions:
            return False
        self._watch = None
        self.watchdog_fired += 1
        why = f"no progress toward {target.label} in {self.watch_decisions} decisions"
        return self._give_up(target, why, notes)

    def _give_up(self, target: Target, why: str, notes: list[str], done: str = "") -> bool:
        """Give `target` up for now (a plan step skipped, an exploration target counted seen, else
        the route's next cell learned blocked); the note says why. True when the choice must be
        made again."""
        if target.kind == "step":
            self.source.give_up_step(target, why)
            self._steps = [t for t in self._steps if t.key != target.key]
            notes.append(f"{why}: {done + '; ' if done else ''}trying another step of the plan")
        elif target.kind in ("unvisited", "coverage"):
            self.coverage.visited.reshape(-1)[target.cells] = True  # counted seen: choose another
            self.explorer.forget()
            notes.append(f"{why}: {done + '; ' if done else ''}exploring elsewhere")
        else:
            blocked = [] if done else self.learn_blocked_ahead(1)
            notes.append(f"{why}: {done}" if done else
                         f"{why}: the route's next cell learned blocked" if blocked else
                         f"{why}: routing afresh")
            self.explorer.forget()
            return bool(blocked or done)
        return True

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
        source = self.source
        aside = {key for key, until in self._set_aside.items() if until > self.decision}
        pickups = [t for t in (source.pickup_target(p) for p in self.memory.filter(wanted))
                   if t.key not in aside]
        exits = [t for t in source.exit_targets if t.key not in aside]
        needed = []
        if exits and not any(self.router.route(t, start, keys) for t in exits):
            available = {name: source.key_bits((name,)) for name in source.key_targets}
            for name in keys_the_exit_needs(self.router, start, keys, exits, available):
                if source.key_targets[name].key not in aside:
                    needed.append(source.key_targets[name])
        # Exploring goes first toward the plan's steps that cannot be routed to yet.
        self._toward = [(t.key, t.label) for t in self._steps if ("toward", t.key) not in aside]
        toward = tuple((tuple(t.point), t.label) for t in self._steps if ("toward", t.key) not in aside)
        # No second lap while learned blocks may hide unvisited cells: none is found, the plan
        # forgets the blocks and asks again (then a lap may begin).
        lap_allowed = not self.grid.learned.any()
        return choose(self.router, start, keys, pickups, exits, needed,
                      lambda: self.explorer.choose(start, keys, self.decision, toward, lap_allowed), self._steps)

    def _plan_along(self, choice: Choice, start: int, x, y, angle, keys, notes, given_up) -> Plan:
        source = self.source
        target, route = choice.target, choice.route
        whole = self.router.path(route, start, source.route_cells or HORIZON_CELLS)
        if whole and whole[0] != start:  # a fixed route picked up a cell or so off the pilot
            whole = [start] + whole
        path = whole[:HORIZON_CELLS]
        self._last_path = path
        ahead = source.look_ahead(self.grid.passable_edges(keys), path, x, y, angle)
        self._last_ahead = ahead
        if route.cost(start) == 0 or (source.arrive_in_line and ahead.mode == "walk"
                                       and ahead.index == len(path) - 1 and target.kind == "pickup"
                                       and route.cost(path[-1]) == 0):
            # At the target (or a pickup in a straight line): look at the switch, step on the item.
            ahead = source.arrive(target.aim or target.point, len(path) - 1)
        distance = cost_to_length(source.walked_cost(route.cost(start), whole), self.grid.cell)
        distance += math.hypot(*np.subtract(self.grid.centre(start), (x, y)))
        kind, reason = describe(target, ahead, source.way(ahead), self.body.metres(distance), x, y,
                                self.coverage.lap, bool(source.exit_targets))
        locked = source.locked_door_near(x, y, keys)
        if locked:
            reason = f"{locked}; {reason}"
        progress = source.plan_progress()
        if progress and target.kind in ("step", "key"):
            reason = f"{reason} ({progress})"
        use = source.use_now(x, y, angle, self.keys_held, ahead)
        return self._make_plan(ahead.waypoint, kind, reason, use, ahead.wait, distance, x, y,
                               angle, target, path, start, notes, given_up)

    # ----- helpers -----------------------------------------------------------------------------

    def _start_cells(self, x: float, y: float, keys: int) -> list[int]:
        """Open cells to plan from, nearest first: the pilot's own cell if open, then the open
        cells within the source's start_search_cells (the body near a wall or a ledge edge can
        stand where a cell centre could not)."""
        cell = self.source.cell_of(x, y)
        if cell is None:
            return []
        open_cells = self.grid.open_cells(keys)
        r = self.source.start_search_cells
        found = []
        for dy in range(-r, r + 1):
            for dx in range(-r, r + 1):
                ix, iy = cell.ix + dx, cell.iy + dy
                if self.grid.inside(ix, iy) and open_cells[iy * self.grid.nx + ix]:
                    cx, cy = self.grid.centre(Cell(ix, iy))
                    found.append((math.hypot(cx - x, cy - y), iy * self.grid.nx + ix))
        return [flat for _, flat in sorted(found)]

    def _check_exits(self) -> ExitCheck:
        source = self.source
        starts = self._start_cells(*source.spawn, 0)

        def reachable(keys: int) -> bool:
            return bool(starts) and any(self.router.route(t, starts[0], keys) is not None
                                        for t in source.exit_targets)
        return ExitCheck(source.exit_ids, tuple(t.payload for t in source.exit_targets), reachable(0),
                         reachable(source.key_bits(source.keys_on_map)), source.keys_on_map)

    def _nowhere(self, x, y, angle, notes, reason, given_up=()) -> Plan:
        self._last_path = []
        use = self.source.use_now(x, y, angle, self.keys_held, None)
        return Plan(None, "none", "; ".join([*notes, reason]), use, False, math.inf, 0.0, 0.0,
                    None, "", None, (), self.source.cell_of(x, y), self.decision, tuple(notes),
                    tuple(given_up))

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


def navigator_header(nav: Navigator, exits: list, **engine_fields) -> dict:
    """The record header's account of the navigator: its grid, the exits (as the engine words
    them), the keys on the map, the engine's own fields, and whether the exit is reachable."""
    check = nav.exit_check
    return {
        "grid_cells": [int(nav.grid.nx), int(nav.grid.ny)],
        "cell": nav.grid.cell,
        "exits": exits,
        "keys_on_map": list(check.keys_on_map),
        **engine_fields,
        "exit_reachable_without_keys": check.reachable_without_keys,
        "exit_reachable_with_map_keys": check.reachable_with_map_keys,
    }


def level_plan_header(nav: Navigator) -> list[str] | None:
    """The level plan as sentences for the record header (None: the engine makes no plan)."""
    account = nav.source.plan_account()
    return None if account is None else list(account["sentences"])
