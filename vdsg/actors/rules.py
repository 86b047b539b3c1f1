"""The rule policy actor: π_R over what the facts make pressing (docs/design.md §1, "Rule policy").

Each goal is *wanted* or not by a plain rule over the facts; the proposal scores every goal by
π_R's fixed priority, lifted above all unwanted goals when wanted. spec.select then executes the
highest-priority wanted goal the contract permits — or, if none is permitted, the highest-priority
permitted goal. No fitted parameters; the only state is the time of the last hit (for SEARCH;
a hit the floor underfoot dealt does not count: no enemy made it).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from vdsg.actors.base import Proposal
from vdsg.engines.base import Units
from vdsg.facts import Enemy, Facts, best_health, suspects
from vdsg.spec import GOALS, PRIORITY, PRIORITY_SCORES, Goal

WANTED_LIFT = 100.0  # larger than any gap between priority scores


@dataclass(frozen=True)
class RuleThresholds:
    """Every rule's threshold, in metres, seconds and fractions of full health — never engine units."""

    heal_below: float = 0.5  # of full health, a health pickup anywhere in view
    heal_near_below: float = 0.8  # of full health, when the pickup is near
    heal_near_m: float = 4.0
    heal_worth: float = 0.1  # of full health: a smaller pickup is worth a detour only when near
    danger_m: float = 8.0  # an enemy in view this close comes before any pickup
    retreat_health_below: float = 0.25
    dodge_within_s: float = 1.0
    search_after_hit_s: float = 2.0
    ammo_low_fraction: float = 0.25
    engage_within_m: float = 20.0  # farther than this, only an enemy facing the pilot is engaged
    melee_within_m: float = 3.0  # with nothing but a melee weapon, engage only this close
    futile_after_s: float = 3.0  # engaging one enemy this long without a shot on target...
    futile_for_s: float = 10.0  # ...leaves it alone this long (a ledge or a window in the way)
    strike_lead_s: float = 0.5  # an enemy that reaches arm's length within this is never left alone as futile
    outgunned_hurt_below: float = 0.5  # of full health: hit by one hitscanner in view, the pilot takes cover
    outgunned_by: int = 2  # this many hitscanners in view facing the pilot: it takes cover whatever its health


