"""The DOOM grid on small synthetic maps: passages, ledges, doors, keys, lifts, live heights."""

from __future__ import annotations

import numpy as np
import pytest

from vdsg.doom.grid import DoomGrid, doom_body
from vdsg.doom.doors import analyse
from vdsg.navigator.grid import KEY_BITS, Cell
from vdsg.navigator.wavefront import backward_field
from tests.navigator.synthetic import Room, Special, build_map

BODY = doom_body()


def grid_of(rooms, specials=(), things=(), start=(32, 32)):
    doom_map = build_map(rooms, specials, things, start)
    return DoomGrid(doom_map, analyse(doom_map, 3), BODY)


def reachable(dg: DoomGrid, a, b, keys: int = 0) -> bool:
    g = dg.grid
    source, target = g.flat(g.cell_of(*a)), g.flat(g.cell_of(*b))
    field = backward_field(g.passable_edges(keys), g.offsets, np.array([target]),
                           g.edge_cost.reshape(8, -1))
    return field.reached(source)


def corridor(width: float, y0: float):
    """Two 128-unit rooms joined by a 64-unit corridor of `width` starting at y0."""
    return [Room(0, 0, 128, 192), Room(128, y0, 192, y0 + width), Room(192, 0, 320, 192)]


@pytest.mark.parametrize("y0", [32, 40])  # on the 16-unit grid, and half a cell off it
def test_a_48_unit_passage_stays_open(y0):
    dg = grid_of(corridor(48, y0))
    assert reachable(dg, (48, 96), (272, 96)) and reachable(dg, (272, 96), (48, 96))


def test_a_32_unit_passage_closes():
    dg = grid_of(corridor(32, 32))
    assert not reachable(dg, (48, 96), (272, 96))


def test_blocking_is_an_exact_distance_not_an_inflation():
    dg = grid_of(corridor(48, 32))
    g = dg.grid
    # Centres at y = 40 and 72 are 8 units from a corridor wall: blocked; y = 56 is 24 from both.
    row = {y: g.free[g.cell_of(160, y).iy, g.cell_of(160, y).ix] for y in (40, 56, 72)}
    assert row == {40: False, 56: True, 72: False}


@pytest.mark.parametrize("step, climbable", [(24, True), (25, False), (32, False)])
def test_a_ledge_is_one_way(step, climbable):
    dg = grid_of([Room(0, 0, 128, 128, floor=0), Room(128, 0, 256, 128, floor=step)])
    low, high = (48, 64), (208, 64)
    assert reachable(dg, high, low)  # dropping down is always allowed
    assert reachable(dg, low, high) == climbable


def test_a_gap_lower_than_the_player_is_closed():
    dg = grid_of([Room(0, 0, 128, 128), Room(128, 0, 192, 128, ceiling=48), Room(192, 0, 320, 128)])
    assert not reachable(dg, (48, 64), (272, 64))


def keyed_door_map(special=26):
    rooms = [Room(0, 0, 128, 128), Room(128, 32, 144, 96, ceiling=0), Room(144, 0, 272, 128)]
    specials = (Special(128, 32, 128, 96, special, front=0), Special(144, 32, 144, 96, special, front=2))
    return grid_of(rooms, specials)


def test_a_keyed_door_opens_only_with_its_key():
    dg = keyed_door_map()
    a, b = (48, 64), (224, 64)
    assert dg.features.doors[1].key == "blue"
    assert not reachable(dg, a, b, keys=0)
    assert not reachable(dg, a, b, keys=KEY_BITS["red"] | KEY_BITS["yellow"])
    assert reachable(dg, a, b, keys=KEY_BITS["blue"])


def test_a_closed_door_is_passable_for_planning_and_protected():
    dg = keyed_door_map(special=1)
    g = dg.grid
    assert reachable(dg, (48, 64), (224, 64))
    door_cell = g.cell_of(136, 64)
    assert g.protected[door_cell.iy, door_cell.ix]
    # ... but not walkable right now: the ceiling is down.
    before, after = g.flat(g.cell_of(120, 64)), g.flat(door_cell)
    assert not dg.walkable_now(before, after)
    dg.update_heights([(1, 0.0, 124.0)])
    assert dg.walkable_now(before, after)


