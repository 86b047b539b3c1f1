"""A door is opened from the front side of its own lines only (the engine uses a line from its
front side): met from behind, its way through is learned blocked and the route goes round."""

from __future__ import annotations

from vdsg.doom.mapsource import DoomMapSource
from vdsg.navigator.navigator import Navigator
from tests.navigator.synthetic import Room, Special, build_map

EXIT_SWITCH = 11
DOOR = 1  # DR: open, wait, close


def _door_with_one_usable_face(faces=("east",)) -> Navigator:
    rooms = [Room(0, 0, 256, 256), Room(256, 96, 272, 160, ceiling=0), Room(272, 0, 528, 256),
             Room(0, -128, 528, 0)]  # the way round, south of both rooms
    specials = [Special(528, 112, 528, 144, EXIT_SWITCH, front=2)]
    if "east" in faces:
        specials.append(Special(272, 96, 272, 160, DOOR, front=2))
    if "west" in faces:
        specials.append(Special(256, 96, 256, 160, DOOR, front=0))
    return Navigator(DoomMapSource(build_map(rooms, tuple(specials), start=(64, 128))))


def _touches_door(nav: Navigator, path) -> bool:
    return any(1 in nav.source.doom_grid.sectors_of(c).tolist() for c in path)


def test_a_door_met_from_behind_is_learned_blocked_and_the_route_goes_round():
    nav = _door_with_one_usable_face()
    plan = nav.plan(232.0, 128.0, 0.0)  # west of the door, facing it; only its east face opens it
    assert any("opens only from its other side" in n and "learned blocked" in n for n in plan.notes)
    assert not _touches_door(nav, nav._last_path)
    assert min(y for _, y in plan.path) < 0  # round by the south room


def test_a_door_met_from_its_front_is_opened():
    nav = _door_with_one_usable_face(("east", "west"))
    plan = nav.plan(232.0, 128.0, 0.0)
    assert not any("other side" in n for n in plan.notes)
    assert _touches_door(nav, nav._last_path) and "opening a door" in plan.reason


def test_a_door_learned_blocked_from_behind_is_routed_through_again_once_it_stands_open():
    nav = _door_with_one_usable_face()
    nav.plan(232.0, 128.0, 0.0)
    assert nav.grid.learned.any()
    nav.source.update_heights([(1, 0.0, 128.0)])  # opened from the other side (or by another line)
    plan = nav.plan(232.0, 128.0, 0.0)
    assert any("stands open" in n for n in plan.notes) and not nav.grid.learned.any()
    assert _touches_door(nav, nav._last_path)