class RuleActor:
    """The rule policy as an actor."""

    name = "rules"

    def __init__(self, units: Units, thresholds: RuleThresholds = RuleThresholds()) -> None:
        self.units = units
        self.t = thresholds
        self.reset(0)

    def reset(self, seed: int) -> None:
        self._last_hit_tic = None
        self._engaged: tuple[int, int, float] | None = None  # (enemy id, since tic, shots on target then)
        self._futile: dict[int, int] = {}  # enemy id → tic until which it is left alone

    def propose(self, facts: Facts, domain: frozenset[Goal]) -> Proposal:
        # A hit on the beat of the floor underfoot is the floor's: no shooter to turn and look for
        # (standing to look, on nukage, is how the pilot died in pits it had walked into).
        if facts.hit_recently and not facts.hurt_by_floor:
            self._last_hit_tic = facts.tic
        wanted = self.wanted(facts)
        scores = tuple(PRIORITY_SCORES[g] + (WANTED_LIFT if g in wanted else 0.0) for g in GOALS)
        barred = [g for g in PRIORITY if g in wanted and g not in domain]
        fallback = "nothing it wants is permitted: the highest-priority permitted goal"
        if barred:
            first = barred[0]
            fallback = f"{first.name} is wanted ({wanted[first]}) but not permitted: the highest-priority permitted goal"
        return Proposal(scores, wanted, default_reason=fallback)

    # --- the rules -----------------------------------------------------------------------------

    def wanted(self, f: Facts) -> dict[Goal, str]:
        """Each wanted goal with the sentence that says why."""
        u, t = self.units, self.t
        out: dict[Goal, str] = {}
        full = u.full_health
        seen = f.visible_enemies()
        m = u.units_per_metre

        p = best_health(f, m)
        threatened = any(e.distance < t.danger_m * m for e in seen)
        if p is not None and not threatened:
            near = p.distance < t.heal_near_m * m
            worth = p.amount >= t.heal_worth * full or near
            if worth and (f.health < t.heal_below * full or (f.health < t.heal_near_below * full and near)):
                out[Goal.HEAL] = f"health {f.health:.0f} and a {p.name} in view {p.distance / m:.1f} m away"

        if seen:
            e = seen[0]
            arm = next((a for a in f.arms if a.weapon == f.in_hand), None)
            if arm is not None and e.distance < arm.min_range:
                out[Goal.RETREAT] = f"{e.kind} {e.distance / m:.1f} m away, inside the {arm.weapon.name.lower()}'s blast"
            elif f.health < t.retreat_health_below * full and e.distance < 3 * m:
                out[Goal.RETREAT] = f"health {f.health:.0f} with a {e.kind} {e.distance / m:.1f} m away"
            elif f.cover is not None:
                reason = self._outgunned(f, seen)
                if reason:
                    out[Goal.RETREAT] = reason

        soon = [x for x in f.threats if x.eta_tics <= t.dodge_within_s * u.tics_per_second]
        if soon:
            x = soon[0]
            side = "left" if x.bearing_deg > 0 else "right"
            out[Goal.DODGE] = f"a {x.kind} arriving in {x.eta_tics / u.tics_per_second:.1f} s from the {side}"

        ranged = any(a.usable and a.melee_range is None for a in f.arms)
        reach = (t.engage_within_m if ranged else t.melee_within_m) * m
        worth = [e for e in seen if (e.distance <= reach or (ranged and e.faces_pilot))
                 and (not self._is_futile(e.id, f.tic) or self._strikes_soon(e))]
        if worth and any(a.usable for a in f.arms):
            e = worth[0]
            self._track_engagement(e.id, f)
            side = "left" if e.bearing_deg > 0 else "right"
            facing = ", facing the pilot" if e.faces_pilot else ""
            out[Goal.ATTACK] = f"a {e.kind} in view {e.distance / m:.1f} m away, {abs(e.bearing_deg):.0f}° {side}{facing}"

        # Turning to find a shooter is worth it only with a gun to answer it (with a blade alone the
        # pilot would stop to look, be shot again, and look again), and not when the suspect the
        # actuator turns to (the nearest) is one the pilot has given up on: it would see it, leave
        # it alone, turn back to the route, be hit, and turn to it again.
        recently_hit = self._last_hit_tic is not None and f.tic - self._last_hit_tic <= t.search_after_hit_s * u.tics_per_second
        if not seen and recently_hit and ranged:
            likely = suspects(f, m)
            if not (likely and self._is_futile(likely[0].id, f.tic)):
                out[Goal.SEARCH] = "hit without an enemy in view"

        resupply = self._resupply_reason(f)
        if resupply:
            out[Goal.RESUPPLY] = resupply

        out[Goal.EXPLORE] = "nothing more pressing: making progress through the map"
        return out

    def _outgunned(self, f: Facts, seen: tuple[Enemy, ...]) -> str | None:
        """Why the pilot should break the hitscanners' line of sight (cover is known), or None: shot at
        by `outgunned_by` hitscanners in view at once, or by one while hurt and just hit. Hitscan
        cannot be stepped away from: only cover stops it."""
        t, u = self.t, self.units
        shooting = [e for e in seen if e.hitscan and e.faces_pilot]
        recently_hit = self._last_hit_tic is not None and f.tic - self._last_hit_tic <= t.search_after_hit_s * u.tics_per_second
        hurt = f.health < t.outgunned_hurt_below * u.full_health and recently_hit
        if not shooting or (len(shooting) < t.outgunned_by and not hurt):
            return None
        x, y = f.cover or (f.pose.x, f.pose.y)
        away = math.hypot(x - f.pose.x, y - f.pose.y) / u.units_per_metre
        kinds = ", ".join(sorted({e.kind for e in shooting}))
        return f"shot at by {len(shooting)} in view ({kinds}), health {f.health:.0f}: to cover {away:.1f} m away"

    def _strikes_soon(self, e: Enemy) -> bool:
        """It can strike at arm's length within strike_lead_s: whatever stood in the way before, it is here now."""
        return e.reach > 0 and e.distance < e.reach + e.speed * self.t.strike_lead_s

    def _is_futile(self, enemy_id: int, tic: int) -> bool:
        return self._futile.get(enemy_id, -1) > tic

    def _track_engagement(self, enemy_id: int, f: Facts) -> None:
        """An enemy engaged for futile_after_s with no shot on target is left alone for futile_for_s."""
        hits = f.counters.get("shots_on_target", 0.0)
        tps = self.units.tics_per_second
        if self._engaged is None or self._engaged[0] != enemy_id or hits > self._engaged[2]:
            self._engaged = (enemy_id, f.tic, hits)
        elif f.tic - self._engaged[1] >= self.t.futile_after_s * tps:
            self._futile[enemy_id] = f.tic + int(self.t.futile_for_s * tps)
            self._engaged = None

    def _resupply_reason(self, f: Facts) -> str | None:
        m = self.units.units_per_metre
        if f.wanted_weapons:
            p = f.pickup(f.wanted_weapons[0])
            if p is not None:
                return f"a {p.name} on the radar {p.distance / m:.1f} m away, not carried"
        ranged = [a for a in f.arms if a.melee_range is None and a.capacity]
        low = not ranged or all((a.ammo or 0) < self.t.ammo_low_fraction * (a.capacity or 1) for a in ranged)
        if low and f.resupply_ids:
            p = f.pickup(f.resupply_ids[0])
            if p is not None:
                return f"ammunition low and a {p.name} on the radar {p.distance / m:.1f} m away"
        return None

