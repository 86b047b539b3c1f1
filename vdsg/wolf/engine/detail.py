"""WolfDetail: everything a situation report or a teacher needs from one Wolfenstein observation.

Coordinates. Positions are right-handed, in tiles: x grows east, y grows NORTH, so a map tile at
grid column c, row r (row grows south, as the map files store it) covers x in [c, c+1) and
y in (-(r+1), -r], with its centre at (c + 0.5, -(r + 0.5)). `tile_centre` and `tile_at` convert.
Grids are numpy arrays indexed [row, column]. Angles are degrees counter-clockwise from east
(90 = north). Distances are in tiles. All of it is read-only; nothing here changes the world.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vdsg.spec import Weapon

from .constants import (
    DIR_ANGLE, DOOR_OPEN_MAX, DOOR_STATE_NAMES, DR_OPEN, ELEVATORTILE, EXITTILE, FL_AMBUSH, FL_ATTACKMODE, FL_SHOOTABLE,
    KEY_NAMES, LOCK_NAMES, MAPSIZE, NODIR, PUSHABLETILE, AREATILE, NUMAREAS,
)
from .doors import has_key
from .projection import FOV_DEG, PIXEL_FOCAL, SCALE
from .render import ColumnTeacher
from .statinfo import PICKUP_CLASS, STATIC_TYPES
from .use import use_target
from .world import WorldActor, Door, Static, World

WOLF_WEAPONS = (Weapon.KNIFE, Weapon.PISTOL, Weapon.MACHINE_GUN, Weapon.CHAINGUN)


def wolf_to_pose(x_global: int, y_global: int) -> tuple[float, float]:
    """The one conversion from Wolf global units (y south) to right-handed tiles (y north)."""
    return x_global / 65536, -(y_global / 65536)


def tile_centre(column: int, row: int) -> tuple[float, float]:
    return column + 0.5, -(row + 0.5)


def tile_at(x: float, y: float) -> tuple[int, int]:
    """(column, row) of the tile holding the right-handed point (x, y)."""
    return math.floor(x), math.floor(-y)


@dataclass(frozen=True)
class DoorInfo:
    """A door. `vertical`: its slab runs north-south, so it is passed east-west."""

    id: int
    tile: tuple[int, int]  # (column, row)
    x: float  # tile centre, right-handed
    y: float
    vertical: bool
    lock: str  # none | gold | silver | key3 | key4 | elevator (an elevator door needs no key)
    state: str  # closed | opening | open | closing
    open_fraction: float  # 0 shut .. 1 fully open
    passable: bool  # fully open, so the door itself does not block (a live actor standing in it may)
    can_open: bool  # the player may open it (no lock, or the key is held)


@dataclass(frozen=True)
class ActorInfo:
    """An enemy (or an inert corpse) of the level."""

    id: int
    kind: str  # guard | officer | ss | dog | mutant | hans | gretel | dead guard
    x: float
    y: float
    tile: tuple[int, int]  # the tile it stands on (column, row)
    facing_deg: float | None  # 0 east, 90 north, ...; None when it has no direction
    state: str  # standing | patrol | chasing | shooting | pain | dying | dead
    health: int
    alive: bool  # still shootable
    attack_mode: bool  # has noticed the player
    ambush: bool  # deaf until it sees the player
    visible: bool  # drawn in this frame
    distance: float  # from the player's centre, tiles


@dataclass(frozen=True)
class StaticInfo:
    """A static object: a pickup, a decoration or an obstacle."""

    id: int
    kind: str  # pickup class (ammo health key weapon treasure extra_life) | decoration | obstacle
    item: str | None  # the bonus item (ammo, small_ammo, food, first_aid, gold_key, ...) or None
    name: str
    x: float
    y: float
    tile: tuple[int, int]
    taken: bool
    blocking: bool


@dataclass(frozen=True)
class PlayerInfo:
    health: int
    ammo: int
    lives: int
    score: int
    weapons: tuple[Weapon, ...]  # every weapon up to the best one carried (Wolf3D's rule)
    weapon: Weapon  # in hand (the knife when out of ammo)
    chosen_weapon: Weapon
    keys: tuple[str, ...]  # "gold", "silver"
    attacking: bool  # a weapon animation is running (USE and weapon keys are ignored)
    x: float
    y: float
    angle_deg: int
    tile: tuple[int, int]
    area: int  # floor area number of the player's tile (-1 when not a floor)


@dataclass(frozen=True, eq=False)  # holds numpy arrays: compare fields, not objects
class TileGrid:
    """The level's tiles, each array (64, 64) indexed [row, column].

    wall_code: 0 open, 1..63 a wall's texture code (the elevator switch is 21, 22 once thrown;
    a moving pushwall keeps its code); door_id: door number on door tiles, else -1; obstacle:
    a blocking static stands there; area: floor area number (-1 for walls and doors).
    """

    wall_code: np.ndarray
    door_id: np.ndarray
    obstacle: np.ndarray
    area: np.ndarray
    elevator_switches: tuple[tuple[int, int], ...]  # (column, row) of switch walls (use facing east/west)
    exit_tiles: tuple[tuple[int, int], ...]  # plane-1 exit tiles (episode ends on stepping there)
    pushwalls: tuple[tuple[int, int], ...]  # walls still marked pushable
    moving_pushwall: tuple[int, int] | None  # the tile a pushwall is sliding out of, if any

    def solid(self) -> np.ndarray:
        """Tiles the player cannot enter now (walls, obstacles; doors are in `door_id`)."""
        return (self.wall_code > 0) | self.obstacle


@dataclass(frozen=True)
class UseTarget:
    """The one tile USE acts on now and what is there."""

    tile: tuple[int, int]
    facing: str  # north | east | south | west
    what: str  # door | elevator | pushwall | wall | nothing
    door_id: int | None
    elevator_ok: bool  # a switch faced east or west (USE would end the level)


@dataclass(frozen=True, eq=False)  # holds numpy arrays: compare fields, not objects
class WolfDetail:
    """The engine-specific payload of an Observation (Observation.detail).

    tic, map_name, map_number, difficulty; player (PlayerInfo); grid (TileGrid); doors; actors
    (all actors, corpses included); statics (every static ever spawned, taken ones too);
    use_target; eye_x, eye_y (the camera, 0x5700 behind the player's centre: every distance in
    `teacher` is measured from it); focal_px (218.75, the ray pitch), scale_px (218: a wall at
    perpendicular distance d tiles is ~scale_px/d pixels tall), fov_deg; teacher
    (ColumnTeacher, one entry per frame column); last_use (what USE did on each tic of the last
    step it was down: door, elevator, pushwall, nothing); level_end (None while playing, else
    completed | secretlevel | victorious | died); unsupported (enemies of the map this engine
    does not run).
    """

    tic: int
    map_name: str
    map_number: int
    difficulty: int
    player: PlayerInfo
    grid: TileGrid
    doors: tuple[DoorInfo, ...]
    actors: tuple[ActorInfo, ...]
    statics: tuple[StaticInfo, ...]
    use_target: UseTarget
    eye_x: float
    eye_y: float
    focal_px: float
    scale_px: int
    fov_deg: float
    teacher: ColumnTeacher
    last_use: tuple[str, ...]
    level_end: str | None
    unsupported: tuple[str, ...]

    def door_at(self, column: int, row: int) -> DoorInfo | None:
        index = int(self.grid.door_id[row, column])
        return self.doors[index] if index >= 0 else None

    def visible_actors(self) -> tuple[ActorInfo, ...]:
        return tuple(a for a in self.actors if a.visible)


# --- building -----------------------------------------------------------------------------------


def _door_info(world: World, door: Door) -> DoorInfo:
    x, y = tile_centre(door.tilex, door.tiley)
    return DoorInfo(door.number, (door.tilex, door.tiley), x, y, door.vertical, LOCK_NAMES[door.lock],
                    DOOR_STATE_NAMES[door.action], door.position / DOOR_OPEN_MAX,
                    door.action == DR_OPEN,
                    has_key(world, door.lock))


def _actor_info(world: World, actor: WorldActor, drawn: frozenset[int]) -> ActorInfo:
    x, y = wolf_to_pose(actor.x, actor.y)
    px, py = wolf_to_pose(world.player.x, world.player.y)
    facing = None if actor.dir == NODIR else float(DIR_ANGLE[actor.dir])
    return ActorInfo(actor.uid, actor.kind, x, y, tile_at(x, y), facing, actor.state.phase, actor.hitpoints,
                     bool(actor.flags & FL_SHOOTABLE), bool(actor.flags & FL_ATTACKMODE),
                     bool(actor.flags & FL_AMBUSH), actor.uid in drawn, math.hypot(x - px, y - py))


def _static_info(static: Static) -> StaticInfo:
    kind = STATIC_TYPES[static.type]
    x, y = tile_centre(static.tilex, static.tiley)
    label = PICKUP_CLASS[kind.item] if kind.item else kind.category
    return StaticInfo(static.uid, label, kind.item, kind.name, x, y, (static.tilex, static.tiley), static.taken,
                      kind.blocking)


def _player_info(world: World) -> PlayerInfo:
    g, p = world.game, world.player
    x, y = wolf_to_pose(p.x, p.y)
    area = world.plane0[p.tiley * MAPSIZE + p.tilex] - AREATILE
    return PlayerInfo(g.health, g.ammo, g.lives, g.score, WOLF_WEAPONS[:g.bestweapon + 1], WOLF_WEAPONS[g.weapon],
                      WOLF_WEAPONS[g.chosenweapon], tuple(KEY_NAMES[i] for i in range(4) if g.keys & (1 << i)),
                      p.attacking, x, y, p.angle, (p.tilex, p.tiley), area if 0 <= area < NUMAREAS else -1)


class GridCache:
    """TileGrid is rebuilt only when the tile map changed (doors opening do not change it)."""

    def __init__(self) -> None:
        self._key: bytes | None = None
        self._grid: TileGrid | None = None

    def grid(self, world: World) -> TileGrid:
        key = bytes(world.tilemap)
        if key != self._key or self._grid is None:
            self._grid = build_grid(world)
            self._key = key
        return self._grid


def build_grid(world: World) -> TileGrid:
    tiles = np.frombuffer(bytes(world.tilemap), np.uint8).reshape(MAPSIZE, MAPSIZE)
    is_door = (tiles & 0xC0) == 0x80
    wall_code = np.where(is_door, 0, tiles & 0x3F).astype(np.uint8)
    door_id = np.where(is_door, tiles & 0x3F, -1).astype(np.int8)
    obstacle = np.zeros((MAPSIZE, MAPSIZE), bool)
    for static in world.statics:
        if STATIC_TYPES[static.type].blocking:
            obstacle[static.tiley, static.tilex] = True
    plane0 = np.array(world.plane0, np.int32).reshape(MAPSIZE, MAPSIZE)
    area = np.where((tiles == 0) & (plane0 >= AREATILE), plane0 - AREATILE, -1).astype(np.int16)
    switches = tuple((int(c), int(r)) for r, c in zip(*np.nonzero((wall_code == ELEVATORTILE)
                                                                   | (wall_code == ELEVATORTILE + 1))))
    plane1 = np.array(world.plane1, np.int32).reshape(MAPSIZE, MAPSIZE)
    exits = tuple((int(c), int(r)) for r, c in zip(*np.nonzero(plane1 == EXITTILE)))
    pushwalls = tuple((int(c), int(r)) for r, c in zip(*np.nonzero(plane1 == PUSHABLETILE)))
    moving = (world.pwall_x, world.pwall_y) if world.pwall_state else None
    return TileGrid(wall_code, door_id, obstacle, area, switches, exits, pushwalls, moving)


def _use_target(world: World, grid: TileGrid) -> UseTarget:
    x, y, direction = use_target(world)
    facing = ("north", "east", "south", "west")[direction]
    door = int(grid.door_id[y, x])
    if world.plane1[y * MAPSIZE + x] == PUSHABLETILE:
        what = "pushwall"
    elif door >= 0:
        what = "door"
    elif grid.wall_code[y, x] == ELEVATORTILE:
        what = "elevator"
    elif grid.wall_code[y, x]:
        what = "wall"
    else:
        what = "nothing"
    return UseTarget((x, y), facing, what, door if door >= 0 else None,
                     what == "elevator" and facing in ("east", "west"))


def build_detail(world: World, grid: TileGrid, teacher: ColumnTeacher, drawn: frozenset[int], map_number: int,
                 last_use: tuple[str, ...]) -> WolfDetail:
    from .visibility import current_view

    view = current_view(world)
    eye_x, eye_y = wolf_to_pose(view.x, view.y)
    return WolfDetail(
        tic=world.tic, map_name=world.name, map_number=map_number, difficulty=world.game.difficulty,
        player=_player_info(world), grid=grid,
        doors=tuple(_door_info(world, d) for d in world.doors),
        actors=tuple(_actor_info(world, a, drawn) for a in world.actors),
        statics=tuple(_static_info(s) for s in world.all_statics),
        use_target=_use_target(world, grid), eye_x=eye_x, eye_y=eye_y,
        focal_px=PIXEL_FOCAL, scale_px=SCALE, fov_deg=FOV_DEG, teacher=teacher,
        last_use=last_use, level_end=world.game.playstate, unsupported=tuple(world.unsupported),
    )


__all__ = ["WolfDetail", "DoorInfo", "ActorInfo", "StaticInfo", "PlayerInfo", "TileGrid", "UseTarget",
           "ColumnTeacher", "build_detail", "GridCache", "wolf_to_pose", "tile_centre", "tile_at"]
