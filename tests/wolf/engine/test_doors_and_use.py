"""The door state machine and its toggle, and USE on exactly the one facing-cardinal tile."""

from __future__ import annotations

import pytest

from vdsg.wolf.engine.actors import spawn_stand
from vdsg.wolf.engine.constants import DR_CLOSED, DR_CLOSING, DR_OPEN, DR_OPENING, GUARD, OPENTICS
from vdsg.wolf.engine.level import setup_level
from vdsg.wolf.engine.tic import TicInput, run_tic
from vdsg.wolf.engine.use import use_target
from vdsg.wolf.engine.world import World

from .helpers import box_map

USE = TicInput(buttons=frozenset({"use"}))
IDLE = TicInput()


def place(world: World, tile: tuple[int, int], angle: int) -> None:
    p = world.player
    p.tilex, p.tiley = tile
    p.x, p.y = (tile[0] << 16) + 0x8000, (tile[1] << 16) + 0x8000
    p.angle = angle


def door_world(door: str = "|", key: str | None = None) -> World:
    """A wall along x = 10 with one door at (10, 5); the player west of it facing east."""
    cells = {(10, y): "#" for y in range(1, 31)} | {(10, 5): door, (3, 3): ">", (20, 20): "S"}
    if key:
        cells[(4, 8)] = key
    world = setup_level(box_map(cells), 2, 0)
    place(world, (9, 5), 0)
    return world


def tics_until(world: World, action: int, limit: int = 1000) -> int:
    for n in range(1, limit + 1):
        run_tic(world, IDLE)
        if world.doors[0].action == action:
            return n
    raise AssertionError("door never reached the state")


def test_door_cycle_timing() -> None:
    world = door_world()
    door = world.doors[0]
    assert door.action == DR_CLOSED and world.actorat[5 * 64 + 10]  # a shut door is solid
    run_tic(world, USE)
    assert door.action == DR_OPENING
    assert tics_until(world, DR_OPEN) == 64  # 1024 a tic
    assert door.position == 0xFFFF and world.actorat[5 * 64 + 10] == 0
    place(world, (5, 5), 0)  # out of the doorway
    assert tics_until(world, DR_CLOSING) == OPENTICS  # held open 300 tics
    assert world.actorat[5 * 64 + 10]  # solid again as soon as it starts closing
    assert tics_until(world, DR_CLOSED) == 64


def test_use_toggles_a_door_and_reverses_a_closing_one() -> None:
    world = door_world()
    door = world.doors[0]
    run_tic(world, USE)
    tics_until(world, DR_OPEN)
    run_tic(world, USE)  # a fresh press on an open door closes it
    assert door.action == DR_CLOSING
    for _ in range(20):
        run_tic(world, IDLE)
    partly = door.position
    assert 0 < partly < 0xFFFF
    run_tic(world, USE)  # and on a closing door opens it again (this tic's step was still closing)
    assert door.action == DR_OPENING and door.position == partly - 1024
    run_tic(world, IDLE)
    assert door.position == partly


def test_use_on_an_opening_door_changes_nothing() -> None:
    # OperateDoor calls CloseDoor for an opening door, and CloseDoor refuses because the door's own
    # solid mark is still on its tile until it is fully open (WL_ACT1.C): the door keeps opening.
    world = door_world()
    door = world.doors[0]
    run_tic(world, USE)
    for _ in range(20):
        run_tic(world, IDLE)
    assert door.action == DR_OPENING
    before = door.position
    run_tic(world, USE)
    assert door.action == DR_OPENING and door.position == before + 1024
    assert tics_until(world, DR_OPEN) == 64 - 21  # as if USE had not been pressed


def test_held_use_does_not_toggle_again() -> None:
    world = door_world()
    for _ in range(30):
        run_tic(world, USE)
    assert world.doors[0].action == DR_OPENING  # one press, however long it is held


def test_door_refuses_to_close_on_the_player() -> None:
    world = door_world()
    run_tic(world, USE)
    tics_until(world, DR_OPEN)
    place(world, (10, 5), 0)  # standing in the doorway
    for _ in range(OPENTICS + 50):
        run_tic(world, IDLE)
    assert world.doors[0].action == DR_OPEN
    place(world, (9, 5), 0)
    world.player.x = (10 << 16) - 0x4000  # centre in the west tile, box overlapping the door tile
    for _ in range(40):
        run_tic(world, IDLE)
    assert world.doors[0].action == DR_OPEN
    run_tic(world, USE)  # even asked to, it will not close
    assert world.doors[0].action == DR_OPEN


