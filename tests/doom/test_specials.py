"""The specials table, and each family resolved on small maps built in code."""

from __future__ import annotations

import dataclasses

from vdsg.doom import specials as sp
from vdsg.doom.machinery import Machinery
from tests.navigator.synthetic import Room, Special, build_map


def test_every_vanilla_number_has_one_row():
    assert sorted(sp.SPECIALS) == list(range(1, 142))
    assert sp.special(0) is None and sp.special(142) is None


def test_keyed_doors_and_their_colours():
    assert [(n, sp.SPECIALS[n].key, sp.SPECIALS[n].code) for n in (26, 27, 28)] == [
        (26, "blue", "DR"), (27, "yellow", "DR"), (28, "red", "DR")]
    assert [(n, sp.SPECIALS[n].key) for n in (32, 33, 34)] == [(32, "blue"), (33, "red"), (34, "yellow")]
    assert {sp.SPECIALS[n].key for n in (99, 133, 134, 135, 136, 137)} == {"blue", "red", "yellow"}
    assert all(sp.SPECIALS[n].target == sp.BACK for n in (1, 26, 27, 28, 31, 32, 33, 34, 117, 118))


def test_speeds_waits_and_monsters():
    lift, blazing = sp.SPECIALS[62], sp.SPECIALS[123]
    assert (lift.code, lift.speed, lift.wait, lift.action) == ("SR", 4, 105, sp.LIFT)
    assert (blazing.speed, blazing.wait) == (8, 105)
    assert (sp.SPECIALS[1].speed, sp.SPECIALS[1].wait, sp.SPECIALS[1].monsters) == (2, 150, True)
    assert sp.SPECIALS[16].wait == 1050 and sp.SPECIALS[16].motion == sp.CLOSE_WAIT_OPEN
    assert not sp.SPECIALS[26].monsters and sp.SPECIALS[88].monsters


def test_exits_teleports_and_inert_lines():
    assert [(n, sp.SPECIALS[n].code, sp.SPECIALS[n].motion) for n in (11, 51, 52, 124)] == [
        (11, "S1", "normal"), (51, "S1", "secret"), (52, "W1", "normal"), (124, "W1", "secret")]
    assert sp.SPECIALS[97].player_can_trigger and not sp.SPECIALS[126].player_can_trigger
    assert not sp.SPECIALS[48].player_can_trigger and not sp.SPECIALS[48].moves_sectors
    assert sp.SPECIALS[24].trigger == sp.GUN and sp.SPECIALS[46].repeatable


def _room_with(target: Room, special: int, neighbours=(), tag=5, things=()):
    """Room 0 (start) with a switch/walk line on its west wall acting on `target` (room 1)."""
    rooms = [Room(0, 0, 256, 256), dataclasses.replace(target, tag=tag), *neighbours]
    line = Special(0, 96, 0, 160, special, tag=tag, front=0)
    return Machinery(build_map(rooms, (line,), things, start=(128, 128)))


def test_door_opens_to_four_below_the_lowest_neighbouring_ceiling():
    m = _room_with(Room(256, 96, 272, 160, ceiling=0), 103)
    (mech,) = [x for x in m.mechanisms.values() if x.special.number == 103]
    assert mech.sectors == (1,) and mech.heights[1] == ((0.0, 124.0),)
    assert m.state_of(1, 0.0, 0.0) == "closed" and m.state_of(1, 0.0, 124.0) == "open"
    assert m.state_of(1, 0.0, 60.0) == "partly open"


def test_a_manual_door_moves_the_sector_behind_it():
    rooms = [Room(0, 0, 256, 256), Room(256, 96, 272, 160, ceiling=0), Room(272, 0, 528, 256)]
    m = Machinery(build_map(rooms, (Special(256, 96, 256, 160, 1, front=0),), start=(64, 64)))
    (mech,) = m.mechanisms.values()
    assert mech.sectors == (1,) and set(mech.heights[1]) == {(0.0, 124.0), (0.0, 0.0)}
    assert m.cycle_tics(mech.line) == 2 * 124 // 2 + 150


