"""Exploring: the nearest unvisited cell by a forward wavefront, then coverage laps.

Exploring has a purpose when the caller names places it wants to reach but cannot route to yet
(the level plan's steps: a key, a switch): the nearest unvisited cell within TOWARD_CELLS of one
of them is tried first, so the pilot uncovers the way there before sweeping elsewhere.

A cell whose floor hurts (the map source's `Grid.hurts`) is never a target.

The path found is kept as a fixed route while the pilot follows it, the cell stays unvisited and
its patience lasts, so a far target costs one search, not one per decision. When no unvisited cell
is reachable a new lap begins, unless the pilot's start cell reaches so little of the level that
it must be a misplaced start (a cell on the wrong side of a ledge edge), or the caller says a lap
may not begin yet: no second lap of covered ground while unvisited cells may still be reachable
(the navigator forgets the cells it learned blocked first, and asks again).
"""

from __future__ import annotations

import numpy as np

from vdsg.navigator.coverage import Coverage
from vdsg.navigator.grid import Grid
from vdsg.navigator.route import Choice, Route, Router, Target

EXPLORE_PATIENCE = 60  # decisions to reach an unvisited target before counting it as seen
POCKET_CELLS = 64  # a start reaching fewer cells than this is a misplaced start, not a level
TOWARD_CELLS = 12  # how near (cells, per axis) an unvisited cell must be to a wanted place
TOWARD_WORDS = "the unvisited area toward "


class Explorer:
    """The exploration target of one episode."""

    def __init__(self, grid: Grid, router: Router, coverage: Coverage):
        self.grid, self.router, self.coverage = grid, router, coverage
        self._current: tuple[Route, int] | None = None  # the route and the decision it was chosen

    def forget(self) -> None:
        self._current = None

    def choose(self, start: int, keys: int, decision: int,
               toward: tuple[tuple[tuple[float, float], str], ...] = (), lap_allowed: bool = True) -> Choice | None:
        """The exploration target: the kept one, else the nearest unvisited cell near a wanted
        place of `toward` ((point, words), in order of want), else the nearest unvisited cell;
        with none, a new coverage lap's nearest cell when `lap_allowed`, else None."""
        kept = self._keep(start, keys, decision)
        if kept is not None:
            return kept
        # A floor that hurts is no place to explore: what it holds is seen from its dry edge, and
        # walking it cell by cell is how a pit's beats kill (the route still crosses it).
        open_cells = self.grid.open_cells(keys) & ~self.grid.hurts.reshape(-1)
        for point, words in toward:
            near = self._near(point)
            if near is None:
                continue
            found = self.router.nearest(start, self.coverage.unvisited(open_cells) & near, keys)
            if found is not None:
                return self._take(found, start, keys, decision, f"{TOWARD_WORDS}{words}")
        for attempt in range(2):
            found = self.router.nearest(start, self.coverage.unvisited(open_cells), keys)
            if found is not None:
                return self._take(found, start, keys, decision, "the nearest unvisited area")
            if attempt == 0 and lap_allowed and self.router.last_reached >= POCKET_CELLS:
                here = self.grid.unflat(start)
                self.coverage.new_lap(here.ix, here.iy)
            else:
                return None
        return None

    def _take(self, found, start: int, keys: int, decision: int, words: str) -> Choice:
        cell, _cost, field = found
        kind = "unvisited" if self.coverage.lap == 1 else "coverage"
        target = Target(kind, ("lap", self.coverage.lap), np.array([cell]), words, self.grid.centre(cell))
        route = self.router.fixed_route(target, start, field, keys)
        self._current = (route, decision)
        return Choice(target, route)

    def _near(self, point: tuple[float, float]) -> np.ndarray | None:
        """Flat bool: the cells within TOWARD_CELLS (per axis) of a point; None off the grid."""
        cell = self.grid.cell_of(*point)
        if cell is None:
            return None
        near = np.zeros((self.grid.ny, self.grid.nx), dtype=bool)
        near[max(cell.iy - TOWARD_CELLS, 0):cell.iy + TOWARD_CELLS + 1,
             max(cell.ix - TOWARD_CELLS, 0):cell.ix + TOWARD_CELLS + 1] = True
        return near.reshape(-1)

    def _keep(self, start: int, keys: int, decision: int) -> Choice | None:
        if self._current is None:
            return None
        route, since = self._current
        cell = int(route.target.cells[0])
        visited = bool(self.coverage.visited.reshape(-1)[cell])
        fresh = route.version == self.grid.version and route.keys == keys
        patient = decision - since < EXPLORE_PATIENCE
        if fresh and not visited and patient and route.reaches(start):
            return Choice(route.target, route)
        if not visited and not patient:  # not reached in time: count it as seen and move on
            c = self.grid.unflat(cell)
            self.coverage.visit(c.ix, c.iy)
        self._current = None
        return None