def test_door_refuses_to_close_on_an_actor_and_reopens_when_one_steps_in() -> None:
    world = door_world()
    run_tic(world, USE)
    tics_until(world, DR_OPEN)
    place(world, (3, 3), 0)
    guard = spawn_stand(world, GUARD, 10, 5, 0)  # a guard in the doorway
    guard.active = False
    world.areabyplayer = [False] * len(world.areabyplayer)  # keep it from thinking
    world.player.areanumber = -1
    for _ in range(OPENTICS + 20):
        run_tic(world, IDLE)
    assert world.doors[0].action == DR_OPEN
    world.actorat[5 * 64 + 10] = 0  # it leaves
    tics_until(world, DR_CLOSING)
    world.actorat[5 * 64 + 10] = guard  # and steps back in while the door closes
    run_tic(world, IDLE)
    assert world.doors[0].action == DR_OPENING


def test_locked_door_needs_its_key() -> None:
    world = door_world(door="[", key="k")
    run_tic(world, USE)
    assert world.doors[0].action == DR_CLOSED  # no gold key
    world.game.keys |= 1
    run_tic(world, IDLE)
    run_tic(world, USE)
    assert world.doors[0].action == DR_OPENING


def test_silver_door_ignores_the_gold_key() -> None:
    world = door_world(door="{")
    world.game.keys = 1
    run_tic(world, USE)
    assert world.doors[0].action == DR_CLOSED
    world.game.keys = 2
    run_tic(world, IDLE)
    run_tic(world, USE)
    assert world.doors[0].action == DR_OPENING


# --- USE: the one facing-cardinal tile -------------------------------------------------------------


def cross_world() -> World:
    """The player at (10, 10) with a door on each side and doors two tiles out."""
    cells = {(x, y): "#" for x in range(8, 13) for y in range(8, 13)}
    cells |= {(10, 10): ".", (11, 10): "|", (9, 10): "|", (10, 9): "-", (10, 11): "-"}
    cells |= {(3, 3): ">", (20, 20): "S"}
    world = setup_level(box_map(cells), 2, 0)
    place(world, (10, 10), 0)
    return world


EXPECTED = {0: (11, 10), 44: (11, 10), 45: (10, 9), 134: (10, 9), 135: (9, 10), 224: (9, 10), 225: (10, 11),
            315: (10, 11), 316: (11, 10), 359: (11, 10), 90: (10, 9), 180: (9, 10), 270: (10, 11)}


@pytest.mark.parametrize("angle, tile", sorted(EXPECTED.items()))
def test_use_opens_only_the_faced_door(angle: int, tile: tuple[int, int]) -> None:
    world = cross_world()
    world.player.angle = angle
    run_tic(world, USE)
    opened = [(d.tilex, d.tiley) for d in world.doors if d.action != DR_CLOSED]
    assert opened == [tile]


def test_use_never_targets_a_diagonal_or_farther_tile() -> None:
    world = cross_world()
    for angle in range(360):
        world.player.angle = angle
        x, y, _ = use_target(world)
        assert abs(x - 10) + abs(y - 10) == 1


def test_elevator_switch_only_facing_east_or_west() -> None:
    cells = {(12, y): "#" for y in range(1, 31)} | {(12, 5): "S", (3, 3): ">"}
    cells |= {(5, 4): "S"}  # a switch north of the player's other spot
    world = setup_level(box_map(cells), 2, 0)
    place(world, (5, 5), 90)  # facing north at a switch: nothing
    run_tic(world, USE)
    assert world.game.playstate is None
    place(world, (11, 5), 0)  # facing east at a switch: the level ends
    run_tic(world, IDLE)
    run_tic(world, USE)
    assert world.game.playstate == "completed"
    assert world.tilemap[5 * 64 + 12] == 22  # the switch is thrown


def test_a_pushwall_slides_two_tiles() -> None:
    cells = {(10, y): "#" for y in range(1, 31)} | {(10, 5): "*", (3, 3): ">", (20, 20): "S"}
    world = setup_level(box_map(cells), 2, 0)
    assert world.game.secrettotal == 1
    place(world, (9, 5), 0)
    run_tic(world, USE)
    assert world.game.secretcount == 1 and world.pwall_state
    for _ in range(300):
        run_tic(world, IDLE)
    assert not world.pwall_state
    solid = [bool(world.actorat[5 * 64 + x]) for x in (10, 11, 12, 13)]
    assert solid == [False, False, True, False]  # 128 tics a tile, stopped after two
    assert world.tilemap[5 * 64 + 12] == 1
