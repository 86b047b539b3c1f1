"""The targets a DOOM route can go to: the exit lines, the keys on the map, wanted pickups.

Each becomes a `route.Target` whose cells are where the body must stand: in front of an exit
switch within the use range, across an exit line, or close enough to an item to take it (per
axis, as the engine overlaps boxes, and at a height the engine allows).
"""

from __future__ import annotations

import numpy as np

from vdsg.doom.grid import DoomGrid
from vdsg.doom.doors import Features, stand_place
from vdsg.navigator.pickups import Pickup
from vdsg.navigator.route import Target

ITEM_BELOW_FEET = 8.0  # an item lower than the feet by more than this is not taken (P_TouchSpecialThing)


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
    most `height` above the feet and at most ITEM_BELOW_FEET below them."""
    grid, body = dg.grid, dg.body
    reach = body.pickup_reach
    gx, gy = np.meshgrid(grid.centres_x(), grid.centres_y())
    near = (np.abs(gx - x) <= reach) & (np.abs(gy - y) <= reach) & grid.free
    flat = np.flatnonzero(near.reshape(-1))
    sector = dg.sector_at(x, y)
    if sector is None:
        return flat
    rise = dg.floors[sector] - np.array([dg.floor_of(int(c)) for c in flat])
    return flat[(rise <= body.height) & (rise >= -ITEM_BELOW_FEET)]
