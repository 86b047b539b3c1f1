"""Open ground around the pilot from the navigator's grid (GridGround.rooms), against a walk along
each ray cell by cell, on a synthetic room and on Freedoom E1M1 at random poses."""

from __future__ import annotations

import math
import os

import numpy as np
import pytest

from tests.navigator.synthetic import Room, build_map
from vdsg.engines.base import Pose
from vdsg.facts import CLEARANCE_BEARINGS
from vdsg.doom.lane import GridGround
from vdsg.navigator.navigator import Navigator
from vdsg.doom.mapsource import doom_navigator, navigator_from_wad
from vdsg.navigator.grid import key_mask


def walked(nav: Navigator, pose: Pose, bearing: float, horizon: float) -> float:
    """The reference: step half a cell at a time; the room is the last open step before a closed one."""
    grid = nav.grid
    open_cells = grid.open_cells(key_mask(nav.keys_held))
    a = math.radians(pose.angle_deg + bearing)
    step, d = grid.cell / 2, grid.cell / 2
    while d <= horizon:
        cell = grid.cell_of(pose.x + d * math.cos(a), pose.y + d * math.sin(a))
        if cell is None or not open_cells[grid.flat(cell)]:
            return d - step
        d += step
    return horizon


def test_a_wall_ahead_bounds_the_room_ahead_and_not_behind() -> None:
    nav = doom_navigator(build_map([Room(0, 0, 512, 256)], start=(64, 128)), skill=3)
    ground = GridGround(nav)
    east = ground.rooms(Pose(400.0, 128.0, 0.0), CLEARANCE_BEARINGS, 96.0)
    assert east[CLEARANCE_BEARINGS.index(0.0)] < 96.0  # the east wall is 112 away, less the body
    assert east[CLEARANCE_BEARINGS.index(180.0)] == 96.0
    assert ground.rooms(Pose(100.0, 128.0, 180.0), (180.0,), 32.0)[0] >= 32.0  # facing west, room behind


def test_rooms_match_the_walk_on_e1m1() -> None:
    import vizdoom

    e1m1_nav = navigator_from_wad(os.path.join(os.path.dirname(vizdoom.__file__), "freedoom1.wad"), "E1M1", skill=3)
    ground = GridGround(e1m1_nav)
    grid = e1m1_nav.grid
    rng = np.random.default_rng(7)
    free = np.flatnonzero(grid.open_cells(0))
    for index in rng.choice(free, size=60, replace=False):
        cell = grid.unflat(int(index))
        x = grid.origin[0] + (cell.ix + rng.random()) * grid.cell
        y = grid.origin[1] + (cell.iy + rng.random()) * grid.cell
        pose = Pose(float(x), float(y), float(rng.uniform(0, 360)))
        got = ground.rooms(pose, CLEARANCE_BEARINGS, 96.0)
        want = tuple(walked(e1m1_nav, pose, b, 96.0) for b in CLEARANCE_BEARINGS)
        assert got == pytest.approx(want), pose
