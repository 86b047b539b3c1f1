"""Both stuck rules, the escape's sizing formulas, its sentence, and the state machine the actuator drives."""

import math
import re

import numpy as np
import pytest

from vdsg.engines.base import Pose, Units
from vdsg.senses.odometer import Odometer
from vdsg.senses.eye.ranging import RangeProfile, column_bearings_deg
from vdsg.stuck import (
    Escape,
    StuckEvent,
    StuckGuard,
    StuckRule,
    StuckThresholds,
    deepest_open_space,
    smooth,
)

DOOM_LIKE = Units("map unit", 32.0, 35.0, 4, 16.0, 90.0)
WOLF_LIKE = Units("tile", 0.5, 70.0, 8, 22.0 / 64.0, 72.37)


def odometer_with(units: Units, pace: float, gain: float | None = None) -> Odometer:
    odo = Odometer(units)
    for i in range(20):
        odo.observe(1.0, 0.0, 0.0, Pose(pace * i, 0, 0), Pose(pace * (i + 1), 0, 0))
    if gain is not None:
        for _ in range(20):
            odo.observe(0.0, 0.0, 10.0, Pose(0, 0, 0), Pose(0, 0, 10.0 * gain))
    return odo


class Navigator:
    def __init__(self) -> None:
        self.blocked: list[tuple[float, float]] = []
        self.forgotten = 0

    def learn_blocked(self, points):
        self.blocked.extend(points)

    def forget_route(self):
        self.forgotten += 1


@pytest.mark.parametrize("units", [DOOM_LIKE, WOLF_LIKE], ids=["doom-like", "wolf-like"])
def test_thresholds_come_from_each_engines_units(units):
    t = StuckThresholds.from_units(units)
    assert t.tau0 == pytest.approx(units.player_radius / 4)
    assert t.delta == pytest.approx(2 * units.player_radius)
    assert t.n1 == math.ceil(0.5 / units.seconds_per_decision)
    assert t.n2 == math.ceil(3.0 / units.seconds_per_decision)


def test_rule1_fires_after_n1_still_decisions_while_asking_to_move():
    rule = StuckRule(DOOM_LIKE)
    n1 = rule.thresholds.n1
    here = Pose(0, 0, 90.0)
    expected = 60.0
    assert rule.still_limit(expected) == pytest.approx(18.0)  # max(τ0 = 4, 0.3·60)
    for _ in range(n1 - 1):
        assert rule.observe(1.0, 0.0, here, Pose(0, 10.0, 90.0), expected) is None  # 10 < 18: still
        here = Pose(0, 0, 90.0)
    event = rule.observe(1.0, 0.0, here, here, expected)
    assert isinstance(event, StuckEvent) and event.rule == 1 and event.decisions == n1
    assert event.heading_deg == pytest.approx(90.0)
    assert "not moving forward" in event.sentence(DOOM_LIKE)


def test_rule1_skips_decisions_that_chose_not_to_move_and_resets_on_a_real_step():
    rule = StuckRule(DOOM_LIKE)
    here = Pose(0, 0, 0)
    for _ in range(rule.thresholds.n1 - 1):
        rule.observe(1.0, 0.0, here, here, 60.0)
    for _ in range(10):
        assert rule.observe(0.0, 0.0, here, here, None) is None  # standing to shoot: not counted
    assert rule.still_run == rule.thresholds.n1 - 1, "…and the run is not broken either"
    rule.observe(1.0, 0.0, here, Pose(50, 0, 0), 60.0)
    assert rule.still_run == 0


def test_rule1_uses_tau0_until_the_odometer_has_a_pace():
    rule = StuckRule(DOOM_LIKE)
    assert rule.still_limit(None) == rule.thresholds.tau0
    assert rule.still_limit(1.0) == rule.thresholds.tau0  # 0.3·E below τ0


def test_rule2_net_displacement_catches_movement_that_goes_nowhere():
    rule = StuckRule(DOOM_LIKE)
    n2 = rule.thresholds.n2
    events = []
    for i in range(n2):
        x0 = 0.0 if i % 2 == 0 else 30.0
        events.append(rule.observe(1.0, 0.0, Pose(x0, 0, 0), Pose(30.0 - x0, 0, 0), 60.0))  # 30 a step, back and forth
    fired = [e for e in events if e is not None]
    assert len(fired) == 1 and fired[0].rule == 2 and events[-1] is fired[0]
    assert fired[0].moved < rule.thresholds.delta
    assert "went nowhere" in fired[0].sentence(DOOM_LIKE)


def test_rule2_never_fires_on_steady_progress_even_with_the_same_action_repeated():
    rule = StuckRule(DOOM_LIKE)
    for i in range(200):
        assert rule.observe(1.0, 0.0, Pose(20.0 * i, 0, 0), Pose(20.0 * (i + 1), 0, 0), 60.0) is None


def view_profile(peak_deg: float, peak: float, rest: float = 100.0, units: Units = DOOM_LIKE) -> RangeProfile:
    bearings = column_bearings_deg(64, units.fov_deg)
    distances = np.full(64, rest)
    distances[np.argsort(np.abs(bearings - peak_deg))[:5]] = peak
    return RangeProfile(bearings, distances)


def stuck_at(heading: float = 0.0) -> StuckEvent:
    return StuckEvent(1, 5, 0.0, 18.0, heading, (100.0, 200.0))


def test_smoothing_is_a_five_column_mean_and_unknown_counts_as_closed():
    s = smooth(np.array([0, 0, 10, 0, 0, 0, 0], float))
    assert s[2] == pytest.approx(2.0) and s[0] == pytest.approx(10 / 3)
    assert smooth(np.array([np.nan, 5.0, 5.0]))[0] == pytest.approx(2.5)


