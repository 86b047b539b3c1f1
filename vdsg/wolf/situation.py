"""Wolfenstein 3D's situation report: F(s) from one bundled-engine observation — the only Wolf-specific decision stage.

Everything comes from the WolfDetail the engine reports (vdsg/wolf/engine/detail.py): enemies from
its actors (in view when the renderer drew pixels of them this frame, the engine's own witness),
pickups from its untaken bonus statics (in view when a teacher column shows them), the player's
health, ammunition pool, weapons and keys as the game state holds them, and the range profile from
the per-column teacher. Lengths are tiles, times tics (70 a second): every threshold is derived
from the adapter's Units or from Wolf3D's own constants, never from DOOM's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from vdsg.engines.base import Observation, Pose, Units
from vdsg.wolf.engine.constants import ACTORSIZE, FOCALLENGTH, KNIFE_REACH, MAX_AMMO, TILEGLOBAL
from vdsg.wolf.engine.detail import ActorInfo, StaticInfo, WolfDetail, tile_at
from vdsg.facts import Arm, Enemy, Facts, Pickup, PickupKind, relative_bearing
from vdsg.spec import SLOT_OF, Weapon

GUNS = (Weapon.PISTOL, Weapon.MACHINE_GUN, Weapon.CHAINGUN)  # one shared ammunition pool
WEAPON_RANK: tuple[Weapon, ...] = (Weapon.CHAINGUN, Weapon.MACHINE_GUN, Weapon.PISTOL, Weapon.KNIFE)
# An actor's sprite is one tile wide (64 texels at the tile's scale): half a tile either side.
ACTOR_RADIUS = (TILEGLOBAL // 2) / TILEGLOBAL
# The knife reaches an actor whose transformed distance (forward of the eye, less the actor fudge)
# is within KNIFE_REACH (WL_AGENT.C KnifeAttack); from the player's centre to the actor's edge:
KNIFE_RANGE = (KNIFE_REACH + ACTORSIZE - FOCALLENGTH) / TILEGLOBAL - ACTOR_RADIUS
GIBS_BELOW = 10  # GetBonus takes gibs only at health 10 or less

# bonus item → (kind, amount given: health points, rounds, or score points for treasure)
ITEMS: dict[str, tuple[PickupKind, float]] = {
    "food": (PickupKind.HEALTH, 10), "first_aid": (PickupKind.HEALTH, 25), "dog_food": (PickupKind.HEALTH, 4),
    "gibs": (PickupKind.HEALTH, 1), "one_up": (PickupKind.HEALTH, 99),
    "ammo": (PickupKind.AMMO, 8), "small_ammo": (PickupKind.AMMO, 4),
    "machine_gun": (PickupKind.WEAPON, 6), "chaingun": (PickupKind.WEAPON, 6),
    "gold_key": (PickupKind.KEY, 0), "silver_key": (PickupKind.KEY, 0),
    "cross": (PickupKind.TREASURE, 100), "chalice": (PickupKind.TREASURE, 500),
    "chest": (PickupKind.TREASURE, 1000), "crown": (PickupKind.TREASURE, 5000),
}
WEAPON_ITEMS = {"machine_gun": Weapon.MACHINE_GUN, "chaingun": Weapon.CHAINGUN}
KEY_ITEMS = {"gold_key": "gold", "silver_key": "silver"}
# Teacher sprite kinds that stop a body (blocking statics, live actors): they bound the range profile.
NOT_OBSTACLES = frozenset({None, "corpse", "decoration", "ammo", "health", "key", "weapon", "treasure", "extra_life"})
RANGE_SECTORS = 64


@dataclass
class WolfSituation:
    """Builds Facts from successive Wolfenstein observations (it keeps what one frame cannot say)."""

    units: Units
    radar_range_m: float = 30.0
    retreat_room_m: float = 1.5
    sectors: int = RANGE_SECTORS
    _last_damage_taken: float | None = None
    _reachable: Callable[[int], bool] | None = None
    _last_tic: int = field(default=-1, repr=False)

    def set_reachability(self, reachable: Callable[[int], bool] | None) -> None:
        """The navigator's answer to "is this pickup (by id) still within reach?" (None: assume so)."""
        self._reachable = reachable

    def report(self, obs: Observation[WolfDetail]) -> Facts:
        d: WolfDetail = obs.detail
        pose = obs.pose
        if obs.tic < self._last_tic:  # a new episode
            self._last_damage_taken = None
        self._last_tic = obs.tic
        taken = float(obs.counters.get("damage_taken", 0.0))
        damage = 0.0 if self._last_damage_taken is None else max(0.0, taken - self._last_damage_taken)
        self._last_damage_taken = taken
        arms = arms_of(d)
        carried = {a.weapon for a in arms}
        shown = set(d.teacher.sprite_id[d.teacher.sprite_id >= 0].tolist())
        enemies = sorted((enemy_of(a, pose, column_span(d, a.id)) for a in d.actors if a.alive),
                         key=lambda e: e.distance)
        radar = self.units.units_per_metre * self.radar_range_m
        pickups = sorted((p for s in d.statics if (p := pickup_of(s, pose, s.id in shown, d.player.health))
                          and p.distance <= radar), key=lambda p: p.distance)
        wanted = self._wanted_weapons(pickups, carried)
        return Facts(
            tic=obs.tic,
            pose=pose,
            health=obs.health,
            armour=None,
            in_hand=d.player.weapon,
            arms=arms,
            weapon_ready=not d.player.attacking,
            enemies=tuple(enemies),
            pickups=tuple(pickups),
            threats=(),  # the actors this engine runs shoot hit-scan: nothing is in flight
            damage_taken=damage,
            ground_behind=free_behind(d, pose, self.units.units_per_metre * self.retreat_room_m,
                                      self.units.player_radius),
            keys_held=frozenset(d.player.keys),
            range_profile=range_profile(d, pose, self.sectors),
            counters=dict(obs.counters),  # the engine reports the runtime's names itself
            wanted_weapons=wanted,
            resupply_ids=wanted + self._ammo(pickups, d.player.ammo),
        )

    def _reach(self, p: Pickup) -> bool:
        return self._reachable is None or self._reachable(p.id)

    def _wanted_weapons(self, pickups: list[Pickup], carried: set[Weapon]) -> tuple[int, ...]:
        """Guns that shoot (slot three and up), not carried, within reach; nearest first."""
        return tuple(p.id for p in pickups if p.kind is PickupKind.WEAPON and p.weapon is not None
                     and SLOT_OF[p.weapon] >= 3 and p.weapon not in carried and self._reach(p))

    def _ammo(self, pickups: list[Pickup], ammo: int) -> tuple[int, ...]:
        """Ammunition within reach while the shared pool is not full (GetBonus refuses it at 99)."""
        if ammo >= MAX_AMMO:
            return ()
        return tuple(p.id for p in pickups if p.kind is PickupKind.AMMO and self._reach(p))


