"""The odometer on synthetic tracks built from each engine's declared Units, never from its constants.

DOOM-like: speed ramps up from standstill toward a terminal speed (a first-order lag); Wolf-like:
constant pace from the first decision. Both tracks are written in seconds and metres and turned
into each engine's units through its Units.
"""

import math

import numpy as np
import pytest

from vdsg.engines.base import Pose, Units
from vdsg.senses.odometer import Odometer, OdometerError, heading_change_deg

DOOM_LIKE = Units("map unit", 32.0, 35.0, 4, 16.0, 90.0)
WOLF_LIKE = Units("tile", 0.5, 70.0, 8, 22.0 / 64.0, 72.37)


def ramp_track(units: Units, speed_m_s: float, lag_s: float, runs: list[int]):
    """Displacements per decision of runs from standstill, each run `n` decisions long.

    Per tic the speed moves toward the terminal speed by the fraction 1 − e^(−1/(lag·tics/s)).
    """
    terminal = speed_m_s * units.units_per_metre / units.tics_per_second  # per tic
    keep = math.exp(-1.0 / (lag_s * units.tics_per_second))
    steps = []
    for n in runs:
        v = 0.0
        for _ in range(n):
            moved = 0.0
            for _ in range(units.tics_per_decision):
                v = terminal + (v - terminal) * keep
                moved += v
            steps.append(moved)
    return steps, terminal * units.tics_per_decision


def drive(odometer: Odometer, steps, forward=1.0, heading=0.0):
    x = 0.0
    for s in steps:
        before = Pose(x, 0.0, heading)
        x += s
        odometer.observe(forward, 0.0, 0.0, before, Pose(x, 0.0, heading))


def test_doom_like_ramp_from_standstill_settles_on_the_steady_pace():
    steps, steady = ramp_track(DOOM_LIKE, speed_m_s=18.0, lag_s=0.3, runs=[40, 25, 30])
    odo = Odometer(DOOM_LIKE)
    drive(odo, steps)
    assert steps[0] < 0.5 * steady, "the track really ramps"
    assert odo.pace == pytest.approx(steady, rel=0.01)
    assert odo.settled and odo.settled_after > 9
    assert odo.expected(0.5) == pytest.approx(0.5 * odo.pace)


def test_wolf_like_constant_pace_settles_at_once():
    pace = 3.0 * WOLF_LIKE.units_per_metre * WOLF_LIKE.seconds_per_decision  # 3 m/s in tiles per decision
    odo = Odometer(WOLF_LIKE)
    drive(odo, [pace] * 30)
    assert odo.pace == pytest.approx(pace)
    k = math.ceil(1.0 / WOLF_LIKE.seconds_per_decision)  # the settling window: one second of decisions
    assert odo.settled_after == k and odo.settled_pace == pytest.approx(pace)
    assert odo.reading().value == pytest.approx(pace) and odo.reading().error == pytest.approx(0.0)


def test_the_ramp_takes_longer_to_settle_than_a_constant_pace():
    steps, _ = ramp_track(DOOM_LIKE, 18.0, 0.3, [60])
    ramp = Odometer(DOOM_LIKE)
    drive(ramp, steps)
    flat = Odometer(DOOM_LIKE)
    drive(flat, [steps[-1]] * 60)
    assert ramp.settled_after > flat.settled_after


def test_pace_ignores_walls_and_standing_still_below_the_80th_percentile():
    steps, steady = ramp_track(DOOM_LIKE, 18.0, 0.3, [30])
    odo = Odometer(DOOM_LIKE)
    drive(odo, steps + [0.0] * 5 + steps[:10])  # pressing into a wall, then a restart
    assert odo.pace == pytest.approx(steady, rel=0.02)


def test_only_clean_samples_count():
    odo = Odometer(DOOM_LIKE)
    odo.observe(0.4, 0.0, 0.0, Pose(0, 0, 0), Pose(10, 0, 0))  # less than half forward
    odo.observe(1.0, 0.5, 0.0, Pose(0, 0, 0), Pose(10, 0, 0))  # strafing
    assert odo.pace is None and odo.samples == 0
    odo.observe(-0.5, 0.0, 0.0, Pose(0, 0, 0), Pose(-20, 0, 0))  # half backward: displacement ÷ |u|
    assert odo.pace == pytest.approx(40.0)


def test_a_teleport_is_not_a_step():
    odo = Odometer(DOOM_LIKE)
    far = 60.0 * DOOM_LIKE.units_per_metre * DOOM_LIKE.seconds_per_decision
    odo.observe(1.0, 0.0, 0.0, Pose(0, 0, 0), Pose(far, 0, 0))
    assert odo.pace is None


def test_turn_gain_handles_wrap_around():
    assert heading_change_deg(350.0, 10.0) == pytest.approx(20.0)
    assert heading_change_deg(10.0, 350.0) == pytest.approx(-20.0)
    odo = Odometer(DOOM_LIKE)
    heading = 340.0
    for _ in range(12):
        after = (heading + 18.0) % 360.0  # asked 20° left, turned 18°
        odo.observe(0.0, 0.0, 20.0, Pose(0, 0, heading), Pose(0, 0, after))
        heading = after
    assert odo.turn_gain == pytest.approx(0.9)
    assert odo.turn_settled_after == math.ceil(1.0 / DOOM_LIKE.seconds_per_decision)
    odo.observe(0.0, 0.0, -20.0, Pose(0, 0, 5.0), Pose(0, 0, 347.0))  # right turn across 0°
    assert odo.turn_gain == pytest.approx(0.9)


def test_eta_is_distance_over_pace_times_the_decision_period():
    odo = Odometer(DOOM_LIKE)
    assert odo.eta_s(100.0) is None
    drive(odo, [50.0] * 10)
    assert odo.eta_s(500.0) == pytest.approx(10 * DOOM_LIKE.seconds_per_decision)
    assert "settled after" in odo.describe() and "m/s" in odo.describe()


def test_commands_outside_the_range_are_refused():
    with pytest.raises(OdometerError, match="forward command `1.5` is outside"):
        Odometer(DOOM_LIKE).observe(1.5, 0.0, 0.0, Pose(0, 0, 0), Pose(1, 0, 0))
    with pytest.raises(OdometerError, match="strafe"):
        Odometer(DOOM_LIKE).observe(1.0, float("nan"), 0.0, Pose(0, 0, 0), Pose(1, 0, 0))


def test_window_forgets_old_pace():
    odo = Odometer(WOLF_LIKE)
    drive(odo, [1.0] * 200)
    drive(odo, [2.0] * 200)  # a faster pace (a speed power-up, a different floor): only the window counts
    assert odo.pace == pytest.approx(2.0)
    assert np.isfinite(odo.reading().error)
