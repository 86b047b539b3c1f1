"""What lies just ahead on a Wolfenstein route: the waypoint, and the door to deal with first.

The path is string-pulled, never past a door that is not open (a Wolf door is solid until fully
open). While such a door is further on, the pilot steers for the tile in front of it; once the
route's next step *is* the door, the pilot is at it: it turns to face the door (USE acts only on
the facing tile), presses USE once while it is shut, and holds still while it opens (64 tics).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Mapping

import numpy as np

from vdsg.wolf.engine.detail import DoorInfo
from vdsg.navigator.sightline import walkable_lines
from vdsg.wolf.grid import WolfGrid
from vdsg.wolf.use import SHUT, facing_tile

BESIDE_DOOR_TILES = 1.5  # from the door's centre: the far edge of the tile in front of it


@dataclass(frozen=True)
class Ahead:
    """The waypoint and what the pilot is doing to reach it.

    mode: "walk", "arrive" (at the target: look at it), or at a door the next step enters:
    "door-turn" (shut, not faced yet), "door-open" (shut and faced: USE), "door-wait" (opening).
    """

    waypoint: tuple[float, float]
    index: int  # index into the path of the cell the waypoint belongs to
    mode: str
    wait: bool
    door: DoorInfo | None = None

    @property
    def at_door(self) -> bool:
        return self.mode.startswith("door-")


def first_shut_door(wg: WolfGrid, doors: Mapping[int, DoorInfo], path: list[int]) -> int | None:
    """Index (≥ 1) of the first path cell holding a door that is not fully open, or None."""
    for i in range(1, len(path)):
        cell = wg.door_at(path[i])
        if cell is not None and not doors[cell.id].passable:
            return i
    return None


def look_ahead(wg: WolfGrid, doors: Mapping[int, DoorInfo], edges: np.ndarray, path: list[int],
               pose: tuple[float, float], tile: tuple[int, int], angle_deg: float) -> Ahead:
    """`edges`: the planner's passable edges; `tile`, `angle_deg`: the pilot's, as USE reads them."""
    grid = wg.grid
    if len(path) <= 1:
        return Ahead(pose, 0, "arrive", False)
    shut = first_shut_door(wg, doors, path)
    if shut == 1:
        return _at_door(wg, doors, path, 1, tile, angle_deg)
    if shut == 2 and _opening_beside(wg, doors, path[2], pose):
        return _at_door(wg, doors, path, 2, tile, angle_deg)
    stop = None if shut is None else shut - 1  # the tile in front of the door
    index = max(pull_body(wg, edges, pose, path, stop), 1)
    return Ahead(grid.centre(path[index]), index, "walk", False)


def pull_body(wg: WolfGrid, edges: np.ndarray, pose: tuple[float, float], path: list[int],
              stop_at: int | None = None) -> int:
    """Index of the farthest path cell the player's box can slide to in a straight line, never
    beyond `stop_at`: the centre line and the two lines the box's outermost corners sweep must
    all be walkable (a one-tile door or corridor is passed only close to its middle line, where a
    point-sized line would let the box catch the wall beside it and stall)."""
    grid = wg.grid
    last = len(path) - 1 if stop_at is None else min(stop_at, len(path) - 1)
    if last <= 0:
        return 0
    ends = np.array([grid.centre(c) for c in path[1:last + 1]])
    start = np.asarray(pose, dtype=np.float64)
    normal = np.stack([start[1] - ends[:, 1], ends[:, 0] - start[0]], axis=1)  # left of the motion
    corner = np.sign(normal) * wg.body.radius * (1 - 1e-6)  # the box corner farthest to the left
    ok = walkable_lines(grid, edges, start, ends)
    for side in (1.0, -1.0):
        ok &= walkable_lines(grid, edges, start + side * corner, ends + side * corner)
    blocked = np.flatnonzero(~ok)
    return int(last if blocked.size == 0 else blocked[0])  # ok[i] is path[i + 1]


def _opening_beside(wg: WolfGrid, doors: Mapping[int, DoorInfo], cell: int, pose: tuple[float, float]) -> bool:
    """The door in `cell` is opening and the pilot is still beside it (within the tile in front of it,
    give or take a step: being nudged back a little while it opens is still waiting for it)."""
    door = doors[wg.door_at(cell).id]
    x, y = wg.grid.centre(cell)
    return door.state not in SHUT and max(abs(x - pose[0]), abs(y - pose[1])) <= BESIDE_DOOR_TILES


def _at_door(wg: WolfGrid, doors: Mapping[int, DoorInfo], path: list[int], i: int, tile: tuple[int, int],
             angle_deg: float) -> Ahead:
    """The pilot at the door in path[i] (i = 1: in front of it)."""
    door = doors[wg.door_at(path[i]).id]
    centre = wg.grid.centre(path[i])
    if door.state not in SHUT:
        return Ahead(centre, i, "door-wait", True, door)  # opening: hold still until it is open
    if facing_tile(tile, angle_deg) == tuple(door.tile):
        # Press USE walking into the shut door (it stops the pilot): nothing left to brake after.
        return Ahead(centre, i, "door-open", False, door)
    return Ahead(centre, i, "door-turn", False, door)
