"""USE: the one tile adjacent to the player's tile in the facing cardinal direction (WL_AGENT.C Cmd_Use).

Facing is read from the integer angle: east for angle < 45 or > 315, north for 45..134, west for
135..224, south for 225..315. On that tile, in this order: a pushwall marker pushes (even with
USE held), the elevator switch (facing east or west only) ends the level, a door operates; the
last two only on a fresh press. Diagonal and farther tiles are never touched.
"""

from __future__ import annotations

from .constants import (
    ALTELEVATORTILE, DI_EAST, DI_NORTH, DI_SOUTH, DI_WEST, DI_STEP, ELEVATORTILE, PUSHABLETILE,
)
from .doors import operate_door
from .pushwalls import push_wall
from .world import World, tile_index


def facing(angle: int) -> int:
    """The controldir_t (DI_NORTH..DI_WEST) the player faces for USE."""
    if angle < 45 or angle > 315:
        return DI_EAST
    if angle < 135:
        return DI_NORTH
    if angle < 225:
        return DI_WEST
    return DI_SOUTH


def use_target(world: World) -> tuple[int, int, int]:
    """(x, y, direction) of the one tile USE acts on."""
    p = world.player
    direction = facing(p.angle)
    dx, dy = DI_STEP[direction]
    return p.tilex + dx, p.tiley + dy, direction


def cmd_use(world: World) -> str:
    """Cmd_Use; returns what happened: pushwall, elevator, door, or nothing."""
    checkx, checky, direction = use_target(world)
    i = tile_index(checkx, checky)
    controls = world.controls
    if world.plane1[i] == PUSHABLETILE:
        return "pushwall" if push_wall(world, checkx, checky, direction) else "nothing"
    held = controls.was_held("use")
    tile = world.tilemap[i]
    if not held and tile == ELEVATORTILE and direction in (DI_EAST, DI_WEST):
        controls.held["use"] = True
        world.tilemap[i] = tile + 1  # flip the switch
        own = world.plane0[tile_index(world.player.tilex, world.player.tiley)]
        world.game.playstate = "secretlevel" if own == ALTELEVATORTILE else "completed"
        return "elevator"
    if not held and tile & 0x80 and tile < 0xC0:
        controls.held["use"] = True
        operate_door(world, world.doors[tile & 0x3F])
        return "door"
    return "nothing"
