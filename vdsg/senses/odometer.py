"""The odometer: pace p̂ and turn gain g measured from the engine's own poses, per decision.

Pace p̂ is the 80th percentile, over a recent window, of clean samples of displacement ÷ |forward
command| (a clean sample asks for |forward| ≥ ½ and no strafe). The 80th percentile, not the mean,
because the samples that matter are steady running: the slow steps of a ramp from standstill and
the zero steps against a wall sit below it and must not drag the estimate down.
Turn gain g is heading change ÷ turn asked (both in degrees, so g ≈ 1 on an engine that turns as
told), the same percentile over the same kind of window.

Everything is in the engine's own units (`Units`): displacement in its length unit, the window and
the settling test in decisions derived from seconds.
"""

from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass

import numpy as np

from vdsg.engines.base import Pose, Units
from vdsg.errors import VdsgError
from vdsg.senses.base import Reading

# A clean forward sample asks for at least half of full forward and no strafe at all.
CLEAN_FORWARD = 0.5
# A turn sample asks for at least this many degrees, so that rounding of the engine's angle does not
# dominate the ratio.
CLEAN_TURN_DEG = 1.0


class OdometerError(VdsgError):
    """The odometer was given a command outside its range."""


def heading_change_deg(before: float, after: float) -> float:
    """Signed heading change in degrees, wrapped into [-180, 180): counter-clockwise positive."""
    return (after - before + 180.0) % 360.0 - 180.0


def planar_displacement(before: Pose, after: Pose) -> float:
    """Distance moved on the map plane, in the engine's length unit (height changes ignored)."""
    return math.hypot(after.x - before.x, after.y - before.y)


@dataclass(frozen=True)
class OdometerSettings:
    """The odometer's windows, in seconds; converted to decisions through Units."""

    quantile: float = 0.8
    window_s: float = 10.0  # the recent window the percentile is taken over
    settle_s: float = 1.0  # the estimate must hold still over this long to be "settled"
    settle_tolerance: float = 0.02  # "changes by < 2 %"
    teleport_speed_m_s: float = 50.0  # a step faster than this is a teleport, not a step


class _Estimate:
    """One percentile over a rolling window of ratios, with its settling history."""

    def __init__(self, window: int, settle_samples: int, quantile: float, tolerance: float) -> None:
        self.samples: deque[float] = deque(maxlen=window)
        self.history: deque[float] = deque(maxlen=settle_samples)
        self.quantile = quantile
        self.tolerance = tolerance
        self.count = 0
        self.settled_after: int | None = None
        self.settled_value: float | None = None
        self.value: float | None = None

    def add(self, ratio: float) -> None:
        self.samples.append(ratio)
        self.count += 1
        self.value = float(np.quantile(np.fromiter(self.samples, float), self.quantile))
        self.history.append(self.value)
        if self.settled_after is None and self.is_settled():
            self.settled_after, self.settled_value = self.count, self.value

    def is_settled(self) -> bool:
        """The estimate over the last k samples stayed within the tolerance of its current value."""
        if len(self.history) < self.history.maxlen or not self.value:
            return False
        spread = max(self.history) - min(self.history)
        return spread < self.tolerance * abs(self.value)

    def spread(self) -> float | None:
        """Half the 70–90 inter-percentile range: how far the samples scatter around the 80th."""
        if len(self.samples) < 2:
            return None
        lo, hi = np.quantile(np.fromiter(self.samples, float), [0.7, 0.9])
        return float(hi - lo) / 2.0


class Odometer:
    """Pace and turn gain from (command, pose before, pose after), one call per decision.

    Call `observe` after every decision with what was asked and the two poses. Read `pace`
    (length units per decision at full forward), `turn_gain` (dimensionless), `expected(u)`,
    `eta_s(d)`, `settled`, `settled_after`, and `reading()` for the console.
    """

    name = "odometer"

    def __init__(self, units: Units, settings: OdometerSettings = OdometerSettings()) -> None:
        self.units = units
        self.settings = settings
        window = max(2, math.ceil(settings.window_s / units.seconds_per_decision))
        settle = max(2, math.ceil(settings.settle_s / units.seconds_per_decision))
        self._pace = _Estimate(window, settle, settings.quantile, settings.settle_tolerance)
        self._turn = _Estimate(window, settle, settings.quantile, settings.settle_tolerance)
        self._teleport = settings.teleport_speed_m_s * units.units_per_metre * units.seconds_per_decision
        self.decisions = 0

    # --- input -------------------------------------------------------------------------------

    def observe(self, forward: float, strafe: float, turn_deg: float, before: Pose, after: Pose) -> None:
        """Record one decision.

        forward, strafe: fractions in [-1, 1] of full (running) forward and strafe; strafe positive
        is to the right. turn_deg: the heading change asked for this decision in degrees,
        counter-clockwise (left) positive, 0 for none. Poses are the engine's before and after.
        """
        for name, value in (("forward", forward), ("strafe", strafe)):
            if not -1.0 <= value <= 1.0 or math.isnan(value):
                raise OdometerError(f"{name} command `{value}` is outside [-1, 1]")
        self.decisions += 1
        moved = planar_displacement(before, after)
        if moved > self._teleport:
            return  # a teleport or a respawn says nothing about pace or turning
        if abs(forward) >= CLEAN_FORWARD and strafe == 0.0:
            self._pace.add(moved / abs(forward))
        if abs(turn_deg) >= CLEAN_TURN_DEG:
            self._turn.add(heading_change_deg(before.angle_deg, after.angle_deg) / turn_deg)

    # --- output ------------------------------------------------------------------------------

    @property
    def pace(self) -> float | None:
        """p̂: length units per decision at full forward, None before the first clean sample."""
        return self._pace.value

    @property
    def turn_gain(self) -> float | None:
        """g: degrees turned per degree asked, None before the first turn sample."""
        return self._turn.value

    @property
    def samples(self) -> int:
        return self._pace.count

    @property
    def settled(self) -> bool:
        return self._pace.settled_after is not None

    @property
    def settled_after(self) -> int | None:
        """How many clean samples it took until the pace first held within the tolerance."""
        return self._pace.settled_after

    @property
    def settled_pace(self) -> float | None:
        """The pace when it first settled."""
        return self._pace.settled_value

    @property
    def turn_settled_after(self) -> int | None:
        return self._turn.settled_after

    def expected(self, command: float) -> float | None:
        """E = p̂·|u|: the displacement to expect this decision for a forward fraction u."""
        return None if self.pace is None else self.pace * min(1.0, abs(command))

    def eta_s(self, distance: float) -> float | None:
        """ETA(d) = d / p̂ · Δt: seconds to cover `distance` (length units) at full forward."""
        if not self.pace:
            return None
        return distance / self.pace * self.units.seconds_per_decision

    def reading(self) -> Reading:
        """The pace (length units per decision) with its spread around the 80th percentile."""
        return Reading(self.pace, self._pace.spread(), None, self._pace.count)

    def describe(self) -> str:
        """For the console: pace in the engine's unit and in m/s, and whether it has settled."""
        if self.pace is None:
            return "odometer: no clean forward sample yet"
        speed = self.units.metres(self.pace) / self.units.seconds_per_decision
        state = f"settled after {self.settled_after} samples" if self.settled else "settling"
        gain = "" if self.turn_gain is None else f", turn gain {self.turn_gain:.2f}"
        return (
            f"odometer: pace {self.reading().describe(self.units.length_unit)} per decision "
            f"({speed:.1f} m/s), {state}{gain}"
        )
