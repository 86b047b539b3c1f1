"""DOOM's situation report: F(s) from one ViZDoom observation — the only DOOM-specific decision stage.

Names are ZDoom class names as ViZDoom reports them (docs/doom.md §3.3); sizes from the engine's own
actor definitions (docs/doom.md §2.2). Enemies are "in view" when the labels buffer has pixels of
them this frame, not merely when the object list knows of them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Callable, Protocol

import numpy as np

from vdsg.cover import CoverMemory
from vdsg.engines.base import Observation, Pose, Units
from vdsg.doom.adapter import DoomDetail, ObjectInfo
from vdsg.doom.bestiary import MELEE_RANGE, PROJECTILE_RADII, monster
from vdsg.doom.floors import floor_beat_between
from vdsg.facts import CLEARANCE_BEARINGS, Arm, Enemy, Facts, Pickup, PickupKind, Threat, relative_bearing, wrap_deg
from vdsg.spec import SLOT_OF, Weapon


WEAPON_PICKUPS: dict[str, Weapon] = {
    "Shotgun": Weapon.SHOTGUN, "SuperShotgun": Weapon.SUPER_SHOTGUN, "Chaingun": Weapon.CHAINGUN,
    "RocketLauncher": Weapon.ROCKET_LAUNCHER, "PlasmaRifle": Weapon.PLASMA_RIFLE, "BFG9000": Weapon.BFG,
    "Chainsaw": Weapon.CHAINSAW, "Pistol": Weapon.PISTOL,
}
BULLETS = (Weapon.PISTOL, Weapon.CHAINGUN)
SHELLS = (Weapon.SHOTGUN, Weapon.SUPER_SHOTGUN)
ROCKETS = (Weapon.ROCKET_LAUNCHER,)
CELLS = (Weapon.PLASMA_RIFLE, Weapon.BFG)
AMMO_FEEDS: dict[str, tuple[Weapon, ...]] = {
    "Clip": BULLETS, "ClipBox": BULLETS, "Shell": SHELLS, "ShellBox": SHELLS,
    "RocketAmmo": ROCKETS, "RocketBox": ROCKETS, "Cell": CELLS, "CellPack": CELLS,
    "Backpack": BULLETS + SHELLS + ROCKETS + CELLS,
}
KEY_COLOURS: dict[str, str] = {
    "BlueCard": "blue", "BlueSkull": "blue", "RedCard": "red", "RedSkull": "red",
    "YellowCard": "yellow", "YellowSkull": "yellow",
}
# What a pickup gives (DOOM's item definitions): health/armour points, or rounds at skills 2–4.
PICKUP_AMOUNT: dict[str, float] = {
    "HealthBonus": 1, "Stimpack": 10, "Medikit": 25, "Soulsphere": 100, "Megasphere": 200, "Berserk": 100,
    "ArmorBonus": 1, "GreenArmor": 100, "BlueArmor": 200,
    "Clip": 10, "ClipBox": 50, "Shell": 4, "ShellBox": 20, "RocketAmmo": 1, "RocketBox": 5, "Cell": 20,
    "CellPack": 100, "Backpack": 10,
}
PICKUP_CATEGORIES: dict[str, PickupKind] = {
    "Health": PickupKind.HEALTH, "Armor": PickupKind.ARMOUR, "Ammo": PickupKind.AMMO,
    "Weapon": PickupKind.WEAPON, "Key": PickupKind.KEY, "Powerup": PickupKind.POWERUP,
}
# Projectiles that hurt; BulletPuff shares the category but is a spent bullet's smoke.
HARMLESS_EXPLOSIVES = frozenset({"BulletPuff"})
PROJECTILE_RADIUS = 8.0  # the margin a flight is looked at within (twice pilot plus this)

# Slot → the weapons it holds, in the order ViZDoom's WEAPONn count fills them for DOOM's IWADs.
SLOT_WEAPONS: dict[int, tuple[Weapon, ...]] = {
    1: (Weapon.FIST, Weapon.CHAINSAW), 2: (Weapon.PISTOL,), 3: (Weapon.SHOTGUN, Weapon.SUPER_SHOTGUN),
    4: (Weapon.CHAINGUN,), 5: (Weapon.ROCKET_LAUNCHER,), 6: (Weapon.PLASMA_RIFLE,), 7: (Weapon.BFG,),
}
# Best first, for the actuator's "best permitted weapon". Rockets splash: keep them for range.
WEAPON_RANK: tuple[Weapon, ...] = (
    Weapon.SUPER_SHOTGUN, Weapon.PLASMA_RIFLE, Weapon.CHAINGUN, Weapon.SHOTGUN, Weapon.ROCKET_LAUNCHER,
    Weapon.BFG, Weapon.PISTOL, Weapon.CHAINSAW, Weapon.FIST,
)
AMMO_VARIABLE: dict[Weapon, str] = {
    Weapon.PISTOL: "AMMO2", Weapon.CHAINGUN: "AMMO2", Weapon.SHOTGUN: "AMMO3", Weapon.SUPER_SHOTGUN: "AMMO3",
    Weapon.ROCKET_LAUNCHER: "AMMO5", Weapon.PLASMA_RIFLE: "AMMO6", Weapon.BFG: "AMMO6",
}
AMMO_CAPACITY: dict[str, int] = {"AMMO2": 200, "AMMO3": 50, "AMMO5": 50, "AMMO6": 300}
FLOOR_CONTACT = 1.0  # map units above its floor at which the pilot still stands on it
ROCKET_SPLASH = 128.0  # a rocket's blast radius: closer than this it hurts the shooter
MELEE_REACH = 64.0  # fist and chainsaw reach (MELEERANGE)

# The depth buffer's scale along the view axis (docs/doom.md §5, re-measured by `vdsg calibrate depth`).
DEPTH_UNITS_PER_STEP = 7.3
RANGE_SECTORS = 64


class Ground(Protocol):
    """What the report asks of the navigator: how far the ground stays walkable along bearings
    relative to the pilot's heading (up to a horizon)."""

    def rooms(self, pose: Pose, bearings_deg: tuple[float, ...], horizon: float) -> tuple[float, ...]: ...