def test_pivot_and_walk_are_sized_by_the_formulas():
    odo = odometer_with(DOOM_LIKE, pace=47.0, gain=0.9)
    escape = Escape(DOOM_LIKE, odo)
    omega = 180.0 * DOOM_LIKE.seconds_per_decision
    assert escape.omega_deg == pytest.approx(omega)
    profile = view_profile(-42.0, 470.4)
    beta, depth, ahead, theta, n_pivot, per, n_walk = escape.size(profile)
    assert beta == pytest.approx(-42.0, abs=1.5) and not ahead
    assert depth == pytest.approx(470.4)  # five equal columns: the smoothed peak is the peak
    assert theta == pytest.approx(-45.0), "clip(|β*|, 45°, 150°), to the right"
    assert n_pivot == math.ceil(45.0 / (omega * 0.9))
    assert per * n_pivot * 0.9 == pytest.approx(theta), "the pivot achieves θ exactly"
    clear = float(np.clip(470.4 / 2, 1 * 32.0, 10 * 32.0))
    assert n_walk == int(np.clip(math.ceil(clear / 47.0), 3, 20))


def test_wide_profiles_pivot_up_to_150_degrees_and_walks_stay_within_3_to_20():
    odo = odometer_with(DOOM_LIKE, pace=66.0)
    escape = Escape(DOOM_LIKE, odo)
    fan = np.linspace(-180, 180, 73)[:-1]
    behind = RangeProfile(fan, np.where(np.abs(fan - 120) <= 10, 5000.0, 20.0))
    _, depth, _, theta, n_pivot, _, n_walk = escape.size(behind)
    assert theta == pytest.approx(120.0) and n_walk == 5  # ⌈min(½·5000, 10 m) / 66⌉ = ⌈320 / 66⌉
    back = RangeProfile(fan, np.where(np.abs(fan + 170) <= 10, 5000.0, 20.0))
    assert escape.size(back)[3] == pytest.approx(-150.0)
    near = RangeProfile(fan, np.full(72, 10.0))
    assert escape.size(near)[6] == 3
    slow = Escape(DOOM_LIKE, odometer_with(DOOM_LIKE, pace=5.0))
    assert slow.size(behind)[6] == 20


def test_the_escape_states_its_case():
    odo = odometer_with(DOOM_LIKE, pace=47.0)
    plan = Escape(DOOM_LIKE, odo).start(stuck_at(), view_profile(-42.0, 470.4))
    assert re.fullmatch(r"deepest open space 4[12]° right \(14\.7 m\) — pivoting right 45°, walking clear \d+ decisions",
                        plan.sentence), plan.sentence
    assert str(plan.walk_decisions) in plan.sentence


def test_straight_ahead_yet_stuck_alternates_sides():
    odo = odometer_with(DOOM_LIKE, pace=47.0)
    escape = Escape(DOOM_LIKE, odo)
    ahead = view_profile(0.0, 600.0)
    beta, _, straight = deepest_open_space(ahead)
    assert straight
    first = escape.start(stuck_at(), ahead)
    second = escape.start(stuck_at(), ahead)
    assert first.pivot_deg == pytest.approx(45.0) and second.pivot_deg == pytest.approx(-45.0)
    assert "straight ahead" in first.sentence and "alternating sides" in first.sentence


def test_the_escape_teaches_the_navigator_and_drives_pivot_then_walk():
    odo = odometer_with(DOOM_LIKE, pace=47.0)
    nav = Navigator()
    escape = Escape(DOOM_LIKE, odo, nav)
    plan = escape.start(stuck_at(heading=90.0), view_profile(30.0, 300.0))
    r = DOOM_LIKE.player_radius
    assert nav.forgotten == 1
    assert nav.blocked == [pytest.approx((100.0, 200.0 + 1.5 * r)), pytest.approx((100.0, 200.0 + 2.5 * r))]
    commands = []
    while escape.active:
        commands.append(escape.command())
        escape.advance()
    assert escape.command() is None
    pivots, walks = commands[: plan.pivot_decisions], commands[plan.pivot_decisions:]
    assert plan.turn_per_decision_deg > 0
    assert all(c.forward == 0 and c.turn_deg == pytest.approx(plan.turn_per_decision_deg) for c in pivots)
    assert len(walks) == plan.walk_decisions and all(c.forward == 1 and c.turn_deg == 0 for c in walks)


def test_guard_takes_the_wheel_when_a_pilot_pushes_into_a_wall_and_gives_it_back():
    odo = odometer_with(DOOM_LIKE, pace=60.0)
    nav = Navigator()
    guard = StuckGuard(DOOM_LIKE, odo, nav)
    profile = view_profile(-30.0, 400.0)
    wall = Pose(0, 0, 0)
    plan = None
    for _ in range(guard.rule.thresholds.n1):
        assert guard.command() is None
        plan = guard.observe(1.0, 0.0, wall, wall, profile)
    assert plan is not None and guard.active and len(guard.events) == 1
    taken = 0
    heading = 0.0
    while guard.active:
        cmd = guard.command()
        heading += cmd.turn_deg
        after = Pose(50.0 * cmd.forward * taken, 0, heading)
        guard.observe(cmd.forward, cmd.strafe, Pose(50.0 * cmd.forward * (taken - 1), 0, heading), after, profile)
        taken += 1
    assert taken == plan.pivot_decisions + plan.walk_decisions
    assert heading == pytest.approx(-45.0)
    assert guard.command() is None
