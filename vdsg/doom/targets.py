"""The targets a DOOM route can go to: the exit lines, the keys on the map, wanted pickups.

Each becomes a `route.Target` whose cells are where the body must stand: in front of an exit
switch within the use range, across an exit line, or close enough to an item to take it (per
axis, as the engine overlaps boxes, and at a height the engine allows).
"""

from __future__ import annotations

import math

import numpy as np

from vdsg.doom.grid import DOOM_ITEM_RADIUS, DoomGrid
from vdsg.doom.doors import Features, stand_place
from vdsg.navigator.pickups import Pickup
from vdsg.navigator.route import Target

ITEM_BELOW_FEET = 8.0  # an item lower than the feet by more than this is not taken
ITEM_RADIUS = DOOM_ITEM_RADIUS  # an item's box: its half side (every key and pickup DOOM defines)
BOX_MARGIN = 2.0  # boxes that overlap by less than this are not counted as touching


def exit_targets(dg: DoomGrid, features: Features) -> list[Target]:
    """Normal exits first, then secret ones; shot exits are skipped (the route does not aim)."""
    targets = []
    for ex in sorted(features.exits, key=lambda e: e.secret):
        if ex.trigger == "shoot":
            continue
        line = dg.map.linedefs[ex.line]
        place = stand_place(dg.grid, line, dg.body, ex.trigger)
        cells = np.array([dg.grid.flat(c) for c in place.cells], dtype=np.int64)
        words = "the exit switch" if ex.trigger == "switch" else "the exit line"
        if ex.secret:
            words = words.replace("exit", "secret exit")
        targets.append(Target("exit", ("exit", ex.line), cells, words, line.midpoint,
                              aim=line.midpoint if ex.trigger == "switch" else None, payload=place))
    return targets


def key_targets(dg: DoomGrid, features: Features) -> dict[str, Target]:
    """One target per key colour on the map (the first key of that colour)."""
    targets: dict[str, Target] = {}
    for key in features.keys:
        if key.colour not in targets:
            targets[key.colour] = Target("key", ("key", key.colour, key.thing),
                                         cells_to_take(dg, key.x, key.y), f"the {key.colour} key",
                                         (key.x, key.y), payload=key)
    return targets


def pickup_target(dg: DoomGrid, pickup: Pickup) -> Target:
    """A wanted pickup; its cache key includes its cell, so a moved item gets a new route."""
    cell = dg.grid.cell_of(pickup.x, pickup.y)
    where = dg.grid.flat(cell) if cell is not None else -1
    return Target("pickup", ("pickup", pickup.id, where), cells_to_take(dg, pickup.x, pickup.y),
                  f"the {pickup.name}", (pickup.x, pickup.y), payload=pickup)


def cells_to_take(dg: DoomGrid, x: float, y: float) -> np.ndarray:
    """Free cells from which the body takes an item at (x, y): within reach per axis, the item at
    most `height` above the feet and at most ITEM_BELOW_FEET below them; and, for an item on a
    ledge too high to step onto (but not above the body's head), the cells from which walking
    straight at it brings the body's box over the item's before the ledge stops it
    (`ledge_cells`)."""
    grid, body = dg.grid, dg.body
    flat = free_cells_within(grid, x, y, body.pickup_reach)
    sector = dg.sector_at(x, y)
    if sector is None:
        return flat
    rise = dg.floors[sector] - np.array([dg.floor_of(int(c)) for c in flat])
    taken = flat[(rise <= body.height) & (rise >= -ITEM_BELOW_FEET)]
    ledge = ledge_cells(dg, x, y, float(dg.floors[sector]))
    return np.concatenate([taken, ledge[~np.isin(ledge, taken)]]) if ledge.size else taken


def free_cells_within(grid, x: float, y: float, half: float) -> np.ndarray:
    """The free cells whose centre is at most `half` from (x, y) on each axis, in flat order (row
    by row): only the window's rows and columns are looked at, not the whole grid."""
    xs, ys = grid.centres_x(), grid.centres_y()
    cols = np.flatnonzero(np.abs(xs - x) <= half)
    rows = np.flatnonzero(np.abs(ys - y) <= half)
    if not cols.size or not rows.size:
        return np.zeros(0, dtype=np.int64)
    window = grid.free[rows[0]:rows[-1] + 1, cols[0]:cols[-1] + 1]
    r, c = np.nonzero(window)
    return ((r + rows[0]) * grid.nx + (c + cols[0])).astype(np.int64)