# --- the parts of one report ---------------------------------------------------------------------


def arms_of(d: WolfDetail) -> tuple[Arm, ...]:
    """Carried weapons, best first: the guns share one pool of ammunition; the knife needs none."""
    arms = []
    for w in d.player.weapons:
        gun = w in GUNS
        arms.append(Arm(weapon=w, ammo=d.player.ammo if gun else None, rank=WEAPON_RANK.index(w),
                        melee_range=None if gun else KNIFE_RANGE, capacity=MAX_AMMO if gun else None))
    return tuple(sorted(arms, key=lambda a: a.rank))


def enemy_of(a: ActorInfo, pose: Pose, columns: tuple[int, int] | None) -> Enemy:
    return Enemy(id=a.id, kind=a.kind, x=a.x, y=a.y, distance=a.distance, bearing_deg=relative_bearing(pose, a.x, a.y),
                 in_view=a.visible, faces_pilot=faces_pilot(a, pose), radius=ACTOR_RADIUS, columns=columns)


def faces_pilot(a: ActorInfo, pose: Pose) -> bool:
    """An enemy that has noticed the pilot (it chases and shoots from any side), or one the pilot
    stands in front of by CheckSight's own test: a cardinal facing rules out the half-plane behind it
    (WL_STATE.C checks only the four cardinal directions, so a diagonal facing sees every way)."""
    if a.attack_mode:
        return True
    if a.facing_deg is None:
        return False
    facing = int(a.facing_deg) % 360
    if facing % 90:
        return True
    rad = math.radians(facing)
    return (pose.x - a.x) * math.cos(rad) + (pose.y - a.y) * math.sin(rad) >= 0.0


