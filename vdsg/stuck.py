"""The stuck rule (two rules, calibrated by the odometer) and the sized escape it triggers.

Rule 1, not moving forward: a decision is *still* when it asked to move and moved less than
max(τ0, 0.3·E), E = p̂·|u| the odometer's expected displacement; n1 consecutive still decisions
make the pilot stuck. A decision that chose not to move neither counts nor breaks the run.
Rule 2, movement that goes nowhere: over the last n2 decisions that asked to move, the *net*
displacement (first position to last) is below δ — net displacement, not "the same action
repeated", so circling in a pocket counts and a long straight corridor walk never does.

τ0 = ¼ player radius and δ = 2 player radii (one body width) in the engine's length unit; n1 and
n2 are ½ s and 3 s in decisions. All come from `Units`, so a Wolfenstein pilot (tiles, 70 tics/s,
8 tics a decision) gets its own thresholds from its own declaration.

Escape (`Escape`): learn the cells the pilot was trying to enter as blocked, forget the route,
pivot toward the deepest open space of the range profile (smoothed over five columns) by
θ = clip(|β*|, 45°, 150°) in n_p = ⌈θ / (ω·g)⌉ decisions, walk clear for
n_w = clip(⌈clip(½d*, d_min, d_max) / p̂⌉, 3, 20) decisions, then hand back so the pilot replans.
ω is the largest turn the escape asks for in one decision (a turn rate in °/s times Δt, so the
same on every engine), g the odometer's turn gain (degrees turned per degree asked; 1 until
measured), so ω·g is the degrees a full escape turn achieves per decision. Each pivot decision
asks θ / (n_p·g), which achieves θ in n_p decisions exactly. If the deepest space is straight
ahead (within the smoothing window) yet the pilot is stuck, the escape alternates sides.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass
from typing import Protocol, Sequence

import numpy as np

from vdsg.engines.base import Pose, Units
from vdsg.senses.odometer import Odometer, planar_displacement
from vdsg.senses.eye.ranging import RangeProfile

SMOOTHING_COLUMNS = 5


class BlockLearner(Protocol):
    """What the escape needs from a navigator: mark points blocked, drop the current route."""

    def learn_blocked(self, points: Sequence[tuple[float, float]]) -> None: ...
    def forget_route(self) -> None: ...


# --- the rule ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class StuckThresholds:
    """The rule's thresholds in the engine's own units (lengths) and decisions (counts)."""

    tau0: float  # smallest displacement that is not still, length units
    still_fraction: float  # of the expected displacement E
    n1: int  # consecutive still decisions → stuck (rule 1)
    n2: int  # moving decisions whose net displacement is tested (rule 2)
    delta: float  # net displacement below which n2 decisions went nowhere, length units

    @classmethod
    def from_units(
        cls,
        units: Units,
        *,
        tau0_radii: float = 0.25,
        still_fraction: float = 0.3,
        rule1_s: float = 0.5,
        rule2_s: float = 3.0,
        delta_radii: float = 2.0,
    ) -> "StuckThresholds":
        per = units.seconds_per_decision
        return cls(
            tau0=tau0_radii * units.player_radius,
            still_fraction=still_fraction,
            n1=max(2, math.ceil(rule1_s / per - 1e-9)),
            n2=max(2, math.ceil(rule2_s / per - 1e-9)),
            delta=delta_radii * units.player_radius,
        )


@dataclass(frozen=True)
class StuckEvent:
    rule: int  # 1: not moving forward; 2: movement that goes nowhere
    decisions: int  # how many decisions the rule looked at
    moved: float  # rule 1: the last still step; rule 2: the net displacement, length units
    limit: float  # the threshold it fell below, length units
    heading_deg: float  # the direction the pilot was trying to move, map degrees
    position: tuple[float, float]

    def sentence(self, units: Units) -> str:
        if self.rule == 1:
            return (f"stuck: not moving forward for {self.decisions} decisions "
                    f"(last step {units.metres(self.moved):.2f} m < {units.metres(self.limit):.2f} m)")
        return (f"stuck: {self.decisions} decisions of movement went nowhere "
                f"({units.metres(self.moved):.2f} m net < {units.metres(self.limit):.2f} m)")


def movement_heading_deg(heading_deg: float, forward: float, strafe: float) -> float:
    """Map direction of a (forward, strafe) command; strafe positive = right (clockwise)."""
    return heading_deg + math.degrees(math.atan2(-strafe, forward))


class StuckRule:
    """observe(...) once per decision; returns a StuckEvent the decision a rule fires, else None."""

    def __init__(self, units: Units, thresholds: StuckThresholds | None = None) -> None:
        self.units = units
        self.thresholds = thresholds or StuckThresholds.from_units(units)
        self._still = 0
        self._track: deque[tuple[float, float]] = deque(maxlen=self.thresholds.n2 + 1)

    def reset(self) -> None:
        self._still = 0
        self._track.clear()

    @property
    def still_run(self) -> int:
        return self._still

    def still_limit(self, expected: float | None) -> float:
        """max(τ0, 0.3·E); τ0 alone while the odometer has no pace."""
        t = self.thresholds
        return t.tau0 if expected is None else max(t.tau0, t.still_fraction * expected)

    def observe(self, forward: float, strafe: float, before: Pose, after: Pose, expected: float | None) -> StuckEvent | None:
        """One decision: what was asked (fractions), the poses, and E for what was asked."""
        if forward == 0.0 and strafe == 0.0:
            return None  # chose not to move: not counted, and the run is not broken
        moved = planar_displacement(before, after)
        limit = self.still_limit(expected)
        self._still = self._still + 1 if moved < limit else 0
        if not self._track:
            self._track.append((before.x, before.y))
        self._track.append((after.x, after.y))
        heading = movement_heading_deg(before.angle_deg, forward, strafe)
        t = self.thresholds
        if self._still >= t.n1:
            event = StuckEvent(1, self._still, moved, limit, heading, (after.x, after.y))
            self.reset()
            return event
        if len(self._track) == self._track.maxlen:
            (x0, y0), (x1, y1) = self._track[0], self._track[-1]
            net = math.hypot(x1 - x0, y1 - y0)
            if net < t.delta:
                self.reset()
                return StuckEvent(2, t.n2, net, t.delta, heading, (after.x, after.y))
        return None


# --- the escape --------------------------------------------------------------------------------


@dataclass(frozen=True)
class EscapeCommand:
    """What the actuator executes this decision while an escape is active."""

    forward: float  # fraction of full forward
    strafe: float  # fraction of full strafe, right positive
    turn_deg: float  # heading change asked, counter-clockwise (left) positive


@dataclass(frozen=True)
class EscapeSizing:
    """The escape's parameters in seconds and metres; turned into the engine's units by Units."""

    turn_rate_deg_s: float = 180.0  # ω = this × Δt degrees per decision
    min_pivot_deg: float = 45.0
    max_pivot_deg: float = 150.0
    walk_min_m: float = 1.0  # d_min
    walk_max_m: float = 10.0  # d_max
    min_walk_decisions: int = 3
    max_walk_decisions: int = 20


@dataclass(frozen=True)
class EscapePlan:
    bearing_deg: float  # β*, left positive
    depth: float  # d*, length units (smoothed)
    straight_ahead: bool
    pivot_deg: float  # θ, signed: left positive
    pivot_decisions: int
    turn_per_decision_deg: float  # asked per pivot decision
    walk_decisions: int
    sentence: str
    blocked: tuple[tuple[float, float], ...]


def smooth(distances: np.ndarray, width: int = SMOOTHING_COLUMNS) -> np.ndarray:
    """Mean over `width` neighbouring columns (fewer at the edges); unknown distances count as 0."""
    d = np.nan_to_num(np.asarray(distances, float), nan=0.0, posinf=0.0)
    kernel = np.ones(width)
    return np.convolve(d, kernel, "same") / np.convolve(np.ones_like(d), kernel, "same")


def deepest_open_space(profile: RangeProfile, width: int = SMOOTHING_COLUMNS) -> tuple[float, float, bool]:
    """(β*, d*, straight ahead?) of the smoothed profile. Straight ahead: within half the window."""
    s = smooth(profile.distances, width)
    i = int(np.argmax(s))
    spacing = float(np.median(np.abs(np.diff(profile.bearings_deg)))) if s.size > 1 else 0.0
    beta = float(profile.bearings_deg[i])
    return beta, float(s[i]), abs(beta) <= spacing * width / 2.0


class Escape:
    """A small state machine: idle → pivoting → walking clear → idle (the pilot then replans)."""

    def __init__(self, units: Units, odometer: Odometer, navigator: BlockLearner | None = None,
                 sizing: EscapeSizing = EscapeSizing()) -> None:
        self.units = units
        self.odometer = odometer
        self.navigator = navigator
        self.sizing = sizing
        self.omega_deg = sizing.turn_rate_deg_s * units.seconds_per_decision
        self._next_side = 1.0  # alternate sides, starting left
        self._queue: deque[EscapeCommand] = deque()
        self.plan: EscapePlan | None = None
        self.escapes = 0

    @property
    def active(self) -> bool:
        return bool(self._queue)

    def command(self) -> EscapeCommand | None:
        """The command for this decision while active (no side effect), None when idle."""
        return self._queue[0] if self._queue else None

    def advance(self) -> None:
        """The current command was executed: move on to the next one."""
        if self._queue:
            self._queue.popleft()

    def cancel(self) -> None:
        self._queue.clear()

    def size(self, profile: RangeProfile) -> tuple[float, float, bool, float, int, float, int]:
        """β*, d*, straight ahead, θ (signed), n_p, turn per pivot decision, n_w for a profile."""
        z = self.sizing
        beta, depth, ahead = deepest_open_space(profile)
        side = self._next_side if ahead else (1.0 if beta > 0 else -1.0)
        theta = side * float(np.clip(abs(beta), z.min_pivot_deg, z.max_pivot_deg))
        measured = self.odometer.turn_gain
        gain = measured if measured is not None and measured > 0.1 else 1.0  # unmeasured or absurd: as told
        n_pivot = max(1, math.ceil(abs(theta) / (self.omega_deg * gain) - 1e-9))
        per = theta / (n_pivot * gain)
        metre = self.units.units_per_metre
        clear = float(np.clip(depth / 2.0, z.walk_min_m * metre, z.walk_max_m * metre))
        pace = self.odometer.pace
        steps = math.ceil(clear / pace - 1e-9) if pace else z.min_walk_decisions
        n_walk = int(np.clip(steps, z.min_walk_decisions, z.max_walk_decisions))
        return beta, depth, ahead, theta, n_pivot, per, n_walk

    def start(self, event: StuckEvent, profile: RangeProfile) -> EscapePlan:
        """Begin an escape for a stuck event; returns its plan, whose sentence the console shows."""
        beta, depth, ahead, theta, n_pivot, per, n_walk = self.size(profile)
        if ahead:
            self._next_side = -self._next_side
        blocked = self._blocked_points(event)
        if self.navigator is not None:
            self.navigator.learn_blocked(blocked)
            self.navigator.forget_route()
        self._queue = deque([EscapeCommand(0.0, 0.0, per)] * n_pivot + [EscapeCommand(1.0, 0.0, 0.0)] * n_walk)
        self.escapes += 1
        self.plan = EscapePlan(beta, depth, ahead, theta, n_pivot, per, n_walk,
                               self._sentence(beta, depth, ahead, theta, n_walk), blocked)
        return self.plan

    def _blocked_points(self, event: StuckEvent) -> tuple[tuple[float, float], ...]:
        """The cells it was trying to enter: 1.5 and 2.5 player radii along the intended motion."""
        a = math.radians(event.heading_deg)
        x, y = event.position
        r = self.units.player_radius
        return tuple((x + k * r * math.cos(a), y + k * r * math.sin(a)) for k in (1.5, 2.5))

    def _sentence(self, beta: float, depth: float, ahead: bool, theta: float, n_walk: int) -> str:
        side = "left" if theta > 0 else "right"
        metres = self.units.metres(depth)
        pace = "" if self.odometer.pace else " (pace not measured yet)"
        if ahead:
            where = f"deepest open space straight ahead ({metres:.1f} m) yet not moving"
            turn = f"pivoting {side} {abs(theta):.0f}° (alternating sides)"
        else:
            where = f"deepest open space {abs(beta):.0f}° {'left' if beta > 0 else 'right'} ({metres:.1f} m)"
            turn = f"pivoting {side} {abs(theta):.0f}°"
        return f"{where} — {turn}, walking clear {n_walk} decisions{pace}"


class StuckGuard:
    """The rule and the escape together; what the actuator calls each decision.

    Before acting: `cmd = guard.command()`; when it is not None the actuator executes it instead of
    its own movement (buttons other than movement stay the actuator's). After the engine step:
    `plan = guard.observe(forward, strafe, before, after, profile)` with what was actually asked;
    a plan is returned the decision an escape starts (show `plan.sentence`), else None.
    `guard.active` is False again once the escape has walked clear: the pilot replans then.
    """

    def __init__(self, units: Units, odometer: Odometer, navigator: BlockLearner | None = None,
                 thresholds: StuckThresholds | None = None, sizing: EscapeSizing = EscapeSizing()) -> None:
        self.odometer = odometer
        self.rule = StuckRule(units, thresholds)
        self.escape = Escape(units, odometer, navigator, sizing)
        self.events: list[StuckEvent] = []

    @property
    def active(self) -> bool:
        return self.escape.active

    def command(self) -> EscapeCommand | None:
        return self.escape.command()

    def observe(self, forward: float, strafe: float, before: Pose, after: Pose, profile: RangeProfile) -> EscapePlan | None:
        if self.escape.active:
            self.escape.advance()
        event = self.rule.observe(forward, strafe, before, after, self.odometer.expected(math.hypot(forward, strafe)))
        if event is None:
            return None
        self.events.append(event)
        return self.escape.start(event, profile)
