"""Vectorised wavefront over a grid's directed edges: cost fields to a set of cells, or from one.

A bucket-queue Dijkstra with small integer edge costs (see grid.BASE_COST): every bucket window
is relaxed as one numpy batch over all eight directions, so the Python loop runs once per pair of
cost values, not once per cell. Fields are either *backward* (cost from every cell to the nearest
source: `step[c]` is the direction to move) or *forward* (cost from one source to every cell:
`step[c]` is the direction the cell was entered by).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vdsg.navigator.grid import BASE_COST

INF = np.iinfo(np.int32).max // 2
# Every edge costs at least WINDOW (penalties only add), so no cell settled in a window of that
# many cost values can improve another in the same window: a window is one batch.
WINDOW = min(BASE_COST)


@dataclass
class Field:
    """A cost field. `dist` in cost units (INF: unreached); `step` as described in the module."""

    dist: np.ndarray
    step: np.ndarray  # direction index 0..7 (meaningless where dist is 0 or INF)
    backward: bool
    stopped_at: int | None = None  # the cell that ended an early-stopping search
    limited: bool = False  # stopped at `until` plus the margin, so cells beyond are unknown

    def reached(self, index: int) -> bool:
        return bool(self.dist[index] < INF)


def backward_field(edges: np.ndarray, offsets: np.ndarray, sources: np.ndarray,
                   costs: np.ndarray | None = None, until: int | None = None,
                   margin: int = 0) -> Field:
    """Cost from every cell to the nearest of `sources` along directed `edges` (8, N).

    `costs` (8, N): the cost of each edge, by the cell it leaves (default BASE_COST). With `until`
    (a cell), the search stops `margin` cost units after that cell is settled, so a route from a
    nearby start costs a nearby search; cells further away stay INF.
    """
    return _search(edges, offsets, sources, costs, backward=True, goal=None, until=until,
                   margin=margin)


def forward_field(edges: np.ndarray, offsets: np.ndarray, source: int,
                  costs: np.ndarray | None = None, goal: np.ndarray | None = None) -> Field:
    """Cost from `source` to every cell; with `goal` (N bool), stop at the first goal cell settled."""
    return _search(edges, offsets, np.array([source]), costs, backward=False, goal=goal,
                   until=None, margin=0)


def repair_backward(old: Field, edges: np.ndarray, offsets: np.ndarray, costs: np.ndarray | None,
                    until: int | None = None, margin: int = 0) -> Field:
    """A backward field brought up to date after edges were only removed or made dearer.

    Such changes can only lengthen routes, so a cell whose old route still exists at the same
    cost keeps its value; only the cells whose route ran through a changed edge (the subtree of the
    field's route tree above it, found by pointer doubling) are searched again, from the unchanged
    cells around them. With `until`, as for `backward_field`.
    """
    n = edges.shape[1]
    costs = _costs(costs, n)
    reached = old.dist < INF
    moving = np.flatnonzero(reached & (old.dist > 0))
    step = old.step[moving].astype(np.int64)
    onward = moving + offsets[step]
    still = edges[step, moving] & (old.dist[moving] == costs[step, moving] + old.dist[onward])
    if still.all():
        return old
    # On the moving cells only (compact indices; index k stands for "a source"): a cell is
    # affected when some cell on its route is. Pointer doubling: after round r, hit[i] says
    # whether any of the first 2^r cells of i's route is affected.
    k = moving.size
    compact = np.full(n, k, dtype=np.int64)
    compact[moving] = np.arange(k)
    jump = np.append(compact[onward], k)
    hit = np.append(~still, False)
    while True:
        further = jump[jump]
        hit |= hit[jump]
        if np.array_equal(further, jump):
            break
        jump = further
    affected = np.zeros(n, dtype=bool)
    affected[moving[hit[:k]]] = True
    state = np.where(reached & ~affected, old.dist * 8 + old.step, INF * 8 + 7).astype(np.int64)
    lost = np.flatnonzero(affected)
    succ = lost[None, :] + offsets[:, None]
    inside = (succ >= 0) & (succ < n)
    succ = np.where(inside, succ, 0)
    seeding = edges[np.arange(8)[:, None], lost[None, :]] & inside & reached[succ] & ~affected[succ]
    seeds = np.unique(succ[seeding])
    buckets: dict[int, list[np.ndarray]] = {}
    seed_cost = state[seeds] >> 3
    for value in np.unique(seed_cost):
        buckets[int(value)] = [seeds[seed_cost == value]]
    start = int(seed_cost.min()) if seeds.size else 0
    return _run(edges, offsets, costs, True, state, buckets, start, None, until, margin)


def _costs(costs, n) -> np.ndarray:
    if costs is None:
        return np.broadcast_to(np.array(BASE_COST, dtype=np.int64)[:, None], (8, n))
    return costs


def _search(edges, offsets, sources, costs, backward, goal, until, margin) -> Field:
    n = edges.shape[1]
    # One int64 per cell: cost * 8 + direction, so a single minimum settles both at once.
    state = np.full(n, INF * 8 + 7, dtype=np.int64)
    sources = np.unique(np.asarray(sources, dtype=np.int64))
    state[sources] = 7  # cost 0; the direction of a source is meaningless
    return _run(edges, offsets, _costs(costs, n), backward, state, {0: [sources]}, 0, goal, until,
                margin)


def _run(edges, offsets, costs, backward, state, buckets, value, goal, until, margin) -> Field:
    """The bucket loop, from `value`, over `state` (cost * 8 + direction per cell)."""
    n = edges.shape[1]
    flat_edges = edges.reshape(-1)  # edge (d, c) at d * n + c
    flat_costs = np.ascontiguousarray(costs, dtype=np.int64).reshape(-1)
    row_start = (np.arange(8, dtype=np.int64) * n)[:, None]
    shift = offsets[:, None]
    stamp = np.zeros(n, dtype=np.int64)
    stopped_at, limit = None, None
    while buckets:
        chunks = []
        for v in range(value, value + WINDOW):
            chunks.extend(buckets.pop(v, ()))
        if not chunks:
            value = min(buckets) if buckets else value + WINDOW
            continue
        if limit is not None and value > limit:
            break
        front = chunks[0] if len(chunks) == 1 else np.concatenate(chunks)
        cost_front = state[front] >> 3
        front = front[(cost_front >= value) & (cost_front < value + WINDOW)]  # drop superseded
        if len(chunks) > 1 and front.size > 1:
            order = np.arange(front.size)
            stamp[front] = order
            front = front[stamp[front] == order]
        if front.size and goal is not None:
            hit = front[goal[front]]
            if hit.size:
                stopped_at = int(hit[np.argmin(state[hit])])
                break
        if until is not None and limit is None and state[until] >> 3 < value + WINDOW:
            limit = int(state[until] >> 3) + margin
        if front.size:
            _relax(front, backward, flat_edges, flat_costs, row_start, shift, n, state, buckets)
        value += WINDOW
    dist = state >> 3
    return Field(dist=np.where(dist >= INF, INF, dist), step=(state & 7).astype(np.int8),
                 backward=backward, stopped_at=stopped_at, limited=limit is not None)


def _relax(front, backward, flat_edges, flat_costs, row_start, shift, n, state, buckets) -> None:
    """One window: relax every edge into (backward) or out of (forward) the front cells."""
    if backward:
        # Predecessors p of a front cell f along d: p = f - offset[d], and edge (d, p) must exist.
        cand = front[None, :] - shift
        inside = (cand >= 0) & (cand < n)
        index = np.where(inside, cand + row_start, 0)
        ok = flat_edges[index] & inside
    else:
        cand = front[None, :] + shift
        index = front[None, :] + row_start
        ok = flat_edges[index]
    dirs, cols = np.nonzero(ok)
    if dirs.size == 0:
        return
    cells = cand[dirs, cols]
    cost = (state[front[cols]] >> 3) + flat_costs[index[dirs, cols]]
    key = cost * 8 + dirs
    better = key < state[cells]
    cells, key = cells[better], key[better]
    if cells.size == 0:
        return
    np.minimum.at(state, cells, key)
    won = state[cells] == key  # INVARIANT: one winner per cell (a key names its predecessor)
    cells, cost = cells[won], key[won] >> 3
    low = int(cost.min())
    counts = np.bincount(cost - low)
    for delta in np.flatnonzero(counts):
        members = cells if counts[delta] == cells.size else cells[cost == low + delta]
        buckets.setdefault(low + int(delta), []).append(members)


def path_from(field: Field, start: int, offsets: np.ndarray, max_cells: int | None = None) -> list[int]:
    """Cells from `start` down a backward field to a source (at most `max_cells` of them).

    Empty when `start` is not reached.
    """
    if not field.backward:
        raise ValueError("path_from needs a backward field")
    if not field.reached(start):
        return []
    path = [start]
    cell = start
    budget = max_cells if max_cells is not None else field.dist.size
    while field.dist[cell] > 0 and len(path) < budget:
        cell = int(cell + offsets[field.step[cell]])
        path.append(cell)
    return path


def path_to(field: Field, target: int, offsets: np.ndarray) -> list[int]:
    """Cells from the source of a forward field to `target` (empty if unreached)."""
    if field.backward:
        raise ValueError("path_to needs a forward field")
    if not field.reached(target):
        return []
    path = [target]
    cell = target
    while field.dist[cell] > 0:
        cell = int(cell - offsets[field.step[cell]])
        path.append(cell)
    path.reverse()
    return path