def pickup_of(s: StaticInfo, pose: Pose, in_view: bool, health: int) -> Pickup | None:
    """An untaken bonus as a Pickup; None for decorations, obstacles, taken items, and gibs while
    health is above what GetBonus accepts them at."""
    if s.taken or s.item not in ITEMS or (s.item == "gibs" and health > GIBS_BELOW):
        return None
    kind, amount = ITEMS[s.item]
    return Pickup(id=s.id, kind=kind, name=s.name, x=s.x, y=s.y, distance=math.hypot(s.x - pose.x, s.y - pose.y),
                  bearing_deg=relative_bearing(pose, s.x, s.y), in_view=in_view, weapon=WEAPON_ITEMS.get(s.item),
                  key=KEY_ITEMS.get(s.item), feeds=GUNS if kind is PickupKind.AMMO else (), amount=float(amount))


def column_span(d: WolfDetail, uid: int) -> tuple[int, int] | None:
    """Leftmost and rightmost frame column where the teacher shows this sprite, or None."""
    columns = np.flatnonzero(d.teacher.sprite_id == uid)
    return (int(columns[0]), int(columns[-1])) if columns.size else None


def range_profile(d: WolfDetail, pose: Pose, sectors: int = RANGE_SECTORS) -> tuple[float, ...]:
    """Distance (tiles) from the pilot's centre to where each view sector's rays stop, sector 0 leftmost.

    Per frame column the teacher gives the perpendicular distance from the eye to the first wall or
    shut door (a blocking sprite's when one is drawn nearer); the point it stops at lies that far
    ahead of the eye and that times tan(bearing) aside, and the eye sits behind the pilot's centre
    (WolfDetail.eye_x/eye_y), so the distance from the centre is exact without the map. A sector is
    its nearest column.
    """
    t = d.teacher
    perp = t.hit_distance.astype(np.float64)
    blocking = np.array([k not in NOT_OBSTACLES for k in t.sprite_kind])
    perp = np.where(blocking & np.isfinite(t.sprite_distance), np.minimum(perp, t.sprite_distance), perp)
    a = math.radians(pose.angle_deg)
    eye_behind = (pose.x - d.eye_x) * math.cos(a) + (pose.y - d.eye_y) * math.sin(a)
    width = perp.size
    tangents = (width / 2 - 0.5 - np.arange(width)) / d.focal_px
    from_centre = np.hypot(np.maximum(perp - eye_behind, 0.0), perp * tangents)
    groups = from_centre[: (width // sectors) * sectors].reshape(sectors, -1).min(axis=1)
    return tuple(float(x) for x in groups)


def free_behind(d: WolfDetail, pose: Pose, distance: float, radius: float) -> bool:
    """Room to back straight away: the body's box fits on floor (no wall, solid static or shut door)
    at every quarter tile up to `distance` behind the pilot."""
    back = math.radians(pose.angle_deg + 180.0)
    bx, by = math.cos(back), math.sin(back)
    steps = max(1, int(math.ceil(distance / 0.25)))
    for i in range(1, steps + 1):
        cx, cy = pose.x + bx * distance * i / steps, pose.y + by * distance * i / steps
        for ox in (-radius, radius):
            for oy in (-radius, radius):
                if not _floor(d, cx + ox, cy + oy):
                    return False
    return True


def _floor(d: WolfDetail, x: float, y: float) -> bool:
    column, row = tile_at(x, y)
    if not (0 <= column < d.grid.wall_code.shape[1] and 0 <= row < d.grid.wall_code.shape[0]):
        return False
    if d.grid.wall_code[row, column] or d.grid.obstacle[row, column]:
        return False
    door = d.door_at(column, row)
    return door is None or door.passable
