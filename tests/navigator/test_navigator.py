"""The Plan on synthetic maps: target priority, reasons, USE, doors, keys, lifts, exploration."""

from __future__ import annotations

import math

import pytest

from vdsg.doom.mapsource import doom_navigator
from vdsg.navigator import Pickup
from vdsg.navigator.grid import Cell
from tests.navigator.synthetic import Room, Special, build_map

EXIT = 11


def two_rooms(door_special=None, key=False, closed_room=False):
    """Room A (start), optional door sector, room B with the exit switch on its east wall."""
    rooms = [Room(0, 0, 256, 256)]
    specials = []
    if door_special is None:
        rooms.append(Room(256, 0, 512, 256))
        b, east = 1, 512
    else:
        rooms += [Room(256, 96, 272, 160, ceiling=0), Room(272, 0, 528, 256)]
        specials += [Special(256, 96, 256, 160, door_special, front=0),
                     Special(272, 96, 272, 160, door_special, front=2)]
        b, east = 2, 528
    specials.append(Special(east, 112, east, 144, EXIT, front=b))
    if closed_room:
        rooms.append(Room(700, 0, 800, 100))
    things = ((5, 200, 200),) if key else ()
    return doom_navigator(build_map(rooms, tuple(specials), things, start=(48, 48)), skill=3)


def test_the_exit_is_found_and_routed_to():
    nav = two_rooms()
    assert nav.exit_check.reachable_without_keys
    plan = nav.plan(48, 48, 90.0)
    assert plan.target_kind == "exit" and plan.reason.startswith("to the exit switch")
    assert math.isfinite(plan.distance) and 400 < plan.distance < 600
    assert plan.heading_error_deg < 0  # the exit lies east, the pilot faces north: turn clockwise


def test_the_waypoint_is_string_pulled():
    nav = two_rooms()
    plan = nav.plan(48, 128, 0.0)
    assert plan.waypoint_distance > 150  # a straight run across the room, not the next cell
    assert abs(plan.heading_error_deg) < 10


def test_a_wanted_pickup_comes_before_the_exit():
    nav = two_rooms()
    clip = Pickup("clip-1", 180.0, 200.0, "Clip")
    plan = nav.plan(48, 48, 0.0, wanted=[clip])
    assert (plan.target_kind, plan.target_id) == ("pickup", "clip-1")
    assert plan.reason.startswith("to the Clip")


def test_an_unroutable_pickup_is_given_up_and_the_exit_taken():
    nav = two_rooms(closed_room=True)
    stranded = Pickup(99, 750.0, 50.0, "Shell")
    plan = nav.plan(48, 48, 0.0, wanted=[stranded])
    assert plan.target_kind == "exit"
    assert 99 in nav.memory.given_up and any("no route" in note for note in plan.notes)
    assert "gave up the Shell" in plan.reason
    assert nav.plan(48, 48, 0.0, wanted=[stranded]).notes == ()  # remembered, not repeated


def test_a_pickup_never_reached_is_given_up_after_its_patience():
    nav = two_rooms()
    far = Pickup(5, 480.0, 220.0, "Clip")
    kinds = [nav.plan(48, 48, 0.0, wanted=[far]).target_kind for _ in range(150)]
    assert kinds[:149] == ["pickup"] * 149 and kinds[149] == "exit"
    assert "150 decisions" in nav.memory.given_up[5]


def test_a_closed_door_is_used_on_arrival():
    nav = two_rooms(door_special=1)
    plan = nav.plan(216, 128, 0.0)  # 40 units in front of the door, facing it
    assert plan.target_kind == "door" and plan.use_now
    assert plan.reason == "opening a door on the way to the exit switch"
    assert not nav.plan(216, 128, 0.0).use_now  # released: USE acts on a press
    # The heights are looked at again: still closed and not rising, so press again.
    nav.source.update_heights([(1, 0.0, 0.0)])
    assert nav.plan(216, 128, 0.0).use_now
    # Rising: never press (a second USE on a rising door shuts it).
    nav.source.update_heights([(1, 0.0, 16.0)])
    nav.plan(216, 128, 0.0)
    assert not nav.plan(216, 128, 0.0).use_now


def test_use_needs_the_line_in_front_and_in_range():
    nav = two_rooms(door_special=1)
    assert not nav.plan(216, 128, 180.0).use_now  # facing away
    nav.reset()
    assert not nav.plan(150, 128, 0.0).use_now  # 106 units away: out of use range


def test_learned_blocks_never_block_a_door():
    nav = two_rooms(door_special=1)
    door_points = [(260.0, 128.0), (264.0, 110.0), (268.0, 150.0)]
    assert nav.learn_blocked(door_points) == []
    blocked = nav.learn_blocked([(200.0, 200.0), Cell(3, 3)])
    assert len(blocked) == 2 and nav.plan(48, 48, 0.0).target_kind == "exit"