def test_learned_blocks_never_block_a_door():
    dg = keyed_door_map(special=1)
    g = dg.grid
    door_cells = [Cell(int(c), int(r)) for r, c in zip(*np.nonzero(g.protected))]
    assert door_cells and g.learn_blocked(door_cells) == []
    assert not g.learned.any() and reachable(dg, (48, 64), (224, 64))
    room_cell = g.cell_of(48, 96)
    version = g.version
    assert g.learn_blocked([room_cell]) == [room_cell]
    assert g.learned[room_cell.iy, room_cell.ix] and g.version > version


def lift_map():
    """A low room, a lift (tag 1, up at 64) with a switch facing the low room, a high room."""
    rooms = [Room(0, 0, 128, 128, floor=0), Room(128, 0, 192, 128, floor=64, ceiling=192, tag=1),
             Room(192, 0, 320, 128, floor=64, ceiling=192)]
    specials = (Special(128, 0, 128, 128, 62, tag=1, front=0),
                Special(192, 0, 192, 128, 88, tag=1, front=2))
    return grid_of(rooms, specials)


def test_a_lift_is_found_with_its_travel():
    dg = lift_map()
    lift = dg.features.lifts[1]
    assert (lift.low, lift.high, lift.switch_lines != (), lift.walk_lines != ()) == (0, 64, True, True)


def test_a_lift_becomes_walkable_when_lowered():
    dg = lift_map()
    g = dg.grid
    below, onto = g.flat(g.cell_of(104, 64)), g.flat(g.cell_of(120, 64))
    assert reachable(dg, (48, 64), (256, 64))  # planned through: the lift can be called
    assert not dg.walkable_now(below, onto)  # ... but up at 64 it is a wall right now
    assert dg.update_heights([(1, 0.0, 192.0)])  # the engine reports it down
    assert dg.walkable_now(below, onto)
    assert not dg.update_heights([(1, 0.0, 192.0)])  # the same heights again: nothing to do


def test_a_raised_floor_blocks_after_update():
    rooms = [Room(0, 0, 128, 128), Room(128, 0, 192, 128), Room(192, 0, 320, 128)]
    dg = grid_of(rooms)
    assert reachable(dg, (48, 64), (256, 64))
    version = dg.grid.version
    assert dg.update_heights([(1, 64.0, 128.0)])
    assert dg.grid.version > version
    assert not reachable(dg, (48, 64), (256, 64))
    assert reachable(dg, (256, 64), (48, 64)) is False  # 64 up from either side


def test_unchanged_heights_keep_the_signature_and_the_version():
    dg = lift_map()
    signature, version = dg.signature, dg.grid.version
    assert not dg.update_heights([(s.index, s.floor, s.ceiling) for s in dg.map.sectors])
    assert dg.signature == signature and dg.grid.version == version


def test_a_door_moving_does_not_change_the_plan():
    dg = keyed_door_map(special=1)
    version = dg.grid.version
    dg.update_heights([(1, 0.0, 60.0)])  # half open: planning already assumed it open
    assert dg.grid.version == version


def test_body_constants_come_from_the_adapter_units():
    from vdsg.engines.base import Units

    units = Units("map unit", 32.0, 35.0, 4, player_radius=20.0, fov_deg=90.0)
    body = doom_body(units)
    assert (body.radius, body.units_per_metre, body.cell, body.climb, body.height) == (
        20.0, 32.0, 16.0, 24.0, 56.0)
    narrow = build_map(corridor(40, 32))  # centre y = 56 is 16 from both walls
    assert reachable(grid_of(corridor(40, 32)), (48, 96), (272, 96))
    wide_body = DoomGrid(narrow, analyse(narrow, 3), body)
    assert not reachable(wide_body, (48, 96), (272, 96))
