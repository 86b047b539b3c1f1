"""The fake engine's situation report: Facts from engines/fake.py's scripted world (tests, examples)."""

from __future__ import annotations

import math
from dataclasses import dataclass

from vdsg.engines.base import Observation, Units
from vdsg.engines.fake import FakeDetail
from vdsg.facts import Arm, Enemy, Facts, Pickup, PickupKind, relative_bearing
from vdsg.spec import Weapon

RANK = (Weapon.SHOTGUN, Weapon.CHAINGUN, Weapon.PISTOL, Weapon.FIST)
KINDS = {"health": PickupKind.HEALTH, "ammo": PickupKind.AMMO, "weapon": PickupKind.WEAPON, "key": PickupKind.KEY}


@dataclass
class FakeSituation:
    units: Units
    sectors: int = 16
    _last_health: float | None = None

    def report(self, obs: Observation[FakeDetail]) -> Facts:
        d: FakeDetail = obs.detail
        pose = obs.pose
        damage = 0.0 if self._last_health is None else max(0.0, self._last_health - obs.health)
        self._last_health = obs.health
        enemies, pickups = [], []
        for t in d.things:
            dist = math.hypot(t.x - pose.x, t.y - pose.y)
            bearing = relative_bearing(pose, t.x, t.y)
            if t.kind == "enemy":
                enemies.append(Enemy(t.id, "target", t.x, t.y, dist, bearing, t.id in d.in_view, True, 3.0))
            elif t.kind in KINDS:
                pickups.append(
                    Pickup(t.id, KINDS[t.kind], t.kind, t.x, t.y, dist, bearing, t.id in d.in_view,
                           weapon=t.weapon, key=t.key, feeds=(Weapon.PISTOL,) if t.kind == "ammo" else ())
                )
        arms = tuple(
            Arm(w, None if w is Weapon.FIST else d.ammo, RANK.index(w), capacity=None if w is Weapon.FIST else 200,
                melee_range=self.units.player_radius * 2 if w is Weapon.FIST else None)
            for w in sorted(d.carried, key=RANK.index)
        )
        limit = d.half_size - self.units.player_radius
        back = math.radians(pose.angle_deg + 180)
        bx, by = pose.x + 1.5 * self.units.units_per_metre * math.cos(back), pose.y + 1.5 * self.units.units_per_metre * math.sin(back)
        return Facts(
            tic=obs.tic,
            pose=pose,
            health=obs.health,
            armour=None,
            in_hand=d.in_hand,
            arms=arms,
            weapon_ready=True,
            enemies=tuple(sorted(enemies, key=lambda e: e.distance)),
            pickups=tuple(sorted(pickups, key=lambda p: p.distance)),
            threats=(),
            damage_taken=damage,
            ground_behind=abs(bx) < limit and abs(by) < limit,
            keys_held=d.keys,
            range_profile=self._profile(obs, d.half_size),
            counters=dict(obs.counters),
            wanted_weapons=tuple(p.id for p in pickups if p.kind is PickupKind.WEAPON and p.weapon not in d.carried),
            resupply_ids=tuple(p.id for p in pickups if p.kind in (PickupKind.AMMO, PickupKind.WEAPON)
                               and (p.weapon is None or p.weapon not in d.carried)),
        )

    def _profile(self, obs: Observation, half: float) -> tuple[float, ...]:
        """Distance to the square's wall along each view sector's central ray."""
        out = []
        fov = self.units.fov_deg
        for i in range(self.sectors):
            rel = fov / 2 - (i + 0.5) * fov / self.sectors
            a = math.radians(obs.pose.angle_deg + rel)
            dx, dy = math.cos(a), math.sin(a)
            tx = (half - obs.pose.x) / dx if dx > 1e-9 else (-half - obs.pose.x) / dx if dx < -1e-9 else math.inf
            ty = (half - obs.pose.y) / dy if dy > 1e-9 else (-half - obs.pose.y) / dy if dy < -1e-9 else math.inf
            out.append(min(tx, ty))
        return tuple(out)
