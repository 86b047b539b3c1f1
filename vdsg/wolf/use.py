"""When to press USE on Wolfenstein, engine-exact: the one tile in the facing cardinal direction.

Wolf3D's Cmd_Use (WL_AGENT.C) looks at exactly one tile: the player's tile plus one step east
(angle < 45 or > 315), north (45..134), west (135..224) or south (225..315) — never a diagonal or a
farther tile. On that tile a door is operated (a shut door opens; an opening or open one is sent
shut, so USE must not be pressed on it), and the elevator switch ends the level when faced east or
west. Both act only on a fresh press: USE held from the previous tic does nothing, and a decision
holds its buttons for all its tics, so USE is never pressed two decisions running.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Mapping

from vdsg.wolf.engine.constants import ELEVATORTILE, MAPSIZE
from vdsg.wolf.engine.detail import DoorInfo, TileGrid

# (column, row) steps; rows grow south, as the map stores them.
STEPS = {"east": (1, 0), "north": (0, -1), "west": (-1, 0), "south": (0, 1)}
# A door USE would open: shut, or on its way shut (OperateDoor reopens a closing door).
SHUT = frozenset({"closed", "closing"})


def facing(angle_deg: float) -> str:
    """The cardinal direction Cmd_Use reads from the player's integer angle (degrees, 0 = east)."""
    angle = int(math.floor(angle_deg + 0.5)) % 360  # the pose carries the engine's whole degrees
    if angle < 45 or angle > 315:
        return "east"
    if angle < 135:
        return "north"
    if angle < 225:
        return "west"
    return "south"


def facing_tile(tile: tuple[int, int], angle_deg: float) -> tuple[int, int]:
    """The one tile USE acts on from `tile` (column, row) at `angle_deg`."""
    dx, dy = STEPS[facing(angle_deg)]
    return tile[0] + dx, tile[1] + dy


def faces_elevator(tiles: TileGrid, tile: tuple[int, int], angle_deg: float) -> bool:
    """USE here would throw the elevator switch (it is the facing tile, faced east or west)."""
    column, row = facing_tile(tile, angle_deg)
    return facing(angle_deg) in ("east", "west") and _inside(column, row) and \
        int(tiles.wall_code[row, column]) == ELEVATORTILE


def door_to_open(tiles: TileGrid, doors: Mapping[int, DoorInfo], tile: tuple[int, int], angle_deg: float,
                 door_id: int) -> bool:
    """USE here would open door `door_id`: it is the facing tile, shut, and its key (if any) is held."""
    column, row = facing_tile(tile, angle_deg)
    if not _inside(column, row) or int(tiles.door_id[row, column]) != door_id:
        return False
    door = doors.get(door_id)
    return door is not None and door.state in SHUT and door.can_open


@dataclass(frozen=True)
class UseChoice:
    """This decision's USE: whether to press, and on what ("elevator", "door" or "")."""

    press: bool
    what: str = ""


class UseButton:
    """The USE decisions of one episode: a fresh press on the route's shut door or on the switch."""

    def __init__(self) -> None:
        self.reset()

    def reset(self) -> None:
        self._pressed_last = False
        self.door_presses = 0
        self.elevator_presses = 0

    def decide(self, tiles: TileGrid, doors: Mapping[int, DoorInfo], tile: tuple[int, int], angle_deg: float,
               route_door: int | None) -> UseChoice:
        """`route_door`: the door the route's next step enters, when it is not open (else None)."""
        what = ""
        if faces_elevator(tiles, tile, angle_deg):
            what = "elevator"
        elif route_door is not None and door_to_open(tiles, doors, tile, angle_deg, route_door):
            what = "door"
        press = bool(what) and not self._pressed_last
        self._pressed_last = press
        if press:
            if what == "door":
                self.door_presses += 1
            else:
                self.elevator_presses += 1
        return UseChoice(press, what if press else "")


def _inside(column: int, row: int) -> bool:
    return 0 <= column < MAPSIZE and 0 <= row < MAPSIZE
