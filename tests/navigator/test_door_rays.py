"""Where a view ray crosses a door face (the eye's teacher asks it): one ray at a time and a frame's
rays at once agree, on Freedoom E1M1's own doors, and a map without doors has none along any ray."""

from __future__ import annotations

import math

import numpy as np

from vdsg.engines.base import Pose
from vdsg.doom.door_rays import DoorRays
from vdsg.doom.doors import analyse


def test_many_rays_at_once_agree_with_one_at_a_time(e1m1) -> None:
    rays = DoorRays(e1m1, list(analyse(e1m1, skill=3).doors), 24.0)
    rng = np.random.default_rng(11)
    x1, y1, x2, y2 = rays.faces.T
    found = 0
    for _ in range(40):
        i = int(rng.integers(len(rays.faces)))  # stand near a door face, looking about
        pose = Pose(float((x1[i] + x2[i]) / 2 + rng.normal(0, 96)), float((y1[i] + y2[i]) / 2 + rng.normal(0, 96)),
                    float(rng.uniform(0, 360)))
        bearings = np.linspace(45.0, -45.0, 64)
        nearest = np.min(np.stack([rays.crossings(pose.x, pose.y, pose.angle_deg + b) for b in bearings]), axis=1)
        distances = np.where(np.isfinite(nearest), nearest + rng.normal(0, 20, 64), rng.uniform(0, 2000, 64))
        along = rays.along(pose)
        one = np.array([along(float(b), float(d)) for b, d in zip(bearings, distances)])
        assert np.array_equal(along.many(bearings, distances), one)
        found += int(one.sum())
    assert found > 0  # the comparison saw doors, not only empty rays


def test_no_doors_no_door_along_any_ray(e1m1) -> None:
    along = DoorRays(e1m1, [], 24.0).along(Pose(0.0, 0.0, 0.0))
    assert not along(10.0, 100.0) and not along.many(np.array([0.0, 30.0]), np.array([50.0, math.inf])).any()