def test_a_key_the_exit_needs_then_the_exit():
    nav = two_rooms(door_special=26, key=True)
    assert not nav.exit_check.reachable_without_keys and nav.exit_check.reachable_with_map_keys
    plan = nav.plan(48, 48, 0.0)
    assert (plan.target_kind, plan.target_id) == ("key", "blue")
    assert plan.reason.startswith("to the blue key the exit needs")
    near_door = nav.plan(230, 128, 0.0)
    assert near_door.reason.startswith("at a blue door without the blue key")
    nav.key_taken("BlueCard")
    after = nav.plan(200, 200, 0.0)
    assert after.reason.startswith("picked up the blue key; ") and after.target_kind in ("exit", "door")
    assert nav.keys_held == frozenset({"blue"})


def lift_level():
    rooms = [Room(0, 0, 192, 192, floor=0), Room(192, 32, 256, 160, floor=64, ceiling=192, tag=1),
             Room(256, 0, 448, 192, floor=64, ceiling=192)]
    specials = (Special(192, 32, 192, 160, 62, tag=1, front=0),
                Special(256, 32, 256, 160, 88, tag=1, front=2),
                Special(448, 80, 448, 112, EXIT, front=2))
    return doom_navigator(build_map(rooms, specials, start=(48, 96)), skill=3)


def test_a_lift_is_called_ridden_and_left():
    nav = lift_level()
    plan = nav.plan(150, 96, 0.0)  # 42 units from the lift's switch, facing it
    assert plan.target_kind == "lift" and plan.use_now and "calling the lift" in plan.reason
    nav.source.update_heights([(1, 0.0, 192.0)])  # it came down
    plan = nav.plan(160, 96, 0.0)
    assert plan.target_kind == "lift" and not plan.wait and "boarding the lift" in plan.reason
    on_lift = nav.plan(224, 96, 0.0)  # standing on it, down at 0: the high room is 64 up
    assert on_lift.wait and on_lift.target_kind == "lift" and "riding the lift" in on_lift.reason
    nav.source.update_heights([(1, 64.0, 192.0)])
    assert not nav.plan(224, 96, 0.0).wait


def test_exploring_without_an_exit_then_coverage_laps():
    nav = doom_navigator(build_map([Room(0, 0, 160, 160)], start=(48, 48)), skill=3)
    first = nav.plan(48, 48, 0.0)
    assert first.target_kind == "unvisited" and first.reason.startswith("exploring: nearest unvisited area")
    kinds = []
    x, y = 48.0, 48.0
    for _ in range(60):
        plan = nav.plan(x, y, 0.0)
        kinds.append(plan.target_kind)
        x, y = plan.waypoint
    assert "coverage" in kinds and nav.coverage.lap >= 2


def test_nowhere_to_go_off_the_map():
    nav = two_rooms()
    plan = nav.plan(5000.0, 5000.0, 0.0)
    assert plan.waypoint is None and plan.target_kind == "none" and math.isinf(plan.distance)


def test_a_bad_key_name_is_refused():
    from vdsg.errors import WadError

    with pytest.raises(WadError, match="`green` is not a key colour"):
        two_rooms().key_taken("green")


def test_at_the_exit_switch_it_faces_it_and_uses_it():
    nav = two_rooms()
    place = nav.exit_check.stand[0]
    x, y = nav.grid.centre(place.cells[0])
    plan = nav.plan(x, y, place.facing_deg)
    assert plan.target_kind == "exit" and plan.reason == "at the exit switch: using it"
    assert plan.waypoint == (512.0, 128.0) and plan.use_now
    assert abs(nav.plan(x, y, 90.0).heading_error_deg + 90.0) < 20  # turn clockwise to face east


def test_a_key_seen_vanishing_beside_the_pilot_is_taken():
    from vdsg.doom.doors import KeyWitness

    witness = KeyWitness(beside=40.0)
    assert witness.observe([("blue", 100.0, 100.0)], 400.0, 400.0) == []
    assert witness.observe([], 400.0, 400.0) == []  # vanished far away: out of sight, not taken
    witness.observe([("red", 100.0, 100.0)], 300.0, 300.0)
    assert witness.observe([], 110.0, 95.0) == ["red"] and witness.taken == {"red"}


def test_a_solid_thing_blocks_its_cells():
    lamp = 2028  # a floor lamp, radius 16
    open_room = doom_navigator(build_map([Room(0, 0, 256, 256)], start=(48, 48)), skill=3)
    with_lamp = doom_navigator(build_map([Room(0, 0, 256, 256)], things=((lamp, 128, 128),),
                                    start=(48, 48)), skill=3)
    c = with_lamp.grid.cell_of(128, 128)
    assert open_room.grid.free[c.iy, c.ix] and not with_lamp.grid.free[c.iy, c.ix]


def test_a_door_opened_by_a_remote_switch_is_not_planned_through_while_closed():
    rooms = [Room(0, 0, 256, 256), Room(256, 96, 272, 160, ceiling=0, tag=7), Room(272, 0, 528, 256)]
    specials = (Special(0, 96, 0, 160, 103, tag=7, front=0), Special(528, 112, 528, 144, EXIT, front=2))
    nav = doom_navigator(build_map(rooms, specials, start=(48, 48)), skill=3)
    door = nav.source.features.doors[1]
    assert door.opened_by == "switch" and not door.assumed_passable
    assert not nav.exit_check.reachable_without_keys
    nav.source.update_heights([(1, 0.0, 124.0)])  # someone pressed the switch: now it is open
    assert nav.plan(48, 48, 0.0).target_kind == "exit"
