"""The world's state: tile map, actor marks, doors, statics, actors, player and game state (WL_DEF.H).

Only containers live here; the rules that change them live in one module each (doors, movement,
actors, ...). Tiles are indexed `y * 64 + x` everywhere (map y grows south). `actorat` follows the
original exactly: 0 = free, a small int = solid (wall code, 0x80 | door for a shut or moving door,
1 for a blocking static), or a WorldActor standing on (or walking into) that tile.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from .constants import (
    DR_CLOSED, MAPSIZE, NUMAREAS, START_LIVES, STARTAMMO, WP_PISTOL, EXTRAPOINTS, MAX_HEALTH, NODIR,
)
from .rng import RndT


def tile_index(x: int, y: int) -> int:
    return y * MAPSIZE + x


class Door:
    __slots__ = ("number", "tilex", "tiley", "vertical", "lock", "action", "position", "ticcount")

    def __init__(self, number: int, tilex: int, tiley: int, vertical: bool, lock: int) -> None:
        self.number = number
        self.tilex, self.tiley = tilex, tiley
        self.vertical = vertical
        self.lock = lock
        self.action = DR_CLOSED
        self.position = 0  # 0 shut .. 0xFFFF fully open (doorposition[])
        self.ticcount = 0


class Static:
    __slots__ = ("uid", "tilex", "tiley", "type", "bonus", "item", "taken")

    def __init__(self, uid: int, tilex: int, tiley: int, type_index: int, item: str | None) -> None:
        self.uid = uid
        self.tilex, self.tiley = tilex, tiley
        self.type = type_index
        self.bonus = item is not None  # FL_BONUS
        self.item = item
        self.taken = False  # shapenum == -1: the slot is free again


@dataclass(frozen=True)
class State:
    """One entry of an actor's state table (statetype): sprite, duration, think, end action, next."""

    name: str
    phase: str  # standing | patrol | chasing | shooting | pain | dying | dead
    rotate: int  # 0 one view, 1 eight rotations, 2 the two-view pain frame
    shape: int  # sprite index (WL6 enum)
    tics: int
    think: str | None
    action: str | None
    next: str


class WorldActor:
    """One of the world's moving things (Wolf3D's objtype: guards, dogs, bosses, ...); not vdsg.actors' Actor."""

    __slots__ = ("uid", "kind", "x", "y", "tilex", "tiley", "areanumber", "dir", "state", "ticcount",
                 "flags", "hitpoints", "speed", "distance", "temp2", "active", "viewx", "viewheight",
                 "transx", "transy", "states")

    def __init__(self, uid: int, kind: str, tilex: int, tiley: int, states: dict[str, State]) -> None:
        self.uid = uid
        self.kind = kind
        self.tilex, self.tiley = tilex, tiley
        self.x = (tilex << 16) + 0x8000
        self.y = (tiley << 16) + 0x8000
        self.areanumber = 0
        self.dir = NODIR
        self.states = states
        self.state: State = states["stand"]
        self.ticcount = 0
        self.flags = 0
        self.hitpoints = 0
        self.speed = 0
        self.distance = 0
        self.temp2 = 0  # reaction countdown
        self.active = False
        self.viewx = 0
        self.viewheight = 0
        self.transx = 0
        self.transy = 0


class Player:
    __slots__ = ("x", "y", "angle", "tilex", "tiley", "areanumber", "attacking", "anglefrac")

    def __init__(self, tilex: int, tiley: int, angle: int) -> None:
        self.tilex, self.tiley = tilex, tiley
        self.x = (tilex << 16) + 0x8000
        self.y = (tiley << 16) + 0x8000
        self.angle = angle
        self.areanumber = 0
        self.attacking = False  # s_attack instead of s_player
        self.anglefrac = 0


@dataclass
class GameState:
    difficulty: int
    health: int = MAX_HEALTH
    ammo: int = STARTAMMO
    lives: int = START_LIVES
    score: int = 0
    nextextra: int = EXTRAPOINTS
    keys: int = 0
    weapon: int = WP_PISTOL
    chosenweapon: int = WP_PISTOL
    bestweapon: int = WP_PISTOL
    attackframe: int = 0
    attackcount: int = 0
    weaponframe: int = 0
    killcount: int = 0
    killtotal: int = 0
    treasurecount: int = 0
    treasuretotal: int = 0
    secretcount: int = 0
    secrettotal: int = 0
    playstate: str | None = None  # None, "completed", "secretlevel", "died", "victorious"


@dataclass
class Counters:
    """What the adapter reports beside the game state: effects of the player's and enemies' shots."""

    damage_dealt: int = 0
    damage_taken: int = 0
    shots_fired: int = 0
    shots_hit: int = 0


@dataclass
class Controls:
    """One tic's input after PollControls: control axes and this/last tic's buttons."""

    controlx: int = 0
    controly: int = 0
    strafe: int = 0  # -1 left, +1 right: the adapter's strafe buttons (Thrust at angle +-90)
    run: bool = False
    turn_exact: int | None = None  # an exact turn this tic (degrees CCW) instead of controlx
    buttons: dict[str, bool] = field(default_factory=dict)
    held: dict[str, bool] = field(default_factory=dict)

    def pressed(self, name: str) -> bool:
        return self.buttons.get(name, False)

    def was_held(self, name: str) -> bool:
        return self.held.get(name, False)


class World:
    """Everything one level needs; built by level.setup_level, advanced by tic.run_tic."""

    def __init__(self, name: str, plane0: list[int], plane1: list[int], difficulty: int, seed: int) -> None:
        self.name = name
        self.plane0 = plane0
        self.plane1 = plane1
        self.tilemap = bytearray(MAPSIZE * MAPSIZE)
        self.actorat: list[Any] = [0] * (MAPSIZE * MAPSIZE)
        self.doors: list[Door] = []
        self.statics: list[Static] = []  # statobjlist slots in order (a taken slot may be reused)
        self.all_statics: list[Static] = []  # every static ever spawned, by uid
        self.actors: list[WorldActor] = []
        self.player = Player(0, 0, 0)
        self.game = GameState(difficulty)
        self.counters = Counters()
        self.controls = Controls()
        self.rnd = RndT(seed)
        self.areaconnect = [[0] * NUMAREAS for _ in range(NUMAREAS)]
        self.areabyplayer = [False] * NUMAREAS
        self.pwall_state = 0
        self.pwall_pos = 0
        self.pwall_x = self.pwall_y = 0
        self.pwall_dir = 0
        self.madenoise = False
        self.thrustspeed = 0
        self.tic = 0
        self.next_uid = 0
        self.visibility_tic = -1  # tic of the last visibility pass (spotvis, FL_VISABLE)
        self.spotvis: Any = None
        self.cast: Any = None  # raycast.Cast of visibility_tic
        self.facecount = 0  # UpdateFace's counter (it draws RndT every tic)
        self.map_slot = 0  # 0-based slot in the map file (A_DeathScream tests floor 10)
        self.unsupported: list[str] = []

    def new_uid(self) -> int:
        self.next_uid += 1
        return self.next_uid

    def area_at(self, x: int, y: int) -> int:
        """Area number of a floor tile from plane 0 (may be out of range on odd maps)."""
        return self.plane0[tile_index(x, y)] - 107