@dataclass
class DoomSituation:
    """Builds Facts from successive DOOM observations (it keeps what one frame cannot say)."""

    units: Units
    ground: Ground | None = None
    radar_range_m: float = 30.0
    retreat_room_m: float = 1.5  # ground behind: this much open straight back
    clearance_m: float = 3.0  # how far to look for open ground along CLEARANCE_BEARINGS
    fast_monsters: bool = False  # the skill's fast monsters (Nightmare): the kinds marked fast walk twice as fast
    _last_damage_taken: float = 0.0
    _keys_held: set[str] = field(default_factory=set)
    _keys_seen: dict[int, tuple[str, float, float]] = field(default_factory=dict)
    _reachable: Callable[[int], bool] | None = None
    _cover: CoverMemory | None = None
    # The sectors (WAD index) whose floor hurts (vdsg/doom/floors.py); empty: none known.
    hurting_sectors: frozenset[int] = frozenset()
    _last_tic: int | None = None

    def set_reachability(self, reachable: Callable[[int], bool] | None) -> None:
        """The navigator's answer to "is this pickup (by id) still within reach?" (None: assume so)."""
        self._reachable = reachable

    def report(self, obs: Observation[DoomDetail]) -> Facts:
        detail: DoomDetail = obs.detail
        v = detail.variables
        pose = obs.pose
        arms = _arms(v)
        carried = {a.weapon for a in arms}
        visible_ids = {l.object_id for l in detail.labels if l.category != "Self"}
        columns = _label_columns(detail)
        damage = v["DAMAGE_TAKEN"] - self._last_damage_taken
        self._last_damage_taken = v["DAMAGE_TAKEN"]
        hurting, by_floor = self._floor(detail, obs.tic, damage > 0)
        enemies, pickups, threats = [], [], []
        radar = self.units.units_per_metre * self.radar_range_m
        for o in detail.objects:
            distance = math.hypot(o.x - pose.x, o.y - pose.y)
            if o.category == "Monster":
                enemies.append(_enemy(o, pose, distance, o.id in visible_ids, columns.get(o.id), self.units,
                                      self.fast_monsters))
            elif o.category in PICKUP_CATEGORIES and distance <= radar:
                pickups.append(_pickup(o, pose, distance, o.id in visible_ids))
            elif o.category == "Explosive" and o.name not in HARMLESS_EXPLOSIVES:
                threat = _threat(o, pose, self.units.player_radius)
                if threat is not None:
                    threats.append(threat)
        self._track_keys(pickups, pose)
        enemies.sort(key=lambda e: e.distance)
        pickups.sort(key=lambda p: p.distance)
        in_hand = _in_hand(v, carried)
        # One look at the ground along eight bearings gives both the clearance and the ground behind.
        m = self.units.units_per_metre
        clearance = None
        if self.ground is not None:
            clearance = self.ground.rooms(pose, CLEARANCE_BEARINGS, max(self.clearance_m, self.retreat_room_m) * m)
        behind = clearance is not None and clearance[CLEARANCE_BEARINGS.index(180.0)] >= self.retreat_room_m * m
        if self._cover is None:
            self._cover = CoverMemory(self.units)
        shooters = [e for e in enemies if e.in_view and e.faces_pilot and not e.melee_only]
        cover = self._cover.cover_from(pose, shooters)
        self._cover.observe(obs.tic, pose, enemies)
        return Facts(
            tic=obs.tic,
            pose=pose,
            health=obs.health,
            armour=obs.armour,
            in_hand=in_hand,
            arms=tuple(arms),
            weapon_ready=v["ATTACK_READY"] > 0,
            enemies=tuple(enemies),
            pickups=tuple(pickups),
            threats=tuple(threats),
            damage_taken=max(0.0, damage),
            ground_behind=behind,
            keys_held=frozenset(self._keys_held),
            range_profile=range_profile(detail.depth),
            counters=dict(obs.counters),
            wanted_weapons=self._wanted_weapons(pickups, carried),
            resupply_ids=self._resupply(pickups, v, carried),
            clearance=clearance,
            cover=cover,
            hurting_floor=hurting,
            hurt_by_floor=by_floor,
        )

    def _floor(self, detail: DoomDetail, tic: int, hit: bool) -> tuple[bool, bool]:
        """Whether the pilot stands on a floor that hurts, and whether a hit this decision came on
        that floor's beat (the pilot's sector is the engine's own, its floor the live height)."""
        after, self._last_tic = self._last_tic, tic
        if not self.hurting_sectors:
            return False, False
        me = next((o for o in detail.objects if o.category == "Self"), None)
        if me is None or me.sector_id not in self.hurting_sectors:
            return False, False
        floor = next((f for index, f, _ in detail.sector_heights if index == me.sector_id), None)
        if floor is not None and me.z > floor + FLOOR_CONTACT:
            return False, False  # in the air over it (a jump, a fall): the floor hurts only underfoot
        beat = after is not None and floor_beat_between(after, tic)
        return True, hit and beat

    # --- what is worth fetching ----------------------------------------------------------------

    def _reach(self, p: Pickup) -> bool:
        return self._reachable is None or self._reachable(p.id)

    def _wanted_weapons(self, pickups: list[Pickup], carried: set[Weapon]) -> tuple[int, ...]:
        """Guns that shoot (slot three and up), not carried, within reach; nearest first."""
        return tuple(
            p.id
            for p in pickups
            if p.kind is PickupKind.WEAPON and p.weapon is not None and SLOT_OF[p.weapon] >= 3
            and p.weapon not in carried and self._reach(p)
        )

    def _resupply(self, pickups: list[Pickup], v: dict[str, float], carried: set[Weapon]) -> tuple[int, ...]:
        """Wanted guns first (nearest first), then ammunition for a carried gun whose pool is not full."""
        out = []
        for p in pickups:
            if p.kind is not PickupKind.AMMO or not self._reach(p):
                continue
            pools = {AMMO_VARIABLE[w] for w in p.feeds if w in carried}
            if any(v[pool] < AMMO_CAPACITY[pool] for pool in pools):
                out.append(p.id)
        return self._wanted_weapons(pickups, carried) + tuple(out)

    def _track_keys(self, pickups: list[Pickup], pose: Pose) -> None:
        """A key that was on the radar and vanished while the pilot stood on it is held."""
        present = {p.id for p in pickups}
        touch = self.units.player_radius * 4
        for key_id, (colour, x, y) in list(self._keys_seen.items()):
            if key_id not in present:
                if math.hypot(x - pose.x, y - pose.y) <= touch:
                    self._keys_held.add(colour)
                del self._keys_seen[key_id]
        for p in pickups:
            if p.kind is PickupKind.KEY and p.key:
                self._keys_seen[p.id] = (p.key, p.x, p.y)


