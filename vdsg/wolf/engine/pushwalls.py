"""Pushable walls (plane-1 code 98): pushed by USE, they slide one tile every 128 tics (WL_ACT1.C).

# SPEC: the original stops a pushwall when pwallstate passes 256, so at one tic per frame it slides
# three tiles; like Wolf4SDL (and ECWolf's distance 2) this engine stops it at 256: two tiles, the
# distance players of the original saw at ordinary frame rates.
"""

from __future__ import annotations

from .constants import AREATILE, DI_STEP, MAPSIZE
from .world import World, tile_index

PWALL_TICS_PER_TILE = 128
PWALL_TRAVEL_TICS = 256


def push_wall(world: World, checkx: int, checky: int, direction: int) -> bool:
    """PushWall: start the wall at (checkx, checky) moving in `direction` if the tile beyond is free."""
    if world.pwall_state:
        return False
    i = tile_index(checkx, checky)
    oldtile = world.tilemap[i]
    if not oldtile:
        return False
    dx, dy = DI_STEP[direction]
    j = tile_index(checkx + dx, checky + dy)
    if world.actorat[j]:
        return False
    world.actorat[j] = world.tilemap[j] = oldtile
    world.game.secretcount += 1
    world.pwall_x, world.pwall_y, world.pwall_dir = checkx, checky, direction
    world.pwall_state, world.pwall_pos = 1, 0
    world.tilemap[i] |= 0xC0
    world.plane1[i] = 0
    return True


def move_pwalls(world: World) -> None:
    """MovePWalls, once per tic: free the tile left behind at each block boundary and advance."""
    if not world.pwall_state:
        return
    oldblock = world.pwall_state // PWALL_TICS_PER_TILE
    world.pwall_state += 1
    if world.pwall_state // PWALL_TICS_PER_TILE != oldblock:
        i = tile_index(world.pwall_x, world.pwall_y)
        oldtile = world.tilemap[i] & 63
        world.tilemap[i] = 0
        world.actorat[i] = 0
        world.plane0[i] = world.player.areanumber + AREATILE
        if world.pwall_state >= PWALL_TRAVEL_TICS:
            world.pwall_state = 0
            return
        dx, dy = DI_STEP[world.pwall_dir]
        world.pwall_x += dx
        world.pwall_y += dy
        beyond = tile_index(world.pwall_x + dx, world.pwall_y + dy)
        if not (0 <= world.pwall_x + dx < MAPSIZE and 0 <= world.pwall_y + dy < MAPSIZE) or world.actorat[beyond]:
            world.pwall_state = 0
            return
        world.actorat[beyond] = world.tilemap[beyond] = oldtile
        world.tilemap[tile_index(world.pwall_x, world.pwall_y)] = oldtile | 0xC0
    world.pwall_pos = (world.pwall_state // 2) & 63
