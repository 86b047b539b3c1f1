"""How much of a DOOM map an episode saw: the explored share of the reachable area, from a record.

The reachable area is the open cells of the navigator's grid (the map source's, at the map's
starting heights) that a route reaches from the player's start with every key on the map. A cell
is explored when it lies within the navigator's visited radius of some decision's pose. The bench
reports the share for every DOOM episode; `benchmarks/episode_report.py` prints it per record.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Iterable, Mapping

import numpy as np

from vdsg.doom.mapsource import VISIT_RADIUS_CELLS, map_source
from vdsg.doom.wad import load_map
from vdsg.navigator.coverage import Coverage
from vdsg.navigator.grid import Grid, key_mask
from vdsg.navigator.wavefront import INF, forward_field


@lru_cache(maxsize=8)
def reachable_area(iwad: str, map_name: str, pwads: tuple[str, ...], skill: int) -> tuple[Grid, np.ndarray]:
    """The navigator's grid of the map and its (ny, nx) mask of cells reachable from the start."""
    doom_map = load_map(iwad, map_name, list(pwads))
    source = map_source(doom_map, skill)
    grid = source.grid
    start = doom_map.spawn_start()
    cell = grid.cell_of(start.x, start.y)
    if cell is None:
        return grid, np.zeros((grid.ny, grid.nx), dtype=bool)
    edges = grid.passable_edges(key_mask({k.colour for k in source.features.keys}))
    found = forward_field(edges, grid.offsets, grid.flat(cell), grid.edge_cost.reshape(8, -1))
    return grid, (found.dist < INF).reshape(grid.ny, grid.nx)


def explored_share(engine: Mapping, poses: Iterable[tuple[float, float]]) -> float | None:
    """The share (0..1) of the reachable area within the visited radius of the poses, for the map
    the record header's `engine` block names; None when the map reaches no cell."""
    grid, reach = reachable_area(str(engine["iwad"]), str(engine["map"]), tuple(engine.get("pwads") or ()),
                                 int(engine.get("skill", 3)))
    coverage = Coverage(grid, VISIT_RADIUS_CELLS * grid.cell)
    for x, y in poses:
        cell = grid.cell_of(x, y)
        if cell is not None:
            coverage.visit(cell.ix, cell.iy)
    total = int(reach.sum())
    return float((coverage.visited & reach).sum()) / total if total else None
