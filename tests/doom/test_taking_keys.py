"""Where a key is taken from: below a ledge it lies on, and on a floor that must first be lowered.

The engine hands an item over when the body's box overlaps the item's (per axis, the two radii)
and the item lies at most the body's height above the feet; it need not be where the body can
stand. The navigator's targets and the level plan use one rule (vdsg/doom/targets.py).
"""

from __future__ import annotations

from vdsg.doom.levelplan import LevelPlanner
from vdsg.doom.mapsource import DoomMapSource
from vdsg.doom.targets import cells_to_take
from tests.navigator.synthetic import Room, Special, build_map

EXIT_SWITCH = 11
BLUE_CARD = 5
BLUE_DOOR = 26  # DR, needs the blue key
LOWER_TO_LOWEST = 23  # S1: the tagged floor lowers to its lowest neighbour


def _keyed_way(extra_rooms, specials=(), key_at=(128.0, 272.0)):
    """Room A (start), a blue door, room B with the exit switch, and rooms beside A; the blue key at
    `key_at`."""
    rooms = [Room(0, 0, 256, 256, ceiling=256), Room(256, 96, 272, 160, ceiling=0),
             Room(272, 0, 528, 256, ceiling=256), *extra_rooms]
    lines = [Special(528, 112, 528, 144, EXIT_SWITCH, front=2),
             Special(256, 96, 256, 160, BLUE_DOOR, front=0), Special(272, 96, 272, 160, BLUE_DOOR, front=2),
             *specials]
    return build_map(rooms, tuple(lines), things=((BLUE_CARD, *key_at),), start=(64, 64))


def test_a_key_on_a_ledge_above_a_step_is_taken_from_below():
    """A niche 32 units up (more than a step, less than the body's height), the key 16 units in."""
    doom_map = _keyed_way([Room(96, 256, 160, 304, floor=32, ceiling=256)])
    plan = LevelPlanner(doom_map).plan()
    assert plan.reachable and not plan.relaxed
    assert [s.kind for s in plan.steps] == ["key", "push", "exit"]
    source = DoomMapSource(doom_map)
    stand = source.grid.cell_of(*plan.steps[0].stand[0])
    assert source.doom_grid.floor_of(source.grid.flat(stand)) == 0.0  # below, pressing against the ledge
    below = [c for c in cells_to_take(source.doom_grid, 128.0, 272.0) if source.doom_grid.floor_of(int(c)) == 0.0]
    assert below and all(source.grid.centre(c)[1] < 256 - source.body.radius for c in below)


def test_a_key_too_far_onto_a_ledge_is_not_taken_from_below():
    """The same niche, the key 40 units in: pressing against the ledge, the boxes do not overlap."""
    doom_map = _keyed_way([Room(96, 256, 160, 320, floor=32, ceiling=256)], key_at=(128.0, 296.0))
    assert not LevelPlanner(doom_map).plan().reachable
    source = DoomMapSource(doom_map)
    assert all(source.grid.centre(c)[1] > 256 for c in cells_to_take(source.doom_grid, 128.0, 296.0))


def test_a_key_above_the_head_needs_the_switch_that_lowers_its_floor():
    """The key on a block 64 units up (above the body's height): only the switch lowering the block
    lets the pilot take it, so the plan sets it off before the key."""
    block = Room(96, 256, 160, 320, floor=64, ceiling=256, tag=4)
    switch = Special(0, 96, 0, 160, LOWER_TO_LOWEST, tag=4, front=0)
    plan = LevelPlanner(_keyed_way([block], [switch], key_at=(128.0, 288.0))).plan()
    assert plan.reachable and not plan.relaxed
    assert [s.kind for s in plan.steps] == ["switch", "key", "push", "exit"]
    assert "lowers a floor" in plan.steps[0].words
    assert not LevelPlanner(_keyed_way([block], key_at=(128.0, 288.0))).plan().reachable
