"""The damage ledger: who hurt the pilot, from how far, seen or unseen, doing what — so deaths are explained.

The engines say how much damage the pilot took, not from whom, so each hit is *attributed*: to a
projectile that was closing on the pilot at the previous decision and has vanished, else to the
floor when the report says the hit came on the beat of a floor that hurts and the pilot stands on
it, else to the nearest enemy facing the pilot, else to nothing seen (a shooter the report does not
list). The record and the summary say "attributed", never "caused".
"""

from __future__ import annotations

from collections import defaultdict
from dataclasses import dataclass, field

from vdsg.engines.base import Units
from vdsg.facts import Facts

UNSEEN = "unattributed"
FLOOR = "damaging floor"  # the floor the pilot stood on (nukage, slime, lava)


@dataclass(frozen=True)
class Hit:
    tic: int
    amount: float
    source: str  # enemy or projectile kind, or UNSEEN
    shooter_id: int | None
    distance_m: float | None
    in_view: bool
    goal: str | None

    def to_json(self) -> dict:
        return {
            "tic": self.tic, "amount": self.amount, "source": self.source, "shooter_id": self.shooter_id,
            "distance_m": None if self.distance_m is None else round(self.distance_m, 2),
            "in_view": self.in_view, "goal": self.goal,
        }

    def sentence(self) -> str:
        if self.source == UNSEEN:
            return f"{self.amount:g} damage from nothing the report could see, while {self.goal}"
        if self.source == FLOOR:
            return f"{self.amount:g} damage attributed to the damaging floor the pilot stood on, while {self.goal}"
        seen = "in view" if self.in_view else "not in view"
        return f"{self.amount:g} damage attributed to a {self.source} {self.distance_m:.1f} m away ({seen}), while {self.goal}"


@dataclass
class DamageLedger:
    units: Units
    hits: list[Hit] = field(default_factory=list)
    _previous: Facts | None = None

    def observe(self, facts: Facts, goal_before: str | None) -> Hit | None:
        """Attribute the damage this decision reports (taken during the previous goal's execution)."""
        hit = None
        if facts.damage_taken > 0:
            hit = self._attribute(facts, goal_before)
            self.hits.append(hit)
        self._previous = facts
        return hit

    def _attribute(self, facts: Facts, goal: str | None) -> Hit:
        m = self.units.units_per_metre
        prev = self._previous
        if prev is not None:
            now = {t.id for t in facts.threats}
            landed = [t for t in prev.threats if t.id not in now and t.eta_tics <= 2 * self.units.tics_per_decision]
            if landed:
                t = min(landed, key=lambda t: t.distance)
                return Hit(facts.tic, facts.damage_taken, t.kind, t.id, t.distance / m, True, goal)
        if facts.hurt_by_floor:
            return Hit(facts.tic, facts.damage_taken, FLOOR, None, None, False, goal)
        facing = [e for e in facts.enemies if e.faces_pilot]
        if facing:
            e = min(facing, key=lambda e: (not e.in_view, e.distance))
            return Hit(facts.tic, facts.damage_taken, e.kind, e.id, e.distance / m, e.in_view, goal)
        return Hit(facts.tic, facts.damage_taken, UNSEEN, None, None, False, goal)

    def by_source(self) -> dict[str, dict]:
        table: dict[str, dict] = defaultdict(lambda: {"damage": 0.0, "hits": 0, "in_view": 0})
        for h in self.hits:
            row = table[h.source]
            row["damage"] += h.amount
            row["hits"] += 1
            row["in_view"] += int(h.in_view)
        return dict(sorted(table.items(), key=lambda kv: -kv[1]["damage"]))

    def death(self, goal_at_death: str | None) -> dict:
        """Why the pilot died, for the summary."""
        last = self.hits[-1] if self.hits else None
        sources = self.by_source()
        top = next(iter(sources), None)
        sentence = (last.sentence() if last else "died with no damage recorded") + (
            f"; most damage overall from {top} ({sources[top]['damage']:.0f})" if top else ""
        )
        return {
            "sentence": sentence,
            "goal_at_death": goal_at_death,
            "last_hit": None if last is None else last.to_json(),
            "by_source": sources,
        }
