"""The DOOM teacher on synthetic ViZDoom-shaped buffers, and the depth buffer's scale."""

from dataclasses import dataclass

import numpy as np
import pytest

from vdsg.engines.base import Pose, Units
from vdsg.senses.eye.classes import Seen
from vdsg.doom.depth import DepthScale, SurfaceScales, fit_depth, saturation, scales_for, sprite_pairs
from vdsg.senses.eye.labelling import NONE
from vdsg.senses.eye.lesson import NOT_TAUGHT
from vdsg.doom.teacher import DoomTeacher

UNITS = Units("map unit", 32.0, 35.0, 4, 16.0, 90.0)
SCALE = DepthScale(slope=0.1, intercept=0.0, height=240)  # depth 20 ⇔ 200 map units
SCALES = SurfaceScales(SCALE, SCALE)


@dataclass
class Label:  # what vizdoom.Label offers the teacher
    value: int
    object_category: str


@dataclass
class LabelInfo:  # what the adapter's LabelInfo offers
    value: int
    category: str


def room(wall_depth: int = 20) -> tuple[np.ndarray, np.ndarray]:
    """Ceiling rows 0–59, a wall 60–179 at `wall_depth`, floor 180–239 (frame rows, 240×320)."""
    labels = np.ones((240, 320), np.uint8)
    labels[60:180] = 0
    depth = np.full((240, 320), 5, np.uint8)
    depth[60:180] = wall_depth
    return depth, labels


def teach(depth, labels, listed=(), door_along=None, status_bar_rows=0):
    return DoomTeacher(UNITS, scales=SCALES, status_bar_rows=status_bar_rows).teach(depth, labels, listed, door_along)


def test_a_wall_between_ceiling_and_floor():
    lesson = teach(*room())
    assert np.all(lesson.column_label == Seen.WALL)
    assert np.all(lesson.top == 10) and np.all(lesson.bottom == 30) and np.all(lesson.extent == 20)
    assert np.allclose(lesson.distance_perp, 200.0) and lesson.rangeable.all()
    px = lesson.pixel_class
    assert np.all(px[:10] == Seen.CEILING) and np.all(px[10:30] == Seen.WALL) and np.all(px[30:] == Seen.FLOOR)


def test_sprites_name_their_columns_by_category():
    depth, labels = room()
    labels[90:200, 100:140] = 50  # a monster in front of the wall, standing on the floor
    depth[90:200, 100:140] = 10
    labels[190:215, 250:270] = 60  # a medikit on the floor
    depth[190:215, 250:270] = 8
    labels[150:200, 20:40] = 70  # a lamp
    lesson = teach(depth, labels, [Label(50, "Monster"), Label(60, "Health"), Label(70, "Decoration")])
    assert np.all(lesson.column_label[20:28] == Seen.ENEMY)
    assert np.allclose(lesson.distance_perp[20:28], 100.0)
    assert np.all(lesson.top[20:28] == 15) and np.all(lesson.bottom[20:28] == 33)  # rows 93…195 sampled
    assert np.all(lesson.column_label[50:54] == Seen.PICKUP)
    assert np.all(lesson.column_label[4:8] == NONE), "a decoration is no word of the eye's"
    px = lesson.pixel_class
    assert np.all(px[15:33, 20:28] == Seen.ENEMY) and np.all(px[10:15, 20:28] == Seen.WALL)
    assert np.all(px[25:33, 4:8] == NOT_TAUGHT) and np.all(px[:10, 4:8] == Seen.CEILING)
    assert np.all(px[30:32, 50:54] == Seen.FLOOR), "floor above a pickup is floor, not ceiling"


def test_a_sprite_shares_one_height_and_one_distance_over_its_columns():
    depth, labels = room()
    labels[90:200, 100:120] = 50
    labels[60:200, 120:140] = 50  # its head column is taller
    depth[60:200, 100:140] = 10
    depth[60:200, 135:140] = 11
    lesson = teach(depth, labels, [LabelInfo(50, "Monster")])
    assert np.all(lesson.extent[20:28] == lesson.extent[24])
    assert len(set(lesson.distance_perp[20:28])) == 1
    assert np.all(lesson.heights[20:28] == lesson.extent[24] / 40)