def test_lift_travels_to_the_lowest_neighbouring_floor():
    m = _room_with(Room(256, 0, 320, 256, floor=96, ceiling=256), 62,
                   (Room(320, 0, 512, 256, floor=96, ceiling=256),))
    mech = next(x for x in m.mechanisms.values() if x.special.number == 62)
    assert set(mech.heights[1]) == {(0.0, 256.0), (96.0, 256.0)}
    assert m.state_of(1, 96.0, 256.0) == "up" and m.state_of(1, 0.0, 256.0) == "down"
    assert m.state_of(1, 40.0, 256.0) == "moving"


def test_floor_destinations():
    pit = Room(256, 0, 320, 256, floor=-64)
    beyond = (Room(320, 0, 512, 256, floor=32, ceiling=200),)
    heights = {}
    for number in (18, 23, 19, 5, 58, 36):
        m = _room_with(pit, number, beyond)
        mech = next(x for x in m.mechanisms.values() if x.special.number == number)
        heights[number] = mech.heights.get(1, ((None, None),))[0][0]
    # NHF: the lowest floor above (0); LNF never rises (no move); HNF: 32; LNC: 128 (room 0's
    # ceiling, the lowest around); +24; HNF+8 = 40.
    assert heights == {18: 0.0, 23: None, 19: 32.0, 5: 128.0, 58: -40.0, 36: 40.0}


def test_ceiling_rises_to_the_highest_neighbouring_ceiling():
    m = _room_with(Room(256, 0, 320, 256, ceiling=40), 40, (Room(320, 0, 512, 256, ceiling=300),))
    mech = next(x for x in m.mechanisms.values() if x.special.number == 40)
    assert mech.heights[1] == ((0.0, 300.0),)


def test_stairs_follow_the_same_floor_texture():
    rooms = [Room(0, 0, 256, 256), Room(256, 0, 320, 256, tag=5), Room(320, 0, 384, 256),
             Room(384, 0, 448, 256)]
    doom_map = build_map(rooms, (Special(0, 96, 0, 160, 7, tag=5, front=0),
                                 Special(320, 0, 320, 256, 0, front=1),
                                 Special(384, 0, 384, 256, 0, front=2)), start=(64, 64))
    textures = ["FLOOR0", "STEP", "STEP", "OTHER"]
    doom_map = dataclasses.replace(doom_map, sectors=tuple(
        dataclasses.replace(s, floor_texture=t) for s, t in zip(doom_map.sectors, textures)))
    m = Machinery(doom_map)
    mech = next(x for x in m.mechanisms.values() if x.special.number == 7)
    assert {s: h[0][0] for s, h in mech.heights.items()} == {1: 8.0, 2: 16.0}


def test_teleporter_lands_on_the_destination_thing_in_the_tagged_sector():
    m = _room_with(Room(600, 0, 800, 200), 97, tag=3, things=((14, 700, 100),))
    mech = next(x for x in m.mechanisms.values() if x.special.number == 97)
    assert mech.is_teleport and (mech.destination.x, mech.destination.y) == (700, 100)
    assert mech.destination.sector == 1


def test_a_tagged_mover_with_tag_zero_moves_nothing():
    m = _room_with(Room(256, 96, 272, 160, ceiling=0), 103, tag=0)
    mech = next(x for x in m.mechanisms.values() if x.special.number == 103)
    assert mech.sectors == () and not mech.opens_way


def test_a_teleporter_with_tag_zero_lands_in_an_untagged_sector():
    m = _room_with(Room(600, 0, 800, 200), 97, tag=0, things=((14, 700, 100),))
    mech = next(x for x in m.mechanisms.values() if x.special.number == 97)
    assert mech.destination is not None and mech.destination.sector == 1
