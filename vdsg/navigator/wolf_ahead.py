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

from vdsg.engines.wolf.detail import DoorInfo
from vdsg.navigator.sightline import pull_string
from vdsg.navigator.wolf_grid import WolfGrid
from vdsg.navigator.wolf_use import SHUT, facing_tile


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
        return _at_door(wg, doors, path, tile, angle_deg)
    stop = None if shut is None else shut - 1  # the tile in front of the door
    index = max(pull_string(grid, edges, pose, path, stop), 1)
    return Ahead(grid.centre(path[index]), index, "walk", False)


def _at_door(wg: WolfGrid, doors: Mapping[int, DoorInfo], path: list[int], tile: tuple[int, int],
             angle_deg: float) -> Ahead:
    cell = wg.door_at(path[1])
    door = doors[cell.id]
    centre = wg.grid.centre(path[1])
    if door.state not in SHUT:
        return Ahead(centre, 1, "door-wait", True, door)  # opening: hold still until it is open
    if facing_tile(tile, angle_deg) == tuple(door.tile):
        # Press USE walking into the shut door (it stops the pilot): nothing left to brake after.
        return Ahead(centre, 1, "door-open", False, door)
    return Ahead(centre, 1, "door-turn", False, door)
