"""The player's movement constants and collision against the reference (WL_AGENT.C, docs/wolf.md §4)."""

from __future__ import annotations

import pytest

from vdsg.wolf.engine.actors import spawn_stand
from vdsg.wolf.engine.constants import GUARD, MINDIST, TILEGLOBAL
from vdsg.wolf.engine.level import setup_level
from vdsg.wolf.engine.movement import thrust
from vdsg.wolf.engine.tic import TicInput, run_tic

from .helpers import box_map

WALK, RUN = 35, 70


def open_world(angle: int = 0, tile: tuple[int, int] = (15, 15)):
    world = setup_level(box_map({(3, 3): ">", (29, 29): "S"}), 2, 0)
    p = world.player
    p.tilex, p.tiley = tile
    p.x, p.y = (tile[0] << 16) + 0x8000, (tile[1] << 16) + 0x8000
    p.angle = angle
    return world


@pytest.mark.parametrize("tic_input, dx, dy", [
    (TicInput(controly=-WALK), 5249, 0),  # walk forward: 35*150 = 5250, truncated by the sine table
    (TicInput(controly=-RUN, run=True), 10499, 0),  # run: 10500
    (TicInput(controly=WALK), -3499, 0),  # walk back: 35*100 = 3500
    (TicInput(controly=RUN, run=True), -6999, 0),  # run back: 7000
    (TicInput(strafe=1), 0, 5249),  # strafe right while facing east = south
    (TicInput(strafe=-1, run=True), 0, -10499),
])
def test_one_tic_of_motion_facing_east(tic_input: TicInput, dx: int, dy: int) -> None:
    world = open_world(0)
    x, y = world.player.x, world.player.y
    run_tic(world, tic_input)
    assert (world.player.x - x, world.player.y - y) == (dx, dy)


def test_walking_speed_in_tiles() -> None:
    world = open_world(90)  # north: map y decreases
    y = world.player.y
    for _ in range(70):
        run_tic(world, TicInput(controly=-WALK))
    assert (y - world.player.y) / TILEGLOBAL == pytest.approx(5.607, abs=0.001)  # tiles a second


@pytest.mark.parametrize("controlx, run, steps", [
    (WALK, False, [1, 2, 2, 2, 1, 2, 2, 2]),  # 1.75 degrees a tic walking
    (RUN, True, [3, 4, 3, 4, 3, 4, 3, 4]),  # 3.5 running
])
def test_turn_rates(controlx: int, run: bool, steps: list[int]) -> None:
    world = open_world(180)
    angles = []
    for _ in steps:
        before = world.player.angle
        run_tic(world, TicInput(controlx=controlx, run=run))  # positive controlx turns right
        angles.append((before - world.player.angle) % 360)
    assert angles == steps


def test_full_turn_takes_about_206_tics_walking() -> None:
    world = open_world(0)
    total = 0
    tics = 0
    while total < 360:
        before = world.player.angle
        run_tic(world, TicInput(controlx=-WALK))  # left: counter-clockwise
        total += (world.player.angle - before) % 360
        tics += 1
    assert tics == 206


def test_running_is_what_enemy_aim_calls_running() -> None:
    world = open_world(0)
    run_tic(world, TicInput(controly=-WALK))
    assert world.thrustspeed == 5250  # below RUNSPEED 6000
    run_tic(world, TicInput(controly=-WALK, strafe=1))
    assert world.thrustspeed == 10500  # two Thrusts add up


def test_thrust_is_capped_per_call() -> None:
    world = open_world(0)
    x = world.player.x
    thrust(world, 0, 0xB000 * 3)
    assert world.player.x - x == (0xAFFF * 65535) >> 16


def test_the_box_stops_short_of_a_wall() -> None:
    world = open_world(0, (27, 15))  # the room ends at x = 30; x = 31 is wall
    for _ in range(100):
        run_tic(world, TicInput(controly=-RUN, run=True))
    p = world.player
    assert (p.x + MINDIST) >> 16 == 30  # the box's east edge is still in the last open tile
    assert 31 * TILEGLOBAL - MINDIST - p.x < 10500


def test_sliding_along_a_wall() -> None:
    world = open_world(45, (15, 1))  # facing north-east against the north wall (y = 0)
    p = world.player
    p.y = TILEGLOBAL + MINDIST + 10
    x, y = p.x, p.y
    for _ in range(10):
        run_tic(world, TicInput(controly=-WALK))
    assert p.x > x + 10 * 3000  # slides east
    assert y - p.y <= 10  # cannot go north


def test_stuck_in_a_corner() -> None:
    world = open_world(45, (30, 1))
    p = world.player
    p.x, p.y = 31 * TILEGLOBAL - MINDIST - 1, TILEGLOBAL + MINDIST
    before = (p.x, p.y)
    run_tic(world, TicInput(controly=-WALK))
    assert (p.x, p.y) == before


def test_a_living_enemy_blocks_and_a_dead_one_does_not() -> None:
    world = open_world(0, (15, 15))
    guard = spawn_stand(world, GUARD, 17, 15, 0)
    for _ in range(40):
        run_tic(world, TicInput(controly=-WALK))
    p = world.player
    assert guard.x - p.x >= 0x10000  # kept MINACTORDIST away
    guard.flags = 0  # no longer shootable: a corpse
    for _ in range(40):
        run_tic(world, TicInput(controly=-WALK))
    assert p.x > guard.x
