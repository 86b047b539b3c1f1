"""A floor that hurts costs the route more than dry ground: the pilot goes round a pool of nukage
when the dry way is not much longer, and wades when it is the only way."""

from __future__ import annotations

from vdsg.doom.mapsource import DoomMapSource
from vdsg.navigator.navigator import Navigator
from tests.navigator.synthetic import Room, Special, build_map

EXIT_SWITCH = 11
NUKAGE = 5  # hurts 10 each beat


def _two_ways(with_dry_way: bool = True, special: int = NUKAGE) -> Navigator:
    rooms = [Room(0, 0, 256, 256), Room(256, 96, 512, 160, special=special), Room(512, 0, 768, 256)]
    if with_dry_way:
        rooms.append(Room(0, 256, 768, 384))  # north of all three: the way round
    specials = (Special(768, 112, 768, 144, EXIT_SWITCH, front=2),)
    return Navigator(DoomMapSource(build_map(rooms, specials, start=(128, 128))))


def _wades(nav: Navigator, path) -> bool:
    return any(nav.source.doom_grid.centre_sector.reshape(-1)[c] == 1 for c in path)


def test_the_route_goes_round_a_pool_that_hurts():
    nav = _two_ways()
    plan = nav.plan(128.0, 128.0, 0.0)
    assert not _wades(nav, nav._last_path)
    assert max(y for _, y in plan.path) > 256  # by the north room


def test_over_a_dry_floor_the_same_corridor_is_the_way():
    nav = _two_ways(special=0)
    nav.plan(128.0, 128.0, 0.0)
    assert _wades(nav, nav._last_path)


def test_with_no_dry_way_the_pilot_wades():
    nav = _two_ways(with_dry_way=False)
    nav.plan(128.0, 128.0, 0.0)
    assert _wades(nav, nav._last_path)


def _pool_then_a_dry_room(special: int = NUKAGE) -> Navigator:
    rooms = [Room(0, 0, 64, 64), Room(64, 0, 320, 64, special=special), Room(320, 0, 576, 64)]
    return Navigator(DoomMapSource(build_map(rooms, (), start=(32, 32))))


def test_exploring_never_chooses_a_floor_that_hurts_as_its_target():
    nav = _pool_then_a_dry_room()
    plan = nav.plan(32.0, 32.0, 0.0)
    assert plan.target_kind == "unvisited" and plan.target[0] > 320  # the dry room past the pool
    dry = _pool_then_a_dry_room(special=0)
    plan = dry.plan(32.0, 32.0, 0.0)
    assert plan.target_kind == "unvisited" and 64 < plan.target[0] < 320  # the nearest: the corridor
