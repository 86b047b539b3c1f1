"""The walkable map cut into regions joined without any special, and gates joined by machinery.

Built on the occupancy grid (`DoomGrid` with no door or lift assumptions, so every edge is the
engine's move test at the map's starting heights). A cell touching a sector that some line moves
is a gate cell; the rest are static. Regions are the connected pieces of static cells under moves
that work both ways; a static move one way only (a drop from a ledge) is a one-way region edge.
Gates are the connected pieces of gate cells; what a gate joins depends on the heights its
sectors can be at, which `Regions.gate_links` works out for a given set of available heights (the
union of the moves that fit at any of them: a door once open, a lift at either end of its travel,
so a ride is a move onto the low lift and off the high one).
"""

from __future__ import annotations

import itertools
from collections import deque
from dataclasses import dataclass

import numpy as np

from vdsg.doom.doors import Features
from vdsg.doom.grid import DoomGrid, doom_body
from vdsg.doom.jumps import Jump, find_jumps
from vdsg.doom.machinery import Machinery
from vdsg.navigator.grid import DIRECTIONS

Heights = tuple[tuple[float, float], ...]


@dataclass(frozen=True)
class Region:
    index: int
    cells: np.ndarray  # flat cell indices
    centre: tuple[float, float]
    area: float  # square map units


@dataclass
class Gate:
    index: int
    cells: np.ndarray
    sectors: tuple[int, ...]
    border: dict[int, np.ndarray]  # region → its static cells next to the gate