def ledge_cells(dg: DoomGrid, x: float, y: float, item_floor: float) -> np.ndarray:
    """Free cells below a ledge holding an item at (x, y) (its floor `item_floor` more than a step
    and at most the body's height above theirs) from which a straight walk at the item stops
    against the ledge with the boxes overlapping: the engine hands an item over when the boxes
    overlap per axis (the two radii) and the item is within the body's height above the feet,
    whether or not the body can stand where the item is."""
    grid, body = dg.grid, dg.body
    touch = body.radius + ITEM_RADIUS - BOX_MARGIN
    window = touch + grid.cell
    flat = free_cells_within(grid, x, y, window)
    if not flat.size:
        return flat
    floors = np.array([dg.floor_of(int(c)) for c in flat])
    rise = item_floor - floors
    below = (rise > body.climb) & (rise <= body.height)
    flat, floors = flat[below], floors[below]
    if not flat.size:
        return flat
    walls = _stopping_lines(dg, x, y, window + body.radius)
    out = []
    for cell, floor in zip(flat.tolist(), floors.tolist()):
        sx, sy = grid.centre(cell)
        qx, qy = _stop_point(sx, sy, x, y, walls(floor), body.radius)
        if abs(qx - x) < touch and abs(qy - y) < touch:
            out.append(cell)
    return np.array(out, dtype=np.int64)


def _stopping_lines(dg: DoomGrid, x: float, y: float, within: float):
    """A function of the walker's floor: the lines near (x, y) that stop a body standing at that
    floor (one-sided or impassable lines, and two-sided ones with a side it cannot step up to or
    fit under), as an (N, 4) array."""
    body, seg = dg.body, dg.segments
    near = ((np.minimum(seg[:, 0], seg[:, 2]) - within <= x) & (x <= np.maximum(seg[:, 0], seg[:, 2]) + within)
            & (np.minimum(seg[:, 1], seg[:, 3]) - within <= y) & (y <= np.maximum(seg[:, 1], seg[:, 3]) + within))
    lines = [dg.map.linedefs[i] for i in np.flatnonzero(near)]

    def stopping(floor: float) -> np.ndarray:
        rows = []
        for ln in lines:
            solid = not ln.two_sided or ln.impassable or ln.front is None or ln.back is None
            if not solid:
                sides = (ln.front, ln.back)
                solid = any(dg.floors[s] - floor > body.climb
                            or dg.ceilings[s] - max(floor, dg.floors[s]) < body.height for s in sides)
            if solid:
                rows.append((*ln.v1, *ln.v2))
        return np.array(rows, dtype=np.float64).reshape(-1, 4)
    return stopping


def _stop_point(sx: float, sy: float, x: float, y: float, walls: np.ndarray, radius: float,
                step: float = 1.0) -> tuple[float, float]:
    """Where a body of `radius` walking straight from (sx, sy) toward (x, y) stops: the last point,
    `step` by `step`, farther than its radius from every line in `walls` (or the goal itself)."""
    length = math.hypot(x - sx, y - sy)
    if length == 0.0 or not walls.size:
        return x, y
    t = np.arange(0.0, length + step, step) / length
    t = np.minimum(t, 1.0)
    px, py = sx + t * (x - sx), sy + t * (y - sy)
    x1, y1, x2, y2 = (walls[:, i][None, :] for i in range(4))
    dx, dy = x2 - x1, y2 - y1
    length2 = np.maximum(dx * dx + dy * dy, 1e-9)
    u = np.clip(((px[:, None] - x1) * dx + (py[:, None] - y1) * dy) / length2, 0.0, 1.0)
    clear = np.hypot(px[:, None] - (x1 + u * dx), py[:, None] - (y1 + u * dy)).min(axis=1) >= radius
    # The start is where the body stands: only a point past it that comes within the radius stops it.
    blocked = np.flatnonzero(~clear[1:])
    last = int(blocked[0]) if blocked.size else len(t) - 1
    return float(px[last]), float(py[last])
