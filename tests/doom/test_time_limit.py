"""The time limit that fits the map: the plan's walk at the running pace, times the factor."""

from __future__ import annotations

import math

from vdsg.doom.levelplan import (FIT_FACTOR, FIT_FLOOR_S, Plan, Step, fitting_time_limit_s,
                                 plan_walk_length)


def _plan(points, reachable=True):
    steps = [Step("walk", None, None, None, (), (p,), None, p, 0, "a line") for p in points]
    return Plan(reachable, False, steps)


def test_the_walk_is_the_straight_legs_from_the_start():
    assert plan_walk_length(_plan([(300, 0), (300, 400)]), (0, 0)) == 700


def test_a_short_plan_gets_the_floor_and_a_long_one_scales():
    short = fitting_time_limit_s(_plan([(1000, 0)]), (0, 0), 66.0, 4, 35, 0)
    assert short == FIT_FLOOR_S
    far = _plan([(200_000, 0)])
    limit = fitting_time_limit_s(far, (0, 0), 66.0, 4, 35, 100)
    assert limit == math.ceil(FIT_FACTOR * (200_000 / 66.0 * 4 + 100) / 35)
    assert fitting_time_limit_s(_plan([(200_000, 0)], reachable=False), (0, 0), 66.0, 4, 35, 0) == FIT_FLOOR_S
