"""Routes on the grid: cached cost fields to targets, the nearest unvisited cell, and the target
priority (a wanted pickup, the exit, a key the exit needs, the nearest unvisited cell, coverage).

A route is a backward cost field from the target's cells, searched only as far as the pilot's
cell plus a margin; it is reused while the grid version and the held keys are unchanged and the
pilot stays inside the part already searched, so a decision usually costs a walk down the field.
"""

from __future__ import annotations

from collections import OrderedDict
from dataclasses import dataclass, field
from itertools import combinations
from typing import Callable, Hashable, Sequence

import numpy as np


from vdsg.navigator.grid import STRAIGHT_COST, Grid
from vdsg.navigator.sightline import walkable_lines
from vdsg.navigator.wavefront import (INF, Field, backward_field, forward_field, path_from, path_to,
                                      repair_backward)

ROUTE_MARGIN = 96  # cost units searched beyond the pilot's cell (48 straight cells)
# A repair searches a quarter of the margin beyond the pilot: it runs right after the pilot was
# found stuck, and the next repair (or a fresh search) covers a later deviation.
REPAIR_MARGIN_DIVISOR = 4
LOCATE_CELLS = 3  # a fixed route answers a start this many cells from its path ...
LOCATE_AHEAD = 32  # ... at most this many path cells beyond where the pilot was last
CACHE_SIZE = 24


@dataclass(frozen=True)
class Target:
    """Where a route goes. `key` names it for the cache; `cells` are flat goal cells."""

    kind: str  # "pickup", "exit", "key", "step" (of a level plan), "unvisited", "coverage"
    key: Hashable
    cells: np.ndarray
    label: str  # words for the console: "the exit switch", "the blue key", "the Shotgun"
    point: tuple[float, float]  # the thing itself (item, line middle, cell centre)
    aim: tuple[float, float] | None = None  # on arrival, look here (a switch's middle)
    payload: object = None  # the Pickup or Key this target is for


@dataclass
class Route:
    """A way to a target: a backward cost field (answers every start it reached), or a fixed
    cell path from a forward search (answers starts within a straight walkable line of it)."""

    target: Target
    field: Field
    version: int
    keys: int
    complete: bool  # the search exhausted the grid: it answers every start
    path: list[int] | None = None  # fixed routes: the cells from the searched start to the goal
    grid: Grid | None = None  # fixed routes: the grid they were searched on
    _last: int = 0

    def locate(self, start: int) -> int | None:
        """Fixed routes: the furthest path cell, a little behind to well ahead of where the pilot
        was last, within LOCATE_CELLS of `start` and in a straight walkable line from it (string-
        pulled running cuts corners, so the pilot is rarely on the path itself)."""
        grid, path = self.grid, self.path
        here = grid.unflat(start)
        lo, hi = max(self._last - 2, 0), min(self._last + LOCATE_AHEAD, len(path))
        near = [i for i in range(lo, hi)
                if max(abs(grid.unflat(path[i]).ix - here.ix),
                       abs(grid.unflat(path[i]).iy - here.iy)) <= LOCATE_CELLS]
        if not near:
            return None
        if path[near[-1]] == start:
            return near[-1]
        ends = np.array([grid.centre(path[i]) for i in near])
        ok = walkable_lines(grid, grid.passable_edges(self.keys), grid.centre(start), ends)
        reachable = [i for i, good in zip(near, ok) if good or path[i] == start]
        return reachable[-1] if reachable else None

    def reaches(self, start: int) -> bool:
        if self.path is None:
            return self.field.reached(start)
        return self.locate(start) is not None

    def cost(self, start: int) -> int:
        """Cost units from `start` to the target (fixed routes: from the path cell it is at)."""
        if self.path is None:
            return int(self.field.dist[start])
        i = self.locate(start)
        return int(self.field.dist[self.path[-1]] - self.field.dist[self.path[i or 0]])

    def cells_ahead(self, start: int, offsets: np.ndarray, max_cells: int) -> list[int]:
        """The route's cells from `start` (fixed routes: from the path cell it is at) toward the
        target, at most `max_cells`."""
        if self.path is None:
            return path_from(self.field, start, offsets, max_cells)
        i = self.locate(start)
        if i is None:
            return []
        self._last = i
        return self.path[i:i + max_cells]