def _enemy(o: ObjectInfo, pose: Pose, distance: float, in_view: bool, columns: tuple[int, int] | None,
           units: Units, fast: bool) -> Enemy:
    to_pilot = math.degrees(math.atan2(pose.y - o.y, pose.x - o.x))
    kind = monster(o.name)
    return Enemy(
        id=o.id,
        kind=o.name,
        x=o.x,
        y=o.y,
        distance=distance,
        bearing_deg=relative_bearing(pose, o.x, o.y),
        in_view=in_view,
        faces_pilot=abs(wrap_deg(o.angle - to_pilot)) <= 45.0,
        radius=kind.radius,
        columns=columns,
        speed=kind.pace(units.tics_per_second, fast),
        reach=MELEE_RANGE + units.player_radius if kind.melee else 0.0,
        melee_only=kind.attack == "melee",
        hitscan=kind.attack == "hitscan",
    )


def _pickup(o: ObjectInfo, pose: Pose, distance: float, in_view: bool) -> Pickup:
    return Pickup(
        id=o.id,
        kind=PICKUP_CATEGORIES[o.category],
        name=o.name,
        x=o.x,
        y=o.y,
        distance=distance,
        bearing_deg=relative_bearing(pose, o.x, o.y),
        in_view=in_view,
        weapon=WEAPON_PICKUPS.get(o.name),
        key=KEY_COLOURS.get(o.name),
        feeds=AMMO_FEEDS.get(o.name, ()),
        amount=PICKUP_AMOUNT.get(o.name, 0.0),
    )


