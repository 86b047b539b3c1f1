"""What lies just ahead on a DOOM route: the waypoint to steer for, and any door or lift to deal with.

The path is string-pulled up to the first move that does not hold with the sectors as they stand
(a closed door, a lift away): the pilot must stop and act there. If the next few moves are not walkable with the sectors as they stand now, the reason is a closed
door (steer at its line, so that facing the waypoint is facing the door, and USE it), a lift that
is up (steer at its switch and USE it, or wait for it), or a lift carrying the pilot (wait).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vdsg.doom.grid import DoomGrid
from vdsg.doom.doors import Door, Features, Lift, on_front_side
from vdsg.navigator.sightline import pull_string

LOOK_CELLS = 6  # how many moves ahead a door or lift is dealt with (6 cells: past the use range)


@dataclass(frozen=True)
class Ahead:
    """The waypoint and what the pilot is doing to reach it."""

    waypoint: tuple[float, float]
    index: int  # index into the path of the cell the waypoint belongs to
    mode: str  # "walk", "door", "lift-call", "lift-board", "lift-ride", "lift-wait", "arrive"
    wait: bool
    door: Door | None = None
    lift: Lift | None = None
    rising: bool = False  # the door ahead is opening
    beyond: int | None = None  # the path cell past the move that does not hold now (flat)
    mechanism_cells: tuple[int, ...] = ()  # a lift waited for from off it: the cells touching it
    # A door whose own use lines all face away from the pilot (a line is used from its front side
    # only): the cells touching it, for the navigator to learn blocked from this side.
    shut_cells: tuple[int, ...] = ()

    @property
    def holds_for(self) -> int | None:
        """The sector of the door or lift the pilot deals with (None: walking)."""
        thing = self.lift or self.door
        return None if thing is None else thing.sector


def look_ahead(dg: DoomGrid, features: Features, edges: np.ndarray, path: list[int],
               pose: tuple[float, float]) -> Ahead:
    grid = dg.grid
    if len(path) <= 1:
        return Ahead(pose, 0, "arrive", False)
    now = dg.walkable_now_along(path)
    blocked = np.flatnonzero(~now)
    first_blocked = int(blocked[0]) if blocked.size else None
    # Straight lines may run through open doors and standing lifts, never past a move that does
    # not hold right now: the pilot has to stop there and deal with it.
    index = max(pull_string(grid, edges, pose, path, first_blocked), 1)
    if first_blocked is not None and first_blocked < LOOK_CELLS:
        special = _deal_with(dg, features, path, first_blocked, pose)
        if special is not None:
            return special
    return Ahead(grid.centre(path[index]), index, "walk", False)


def _deal_with(dg: DoomGrid, features: Features, path: list[int], i: int,
               pose: tuple[float, float]) -> Ahead | None:
    grid = dg.grid
    here, there = path[i], path[i + 1]
    sectors = set(dg.sectors_of(there).tolist()) | set(dg.sectors_of(here).tolist())
    for sector in sorted(sectors):
        door = features.doors.get(sector)
        if door is not None and dg.ceilings[sector] - dg.floors[sector] < dg.body.height:
            # Rising or not, keep pressing toward it: the pilot passes the moment it is high enough.
            rising = bool(dg.ceilings[sector] > dg.previous_ceilings[sector])
            if door.opened_by == "use" and door.use_lines:
                lines = dg.map.linedefs
                own = [ln for ln in door.use_lines if sector in (lines[ln].front, lines[ln].back)]
                facing = [ln for ln in own if on_front_side(lines[ln], *pose)]
                if own and not facing and not rising:
                    touching = tuple(int(c) for c in dg.cells_touching((sector,)))
                    return Ahead(grid.centre(here), i, "door", False, door=door, shut_cells=touching)
                aim = _nearest_point_on_lines(dg, facing or door.use_lines, grid.centre(there))
                return Ahead(aim, i + 1, "door", False, door=door, rising=rising)
            return Ahead(grid.centre(there), i + 1, "door", False, door=door, rising=rising)
    lifts = [features.lifts[s] for s in sorted(sectors) if s in features.lifts]
    if not lifts:
        return None
    lift = lifts[0]
    floor = dg.floors[lift.sector]
    moving = lift.low + 1.0 < floor < lift.high - 1.0 or floor != dg.previous_floors[lift.sector]
    # A lift resting at the top of its travel stays there until it is called: standing on it is
    # no ride (call it, or the wait bound gives the way up).
    resting_up = not moving and floor >= lift.high - 1.0
    on_lift = lift.sector in set(dg.sectors_of(path[0]).tolist())
    if on_lift and not resting_up:
        # Ride standing wholly on it where the path crosses such a cell: half on it, the pilot's
        # centre may stand on the floor beside it (which may hurt), and a step aside leaves it.
        aboard = _aboard(dg, path, i, lift)
        wholly_here = _wholly_on(dg, path[0], lift)
        crosses_wholly = aboard is not None and _wholly_on(dg, path[aboard], lift)
        if not wholly_here and not crosses_wholly:
            # The path crosses no cell wholly on it (it runs along its edge): while it rests at the
            # bottom, step onto the one nearest the way on beyond the ride.
            inside = _cells_wholly_on(dg, lift)
            if inside and not moving and floor <= lift.low + 1.0:
                best = min(inside, key=lambda c: math.dist(grid.centre(c), grid.centre(there)))
                return Ahead(grid.centre(best), 0, "lift-board", False, lift=lift)
        if wholly_here or (not crosses_wholly and _rideable(dg, path[0], lift)):
            return Ahead(pose, 0, "lift-ride", True, lift=lift, beyond=there)  # on it: it will carry the pilot
        # Half on it (under a ceiling too low for the top of its travel, the rising lift would meet
        # the pilot's head and go back down): step further onto it first.
        if aboard is not None:
            return Ahead(grid.centre(path[aboard]), aboard, "lift-board", False, lift=lift)
    if not on_lift and lift.sector in set(dg.sectors_of(here).tolist()) and i > 0:
        return Ahead(grid.centre(here), i, "lift-board", False, lift=lift)  # it is here: get on
    # A switch is used from its front side only: call the lift from a switch facing the pilot.
    facing_us = [ln for ln in lift.switch_lines if on_front_side(dg.map.linedefs[ln], *pose)]
    if facing_us and not moving:
        aim = _nearest_point_on_lines(dg, facing_us, pose)
        if math.hypot(aim[0] - pose[0], aim[1] - pose[1]) <= dg.body.use_range * 3:
            return Ahead(aim, i, "lift-call", False, lift=lift)
    touching = tuple(int(c) for c in dg.cells_touching((lift.sector,)))
    return Ahead(grid.centre(here), i, "lift-wait", True, lift=lift, beyond=there, mechanism_cells=touching)


def _wholly_on(dg: DoomGrid, cell: int, lift: Lift) -> bool:
    """Standing in `cell`, the body overlaps the lift's sector and no other."""
    return set(dg.sectors_of(cell).tolist()) == {lift.sector}


