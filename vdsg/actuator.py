"""α(goal, F, route, stuck): the buttons that carry out a goal — unmasked by design (docs/design.md §3).

Each goal has one behaviour: ATTACK aims and fires the best permitted weapon; DODGE steps across
a projectile's line, firing; RETREAT backs away facing the enemy (to cover from hit-scanners when
there is one), firing, never along an incoming projectile's line; HEAL and RESUPPLY go to the pickup;
SEARCH turns toward the enemy most likely responsible; EXPLORE follows the route. The actuator
reads the orders' removal mask only to *prefer* what is permitted (a weapon whose select is not
removed); the spec's mask, applied after it, is what enforces the orders.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace
from typing import Protocol

from vdsg.decision import Admission
from vdsg.engines.base import Units
from vdsg.facts import CLEARANCE_BEARINGS, Arm, Enemy, Facts, Pickup, best_health, relative_bearing, suspects, wrap_deg
from vdsg.spec import BUTTONS, Button, Goal, SLOT_OF, select_button
from vdsg.spec.mask import ButtonVector

ROUTED_GOALS = (Goal.EXPLORE, Goal.HEAL, Goal.RESUPPLY)  # the goals whose movement the route decides
MAX_TURN_DEG = 120.0  # per decision; a person's flick, and enough to face any waypoint in two
BACKPEDAL_WITHIN_M = 2.5  # an enemy this close is backed away from while firing
# Holding position (a lift on its way or riding it, a door opening) longer than LOOK_AFTER_S, the
# pilot looks about: half its field of view to one side of the way on, then the other, each for
# LOOK_HOLD_S, so what comes while it waits is seen (and a long ride is not a dead stare).
LOOK_AFTER_S = 2.0
LOOK_HOLD_S = 0.5
LOOKING_WORDS = "looking about while it waits"
# A melee-only enemy is kept farther than its reach plus the ground it walks in this long: the
# pilot sees it every decision, and its own back-pedal needs a few decisions to reach full pace.
MELEE_LEAD_S = 0.5
# A step within this angle of a projectile's line counts as a step along it (the eight bearings
# are 45° apart: one pair of them lies within 22.5° of any line).
ALONG_LINE_DEG = 22.5
# A step within this angle of an enemy's bearing is a step toward it.
TOWARD_DEG = 50.0


@dataclass(frozen=True)
class Motion:
    """Movement in the pilot's frame: forward in [-1, 1] (1 = run), strafe in [-1, 1] (+ = left)."""

    forward: float = 0.0
    strafe: float = 0.0
    turn_deg: float = 0.0  # + = left
    use: bool = False
    trigger: bool = False
    select_slot: int | None = None

    @property
    def moving(self) -> bool:
        return self.forward != 0.0 or self.strafe != 0.0

    def buttons(self) -> ButtonVector:
        pressed = set()
        if self.forward > 0:
            pressed.add(Button.FORWARD)
        elif self.forward < 0:
            pressed.add(Button.BACK)
        if self.strafe > 0:
            pressed.add(Button.STRAFE_LEFT)
        elif self.strafe < 0:
            pressed.add(Button.STRAFE_RIGHT)
        if abs(self.forward) >= 1.0 or abs(self.strafe) >= 1.0:
            pressed.add(Button.SPEED)
        turn = max(-MAX_TURN_DEG, min(MAX_TURN_DEG, self.turn_deg))
        if abs(turn) > 1e-6:
            pressed.add(Button.TURN_LEFT if turn > 0 else Button.TURN_RIGHT)
        else:
            turn = 0.0
        if self.use:
            pressed.add(Button.USE)
        if self.trigger:
            pressed.add(Button.TRIGGER)
        if self.select_slot is not None:
            pressed.add(select_button(self.select_slot))
        return ButtonVector(tuple(b in pressed for b in BUTTONS), turn if turn != 0.0 else None)


