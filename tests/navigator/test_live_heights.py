"""Live sector heights are re-derived incrementally: only the cells touching the sectors that moved,
with the same heights and edges a derivation of the whole grid gives."""

from __future__ import annotations

import numpy as np

from vdsg.doom.doors import analyse
from vdsg.doom.grid import DoomGrid, doom_body


def test_incremental_heights_equal_a_whole_derivation(e1m1):
    dg = DoomGrid(e1m1, analyse(e1m1, 3), doom_body(), 3)
    rng = np.random.default_rng(7)
    moved_any = False
    for _ in range(12):
        sectors = rng.choice(dg.sector_count, size=4, replace=False)
        heights = [(int(s), float(dg.floors[s] + rng.choice([-32.0, 0.0, 24.0, 64.0])),
                    float(dg.ceilings[s] + rng.choice([-72.0, 0.0, 40.0]))) for s in sectors]
        moved_any |= dg.update_heights(heights)
        whole = dg._cell_heights()
        for name, values in whole.items():
            assert np.array_equal(dg._heights[name], values), name
        edges, costs = dg.grid.edges.copy(), dg.grid.edge_cost.copy()
        assert not dg._derive(np.arange(dg.grid.size))  # a whole derivation changes no edge
        assert np.array_equal(dg.grid.edges, edges) and np.array_equal(dg.grid.edge_cost, costs)
    assert moved_any


def test_heights_of_unknown_sectors_are_ignored(e1m1):
    dg = DoomGrid(e1m1, analyse(e1m1, 3), doom_body(), 3)
    assert not dg.update_heights([(-1, 500.0, 600.0), (dg.sector_count, 500.0, 600.0)])
    assert not dg.update_heights([])