@dataclass
class Router:
    """The cache of routes over one grid."""

    grid: Grid
    margin: int = ROUTE_MARGIN
    _cache: "OrderedDict[tuple, Route]" = field(default_factory=OrderedDict)
    searches: int = 0  # how many wavefronts were run (for the benchmark and the tests)
    last_reached: int = 0  # cells reached by the last `nearest` search that found nothing
    repairs: int = 0  # how many cached fields were repaired instead of searched again
    # The cells the last `nearest` search that found nothing reached (it ran to completion), with
    # the start, keys and grid version it was run at: another goal from the same start at the same
    # version that holds none of them is answered None without searching again.
    _reached: tuple[int, int, int, np.ndarray] | None = None

    def forget(self) -> None:
        self._cache.clear()

    def route(self, target: Target, start: int, keys: int) -> Route | None:
        """A route from `start` to `target` with the held `keys`, or None when there is none."""
        cache_key = (target.key, keys)
        cached = self._cache.get(cache_key)
        if cached is not None and cached.version == self.grid.version:
            self._cache.move_to_end(cache_key)
            if cached.reaches(start):
                return cached
            if cached.complete:
                return None
        if target.cells.size == 0:
            return None
        edges = self.grid.passable_edges(keys)
        result = self._repaired(cached, edges, start)
        if result is None:
            self.searches += 1
            result = backward_field(edges, self.grid.offsets, target.cells,
                                    self.grid.edge_cost.reshape(8, -1), until=start,
                                    margin=self.margin)
        route = Route(target, result, self.grid.version, keys, complete=not result.limited)
        self._cache[cache_key] = route
        while len(self._cache) > CACHE_SIZE:
            self._cache.popitem(last=False)
        return route if route.reaches(start) else None

    def _repaired(self, cached: Route | None, edges: np.ndarray, start: int) -> Field | None:
        """The cached field repaired, when the grid has only tightened since it was searched (a
        learned block, a floor risen into a wall) and the pilot's route did not lengthen by more
        than the margin; None: search again."""
        if cached is None or cached.path is not None or self.grid.loosened_at > cached.version:
            return None
        if not cached.field.reached(start) or not edges[:, cached.target.cells].any():
            return None
        self.repairs += 1
        field = repair_backward(cached.field, edges, self.grid.offsets,
                                self.grid.edge_cost.reshape(8, -1), until=start,
                                margin=self.margin // REPAIR_MARGIN_DIVISOR)
        if not field.reached(start) or field.dist[start] > cached.field.dist[start] + self.margin:
            return None
        return field

    def nearest(self, start: int, goal: np.ndarray, keys: int) -> tuple[int, int, Field] | None:
        """The goal cell (flat bool mask) cheapest to reach from `start`, its cost and the forward
        field that found it; None when no goal cell is reachable."""
        known = self._reached
        if known is not None and known[:3] == (start, keys, self.grid.version) and not (goal & known[3]).any():
            return None  # the same search would reach the same cells and stop at none of them
        edges = self.grid.passable_edges(keys)
        self.searches += 1
        result = forward_field(edges, self.grid.offsets, start, self.grid.edge_cost.reshape(8, -1),
                               goal=goal)
        if result.stopped_at is None:
            reached = result.dist < INF
            self.last_reached = int(reached.sum())
            self._reached = (start, keys, self.grid.version, reached)
            return None
        return result.stopped_at, int(result.dist[result.stopped_at]), result

    def fixed_route(self, target: Target, start: int, found: Field, keys: int) -> Route:
        """The route along the forward field `found` from `start` to the target's first cell, kept
        as a fixed path (no second search), valid while the pilot stays on it."""
        path = path_to(found, int(target.cells[0]), self.grid.offsets)
        return Route(target, found, self.grid.version, keys, complete=False, path=path,
                     grid=self.grid)

    def path(self, route: Route, start: int, max_cells: int) -> list[int]:
        return route.cells_ahead(start, self.grid.offsets, max_cells)


def cost_to_length(cost: int, cell: float) -> float:
    """A field cost in map units (a straight step of one cell costs STRAIGHT_COST)."""
    return cost * cell / STRAIGHT_COST


@dataclass(frozen=True)
class Choice:
    """The chosen target and its route."""

    target: Target
    route: Route


def keys_the_exit_needs(router: Router, start: int, held: int, exits: Sequence[Target],
                        available: dict[str, int]) -> list[str]:
    """The fewest not-held key colours with which some exit becomes reachable (empty: none helps).

    `available` maps each colour that can still be fetched to its lock bit.
    """
    colours = sorted(c for c, bit in available.items() if not held & bit)
    for size in range(1, len(colours) + 1):
        for subset in combinations(colours, size):
            keys = held
            for colour in subset:
                keys |= available[colour]
            if any(router.route(target, start, keys) is not None for target in exits):
                return list(subset)
    return []


def choose(router: Router, start: int, keys: int, pickups: Sequence[Target],
           exits: Sequence[Target], needed_keys: Sequence[Target],
           explore: Callable[[], Choice | None],
           plan_steps: Sequence[Target] = ()) -> tuple[Choice | None, list[Target]]:
    """The target priority: the first routable wanted pickup (in the runtime's nearest-first
    order), else an exit, else the nearest routable key the exit needs, else the first routable
    step of the engine's level plan (in plan order: a switch to press, a line to cross), else
    `explore()`.

    Returns the choice (None: nowhere to go) and the pickups found unroutable on the way.
    """
    unroutable: list[Target] = []
    for target in pickups:
        route = router.route(target, start, keys)
        if route is not None:
            return Choice(target, route), unroutable
        unroutable.append(target)
    for target in exits:
        route = router.route(target, start, keys)
        if route is not None:
            return Choice(target, route), unroutable
    best: Choice | None = None
    for target in needed_keys:
        route = router.route(target, start, keys)
        if route is not None and (best is None or route.cost(start) < best.route.cost(start)):
            best = Choice(target, route)
    if best is not None:
        return best, unroutable
    for target in plan_steps:
        route = router.route(target, start, keys)
        if route is not None:
            return Choice(target, route), unroutable
    return explore(), unroutable
