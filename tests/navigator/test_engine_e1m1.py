"""The grid against the real game: a crude follower of the Plan clears Freedoom E1M1 in ViZDoom.

Monsters are off (this checks the geometry, not fighting); the follower turns toward the
waypoint, runs, presses USE when the plan says so. A few hundred decisions at most.
"""

from __future__ import annotations

import pytest

from vdsg.doom.mapsource import navigator_from_wad
from vdsg.doom.follower import embedded_iwad, follow, make_game

DECISIONS = 300


@pytest.mark.engine
def test_following_the_plan_reaches_the_exit_of_e1m1():
    nav = navigator_from_wad(embedded_iwad(), "E1M1", skill=3)
    game = make_game("E1M1", skill=3, seed=1)
    try:
        result = follow(nav, game, DECISIONS)
    finally:
        game.close()
    went_down_the_lift = any(x > 200 and y < 330 for x, y in result.positions)  # the basement
    opened_doors = sum("opening a door" in reason for _, reason in result.reasons)
    assert went_down_the_lift and opened_doors >= 3
    assert result.exited, f"no exit after {result.decisions} decisions: {result.reasons[-3:]}"
    assert result.decisions < DECISIONS
