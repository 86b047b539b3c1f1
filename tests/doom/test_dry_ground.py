"""Off the floor that hurts (unit, no engine): the nearest dry ground along the clearance bearings,
and the fight and the search that step toward it instead of standing in nukage.

In the E1M3 records the pilot, its SEARCH fixed, still died standing in nukage to shoot (a
ShotgunGuy and a Zombieman 6-8 m away, the floor taking 10 every 32 tics); these build a small grid
with a pool of nukage and hand-made facts.
"""

from __future__ import annotations

import math
from dataclasses import replace
from types import SimpleNamespace

import numpy as np

from tests.runtime.test_actuator import DOOM_LIKE, M, admission_for, enemy, facts, open_all
from tests.runtime.test_bestiary_footwork import demon
from vdsg.actuator import Actuator
from vdsg.doom.lane import GridGround
from vdsg.engines.base import Pose
from vdsg.facts import CLEARANCE_BEARINGS, Enemy, relative_bearing
from vdsg.navigator.grid import Grid
from vdsg.spec import Goal

CELL = 16.0
POOL, DRY = 7, 1  # sector numbers: the nukage pool, the floor round it


def pool_ground() -> GridGround:
    """A 40 x 40 cell room (640 units) of open floor; a pool of nukage in its west half (columns
    0-24: 400 units); a wall (closed cells) along row 20 east of column 10."""
    grid = Grid((0.0, 0.0), CELL, (40, 40))
    grid.free[:, :] = True
    grid.free[20, 10:] = False
    sectors = np.full((40, 40), DRY, dtype=np.int64)
    sectors[:, :25] = POOL
    nav = SimpleNamespace(grid=grid, keys_held=frozenset(), source=SimpleNamespace(doom_grid=SimpleNamespace(centre_sector=sectors)))
    return GridGround(nav, frozenset({POOL}))


def test_dry_ground_is_found_along_each_bearing_over_open_cells() -> None:
    ground = pool_ground()
    pose = Pose(300.0, 100.0, 0.0)  # in the pool, 100 units west of its east edge (x = 400), facing east
    found = dict(zip(CLEARANCE_BEARINGS, ground.dry(pose, CLEARANCE_BEARINGS, 10 * M)))
    assert 96.0 <= found[0.0] <= 112.0, "east: the pool ends 100 units away"
    assert found[180.0] is None, "west: nukage to the wall"
    assert found[90.0] is None, "north: the wall at row 20 comes before any dry floor"


def test_dry_ground_beyond_the_horizon_is_not_known() -> None:
    assert pool_ground().dry(Pose(300.0, 100.0, 0.0), (0.0,), 2 * M) == (None,)


def test_the_rooms_are_as_before() -> None:
    ground = pool_ground()
    rooms = dict(zip(CLEARANCE_BEARINGS, ground.rooms(Pose(300.0, 100.0, 0.0), CLEARANCE_BEARINGS, 8 * M)))
    assert rooms[0.0] == 8 * M and rooms[180.0] == 8 * M
    assert 200.0 <= rooms[90.0] <= 220.0, "north: open up to the wall at row 20 (y = 320)"


DRY_EAST = (400.0, 0.0)  # 100 units east of a pilot at (300, 0)


def in_nukage(**kw):
    base = facts(pose=Pose(300.0, 0.0, 0.0), clearance=open_all(), **kw)
    return replace(base, hurting_floor=True, dry_ground=DRY_EAST)


def test_fighting_in_nukage_steps_toward_dry_ground_while_aiming() -> None:
    foe = Enemy(1, "ShotgunGuy", 300.0, 7 * M, 7 * M, 90.0, in_view=True, faces_pilot=True, radius=20.0, hitscan=True)
    out = Actuator(DOOM_LIKE).act(Goal.ATTACK, in_nukage(enemies=[foe]), admission_for(Goal.ATTACK))
    assert out.motion.moving and out.motion.turn_deg == 90.0
    assert "stepping off the floor that hurts" in out.detail
    # The step, aimed from half-way through the turn, heads east (toward the dry ground).
    mid = Pose(300.0, 0.0, 45.0)
    step = math.degrees(math.atan2(out.motion.strafe, out.motion.forward))
    assert abs(step - relative_bearing(mid, *DRY_EAST)) <= 45.0


def test_on_a_dry_floor_the_fight_stands_as_before() -> None:
    still = Actuator(DOOM_LIKE).act(Goal.ATTACK, facts(enemies=[enemy(7.0, 90.0)], clearance=open_all()),
                                    admission_for(Goal.ATTACK))
    assert not still.motion.moving
    unknown = replace(in_nukage(enemies=[enemy(7.0, 90.0)]), dry_ground=None)
    assert not Actuator(DOOM_LIKE).act(Goal.ATTACK, unknown, admission_for(Goal.ATTACK)).motion.moving


def test_searching_in_nukage_steps_toward_dry_ground_as_it_turns() -> None:
    out = Actuator(DOOM_LIKE).act(Goal.SEARCH, in_nukage(), admission_for(Goal.SEARCH))
    assert out.motion.moving and abs(out.motion.turn_deg) == 45.0
    assert out.detail.endswith("; stepping off the floor that hurts")


def test_a_demon_at_arms_length_still_comes_first() -> None:
    out = Actuator(DOOM_LIKE).act(Goal.ATTACK, in_nukage(enemies=[demon(2.0, 0.0)]), admission_for(Goal.ATTACK))
    assert "keeping out of the Demon's reach" in out.detail