@dataclass(frozen=True)
class Steer:
    """What the router says about getting somewhere this decision."""

    waypoint: tuple[float, float] | None
    reason: str
    use_now: bool = False
    target: str = ""  # a stable identity of the route's target, for the console
    wait: bool = False  # hold still (riding a lift, or one is on its way)
    pausing: bool = False  # the next step is a door or a lift: progress is expected to stall


class Steering(Protocol):
    """The navigator as the actuator sees it (vdsg/navigator/steering.py adapts the one navigator to this).

    `pickup` is the pickup HEAL or RESUPPLY goes for; None lets the route choose (EXPLORE).
    """

    def steer(self, facts: Facts, goal: Goal, pickup: Pickup | None) -> Steer: ...


class EscapeControl(Protocol):
    """The stuck rule's escape as the actuator sees it: while active it dictates the movement.

    `motion` is called every decision (so the rule sees every step); it returns the escape's
    movement and sentence only when one is on and `allowed`. `executed` is told what was asked.
    """

    def reset(self) -> None: ...
    def motion(self, facts: Facts, allowed: bool) -> tuple[Motion, str] | None: ...
    def executed(self, motion: Motion, facts: Facts, judged: bool = True) -> None: ...


@dataclass(frozen=True)
class Actuation:
    command: ButtonVector
    motion: Motion
    target: str  # what the goal is aimed at, in words
    detail: str = ""  # the route's or the escape's sentence

    key: str = ""  # a stable identity of what is pursued: the console speaks when it changes


