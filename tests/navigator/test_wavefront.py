"""The vectorised wavefront against a plain heap Dijkstra on random grids, and its early stops."""

from __future__ import annotations

import heapq

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from vdsg.navigator.grid import BASE_COST, Grid
from vdsg.navigator.wavefront import INF, backward_field, forward_field, path_from, path_to


def random_grid(seed: int, size: int = 14, density: float = 0.7) -> tuple[Grid, np.ndarray]:
    rng = np.random.default_rng(seed)
    grid = Grid((0.0, 0.0), 16.0, (size, size))
    grid.free[1:-1, 1:-1] = rng.random((size - 2, size - 2)) < density
    grid.edges[:] = rng.random(grid.edges.shape) < density  # directed: one-way edges abound
    grid.edge_cost[:] += rng.integers(0, 4, grid.edge_cost.shape) * (rng.random(grid.edge_cost.shape) < 0.2)
    grid.seal_border()
    return grid, grid.edge_cost.reshape(8, -1)


def dijkstra(edges, costs, offsets, source, backward):
    n = edges.shape[1]
    dist = np.full(n, INF, dtype=np.int64)
    dist[source] = 0
    heap = [(0, source)]
    while heap:
        d, c = heapq.heappop(heap)
        if d > dist[c]:
            continue
        for k in range(8):
            if backward:
                p = c - offsets[k]
                if 0 <= p < n and edges[k, p] and d + costs[k, p] < dist[p]:
                    dist[p] = d + costs[k, p]
                    heapq.heappush(heap, (dist[p], p))
            elif edges[k, c]:
                m = c + offsets[k]
                if d + costs[k, c] < dist[m]:
                    dist[m] = d + costs[k, c]
                    heapq.heappush(heap, (dist[m], m))
    return dist


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), backward=st.booleans())
def test_the_wavefront_equals_dijkstra(seed, backward):
    grid, costs = random_grid(seed)
    edges = grid.passable_edges(0)
    open_cells = np.flatnonzero(grid.open_cells(0))
    source = int(open_cells[seed % open_cells.size])
    expected = dijkstra(edges, costs, grid.offsets, source, backward)
    field = (backward_field(edges, grid.offsets, np.array([source]), costs) if backward
             else forward_field(edges, grid.offsets, source, costs))
    assert np.array_equal(field.dist, expected)


@settings(max_examples=25, deadline=None)
@given(seed=st.integers(0, 10_000))
def test_paths_follow_edges_and_add_up_to_the_cost(seed):
    grid, costs = random_grid(seed)
    edges = grid.passable_edges(0)
    open_cells = np.flatnonzero(grid.open_cells(0))
    target = int(open_cells[0])
    field = backward_field(edges, grid.offsets, np.array([target]), costs)
    for start in open_cells[::3]:
        path = path_from(field, int(start), grid.offsets)
        if not field.reached(int(start)):
            assert path == []
            continue
        total = 0
        for a, b in zip(path, path[1:]):
            d = list(grid.offsets).index(b - a)
            assert edges[d, a]
            total += costs[d, a]
        assert path[-1] == target and total == field.dist[int(start)]


def test_a_forward_search_stops_at_the_nearest_goal():
    grid = Grid((0.0, 0.0), 16.0, (10, 30))
    grid.free[1:-1, 1:-1] = True
    grid.edges[:] = True
    grid.seal_border()
    edges = grid.passable_edges(0)
    start = grid.flat(grid.cell_of(24, 72))
    goal = np.zeros(grid.size, dtype=bool)
    near, far = grid.flat(grid.cell_of(24 + 16 * 5, 72)), grid.flat(grid.cell_of(24 + 16 * 20, 72))
    goal[[near, far]] = True
    field = forward_field(edges, grid.offsets, start, goal=goal)
    assert field.stopped_at == near and field.dist[near] == 5 * BASE_COST[0]
    assert not field.reached(far)  # it stopped before getting there
    path = path_to(field, near, grid.offsets)
    assert path[0] == start and path[-1] == near and len(path) == 6


def test_a_bounded_backward_search_covers_the_start_and_a_margin_only():
    grid = Grid((0.0, 0.0), 16.0, (6, 60))
    grid.free[1:-1, 1:-1] = True
    grid.edges[:] = True
    grid.seal_border()
    edges = grid.passable_edges(0)
    target = grid.flat(grid.cell_of(24, 40))
    start = grid.flat(grid.cell_of(24 + 16 * 10, 40))
    field = backward_field(edges, grid.offsets, np.array([target]), until=start, margin=8)
    assert field.reached(start) and field.dist[start] == 20
    assert not field.reached(grid.flat(grid.cell_of(24 + 16 * 40, 40)))


@settings(max_examples=40, deadline=None)
@given(seed=st.integers(0, 10_000), cuts=st.integers(1, 12))
def test_a_repaired_field_equals_a_fresh_search_after_tightening(seed, cuts):
    from vdsg.navigator.wavefront import repair_backward

    grid, costs = random_grid(seed, density=0.8)
    open_cells = np.flatnonzero(grid.open_cells(0))
    target = np.array([int(open_cells[seed % open_cells.size])])
    old = backward_field(grid.passable_edges(0), grid.offsets, target, costs)
    rng = np.random.default_rng(seed + 1)
    # Tighten only: close some cells (a learned block) and make some edges dearer.
    closing = [grid.unflat(int(c)) for c in rng.choice(open_cells, size=min(cuts, open_cells.size))
               if int(c) != int(target[0])]
    grid.learn_blocked(closing)
    grid.edge_cost[:] += (rng.random(grid.edge_cost.shape) < 0.05) * 5
    grid.touch(loosened=False)
    costs = grid.edge_cost.reshape(8, -1)
    edges = grid.passable_edges(0)
    fresh = backward_field(edges, grid.offsets, target, costs)
    repaired = repair_backward(old, edges, grid.offsets, costs)
    open_now = grid.open_cells(0)
    assert np.array_equal(np.where(open_now, repaired.dist, INF), np.where(open_now, fresh.dist, INF))


def test_a_second_goal_no_cell_of_which_was_reached_is_answered_without_searching_again():
    from vdsg.navigator.route import Router
    grid = Grid((0.0, 0.0), 16.0, (10, 30))
    grid.free[1:-1, 1:13] = True  # a room; the cells east of it are walled off
    grid.free[1:-1, 15:-1] = True
    grid.edges[:] = True
    grid.seal_border()
    router = Router(grid)
    start = grid.flat(grid.cell_of(24, 72))
    walled = np.zeros(grid.size, dtype=bool)
    walled[grid.flat(grid.cell_of(24 + 16 * 20, 72))] = True
    assert router.nearest(start, walled, 0) is None and router.searches == 1
    reached = router.last_reached
    other = np.zeros(grid.size, dtype=bool)
    other[grid.flat(grid.cell_of(24 + 16 * 18, 40))] = True
    assert router.nearest(start, other, 0) is None and router.searches == 1  # answered from the first
    assert router.last_reached == reached
    inside = np.zeros(grid.size, dtype=bool)
    inside[grid.flat(grid.cell_of(24 + 16 * 5, 72))] = True
    assert router.nearest(start, inside, 0)[0] == int(np.flatnonzero(inside)[0]) and router.searches == 2
    grid.touch()  # the grid changed: searched again
    assert router.nearest(start, other, 0) is None and router.searches == 3