def _cells_wholly_on(dg: DoomGrid, lift: Lift) -> list[int]:
    """The free cells in which the body overlaps the lift's sector and no other."""
    return [int(c) for c in dg.cells_touching((lift.sector,)) if _wholly_on(dg, int(c), lift)]


def _aboard(dg: DoomGrid, path: list[int], i: int, lift: Lift) -> int | None:
    """The path's first cell up to `i` (after the pilot's) to ride the lift from: one wholly on it
    if the path crosses one, else the first on it that leaves the headroom (None: neither)."""
    on = [j for j in range(1, i + 1) if lift.sector in set(dg.sectors_of(path[j]).tolist())
          and _rideable(dg, path[j], lift)]
    return next((j for j in on if _wholly_on(dg, path[j], lift)), on[0] if on else None)


def _rideable(dg: DoomGrid, cell: int, lift: Lift) -> bool:
    """Standing in `cell`, the lift can carry the body to the top of its travel: every other sector
    the body overlaps there leaves headroom above the lift's high floor."""
    return all(s == lift.sector or dg.ceilings[s] >= lift.high + dg.body.height
               for s in dg.sectors_of(cell).tolist())


def _nearest_point_on_lines(dg: DoomGrid, lines, point: tuple[float, float]) -> tuple[float, float]:
    best, best_d = None, math.inf
    px, py = point
    for index in lines:
        (x1, y1), (x2, y2) = dg.map.linedefs[index].v1, dg.map.linedefs[index].v2
        dx, dy = x2 - x1, y2 - y1
        length2 = dx * dx + dy * dy or 1.0
        t = min(max(((px - x1) * dx + (py - y1) * dy) / length2, 0.05), 0.95)
        qx, qy = x1 + t * dx, y1 + t * dy
        d = math.hypot(qx - px, qy - py)
        if d < best_d:
            best, best_d = (qx, qy), d
    return best
