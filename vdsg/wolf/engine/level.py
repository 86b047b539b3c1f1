"""Level setup from the two planes: walls, doors, statics, enemies, the player (WL_GAME.C SetupGameLevel, ScanInfoPlane).

Plane-0 codes below 107 are solid (walls; doors until spawned; ambush markers until cleared),
the rest are floor areas. Plane 1 is scanned row by row and spawns in that order, which fixes the
order of the RndT draws made at load. A level must have a player start and a way out (an
elevator switch, or an exit tile as on the episode-end maps), else MapFormatError.
"""

from __future__ import annotations

from vdsg.errors import MapFormatError

from .actors import spawn_boss, spawn_dead_guard, spawn_patrol, spawn_stand
from .constants import (
    AMBUSHTILE, AREATILE, BOSS_CODES, DEAD_GUARD_CODE, ELEVATORTILE, ENEMY_CODES, EXITTILE, FIRST_DOOR_CODE,
    LAST_DOOR_CODE, MAPSIZE, PLAYER_START_CODES, PUSHABLETILE, UNSUPPORTED_ENEMY_CODES,
)
from .doors import init_areas, spawn_door
from .formats import MapPlanes
from .movement import thrust
from .pickups import spawn_static
from .statinfo import static_type_of_code
from .world import Player, World


def _load_tiles(world: World) -> None:
    for i, code in enumerate(world.plane0):
        if code < AREATILE:
            world.tilemap[i] = code & 0xFF
            world.actorat[i] = code
    for i, code in enumerate(list(world.plane0)):
        if FIRST_DOOR_CODE <= code <= LAST_DOOR_CODE:
            y, x = divmod(i, MAPSIZE)
            vertical = code % 2 == 0
            spawn_door(world, x, y, vertical, (code - FIRST_DOOR_CODE) // 2)


def _spawn_player(world: World, x: int, y: int, angle: int) -> None:
    world.player = Player(x, y, angle)
    thrust(world, 0, 0)  # sets tile and area
    init_areas(world)


def _scan_info_plane(world: World) -> bool:
    """ScanInfoPlane; returns whether a player start was found."""
    found_player = False
    difficulty = world.game.difficulty
    for i, code in enumerate(world.plane1):
        if not code:
            continue
        y, x = divmod(i, MAPSIZE)
        if code in PLAYER_START_CODES:
            _spawn_player(world, x, y, PLAYER_START_CODES[code])
            found_player = True
        elif static_type_of_code(code) is not None:
            spawn_static(world, x, y, static_type_of_code(code))
        elif code == PUSHABLETILE:
            world.game.secrettotal += 1
        elif code in ENEMY_CODES:
            kind, standing, direction, min_skill = ENEMY_CODES[code]
            if difficulty >= min_skill:
                (spawn_stand if standing else spawn_patrol)(world, kind, x, y, direction)
        elif code == DEAD_GUARD_CODE:
            spawn_dead_guard(world, x, y)
        elif code in BOSS_CODES:
            kind, direction = BOSS_CODES[code]
            spawn_boss(world, kind, x, y, direction)
        elif code in UNSUPPORTED_ENEMY_CODES:
            world.unsupported.append(f"{UNSUPPORTED_ENEMY_CODES[code]} at ({x}, {y})")
    return found_player


def _clear_ambush_markers(world: World) -> None:
    for i, code in enumerate(world.plane0):
        if code != AMBUSHTILE:
            continue
        world.tilemap[i] = 0
        if world.actorat[i] == AMBUSHTILE:
            world.actorat[i] = 0
        for j in (i + 1, i - MAPSIZE, i + MAPSIZE, i - 1):
            if 0 <= j < len(world.plane0) and world.plane0[j] >= AREATILE:
                code = world.plane0[j]
        world.plane0[i] = code


def _check_enclosed(planes: MapPlanes) -> None:
    """Rays and walkers rely on a solid rim: an open edge tile is a map error."""
    for i, code in enumerate(planes.plane0):
        y, x = divmod(i, MAPSIZE)
        if (x in (0, MAPSIZE - 1) or y in (0, MAPSIZE - 1)) and code >= AREATILE:
            raise MapFormatError(f"map `{planes.name}` is open at its edge (column {x}, row {y})")


def setup_level(planes: MapPlanes, difficulty: int, seed: int, slot: int = 0) -> World:
    """A fresh World for one level at `difficulty` 0..3, its RndT index set from `seed`."""
    _check_enclosed(planes)
    world = World(planes.name, list(planes.plane0), list(planes.plane1), difficulty, seed)
    world.map_slot = slot
    _load_tiles(world)
    has_player = _scan_info_plane(world)
    _clear_ambush_markers(world)
    if not has_player:
        raise MapFormatError(f"map `{planes.name}` has no player start")
    if ELEVATORTILE not in planes.plane0 and EXITTILE not in planes.plane1:
        raise MapFormatError(f"map `{planes.name}` has no elevator switch or exit tile")
    return world