class Regions:
    def __init__(self, machinery: Machinery, skill: int = 3, body=None, touch_edge: bool = False,
                 jumps: bool = False):
        self.machinery = machinery
        self.body = body or doom_body()
        self.doom_grid = DoomGrid(machinery.map, Features(), self.body, skill, touch_edge)
        grid = self.grid = self.doom_grid.grid
        size = grid.size
        self.free = grid.free.reshape(-1).copy()
        edges = grid.edges.reshape(8, size)
        dg = self.doom_grid
        moved = np.zeros(len(machinery.map.sectors), dtype=bool)
        moved[list(machinery.moved_sectors())] = True
        gate_cell = np.zeros(size, dtype=bool)
        gate_cell[dg.inc_cell[moved[dg.inc_sector]]] = True
        self.gate_cell = gate_cell & self.free
        static = self.free & ~self.gate_cell
        self.offsets = grid.offsets
        self.region_of = np.full(size, -1, dtype=np.int64)
        self.gate_of = np.full(size, -1, dtype=np.int64)
        dest = np.arange(size)[None, :] + self.offsets[:, None]
        valid = (dest >= 0) & (dest < size)
        dest = np.clip(dest, 0, size - 1)
        static_edge = edges & valid & static[None, :] & static[dest]
        both = static_edge.copy()
        for d in range(8):
            back = (d + 4) % 8
            both[d] &= static_edge[back][dest[d]]
        self.regions = self._label(static, both, dest, self.region_of, as_region=True)
        # One-way static edges between regions.
        self.static_links: dict[int, set[int]] = {r.index: set() for r in self.regions}
        for d in range(8):
            src = np.flatnonzero(static_edge[d] & ~both[d])
            for a, b in zip(self.region_of[src], self.region_of[dest[d][src]]):
                if a != b:
                    self.static_links[int(a)].add(int(b))
        # Running jumps (see vdsg/doom/jumps.py), looked for only when asked: from static cells at
        # the start heights (one-way region links), and from the cells of each moved sector at
        # each height a line sends it to (taken when that height is available).
        self.jump_links: dict[tuple[int, int], Jump] = {}
        self.gate_jumps: list[Jump] = []
        if jumps:
            self._find_jumps(machinery, static)
        adjacency = np.ones((8, size), dtype=bool) & valid
        self.gates = self._label(self.gate_cell, adjacency & self.gate_cell[dest], dest, self.gate_of,
                                 as_region=False)
        self._dest = dest
        self._valid = valid
        self._cache: dict[tuple, tuple[dict[int, set[int]], dict[int, set[int]]]] = {}
        self._moves: dict[tuple, dict[int, list[int]]] = {}

    def _find_jumps(self, machinery: Machinery, static: np.ndarray) -> None:
        dg, grid = self.doom_grid, self.grid
        region_of = self.region_of
        def between_regions(a: int, b: int):
            ra, rb = int(region_of[a]), int(region_of[b])
            return (ra, rb) if ra >= 0 and rb >= 0 and ra != rb else None

        known = {(a, b) for a, links in self.static_links.items() for b in links}
        heights = dg._heights
        for jump in find_jumps(machinery.map, grid, self.free, self.body, dg.centre_sector,
                               heights["live"], heights["live_ceiling"], dg.floors, dg.ceilings,
                               takeoff_mask=static, pair_of=between_regions, known=known):
            a, b = between_regions(jump.takeoff, jump.landing)
            self.static_links[a].add(b)
            self.jump_links[(a, b)] = jump
        for sector in sorted(machinery.moved_sectors()):
            floors_at = {f for line in machinery.movers[sector]
                         for f, _ in machinery.mechanisms[line].heights.get(sector, ())}
            touching = np.zeros(grid.size, dtype=bool)
            touching[dg.inc_cell[dg.inc_sector == sector]] = True
            takeoff = touching & self.gate_cell
            for floor in sorted(floors_at - {float(machinery.floors[sector])}):
                floors = dg.floors.copy()
                floors[sector] = floor
                cell_floor = dg._cell_extreme(floors, True)
                into_region = lambda a, b: int(region_of[b]) if region_of[b] >= 0 else None  # noqa: E731
                self.gate_jumps += find_jumps(machinery.map, grid, self.free, self.body,
                                              dg.centre_sector, cell_floor,
                                              heights["live_ceiling"], floors, dg.ceilings,
                                              takeoff_mask=takeoff, needs=((sector, floor),),
                                              pair_of=into_region)

    # ----- labelling ---------------------------------------------------------------------------

    def _label(self, mask, moves, dest, out, as_region: bool):
        pieces = []
        for seed in np.flatnonzero(mask):
            if out[seed] >= 0:
                continue
            label = len(pieces)
            out[seed] = label
            queue, members = deque([seed]), [seed]
            while queue:
                c = queue.popleft()
                for d in range(8):
                    if moves[d, c]:
                        n = dest[d, c]
                        if out[n] < 0 and mask[n]:
                            out[n] = label
                            queue.append(n)
                            members.append(n)
            cells = np.array(sorted(members), dtype=np.int64)
            if as_region:
                xs = self.grid.origin[0] + (cells % self.grid.nx + 0.5) * self.grid.cell
                ys = self.grid.origin[1] + (cells // self.grid.nx + 0.5) * self.grid.cell
                pieces.append(Region(label, cells, (float(xs.mean()), float(ys.mean())),
                                     float(cells.size * self.grid.cell ** 2)))
            else:
                sectors = set()
                for c in cells:
                    sectors.update(int(s) for s in self.doom_grid.sectors_of(int(c)))
                pieces.append(Gate(label, cells, tuple(sorted(sectors)), {}))
        if not as_region:
            for gate in pieces:
                border: dict[int, set[int]] = {}
                for c in gate.cells:
                    for d in range(8):
                        n = int(dest[d, c])
                        r = int(self.region_of[n])
                        if r >= 0:
                            border.setdefault(r, set()).add(n)
                gate.border = {r: np.array(sorted(v), dtype=np.int64) for r, v in border.items()}
        return pieces

    # ----- places ------------------------------------------------------------------------------

    def place_of(self, flat: int) -> tuple[str, int] | None:
        """('region', r) or ('gate', g) for a free cell; None for a cell the body cannot stand in."""
        if self.region_of[flat] >= 0:
            return ("region", int(self.region_of[flat]))
        if self.gate_of[flat] >= 0:
            return ("gate", int(self.gate_of[flat]))
        return None

    def nearest_free(self, x: float, y: float, within: int = 3) -> list[int]:
        """Free cells around a point, nearest first, up to `within` cells away."""
        cell = self.grid.cell_of(x, y)
        if cell is None:
            return []
        found = []
        for dy in range(-within, within + 1):
            for dx in range(-within, within + 1):
                ix, iy = cell.ix + dx, cell.iy + dy
                if 0 <= ix < self.grid.nx and 0 <= iy < self.grid.ny and self.free[iy * self.grid.nx + ix]:
                    cx, cy = self.grid.centre(iy * self.grid.nx + ix)
                    found.append(((cx - x) ** 2 + (cy - y) ** 2, iy * self.grid.nx + ix))
        return [flat for _, flat in sorted(found)]

    # ----- gates under available heights ------------------------------------------------------

    def gate_links(self, gate: Gate, available: dict[int, Heights]):
        """What `gate` joins when each of its sectors can be at the given heights (the start heights
        are always available): (region → regions reached through it, region → gate cells reached)."""
        key = (gate.index, tuple((s, available.get(s, ())) for s in gate.sectors))
        hit = self._cache.get(key)
        if hit is not None:
            return hit
        result = self._gate_links(gate, available)
        self._cache[key] = result
        return result

    def _gate_links(self, gate: Gate, available: dict[int, Heights]):
        dg, m = self.doom_grid, self.machinery
        local = np.concatenate([gate.cells, *gate.border.values()]) if gate.border else gate.cells
        local = np.unique(local)
        index = {int(c): i for i, c in enumerate(local)}
        options = {s: tuple(dict.fromkeys([(float(m.floors[s]), float(m.ceilings[s])),
                                           *available.get(s, ())]))
                   for s in gate.sectors}
        # Per cell: the highest floor and lowest ceiling of the sectors it touches that no line
        # moves, and the moved sectors it touches (whose heights the move's test tries in turn).
        static_floor = np.full(local.size, -np.inf)
        static_ceiling = np.full(local.size, np.inf)
        moving: list[tuple[int, ...]] = []
        for i, c in enumerate(local):
            touched = [int(t) for t in dg.sectors_of(int(c))]
            fixed = [t for t in touched if t not in options]
            if fixed:
                static_floor[i] = float(m.floors[fixed].max())
                static_ceiling[i] = float(m.ceilings[fixed].min())
            elif not touched:
                static_floor[i] = np.nan  # touches no sector: never walkable
            moving.append(tuple(t for t in touched if t in options))
        moves: set[tuple[int, int]] = set()
        seen_shapes: dict[tuple, bool] = {}
        for a, c in enumerate(local):
            if not self.gate_cell[c] and not any(self.gate_cell[self._dest[d, c]] for d in range(8)):
                continue
            for d, (dx, dy) in enumerate(DIRECTIONS):
                if not self._valid[d, c]:
                    continue
                n = int(self._dest[d, c])
                b = index.get(n)
                if b is None or not self.free[n]:
                    continue
                if not (self.gate_cell[c] or self.gate_cell[n]):
                    continue
                sides: tuple[int, ...] = ()
                if dx and dy:
                    side_cells = (int(c + dx), int(c + dy * self.grid.nx))
                    if not all(s in index and self.free[s] for s in side_cells):
                        continue
                    sides = tuple(index[s] for s in side_cells)
                # moves between cells with the same heights and moved sectors fit alike: once each
                shape = tuple((static_floor[i], static_ceiling[i], moving[i]) for i in (a, b, *sides))
                fits = seen_shapes.get(shape)
                if fits is None:
                    fits = seen_shapes[shape] = self._fits_some_heights(
                        a, b, sides, static_floor, static_ceiling, moving, options)
                if fits:
                    moves.add((int(c), n))
        out_of: dict[int, list[int]] = {}
        for a, b in moves:
            out_of.setdefault(a, []).append(b)
        self._moves[(gate.index, tuple((s, available.get(s, ())) for s in gate.sectors))] = out_of
        links: dict[int, set[int]] = {}
        cells_reached: dict[int, set[int]] = {}
        for region, seeds in gate.border.items():
            seen = set(int(s) for s in seeds)
            queue = deque(seen)
            while queue:
                c = queue.popleft()
                for n in out_of.get(c, ()):
                    if n not in seen:
                        seen.add(n)
                        if self.gate_cell[n]:
                            queue.append(n)
            links[region] = {int(self.region_of[c]) for c in seen
                             if self.region_of[c] >= 0 and self.region_of[c] != region}
            cells_reached[region] = {c for c in seen if self.gate_cell[c]}
        return links, cells_reached

    def _fits_some_heights(self, a, b, sides, static_floor, static_ceiling, moving, options) -> bool:
        """Whether the move a→b (and, for a diagonal, a→each side cell) fits with each moved sector
        the cells touch at one of its available heights: every combination of those sectors'
        heights is tried (one height per sector, shared by the cells that touch it), so a lift
        low beside a floor still at its start height counts, whichever order they moved in."""
        cells = (a, b, *sides)
        sectors = sorted({s for i in cells for s in moving[i]})
        for combo in itertools.product(*(options[s] for s in sectors)):
            at = dict(zip(sectors, combo))
            floors, ceilings = {}, {}
            for i in cells:
                floors[i] = max([static_floor[i], *(at[s][0] for s in moving[i])])
                ceilings[i] = min([static_ceiling[i], *(at[s][1] for s in moving[i])])
            if all(self._fits(floors, ceilings, a, other) for other in (b, *sides)):
                return True
        return False

    def _fits(self, floors, ceilings, a, b) -> bool:
        body = self.body
        if not (np.isfinite(floors[a]) and np.isfinite(floors[b])):
            return False
        return (floors[b] - floors[a] <= body.climb
                and ceilings[b] - max(floors[a], floors[b]) >= body.height)

    def regions_from(self, gate: Gate, start: int, available: dict[int, Heights]) -> set[int]:
        """The regions reached from one gate cell (a teleporter's landing, the start) through its gate."""
        self.gate_links(gate, available)
        out_of = self._moves[(gate.index, tuple((s, available.get(s, ())) for s in gate.sectors))]
        seen, queue, regions = {start}, deque([start]), set()
        while queue:
            c = queue.popleft()
            for n in out_of.get(c, ()):
                if n in seen:
                    continue
                seen.add(n)
                if self.region_of[n] >= 0:
                    regions.add(int(self.region_of[n]))
                else:
                    queue.append(n)
        return regions
