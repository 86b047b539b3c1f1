"""Exploring with a purpose: the unvisited area near a place the plan wants comes first."""

from __future__ import annotations

from vdsg.doom.mapsource import DoomMapSource
from vdsg.navigator.explore import TOWARD_CELLS
from vdsg.navigator.navigator import Navigator
from tests.navigator.synthetic import Room, build_map


def _explorer_in_a_long_hall():
    nav = Navigator(DoomMapSource(build_map([Room(0, 0, 2048, 256)], start=(64, 128))))
    start = nav.grid.flat(nav.grid.cell_of(64, 128))
    nav.coverage.visit(*nav.grid.cell_of(64, 128))
    return nav, start


def test_the_nearest_unvisited_cell_without_a_wanted_place():
    nav, start = _explorer_in_a_long_hall()
    choice = nav.explorer.choose(start, 0, 1)
    assert choice.target.label == "the nearest unvisited area"
    assert choice.target.point[0] < 300


def test_the_unvisited_cells_near_a_wanted_place_come_first():
    nav, start = _explorer_in_a_long_hall()
    choice = nav.explorer.choose(start, 0, 1, (((1900.0, 128.0), "the blue key"),))
    assert choice.target.label == "the unvisited area toward the blue key"
    assert abs(choice.target.point[0] - 1900.0) <= (TOWARD_CELLS + 1) * nav.grid.cell


def test_a_wait_that_overran_on_the_way_toward_a_place_stops_exploring_toward_it():
    from types import SimpleNamespace

    nav, start = _explorer_in_a_long_hall()
    nav.source.wait_limit = lambda ahead: 3  # every hold may last three decisions
    key = ("step", 0, 0)
    nav._toward = [(key, "the blue key")]
    choice = nav.explorer.choose(start, 0, 1, (((1900.0, 128.0), "the blue key"),))
    held = SimpleNamespace(wait=True, mode="lift-ride", holds_for=0, beyond=None)
    notes: list[str] = []
    fired = []
    for decision in range(1, 6):
        nav.decision, nav._last_ahead = decision, held
        fired.append(nav._waited_too_long(choice, notes))
    assert fired.index(True) == 3 and any("held position 3 decisions" in n for n in notes)
    assert nav._set_aside[("toward", key)] > nav.decision  # not explored toward for a while


def test_no_second_lap_while_learned_blocks_hide_unvisited_cells():
    """The near half of a hall is covered and a wall of learned blocks hides the far half: the
    plan forgets the blocks and goes on to the far half in the first lap, not a second lap."""
    nav, start = _explorer_in_a_long_hall()
    grid = nav.grid
    for x in range(16, 1000, 16):
        for y in range(16, 256, 16):
            cell = grid.cell_of(x, y)
            if cell is not None:
                nav.coverage.visit(cell.ix, cell.iy)
    wall = [grid.cell_of(1040, y) for y in range(0, 257, 8)]
    assert nav.learn_blocked([c for c in wall if c is not None])
    assert nav.explorer.choose(start, 0, 1, lap_allowed=False) is None
    assert nav.coverage.lap == 1
    plan = nav.plan(64.0, 128.0, 0.0)
    assert any(n.startswith("forgot ") for n in plan.notes)
    assert plan.target_kind == "unvisited" and plan.target[0] > 1000 and nav.coverage.lap == 1


def test_a_lap_still_begins_when_everything_reachable_is_covered():
    nav, start = _explorer_in_a_long_hall()
    nav.coverage.visited[:] = True
    choice = nav.explorer.choose(start, 0, 1)
    assert choice is not None and choice.target.kind == "coverage" and nav.coverage.lap == 2


def test_a_lift_still_moving_is_waited_for_from_when_it_last_moved():
    """The pilot may begin holding part-way through a lift's cycle, and a lift something blocks goes
    back down and comes again: the cycle is counted from the last decision the lift was seen to
    move, and three cycles end the hold all the same."""
    from types import SimpleNamespace

    nav, start = _explorer_in_a_long_hall()
    nav.source.wait_limit = lambda ahead: 3
    choice = nav.explorer.choose(start, 0, 1)
    held = SimpleNamespace(wait=True, mode="lift-ride", holds_for=0, beyond=None)

    def hold(moving: range) -> int:
        nav.source.mechanism_moving = lambda ahead: nav.decision in moving
        nav._holding, nav._overran = None, {}
        for decision in range(1, 30):
            nav.decision, nav._last_ahead = decision, held
            if nav._waited_too_long(choice, []):
                return decision
        raise AssertionError("the hold never ended")

    assert hold(range(0)) == 4  # still throughout: one cycle
    assert hold(range(3, 6)) == 8  # last seen moving at 5: a cycle from there
    assert hold(range(2, 99)) == 10  # moving throughout: three cycles in all
