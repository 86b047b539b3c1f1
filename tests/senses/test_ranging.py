"""Ranging from apparent height on synthetic frames: k̂ from teacher pairs, d̂⊥ = k̂ / h, d̂ = d̂⊥ / cos θ, ε."""

import math

import numpy as np

from tests.senses import synthetic as syn
from vdsg.engines.base import Pose, Units
from vdsg.senses.eye.classes import ModelSettings, Seen
from vdsg.senses.eye.model import Eye, EyeSettings
from vdsg.senses.odometer import Odometer
from vdsg.senses.eye.quantiser import WORKING_ROWS
from vdsg.senses.eye.scoring import EyeScore
from vdsg.senses.eye.ranging import Ranger, RangeProfile, RangingSettings, bearing_at_deg, column_bearings_deg

UNITS = Units("map unit", 32.0, 35.0, 4, 16.0, 90.0)
K = 96.0  # h·d⊥ of the synthetic walls: a wall at d⊥ = 96 fills the view's height


def wall_lesson(distance: float):
    rows = round(WORKING_ROWS * K / distance)
    scene = syn.wall_scene(rows)
    return scene, syn.lesson(scene, np.full(64, distance))


def taught_eye() -> Eye:
    eye = Eye(UNITS, settings=EyeSettings(models=ModelSettings(min_samples=20), ranging=RangingSettings(min_pairs=10)))
    for d in (120.0, 160.0, 240.0, 320.0, 480.0):
        scene, lesson = wall_lesson(d)
        eye.look_and_learn(syn.render(scene), lesson)
    return eye


def test_bearings_are_symmetric_and_spaced_evenly_in_tangent():
    b = column_bearings_deg(64, 90.0)
    assert np.allclose(b, -b[::-1])
    assert b[0] > 0 > b[-1], "left of the view is counter-clockwise, positive"
    assert np.allclose(np.diff(np.tan(np.radians(b))), np.diff(np.tan(np.radians(b)))[0])
    assert math.isclose(bearing_at_deg(0, 64, 90.0), 45.0) and math.isclose(bearing_at_deg(64, 64, 90.0), -45.0)
    assert math.isclose(bearing_at_deg(32, 64, 90.0), 0.0, abs_tol=1e-12)


def test_k_is_the_median_of_h_times_distance_and_needs_enough_pairs():
    r = Ranger(RangingSettings(min_pairs=5))
    r.add(Seen.ENEMY, np.array([0.5, 0.25, 0.1]), np.array([100.0, 200.0, 400.0]))
    assert r.k(Seen.ENEMY) is None
    r.add(Seen.ENEMY, np.array([0.5, 0.5]), np.array([90.0, 1000.0]))
    assert r.k(Seen.ENEMY) == 50.0  # products 50, 50, 40, 45, 500: the outlier does not move the median
    d = r.perpendicular(np.array([int(Seen.ENEMY), int(Seen.WALL), -1]), np.array([0.25, 0.25, 0.25]))
    assert d[0] == 200.0 and np.isnan(d[1]) and np.isnan(d[2])


def test_k_is_the_median_of_the_most_recent_window_of_pairs():
    r = Ranger(RangingSettings(window=4, min_pairs=1))
    r.add(Seen.WALL, np.ones(3), np.array([1.0, 2.0, 3.0]))
    assert r.pairs(Seen.WALL) == 3 and r.k(Seen.WALL) == 2.0
    r.add(Seen.WALL, np.ones(3), np.array([10.0, 20.0, 30.0]))  # 1 and 2 fall out of the window
    assert r.pairs(Seen.WALL) == 4 and r.k(Seen.WALL) == 15.0  # median of 3, 10, 20, 30
    r.add(Seen.WALL, np.ones(6), np.arange(100.0, 106.0))  # more than a window at once: its last four
    assert r.k(Seen.WALL) == 103.5
    assert r.pairs(Seen.DOOR) == 0 and r.k(Seen.DOOR) is None


def test_the_eye_ranges_a_wall_at_a_distance_it_was_never_taught():
    eye = taught_eye()
    assert math.isclose(eye.ranger.k(Seen.WALL), K, rel_tol=0.05)
    scene, lesson = wall_lesson(200.0)
    look = eye.look(syn.render(scene))
    rows = round(WORKING_ROWS * K / 200.0)
    assert np.allclose(look.distance_perp, eye.ranger.k(Seen.WALL) * WORKING_ROWS / rows)
    assert np.all(np.abs(look.distance_perp - 200.0) / 200.0 < 0.06), "within a row's rounding"
    cos = np.cos(np.radians(column_bearings_deg(64, 90.0)))
    assert np.allclose(look.distance, look.distance_perp / cos), "euclidean along each column's ray"
    assert look.distance[0] > look.distance[32], "the same wall is farther at the edge of the view"


def test_epsilon_is_the_median_relative_error_against_the_teacher():
    eye = taught_eye()
    eye.score = EyeScore()
    scene, lesson = wall_lesson(200.0)
    comparison = eye.compare(eye.look(syn.render(scene)), lesson)
    errors = comparison.eye_errors[Seen.WALL]
    assert errors.size == 64 and np.all(errors < 0.06)
    assert eye.score.epsilon(Seen.WALL) == float(np.median(errors))
    assert comparison.agreement == 1.0


def test_cards_carry_distance_eta_and_the_teachers_distance():
    eye = taught_eye()
    odometer = Odometer(UNITS)
    for i in range(5):
        odometer.observe(1.0, 0.0, 0.0, Pose(40.0 * i, 0, 0), Pose(40.0 * (i + 1), 0, 0))
    eye.odometer = odometer
    scene, lesson = wall_lesson(200.0)
    look = eye.look_and_learn(syn.render(scene), lesson)
    card = look.cards[0]
    assert card.kind == Seen.WALL and card.columns == 64
    assert abs(card.distance - 200.0) / 200.0 < 0.06
    assert math.isclose(card.eta_s, card.distance / 40.0 * UNITS.seconds_per_decision)
    assert math.isclose(card.teacher_distance, 200.0, rel_tol=1e-6)
    assert "eye says" in card.sentence(UNITS)


def test_the_eye_yields_a_range_profile_per_column():
    eye = taught_eye()
    scene, _ = wall_lesson(240.0)
    look = eye.look(syn.render(scene))
    assert isinstance(look.profile, RangeProfile)
    assert look.profile.distances.shape == (64,)
    assert np.array_equal(look.profile.distances, look.distance)


def test_reading_reports_agreement_and_error():
    eye = taught_eye()
    reading = eye.reading()
    assert reading.teacher_agreement == 4 / 5, "the first look came before any lesson and named nothing"
    assert reading.samples == 5
    assert reading.error is not None and reading.error < 0.06
    assert "agrees with the teacher on 80%" in eye.describe() and "wall" in eye.describe()