class Actuator:
    def __init__(self, units: Units, router: Steering | None = None, escape: EscapeControl | None = None) -> None:
        self.units = units
        self.router = router
        self.escape = escape
        self._dodge_side = 1.0
        self._scan_side = 1.0
        self._last_pose = None
        self._waited = 0  # decisions in a row holding position for the route
        self._held = False
        self._look_anchor = 0.0  # the bearing (absolute degrees) the looking about swings round

    def reset(self) -> None:
        self._dodge_side = 1.0
        self._scan_side = 1.0
        self._last_pose = None
        self._pausing = False
        self._waited = 0
        self._held = False
        if self.escape is not None:
            self.escape.reset()

    def act(self, goal: Goal, facts: Facts, admission: Admission) -> Actuation:
        self._pausing = False
        self._held = False
        motion, target, detail, key = self._behave(goal, facts, admission)
        if not self._held:
            self._waited = 0
        if self.escape is not None:
            # A fight or a dodge keeps its own footwork; everything else yields to an escape.
            escaping = self.escape.motion(facts, allowed=goal not in (Goal.ATTACK, Goal.DODGE))
            routed = goal in ROUTED_GOALS and not self._pausing
            if escaping is not None:
                moved, detail = escaping
                motion = replace(moved, use=motion.use)
                key = f"escape|{detail}"
                routed = True
            self.escape.executed(motion, facts, judged=routed)
        self._last_pose = facts.pose
        return Actuation(motion.buttons(), motion, target, detail, key)

    # --- one behaviour per goal ----------------------------------------------------------------

    def _behave(self, goal: Goal, f: Facts, adm: Admission) -> tuple[Motion, str, str, str]:
        if goal is Goal.ATTACK:
            return self._attack(f, adm)
        if goal is Goal.DODGE:
            return self._dodge(f)
        if goal is Goal.RETREAT:
            return self._retreat(f)
        if goal is Goal.SEARCH:
            return self._search(f)
        if goal is Goal.HEAL:
            return self._fetch(f, goal, best_health(f, self.units.units_per_metre))
        if goal is Goal.RESUPPLY:
            return self._fetch(f, goal, next((f.pickup(i) for i in f.resupply_ids if f.pickup(i)), None))
        return self._explore(f)

    def _attack(self, f: Facts, adm: Admission) -> tuple[Motion, str, str, str]:
        seen = f.visible_enemies()
        if not seen:
            return Motion(), "no enemy in view", "", "none"
        e = min(seen, key=lambda e: (not e.faces_pilot, e.distance))
        arm = self._best_arm(f, e, adm)
        select = None
        if arm is not None and arm.weapon != f.in_hand:
            select = SLOT_OF[arm.weapon]
        aimed = _aimed_at(e)
        in_hand = next((a for a in f.arms if a.weapon == f.in_hand), None)
        # A gun on its way up is fought as a gun (not walked into the enemy with the fist still up).
        melee = in_hand is not None and in_hand.melee_range is not None and (arm is None or arm.melee_range is not None)
        fire = aimed and f.weapon_ready and select is None and in_hand is not None and in_hand.usable
        motion, how = self._footwork(f, e, melee, in_hand)
        # Aim where the enemy will be seen from where this decision's movement takes the pilot.
        turn = self._lead(f, e)
        target = f"{e.kind} #{e.id} {self.units.metres(e.distance):.1f} m {_side(e.bearing_deg)}"
        weapon = arm.weapon.name.lower() if arm else "no usable weapon"
        motion = replace(motion, turn_deg=turn, trigger=fire, select_slot=select)
        return motion, target, f"with the {weapon}{how}", f"enemy {e.id}|{weapon}"

    def _footwork(self, f: Facts, e: Enemy, melee: bool, in_hand: Arm | None) -> tuple[Motion, str]:
        """Close in with a melee weapon; keep a melee-only enemy beyond its reach; back away from an
        enemy at arm's length (straight back, or on the open side when a wall is behind); else
        stand and aim.

        Standing is measured: fighting while moving along the route (beyond 4 m) cleared E1M1 in
        fewer seeds (43/80) and Wolf map 1 in 2/10, so the pilot stands to shoot.
        """
        m = self.units.units_per_metre
        if melee:
            if e.distance > (in_hand.melee_range or 0) + e.radius:
                return Motion(1.0), ""
            return Motion(), ""
        # Any melee-only enemy in view inside its keep-away, not only the one aimed at.
        pressing = [x for x in f.visible_enemies() if x.melee_only and x.speed > 0 and x.distance < self._keep_away(x)]
        if pressing and f.clearance:
            # Back away from where the nearest comes from, on the open side; across its path when
            # the ground behind is closed (never into a wall with it at arm's length).
            near = min(pressing, key=lambda x: x.distance - self._keep_away(x))
            heading = self._step_heading(f, wrap_deg(near.bearing_deg + 180.0), floor=-0.1)
            if heading is not None:
                return self._step(heading, self._lead(f, e)), f", keeping out of the {near.kind}'s reach"
        if e.distance < BACKPEDAL_WITHIN_M * m and f.clearance:
            # Straight back where the ground is open; with a wall behind, back away on the open
            # side, as the dodge chooses its step (cornered at arm's length is how imps kill).
            heading = self._dodge_heading(f, 180.0)  # with a clearance, always one of its bearings
            if f.clearance[CLEARANCE_BEARINGS.index(heading)] >= 2 * self.units.player_radius:
                away = math.radians(heading)
                return Motion(_full(math.cos(away)), _full(math.sin(away))), ", backing off"
        return Motion(), ""

    def _keep_away(self, e: Enemy) -> float:
        """How far a melee-only enemy is kept: its reach plus the ground it covers in MELEE_LEAD_S."""
        return e.reach + e.speed * MELEE_LEAD_S

    def _lead(self, f: Facts, e: Enemy) -> float:
        """The enemy's bearing after the pilot drifts as far as it did over the last decision."""
        last = self._last_pose
        if last is None:
            return e.bearing_deg
        px, py = f.pose.x + (f.pose.x - last.x), f.pose.y + (f.pose.y - last.y)
        ahead = replace(f.pose, x=px, y=py)
        return relative_bearing(ahead, e.x, e.y)

    def _best_arm(self, f: Facts, e: Enemy, adm: Admission) -> Arm | None:
        """The best usable weapon whose select no order removes (the mask still decides)."""
        def permitted(a: Arm) -> bool:
            return a.weapon == f.in_hand or not adm.removed[select_button(SLOT_OF[a.weapon])]

        candidates = [a for a in f.arms if a.usable and permitted(a) and e.distance >= a.min_range]
        ranged = [a for a in candidates if a.melee_range is None]
        pool = ranged or candidates
        return min(pool, key=lambda a: a.rank) if pool else None

    def _dodge(self, f: Facts) -> tuple[Motion, str, str, str]:
        """Step across the line of the projectile that arrives first (never along any incoming
        one's line), toward open ground, firing at the enemy in view as it goes."""
        if f.threats:
            t = min(f.threats, key=lambda t: t.eta_tics)
            seen = f.visible_enemies()
            e = min(seen, key=lambda e: (not e.faces_pilot, e.distance)) if seen else None
            turn = self._lead(f, e) if e is not None else 0.0  # keep facing the fight while stepping aside
            heading = self._step_heading(f, t.away_bearing_deg) if f.clearance else None
            if heading is None:
                heading = t.away_bearing_deg
            target = f"{t.kind} {self.units.metres(t.distance):.1f} m {_side(t.bearing_deg)}"
            motion = replace(self._step(heading, turn), trigger=self._can_shoot(f, e))
            return motion, target, f"stepping {_side(heading)} off its line", f"threat {t.id}"
        side = self._dodge_side
        self._dodge_side = -side
        return Motion(0.0, side, 0.0), "no projectile seen", "side-stepping", "none"

    def _step_heading(self, f: Facts, want_deg: float, floor: float = -math.inf) -> float | None:
        """The clearance bearing to step along: as near `want_deg` as the open ground allows, and
        never along the line of a projectile on its way while any other bearing is open.

        Each bearing scores cos(its angle to `want_deg`); a bearing along a projectile's line, or
        toward an enemy in view near enough to strike at arm's length soon, scores below every other.
        None when no bearing has room for a step or every bearing scores at or below `floor`.
        """
        need = 2.0 * self.units.player_radius
        along = math.cos(math.radians(ALONG_LINE_DEG))
        toward = math.cos(math.radians(TOWARD_DEG))
        m = self.units.units_per_metre
        close = [e for e in f.visible_enemies()
                 if e.reach > 0 and e.distance < max(self._keep_away(e), BACKPEDAL_WITHIN_M * m)]
        best, score = None, -math.inf
        for bearing, room in zip(CLEARANCE_BEARINGS, f.clearance or ()):
            if room < need:
                continue
            s = math.cos(math.radians(bearing - want_deg))
            if any(t.along_line(bearing) > along for t in f.threats):
                s -= 3.0
            if any(math.cos(math.radians(bearing - e.bearing_deg)) > toward for e in close):
                s -= 3.0
            if s > score:
                best, score = bearing, s
        return best if score > floor else None

    def _step(self, heading_deg: float, turn_deg: float) -> Motion:
        """A running step along `heading_deg` (relative to the heading now) while turning by
        `turn_deg`: the step is held while the turn happens, so it is aimed from the heading half-way
        through the turn."""
        away = math.radians(heading_deg - 0.5 * max(-MAX_TURN_DEG, min(MAX_TURN_DEG, turn_deg)))
        return Motion(_full(math.cos(away)), _full(math.sin(away)), turn_deg)

    def _can_shoot(self, f: Facts, e: Enemy | None) -> bool:
        """Whether the weapon in hand may be fired at `e` now, without stopping to change weapons."""
        if e is None or not f.weapon_ready:
            return False
        in_hand = next((a for a in f.arms if a.weapon == f.in_hand), None)
        if in_hand is None or not in_hand.usable or in_hand.melee_range is not None or e.distance < in_hand.min_range:
            return False
        return _aimed_at(e)

    def _dodge_heading(self, f: Facts, away_deg: float) -> float:
        """The bearing to step along: off the projectile's line, where the ground is open.

        Each of the eight bearings scores how much of a step it takes away from the line
        (cos of its angle to `away`) times how much of the step the open ground allows.
        """
        if not f.clearance:
            return away_deg
        need = 2.0 * self.units.player_radius
        best, score = away_deg, -math.inf
        for bearing, room in zip(CLEARANCE_BEARINGS, f.clearance):
            s = math.cos(math.radians(bearing - away_deg)) * min(room / need, 1.0)
            if s > score:
                best, score = bearing, s
        return best

    def _retreat(self, f: Facts) -> tuple[Motion, str, str, str]:
        """Back away from the nearest enemy in view, facing it; on the open side, and across (never
        along) the line of a projectile on its way."""
        seen = f.visible_enemies()
        if not seen:
            return Motion(-1.0), "nothing in view", "backing away", "none"
        e = seen[0]
        target = f"away from {e.kind} #{e.id} {self.units.metres(e.distance):.1f} m"
        if f.cover is not None and f.clearance:
            # Back to where the enemies shooting now could not see the pilot, facing them.
            to_cover = relative_bearing(f.pose, *f.cover)
            heading = self._step_heading(f, to_cover)
            if heading is not None:
                motion = replace(self._step(heading, e.bearing_deg), trigger=self._can_shoot(f, e))
                return motion, target, f"to cover {_side(to_cover)}", f"cover|enemy {e.id}"
        # Away or across, never toward it: with every such bearing closed, straight back as before.
        heading = self._step_heading(f, wrap_deg(e.bearing_deg + 180.0), floor=-0.1) if f.clearance else None
        if heading is None:
            return Motion(-1.0, 0.0, e.bearing_deg), target, "", f"enemy {e.id}"
        motion = replace(self._step(heading, e.bearing_deg), trigger=self._can_shoot(f, e))
        return motion, target, f"backing {_side(heading)}", f"enemy {e.id}"

    def _search(self, f: Facts) -> tuple[Motion, str, str, str]:
        likely = suspects(f, self.units.units_per_metre)
        if likely:
            e = likely[0]
            target = f"toward {e.kind} #{e.id} {self.units.metres(e.distance):.1f} m {_side(e.bearing_deg)}"
            return Motion(0.0, 0.0, e.bearing_deg), target, "most likely responsible: facing the pilot, in range", f"enemy {e.id}"
        turn = 45.0 * self._scan_side
        return Motion(0.0, 0.0, turn), "no suspect on the radar", f"scanning {'left' if turn > 0 else 'right'}", "scan"

    def _fetch(self, f: Facts, goal: Goal, p: Pickup | None) -> tuple[Motion, str, str, str]:
        if p is None:
            return self._explore(f)
        label = f"the {p.name} #{p.id}"
        motion, detail, key = self._go(f, goal, p)
        return motion, f"{label} {self.units.metres(p.distance):.1f} m {_side(p.bearing_deg)}", detail, f"pickup {p.id}"

    def _explore(self, f: Facts) -> tuple[Motion, str, str, str]:
        motion, detail, key = self._go(f, Goal.EXPLORE, None)
        return motion, "", detail, key

    # --- movement primitives -------------------------------------------------------------------

    def _go(self, f: Facts, goal: Goal, pickup: Pickup | None) -> tuple[Motion, str, str]:
        """Movement toward a pickup (or the route's own target), its sentence, and its key."""
        if self.router is None:
            if pickup is None:
                return self._wander(f), "no route: heading for the deepest open space", "wander"
            return self._head_for(f, (pickup.x, pickup.y)), f"straight for the {pickup.name}", "straight"
        steer = self.router.steer(f, goal, pickup)
        self._pausing = steer.pausing or steer.wait
        key = f"route|{steer.target}"
        if steer.wait:
            self._held, self._waited = True, self._waited + 1
            look = self._look_about(f, steer.waypoint)
            if look is None:
                return replace(self._brake(f), use=steer.use_now), steer.reason, key
            return (replace(self._brake(f), use=steer.use_now, turn_deg=look),
                    f"{steer.reason}; {LOOKING_WORDS}", key)
        if steer.waypoint is None:
            return replace(self._wander(f), use=steer.use_now), steer.reason, key
        return replace(self._head_for(f, steer.waypoint), use=steer.use_now), steer.reason, key

    def _look_about(self, f: Facts, way_on: tuple[float, float] | None) -> float | None:
        """The turn that looks about while holding position (LOOK_AFTER_S on): to half the field
        of view left of the way on (as it lay when the looking began; the facing then, when the
        way on is where the pilot stands), then right, LOOK_HOLD_S each; None before then."""
        per_decision = self.units.seconds_per_decision
        after = math.ceil(LOOK_AFTER_S / per_decision)
        if self._waited <= after:
            return None
        if self._waited == after + 1:
            near = way_on is None or math.hypot(way_on[0] - f.pose.x, way_on[1] - f.pose.y) < self.units.player_radius
            self._look_anchor = f.pose.angle_deg + (0.0 if near else relative_bearing(f.pose, *way_on))
        hold = max(1, round(LOOK_HOLD_S / per_decision))
        side = 1.0 if ((self._waited - after - 1) // hold) % 2 == 0 else -1.0
        return wrap_deg(self._look_anchor + side * self.units.fov_deg / 2 - f.pose.angle_deg)

    def _brake(self, f: Facts) -> Motion:
        """Hold still: in an engine that coasts, push against the drift of the last decision (a run
        coasts a long way); in one that does not, releasing the keys is already standing still."""
        last = self._last_pose
        if last is None or not self.units.coasts:
            return Motion()
        dx, dy = f.pose.x - last.x, f.pose.y - last.y
        if math.hypot(dx, dy) < 0.25 * self.units.player_radius:
            return Motion()
        a = math.radians(f.pose.angle_deg)
        along = dx * math.cos(a) + dy * math.sin(a)
        side = -dx * math.sin(a) + dy * math.cos(a)
        return Motion(forward=-0.5 if along > 0 else 0.5 if along < 0 else 0.0,
                      strafe=-0.5 if side > 0 else 0.5 if side < 0 else 0.0)

    def _head_for(self, f: Facts, point: tuple[float, float]) -> Motion:
        bearing = relative_bearing(f.pose, *point)
        if abs(bearing) < 45.0:
            forward = 1.0
        elif abs(bearing) < 90.0:
            forward = 0.5
        else:
            forward = 0.0
        return Motion(forward, 0.0, bearing)

    def _wander(self, f: Facts) -> Motion:
        profile = f.range_profile
        if not profile:
            return Motion(1.0, 0.0, 0.0)
        n = len(profile)
        best = max(range(n), key=lambda i: sum(profile[max(0, i - 2) : i + 3]))
        bearing = self.units.fov_deg / 2 - (best + 0.5) * self.units.fov_deg / n
        return Motion(1.0 if abs(bearing) < 45 else 0.5, 0.0, bearing)

    def _open_side(self, f: Facts) -> float:
        profile = f.range_profile
        if not profile:
            return self._dodge_side
        half = len(profile) // 2
        return 1.0 if sum(profile[:half]) >= sum(profile[half:]) else -1.0


def _aimed_at(e: Enemy) -> bool:
    """The enemy is within the aim: its bearing inside the angle 70% of its radius makes at its
    distance (at least a degree)."""
    tolerance = max(1.0, math.degrees(math.atan2(0.7 * e.radius, max(e.distance, 1.0))))
    return abs(e.bearing_deg) <= tolerance


def _full(component: float) -> float:
    """A movement component as a button: run one way, run the other, or not at all."""
    return 1.0 if component > 0.38 else -1.0 if component < -0.38 else 0.0


def _side(bearing: float) -> str:
    if abs(bearing) < 3:
        return "ahead"
    return f"{abs(bearing):.0f}° {'left' if bearing > 0 else 'right'}"
