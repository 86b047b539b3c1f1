"""The time limit that fits the map: the plan's walk at the running pace, times the factor."""

from __future__ import annotations

import math

import pytest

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


@pytest.mark.engine
def test_a_run_with_the_fitted_limit_holds_the_engine_and_the_header_to_it(tmp_path):
    """E1M2's plan walks far enough that its fitted limit is above the floor: the engine's own
    episode limit, the header's config and its account of the limit all say the same seconds."""
    from vdsg.session import RunConfig, build_run

    run = build_run(RunConfig(map="E1M2", fit_timeout=True, eye=False), record_path=tmp_path / "r.jsonl")
    try:
        limit = run.referee.header["time_limit"]
        assert limit["seconds"] > FIT_FLOOR_S and limit["plan_reachable"] and limit["plan_steps"] > 0
        assert run.engine.timeout_s == limit["seconds"] == run.referee.header["config"]["timeout_s"]
        assert run.engine._game.get_episode_timeout() == int(limit["seconds"] * run.engine.units.tics_per_second)
        assert run.referee.header["config"]["fit_timeout"] is True
    finally:
        run.close()
