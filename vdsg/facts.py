"""F(s), the situation report: plain facts about one decision, the same shape for every engine.

An engine's situation report (vdsg/doom/situation.py, vdsg/wolf/situation.py) fills these from one Observation; everything after
it — atoms, the spec, actors, the actuator, the record — reads only these types. Lengths are in the
engine's own unit (Units.length_unit); bearings are degrees relative to the pilot's heading,
positive to the left (counter-clockwise), in (-180, 180].
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from enum import Enum

from vdsg.engines.base import Pose
from vdsg.spec import Weapon


class PickupKind(Enum):
    HEALTH = "health"
    ARMOUR = "armour"
    AMMO = "ammo"
    WEAPON = "weapon"
    KEY = "key"
    POWERUP = "powerup"
    TREASURE = "treasure"


@dataclass(frozen=True)
class Enemy:
    id: int
    kind: str
    x: float
    y: float
    distance: float
    bearing_deg: float
    in_view: bool  # pixels of it are on screen this frame (the engine's own labels), not just listed
    faces_pilot: bool
    radius: float
    columns: tuple[int, int] | None = None  # leftmost, rightmost screen column when in view
    # What the engine's own definition of its kind says (unknown: zero and False, and no footwork
    # reads anything into them):
    speed: float = 0.0  # how fast it walks toward the pilot, length units per second
    reach: float = 0.0  # how close its melee attack lands, centre to centre (0: it has none)
    melee_only: bool = False  # it hurts only at arm's length (it has no ranged attack)
    hitscan: bool = False  # its ranged attack hits at once (no projectile to step away from)


@dataclass(frozen=True)
class Pickup:
    id: int
    kind: PickupKind
    name: str
    x: float
    y: float
    distance: float
    bearing_deg: float
    in_view: bool
    weapon: Weapon | None = None  # for WEAPON pickups
    key: str | None = None  # colour, for KEY pickups
    feeds: tuple[Weapon, ...] = ()  # for AMMO pickups: the weapons this ammunition feeds
    amount: float = 0.0  # what it gives: health or armour points, rounds of ammunition


@dataclass(frozen=True)
class Threat:
    """A projectile on its way: it will pass within `miss_distance` of the pilot in `eta_tics`."""

    id: int
    kind: str
    distance: float
    bearing_deg: float
    eta_tics: float
    miss_distance: float
    away_bearing_deg: float = 90.0  # the direction, relative to the heading, that leaves its line fastest
    speed: float = 0.0  # length units per tic along its line
    radius: float = 0.0  # its own radius: it hits when it passes within this plus the pilot's

    def along_line(self, bearing_deg: float) -> float:
        """How much of a step along `bearing_deg` runs along the projectile's line (|cos| of the
        angle to its line: 1 along it, 0 straight across it)."""
        return abs(math.sin(math.radians(bearing_deg - self.away_bearing_deg)))


@dataclass(frozen=True)
class Arm:
    """One carried weapon: its ammunition (None when it needs none) and its place in the ranking."""

    weapon: Weapon
    ammo: int | None
    rank: int  # lower is better
    min_range: float = 0.0  # closer than this it hurts the pilot (rockets)
    melee_range: float | None = None  # only reaches this far (fist, chainsaw, knife)
    capacity: int | None = None  # the most ammunition its pool holds

    @property
    def usable(self) -> bool:
        return self.ammo is None or self.ammo > 0


@dataclass(frozen=True)
class Facts:
    """Everything the runtime knows about one decision."""

    tic: int
    pose: Pose
    health: float
    armour: float | None
    in_hand: Weapon | None
    arms: tuple[Arm, ...]  # carried weapons, best first
    weapon_ready: bool
    enemies: tuple[Enemy, ...]
    pickups: tuple[Pickup, ...]
    threats: tuple[Threat, ...]
    damage_taken: float  # since the previous decision
    ground_behind: bool
    keys_held: frozenset[str]
    range_profile: tuple[float, ...] | None  # distance to the first obstacle per view column sector
    counters: dict[str, float] = field(default_factory=dict)
    wanted_weapons: tuple[int, ...] = ()  # pickup ids of guns worth fetching, nearest first
    resupply_ids: tuple[int, ...] = ()  # pickup ids that RESUPPLY may route to, nearest first
    clearance: tuple[float, ...] | None = None  # open ground along CLEARANCE_BEARINGS, up to a horizon
    # A recent position from which every enemy in view that faces the pilot with a ranged attack was
    # hidden (vdsg/cover.py): going back there breaks their line of sight. None: none known.
    cover: tuple[float, float] | None = None
    # The pilot stands on a floor that hurts it (nukage, slime, lava: the engine's own sector
    # types), and whether the damage this decision came on that floor's beat: a hit no enemy made,
    # so nothing to turn and look for. False where the engine has no such floors.
    hurting_floor: bool = False
    hurt_by_floor: bool = False

    @property
    def carried(self) -> frozenset[Weapon]:
        return frozenset(a.weapon for a in self.arms)

    @property
    def hit_recently(self) -> bool:
        return self.damage_taken > 0

    def visible_enemies(self) -> tuple[Enemy, ...]:
        return tuple(e for e in self.enemies if e.in_view)

    def pickup(self, pickup_id: int) -> Pickup | None:
        return next((p for p in self.pickups if p.id == pickup_id), None)

    def to_json(self) -> dict:
        """A compact rendering for the record (the atoms are recorded separately and in full)."""
        return {
            "tic": self.tic,
            "health": self.health,
            "armour": self.armour,
            "in_hand": None if self.in_hand is None else self.in_hand.name.lower(),
            "ammo": {a.weapon.name.lower(): a.ammo for a in self.arms},
            "enemies_in_view": [
                {"id": e.id, "kind": e.kind, "distance": round(e.distance, 1), "bearing_deg": round(e.bearing_deg, 1)}
                for e in self.visible_enemies()
            ],
            "damage_taken": self.damage_taken,
            "keys": sorted(self.keys_held),
            # only where it is so (most decisions stand on no such floor)
            **({"hurting_floor": True, "hurt_by_floor": self.hurt_by_floor} if self.hurting_floor else {}),
        }


CLEARANCE_BEARINGS: tuple[float, ...] = (0.0, 45.0, 90.0, 135.0, 180.0, -135.0, -90.0, -45.0)


SUSPECT_REACH_M = 25.0  # an unseen enemy farther than this is not taken for the one shooting


def suspects(f: Facts, units_per_metre: float) -> list[Enemy]:
    """Enemies on the radar but not in view that face the pilot within reach, nearest first: the
    ones most likely to be shooting it when it is hit with no enemy in view."""
    reach = SUSPECT_REACH_M * units_per_metre
    return sorted((e for e in f.enemies if not e.in_view and e.faces_pilot and e.distance <= reach),
                  key=lambda e: e.distance)


def best_health(f: Facts, units_per_metre: float) -> Pickup | None:
    """The health pickup in view worth the most per metre of the way (None when none is in view)."""
    seen = [p for p in f.pickups if p.kind is PickupKind.HEALTH and p.in_view]
    if not seen:
        return None
    return max(seen, key=lambda p: max(p.amount, 1.0) / (p.distance / units_per_metre + 2.0))


def relative_bearing(pose: Pose, x: float, y: float) -> float:
    """Bearing of (x, y) from the pilot, degrees, positive to the left, in (-180, 180]."""
    absolute = math.degrees(math.atan2(y - pose.y, x - pose.x))
    return wrap_deg(absolute - pose.angle_deg)


def wrap_deg(angle: float) -> float:
    """An angle in (-180, 180]."""
    wrapped = math.fmod(angle, 360.0)
    if wrapped <= -180.0:
        wrapped += 360.0
    elif wrapped > 180.0:
        wrapped -= 360.0
    return wrapped
