"""A scripted engine for tests and examples: a flat walled square, things that appear on cue.

It follows the Engine protocol exactly (vdsg/engines/base.py), so the runtime, the record and the
audit can be exercised in milliseconds without a real game. Movement is simple and deterministic:
a fixed pace per tic (doubled with SPEED), binary turns at a fixed rate or an exact turn, and
walls that stop the pilot at the square's edge.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from typing import Any, ClassVar

from vdsg.engines.base import Observation, Outcome, Pose, Units
from vdsg.engines.guard import EpisodeGuard
from vdsg.spec import Button, MaskedCommand, Weapon

FAKE_UNITS = Units(
    length_unit="fake unit",
    units_per_metre=10.0,
    tics_per_second=20.0,
    tics_per_decision=2,
    player_radius=3.0,
    fov_deg=90.0,
    full_health=100.0,
)
WALK_PER_TIC = 1.0  # fake units per tic; twice that with SPEED
TURN_PER_TIC = 5.0  # degrees per tic for a binary turn
# The scripted world can hand the pilot any weapon of the spec (`give_at`), so every order naming one is taken.
FAKE_WEAPONS: frozenset[Weapon] = frozenset(Weapon)
SLOT_WEAPON = {1: Weapon.FIST, 2: Weapon.PISTOL, 3: Weapon.SHOTGUN, 4: Weapon.CHAINGUN}


@dataclass(frozen=True)
class Thing:
    """Something in the fake world. kind: enemy, health, ammo, weapon, key, exit."""

    id: int
    kind: str
    x: float
    y: float
    appears_tic: int = 0
    weapon: Weapon | None = None
    key: str | None = None
    health: float = 20.0
    shoots: float = 0.0  # damage per decision dealt to the pilot while it is in view of it


@dataclass
class FakeDetail:
    """The fake situation report's input: every thing alive, what is in view, the pilot's kit."""

    things: tuple[Thing, ...]
    in_view: frozenset[int]
    carried: frozenset[Weapon]
    in_hand: Weapon
    ammo: int
    keys: frozenset[str]
    half_size: float


@dataclass
class FakeEngine:
    """The scripted world. `things` appear at their tic; reaching an `exit` thing ends the episode."""

    things: tuple[Thing, ...] = ()
    half_size: float = 200.0
    timeout_tics: int = 4000
    give_at: dict[int, Weapon] = field(default_factory=dict)  # tic → weapon handed to the pilot
    name: str = "fake"
    units: Units = FAKE_UNITS
    detail_type: ClassVar[type] = FakeDetail

    def __post_init__(self) -> None:
        self._guard = EpisodeGuard()

    def describe(self) -> dict[str, Any]:
        return {"engine": "fake", "things": len(self.things), "half_size": self.half_size}

    def reset(self, seed: int) -> Observation[FakeDetail]:
        self._guard.reset()
        self._tic = 0
        self._pose = Pose(0.0, 0.0, 0.0)
        self._health = 100.0
        self._alive = {t.id: t for t in self.things}
        self._carried = {Weapon.FIST, Weapon.PISTOL}
        self._in_hand = Weapon.PISTOL
        self._ammo = 50
        self._keys: set[str] = set()
        self._counters = {"kills_map": 0.0, "damage_dealt": 0.0, "shots_on_target": 0.0, "shots_fired": 0.0,
                          "damage_taken": 0.0}
        return self._observe(None)

    def step(self, command: MaskedCommand, tics: int) -> Observation[FakeDetail]:
        self._guard.step(command, tics)
        for _ in range(int(tics)):
            self._tic_once(command, tics)
            if self._tic in self.give_at:
                self._carried.add(self.give_at[self._tic])
        shot = self._fire(command)
        damage = sum(t.shoots for t in self._alive.values() if t.kind == "enemy" and t.id in self._visible())
        self._health -= damage
        self._counters["damage_taken"] += damage
        outcome = None
        if self._health <= 0:
            outcome = Outcome.DIED
        elif any(t.kind == "exit" and math.hypot(t.x - self._pose.x, t.y - self._pose.y) < 10 for t in self._present()):
            outcome = Outcome.EXIT_REACHED
        elif self._tic >= self.timeout_tics:
            outcome = Outcome.TIMED_OUT
        self._pickups()
        return self._observe(outcome, shot)

    def close(self) -> None:
        self._guard.close()

    def __enter__(self) -> "FakeEngine":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- the world -----------------------------------------------------------------------------

    def _tic_once(self, c: MaskedCommand, tics: int) -> None:
        p = c.pressed
        angle = self._pose.angle_deg
        if c.turn_deg is not None:
            angle += c.turn_deg / max(1, tics)
        else:
            angle += TURN_PER_TIC * (p[Button.TURN_LEFT] - p[Button.TURN_RIGHT])
        pace = WALK_PER_TIC * (2.0 if p[Button.SPEED] else 1.0)
        forward = pace * (p[Button.FORWARD] - p[Button.BACK])
        side = pace * (p[Button.STRAFE_LEFT] - p[Button.STRAFE_RIGHT])
        a = math.radians(angle)
        x = self._pose.x + forward * math.cos(a) - side * math.sin(a)
        y = self._pose.y + forward * math.sin(a) + side * math.cos(a)
        limit = self.half_size - self.units.player_radius
        self._pose = Pose(max(-limit, min(limit, x)), max(-limit, min(limit, y)), angle % 360.0)
        for slot, weapon in SLOT_WEAPON.items():
            if p[Button.SELECT_1 + slot - 1] and weapon in self._carried:
                self._in_hand = weapon
        self._tic += 1

    def _present(self) -> list[Thing]:
        return [t for t in self._alive.values() if t.appears_tic <= self._tic]

    def _bearing(self, t: Thing) -> float:
        b = math.degrees(math.atan2(t.y - self._pose.y, t.x - self._pose.x)) - self._pose.angle_deg
        return (b + 180.0) % 360.0 - 180.0

    def _visible(self) -> frozenset[int]:
        half = self.units.fov_deg / 2
        return frozenset(t.id for t in self._present() if abs(self._bearing(t)) <= half)

    def _fire(self, c: MaskedCommand) -> bool:
        if not c.pressed[Button.TRIGGER]:
            return False
        self._counters["shots_fired"] += 1
        if self._in_hand is not Weapon.FIST:
            if self._ammo <= 0:
                return False
            self._ammo -= 1
        targets = [t for t in self._present() if t.kind == "enemy" and abs(self._bearing(t)) < 5.0]
        if not targets:
            return False
        target = min(targets, key=lambda t: math.hypot(t.x - self._pose.x, t.y - self._pose.y))
        self._counters["shots_on_target"] += 1
        self._counters["damage_dealt"] += 10
        left = target.health - 10
        if left <= 0:
            del self._alive[target.id]
            self._counters["kills_map"] += 1
        else:
            self._alive[target.id] = replace(target, health=left)
        return True

    def _pickups(self) -> None:
        for t in self._present():
            if t.kind in ("health", "ammo", "weapon", "key") and math.hypot(t.x - self._pose.x, t.y - self._pose.y) < 8:
                if t.kind == "health":
                    self._health = min(100.0, self._health + 25)
                elif t.kind == "ammo":
                    self._ammo += 10
                elif t.kind == "weapon" and t.weapon is not None:
                    self._carried.add(t.weapon)
                elif t.kind == "key" and t.key:
                    self._keys.add(t.key)
                del self._alive[t.id]

    def _observe(self, outcome: Outcome | None, shot: bool = False) -> Observation[FakeDetail]:
        terminal = outcome is not None
        detail = FakeDetail(
            things=tuple(self._present()),
            in_view=self._visible(),
            carried=frozenset(self._carried),
            in_hand=self._in_hand,
            ammo=self._ammo,
            keys=frozenset(self._keys),
            half_size=self.half_size,
        )
        return self._guard.observed(Observation(
            tic=self._tic,
            pose=self._pose,
            health=self._health,
            armour=None,
            frame=None,
            terminal=terminal,
            outcome=outcome,
            detail=None if terminal else detail,
            counters=dict(self._counters),
        ))
