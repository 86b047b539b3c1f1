"""A map's source is built once per process and copied after: each copy is its own (live heights,
USE, plan progress), and a map whose content differs is built again."""

from __future__ import annotations

from vdsg.doom import mapsource
from vdsg.doom.mapsource import map_source
from tests.navigator.synthetic import Room, Special, build_map

EXIT_SWITCH = 11


def _map(width=528):
    rooms = [Room(0, 0, 256, 256), Room(256, 96, 272, 160, ceiling=0), Room(272, 0, width, 256)]
    return build_map(rooms, (Special(width, 112, width, 144, EXIT_SWITCH, front=2),), start=(64, 64))


def test_a_second_source_of_the_same_map_is_a_copy_not_the_same_object():
    first, second = map_source(_map()), map_source(_map())
    assert first is not second and first.doom_grid is not second.doom_grid
    assert first.plan_account() == second.plan_account()
    assert (first.grid.edges == second.grid.edges).all()
    first.grid.learned[:] = True  # what an episode learns stays in its own copy
    assert not second.grid.learned.any()
    assert not map_source(_map()).grid.learned.any()


def test_another_map_or_skill_is_built_again_and_the_cache_stays_small():
    before = len(mapsource._built)
    map_source(_map(528))
    map_source(_map(560))
    map_source(_map(528), skill=4)
    assert len(mapsource._built) <= mapsource.BUILT_KEEP
    assert len(mapsource._built) >= min(before + 1, mapsource.BUILT_KEEP)
