"""The door state machine, its toggle and the area connections open doors make (WL_ACT1.C).

closed -> opening (1024 per tic, 64 tics) -> open (300 tics) -> closing -> closed. A door refuses
to close on anything in its doorway (an actor or corpse on its tile, the player's box overlapping
it, an actor overlapping from a side tile); a closing door re-opens when something steps in.
Locked doors need their key for the player; enemies open any door. A door connects the two areas
on its sides from the tic it starts opening until the tic it finishes closing.
"""

from __future__ import annotations

from .constants import (
    AREATILE, DOOR_OPEN_MAX, DOOR_STEP, DR_CLOSED, DR_CLOSING, DR_OPEN, DR_OPENING, LOCK_GOLD, LOCK_4,
    MAPSIZE, MAXDOORS, MINDIST, NUMAREAS, OPENTICS, TILESHIFT,
)
from .world import WorldActor, Door, World, tile_index
from vdsg.errors import MapFormatError


def area_ok(area: int) -> bool:
    return 0 <= area < NUMAREAS


def is_area_connected(world: World, area: int) -> bool:
    """areabyplayer[area], with out-of-range areas (odd maps) never connected."""
    return area_ok(area) and world.areabyplayer[area]


def connect_areas(world: World) -> None:
    """ConnectAreas: every area reachable from the player's through open-door connections."""
    reach = [False] * NUMAREAS
    start = world.player.areanumber
    if area_ok(start):
        reach[start] = True
        stack = [start]
        while stack:
            a = stack.pop()
            row = world.areaconnect[a]
            for b in range(NUMAREAS):
                if row[b] and not reach[b]:
                    reach[b] = True
                    stack.append(b)
    world.areabyplayer = reach


def init_areas(world: World) -> None:
    world.areabyplayer = [False] * NUMAREAS
    if area_ok(world.player.areanumber):
        world.areabyplayer[world.player.areanumber] = True


def spawn_door(world: World, tilex: int, tiley: int, vertical: bool, lock: int) -> None:
    """SpawnDoor: the tile becomes door `0x80 | n`, takes its west (north) neighbour's area code."""
    number = len(world.doors)
    if number >= MAXDOORS:
        raise MapFormatError(f"map `{world.name}` has more than {MAXDOORS} doors")
    world.doors.append(Door(number, tilex, tiley, vertical, lock))
    i = tile_index(tilex, tiley)
    world.actorat[i] = world.tilemap[i] = 0x80 | number
    neighbour = i - 1 if vertical else i - MAPSIZE
    world.plane0[i] = world.plane0[neighbour]
    # the wall tiles at the slab's ends show the door-frame texture
    for side in ((i - MAPSIZE, i + MAPSIZE) if vertical else (i - 1, i + 1)):
        if 0 < world.tilemap[side] < 0x40:
            world.tilemap[side] |= 0x40


def _side_areas(world: World, door: Door) -> tuple[int, int]:
    i = tile_index(door.tilex, door.tiley)
    if door.vertical:
        return world.plane0[i + 1] - AREATILE, world.plane0[i - 1] - AREATILE
    return world.plane0[i - MAPSIZE] - AREATILE, world.plane0[i + MAPSIZE] - AREATILE


def _link(world: World, door: Door, delta: int) -> None:
    a, b = _side_areas(world, door)
    if area_ok(a) and area_ok(b):
        world.areaconnect[a][b] += delta
        world.areaconnect[b][a] += delta
    connect_areas(world)


def open_door(world: World, door: Door) -> None:
    """OpenDoor: an open door's timer restarts; any other state starts (or turns to) opening."""
    if door.action == DR_OPEN:
        door.ticcount = 0
    else:
        door.action = DR_OPENING


def _overlaps_from_side(check: object, axis_value: int, tile: int, sign: int) -> bool:
    return isinstance(check, WorldActor) and ((axis_value + sign * MINDIST) >> TILESHIFT) == tile


def doorway_blocked(world: World, door: Door) -> bool:
    """CloseDoor's refusal test: something solid is in the doorway."""
    tx, ty = door.tilex, door.tiley
    i = tile_index(tx, ty)
    p = world.player
    if world.actorat[i] or (p.tilex == tx and p.tiley == ty):
        return True
    if door.vertical:
        if p.tiley == ty and tx in ((p.x + MINDIST) >> TILESHIFT, (p.x - MINDIST) >> TILESHIFT):
            return True
        west, east = world.actorat[i - 1], world.actorat[i + 1]
        return (_overlaps_from_side(west, getattr(west, "x", 0), tx, +1)
                or _overlaps_from_side(east, getattr(east, "x", 0), tx, -1))
    if p.tilex == tx and ty in ((p.y + MINDIST) >> TILESHIFT, (p.y - MINDIST) >> TILESHIFT):
        return True
    north, south = world.actorat[i - MAPSIZE], world.actorat[i + MAPSIZE]
    return (_overlaps_from_side(north, getattr(north, "y", 0), ty, +1)
            or _overlaps_from_side(south, getattr(south, "y", 0), ty, -1))


def close_door(world: World, door: Door) -> bool:
    """CloseDoor: start closing (the tile is solid at once) unless the doorway is occupied."""
    if doorway_blocked(world, door):
        return False
    door.action = DR_CLOSING
    world.actorat[tile_index(door.tilex, door.tiley)] = 0x80 | door.number
    return True


def has_key(world: World, lock: int) -> bool:
    return not (LOCK_GOLD <= lock <= LOCK_4) or bool(world.game.keys & (1 << (lock - LOCK_GOLD)))


def operate_door(world: World, door: Door) -> None:
    """OperateDoor (the player's USE): locked without the key does nothing; else reverse the door."""
    if not has_key(world, door.lock):
        return
    if door.action in (DR_CLOSED, DR_CLOSING):
        open_door(world, door)
    else:
        close_door(world, door)


def _door_opening(world: World, door: Door) -> None:
    if door.position == 0:
        _link(world, door, +1)  # just starting to open: the two areas connect
    door.position += DOOR_STEP
    if door.position >= DOOR_OPEN_MAX:
        door.position = DOOR_OPEN_MAX
        door.ticcount = 0
        door.action = DR_OPEN
        world.actorat[tile_index(door.tilex, door.tiley)] = 0


def _door_closing(world: World, door: Door) -> None:
    i = tile_index(door.tilex, door.tiley)
    p = world.player
    if world.actorat[i] != (0x80 | door.number) or (p.tilex == door.tilex and p.tiley == door.tiley):
        open_door(world, door)  # something got inside the door
        return
    door.position -= DOOR_STEP
    if door.position <= 0:
        door.position = 0
        door.action = DR_CLOSED
        _link(world, door, -1)


def move_doors(world: World) -> None:
    """MoveDoors, once per tic before anything else moves (skipped during the victory run)."""
    if world.game.playstate == "victorious":
        return
    for door in world.doors:
        if door.action == DR_OPEN:
            door.ticcount += 1
            if door.ticcount >= OPENTICS:
                close_door(world, door)
        elif door.action == DR_OPENING:
            _door_opening(world, door)
        elif door.action == DR_CLOSING:
            _door_closing(world, door)