def test_kept_out_of_the_teaching_weapon_full_height_walls_and_status_bar():
    depth, labels = room()
    labels[200:240, 140:180] = 255  # the pilot's weapon
    labels[:, 280:320] = 0  # a wall reaching the top and bottom rows
    lesson = teach(depth, labels, [Label(255, "Self")])
    assert lesson.self_mask[34:, 28:36].all() and not lesson.self_mask[:30].any()
    assert np.all(lesson.pixel_class[34:, 28:36] == NOT_TAUGHT)
    assert np.all(lesson.pixel_class[:, 56:] == NOT_TAUGHT)
    assert np.all(lesson.column_label[56:] == Seen.WALL) and not lesson.rangeable[56:].any()
    bar = labels.copy()
    bar[200:] = 0  # a status bar drawn over the bottom 40 rows reads as wall in the labels buffer
    cut = teach(depth, bar, status_bar_rows=40)
    assert np.all(cut.pixel_class[-1, :56] == Seen.FLOOR), "the bar was cut, the floor above it kept"


def test_doors_come_from_the_callers_door_along():
    calls = []

    def door_along(bearing_deg, distance):
        calls.append((bearing_deg, distance))
        return bearing_deg > 0

    lesson = teach(*room(), door_along=door_along)
    assert np.all(lesson.column_label[:32] == Seen.DOOR) and np.all(lesson.column_label[32:] == Seen.WALL)
    assert np.all(lesson.pixel_class[10:30, :32] == Seen.DOOR)
    bearing, distance = calls[0]
    assert bearing == pytest.approx(44.3, abs=0.5)
    assert distance == pytest.approx(200.0 / np.cos(np.radians(bearing))), "euclidean along the ray"


def test_saturated_depth_is_unknown_and_the_profile_says_at_least_that_far():
    lesson = teach(*room(wall_depth=127))
    assert np.all(np.isnan(lesson.distance_perp)) and not lesson.rangeable.any()
    assert np.all(lesson.profile.distances >= SCALE.max_distance)
    near = teach(*room())
    assert np.allclose(near.profile.distances * np.cos(np.radians(near.profile.bearings_deg)), 200.0)


def test_depth_scale_converts_and_saturates_with_the_screen_height():
    assert saturation(240) == 127 and saturation(480) == 255 and saturation(120) == 63
    assert SCALE.units_per_step == pytest.approx(10.0)
    d = SCALE.perpendicular(np.array([0, 20, 126, 127, 200]))
    assert np.allclose(d[:3], [0, 200, 1260]) and np.isnan(d[3:]).all()
    assert scales_for(480).walls.height == 480 and scales_for(600).sprites.height == 600
    assert scales_for(240).walls.slope > scales_for(240).sprites.slope, "walls: fewer map units per step"


def test_fit_depth_recovers_the_line_through_outliers():
    rng = np.random.default_rng(1)
    d = rng.uniform(50, 900, 400)
    v = 0.136 * d - 0.8 + rng.normal(0, 0.3, d.size)
    v[:20] = rng.uniform(0, 20, 20)  # sprites hidden behind nearer ones
    fit = fit_depth(d, v)
    assert fit.slope == pytest.approx(0.136, rel=0.01) and fit.intercept == pytest.approx(-0.8, abs=0.2)
    assert fit.samples >= 370 and fit.median_residual < 0.4
    assert "map units per step" in fit.describe("sprites")


def test_sprite_pairs_project_positions_on_the_view_axis():
    depth, labels = room()
    labels[100:120, 150:170] = 40
    depth[100:120, 150:170] = 30
    pose = Pose(100.0, 100.0, 90.0)  # facing north
    pairs = sprite_pairs(depth, labels, [(40, 130.0, 400.0), (255, 0.0, 0.0), (41, 0.0, 0.0)], pose)
    assert pairs == [(pytest.approx(300.0), 30.0)]