def _threat(o: ObjectInfo, pose: Pose, player_radius: float) -> Threat | None:
    """A projectile whose straight flight passes near the pilot, or None."""
    rx, ry = pose.x - o.x, pose.y - o.y
    speed2 = o.vx * o.vx + o.vy * o.vy
    if speed2 <= 1e-6:
        return None
    t = (rx * o.vx + ry * o.vy) / speed2  # tics to the closest approach
    if t <= 0:
        return None
    mx, my = rx - o.vx * t, ry - o.vy * t  # from the closest point of its flight to the pilot
    miss = math.hypot(mx, my)
    if miss > 2 * (player_radius + PROJECTILE_RADIUS):
        return None
    if miss < 1e-6:  # dead centre: either side of its line will do
        mx, my = -o.vy, o.vx
    away = wrap_deg(math.degrees(math.atan2(my, mx)) - pose.angle_deg)
    return Threat(o.id, o.name, math.hypot(rx, ry), relative_bearing(pose, o.x, o.y), t, miss, away,
                  speed=math.sqrt(speed2), radius=PROJECTILE_RADII.get(o.name, PROJECTILE_RADIUS))


def _arms(v: dict[str, float]) -> list[Arm]:
    carried: list[Weapon] = []
    for slot, weapons in SLOT_WEAPONS.items():
        count = int(v[f"WEAPON{slot}"])
        carried.extend(weapons[: max(0, count)])
    arms = []
    for w in carried:
        ammo_var = AMMO_VARIABLE.get(w)
        arms.append(
            Arm(
                weapon=w,
                ammo=None if ammo_var is None else int(v[ammo_var]),
                rank=WEAPON_RANK.index(w),
                min_range=ROCKET_SPLASH if w is Weapon.ROCKET_LAUNCHER else 0.0,
                melee_range=MELEE_REACH if w in (Weapon.FIST, Weapon.CHAINSAW) else None,
                capacity=None if ammo_var is None else AMMO_CAPACITY[ammo_var],
            )
        )
    return sorted(arms, key=lambda a: a.rank)


def _in_hand(v: dict[str, float], carried: set[Weapon]) -> Weapon | None:
    """The weapon up. ViZDoom reports only its slot.

    SPEC: within a shared slot (fist and chainsaw, shotgun and super shotgun) ViZDoom cannot say
    which one is up; this reports the later one when both are carried, since DOOM raises a weapon
    when it is picked up. If the guess is wrong, an order naming one of the two is judged as
    though the other were in hand.
    """
    slot = int(v["SELECTED_WEAPON"])
    options = [w for w in SLOT_WEAPONS.get(slot, ()) if w in carried]
    return options[-1] if options else None


def carried_and_in_hand(v: dict[str, float]) -> tuple[set[Weapon], Weapon | None]:
    """The weapons carried and the one in hand, from `WEAPON1`..`WEAPON7` and `SELECTED_WEAPON` (for
    code that reads ViZDoom's variables without a whole situation report, such as the Gymnasium wrapper)."""
    carried = {a.weapon for a in _arms({**{k: 0.0 for k in AMMO_CAPACITY}, **v})}
    return carried, _in_hand(v, carried)


def _label_columns(detail: DoomDetail) -> dict[int, tuple[int, int]]:
    return {l.object_id: (l.x, l.x + l.width) for l in detail.labels}


def range_profile(depth: np.ndarray, sectors: int = RANGE_SECTORS) -> tuple[float, ...]:
    """Distance to the nearest obstacle at eye level per view sector, from the depth buffer's middle rows.

    Values at the buffer's saturation (⌊255·H/480⌋) mean "at least that far".
    """
    h, w = depth.shape
    band = depth[h // 2 - 2 : h // 2 + 2].min(axis=0).astype(np.float32)
    groups = band[: (w // sectors) * sectors].reshape(sectors, -1).min(axis=1)
    return tuple(float(x) * DEPTH_UNITS_PER_STEP for x in groups)
