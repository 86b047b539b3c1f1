"""The tile grid: walls, obstacles and pushwalls block; doors are passable along their axis only;
a locked door needs its key; the elevator is found with the tile to stand on; routes and sentences."""

from __future__ import annotations

import pytest

from vdsg.wolf.engine import UNITS, WolfEngine
from vdsg.navigator.grid import DIRECTIONS
from vdsg.wolf.grid import DOOR_ENTER_COST, LOCK_BITS, WolfGrid, keys_to_bits, wolf_body
from vdsg.wolf.mapsource import wolf_navigator

from .levels import engine_on

# A door that must be opened, a gold-locked door before the elevator, the gold key behind a
# horizontal door in a side room, a table (obstacle) and a pushwall.
ROOMS = (
    "################",
    "#>..|....[...S##",
    "#...#....#...###",
    "#T..#....#.*.###",
    "##-##....#...###",
    "#..k#....#...###",
    "################",
)
# One open room with a door standing free in it (floor on every side) and a lone pillar of wall.
OPEN_ROOM = (
    "############",
    "#..........#",
    "#..........#",
    "#....|.....#",
    "#..........#",
    "#......#...#",
    "#.>........#",
    "#.........S#",
    "############",
)
EAST, NORTH_EAST, NORTH, NORTH_WEST, WEST, SOUTH_WEST, SOUTH, SOUTH_EAST = range(8)


@pytest.fixture(scope="module")
def rooms(tmp_path_factory):
    with engine_on(tmp_path_factory.mktemp("rooms"), ROOMS) as engine:
        yield engine.reset(0).detail


@pytest.fixture(scope="module")
def open_room(tmp_path_factory):
    with engine_on(tmp_path_factory.mktemp("open"), OPEN_ROOM) as engine:
        yield engine.reset(0).detail


def grid_of(detail) -> WolfGrid:
    return WolfGrid(detail.grid, detail.doors, wolf_body(UNITS))


def free(wg: WolfGrid, tile) -> bool:
    cell = wg.cell_of_tile(*tile)
    return bool(wg.grid.free[cell.iy, cell.ix])


def edge(wg: WolfGrid, tile, direction: int) -> bool:
    cell = wg.cell_of_tile(*tile)
    return bool(wg.grid.edges[direction, cell.iy, cell.ix])


def test_tiles_and_cells_match_the_pose_frame(rooms):
    wg = grid_of(rooms)
    player = rooms.player
    assert wg.tile_of_point(player.x, player.y) == tuple(player.tile) == (1, 1)
    cell = wg.cell_of_tile(1, 1)
    assert wg.grid.centre(cell) == pytest.approx((player.x, player.y))
    assert wg.tile_of_flat(wg.grid.flat(cell)) == (1, 1)
    for d, (dx, dy) in enumerate(DIRECTIONS):  # grid y grows north: row numbers shrink
        moved = wg.grid.unflat(wg.grid.flat(cell) + int(wg.grid.offsets[d]))
        assert wg.tile_of_cell(moved) == (1 + dx, 1 - dy)


def test_walls_obstacles_and_pushwalls_block_and_floor_and_doors_are_free(rooms):
    wg = grid_of(rooms)
    assert free(wg, (1, 1)) and free(wg, (6, 2))
    assert not free(wg, (0, 0)) and not free(wg, (4, 2))  # walls
    assert not free(wg, (1, 3))  # the table and chairs
    assert not free(wg, (11, 3))  # a pushwall is a wall: the navigator never pushes one
    assert not free(wg, (13, 1))  # the elevator switch is a wall
    for door in rooms.doors:
        assert free(wg, door.tile)
        cell = wg.cell_of_tile(*door.tile)
        assert wg.grid.protected[cell.iy, cell.ix]
        assert wg.grid.lock[cell.iy, cell.ix] == LOCK_BITS[door.lock]
    assert sorted(d.lock for d in rooms.doors) == ["gold", "none", "none"]


def test_a_door_is_entered_straight_through_its_slab_and_costs_its_opening_time(open_room):
    wg = grid_of(open_room)
    door = (5, 3)  # vertical: its slab runs north-south, so it is passed east-west
    assert edge(wg, (4, 3), EAST) and edge(wg, door, EAST) and edge(wg, (6, 3), WEST) and edge(wg, door, WEST)
    assert not edge(wg, (5, 2), SOUTH) and not edge(wg, (5, 4), NORTH)
    assert not edge(wg, door, NORTH) and not edge(wg, door, SOUTH)
    for d in (NORTH_EAST, NORTH_WEST, SOUTH_WEST, SOUTH_EAST):
        assert not edge(wg, door, d)
    assert not edge(wg, (4, 2), SOUTH_EAST) and not edge(wg, (4, 4), NORTH_EAST)  # no diagonal into it
    assert not edge(wg, (6, 2), SOUTH_WEST) and not edge(wg, (6, 4), NORTH_WEST)
    cell = wg.cell_of_tile(4, 3)
    assert wg.grid.edge_cost[EAST, cell.iy, cell.ix] == 2 + DOOR_ENTER_COST
    assert DOOR_ENTER_COST == round(64 * 70 * 150 / 65536 * 2)  # 64 tics of running, in straight steps


def test_a_diagonal_move_needs_both_tiles_beside_it_free(open_room):
    wg = grid_of(open_room)
    pillar = (7, 5)
    assert not free(wg, pillar)
    assert edge(wg, (6, 6), EAST) and edge(wg, (6, 6), NORTH)
    assert not edge(wg, (6, 6), NORTH_EAST)  # would cut the pillar's corner (7, 5)
    assert not edge(wg, (6, 4), SOUTH_EAST) and not edge(wg, (8, 6), NORTH_WEST) and not edge(wg, (8, 4), SOUTH_WEST)
    assert edge(wg, (2, 6), NORTH_EAST) and edge(wg, (3, 5), SOUTH_WEST)


def test_one_tile_corridors_stay_open_for_the_players_box(tmp_path):
    assert wolf_body(UNITS).radius == pytest.approx(0x5800 / 65536)
    assert wolf_body(UNITS).radius < 0.5  # the box fits one tile with room to spare
    rows = ("##########", "#>......S#", "##########")
    with engine_on(tmp_path, rows) as engine:
        d = engine.reset(0).detail
    nav = wolf_navigator(d, UNITS)
    assert all(edge(nav.source.wolf_grid, (x, 1), EAST) for x in range(1, 7))
    plan = nav.plan(d.player.x, d.player.y, d.player.angle_deg)
    assert plan.target_kind == "exit" and plan.waypoint == pytest.approx((7.5, -1.5))
    assert nav.exit_check.reachable_without_keys


def test_the_elevator_and_the_tile_to_throw_it_from(rooms):
    nav = wolf_navigator(rooms, UNITS)
    (target,) = nav.source.exit_targets
    stand = target.payload
    assert stand.switch == (13, 1)
    assert stand.stands == (((12, 1), 0.0),)  # west of the switch, facing east (east/west only)
    assert [nav.source.wolf_grid.tile_of_flat(c) for c in target.cells] == [(12, 1)]
    assert target.aim == pytest.approx((13.5, -1.5))


def test_a_locked_door_needs_its_key(rooms):
    nav = wolf_navigator(rooms, UNITS)
    check = nav.exit_check
    assert check.keys_on_map == ("gold",)
    assert not check.reachable_without_keys and check.reachable_with_map_keys
    start = nav.source.wolf_grid.flat_of_tile(1, 1)
    assert nav.router.route(nav.source.exit_targets[0], start, 0) is None
    assert nav.router.route(nav.source.exit_targets[0], start, keys_to_bits(["gold"])) is not None
    assert nav.router.route(nav.source.key_targets["gold"], start, 0) is not None


def test_plans_go_for_the_key_the_elevator_needs_then_for_the_elevator(rooms):
    nav = wolf_navigator(rooms, UNITS)
    p = rooms.player
    plan = nav.plan(p.x, p.y, p.angle_deg)
    assert plan.target_kind == "key" and plan.target_id == "gold"
    assert "the gold key the exit needs" in plan.reason
    nav.key_taken("gold")
    plan = nav.plan(p.x, p.y, p.angle_deg)
    assert plan.target_kind == "exit" and plan.notes == ("picked up the gold key",)
    assert plan.reason.startswith("picked up the gold key; to the elevator")
    path_tiles = [nav.source.wolf_grid.tile_of_point(x, y) for x, y in plan.path]
    assert (9, 1) in path_tiles and path_tiles[-1] == (12, 1)  # through the gold door, to the stand


def test_beside_a_locked_door_without_its_key_the_sentence_says_so(tmp_path):
    rows = ("##########", "#.>[...S##", "#...######", "#.k.######", "##########")
    with engine_on(tmp_path, rows) as engine:
        d = engine.reset(0).detail
    nav = wolf_navigator(d, UNITS)
    plan = nav.plan(d.player.x, d.player.y, d.player.angle_deg)
    assert plan.reason.startswith("at a gold-locked door without the gold key; to the gold key the exit needs")
    nav.key_taken("gold")
    assert "locked" not in nav.plan(d.player.x, d.player.y, d.player.angle_deg).reason


def test_the_route_distance_is_tiles_walked_not_the_door_penalty(open_room):
    nav = wolf_navigator(open_room, UNITS)
    p = open_room.player
    plan = nav.plan(p.x, p.y, p.angle_deg)
    assert plan.target_kind == "exit"
    # From (2, 6) to the stand (9, 7): seven steps east, one of them diagonal; no door on the way.
    assert plan.distance == pytest.approx(6 + 1.5, abs=0.01)


def test_shipped_map_one_exit_needs_the_gold_key():
    with WolfEngine(1) as engine:
        d = engine.reset(1).detail
    nav = wolf_navigator(d, UNITS)
    assert nav.exit_check.keys_on_map == ("gold",)
    assert not nav.exit_check.reachable_without_keys and nav.exit_check.reachable_with_map_keys
    assert len(nav.source.exit_targets) == len(d.grid.elevator_switches) == 1


def test_a_learned_block_never_covers_a_door_and_the_grid_rebuilds_on_a_new_tile_map(rooms):
    import dataclasses

    nav = wolf_navigator(rooms, UNITS)
    door = next(d for d in rooms.doors if d.lock == "none" and d.vertical)
    assert nav.learn_blocked([(door.x, door.y)]) == []
    assert nav.learn_blocked([(6.5, -2.5)]) != []
    version = nav.grid.version
    walls = rooms.grid.wall_code.copy()
    walls[2, 6] = 1  # a tile map with one more wall: a new TileGrid object, as the engine makes one
    nav.update(dataclasses.replace(rooms, grid=dataclasses.replace(rooms.grid, wall_code=walls)))
    assert nav.grid.version > version and not free(nav.source.wolf_grid, (6, 2))
    assert nav.grid.learned.sum() == 1  # the evidence is kept across the rebuild


def test_normal_elevators_come_before_secret_ones(tmp_path):
    rows = ("##########", "#>.....S##", "#......###", "#....@S###", "##########")
    with engine_on(tmp_path, rows, legend="  @: floor secret") as engine:
        d = engine.reset(0).detail
    nav = wolf_navigator(d, UNITS)
    assert [(t.label, t.payload.switch, t.payload.secret) for t in nav.source.exit_targets] == [
        ("the elevator", (7, 1), False), ("the secret elevator", (6, 3), True)]
    assert nav.plan(d.player.x, d.player.y, d.player.angle_deg).target_label == "the elevator"


def test_an_exit_tile_is_walked_onto_and_ends_the_episode(tmp_path):
    from vdsg.engines.base import Outcome

    from .levels import run_on

    rows = ("########", "#>...X.#", "########")
    run = run_on(tmp_path / "data", rows)
    nav = run.extras["navigator"]
    assert [(t.label, t.key[1]) for t in nav.source.exit_targets] == [("the exit", (5, 1))]
    assert run.play()["outcome"] == Outcome.EXIT_REACHED.value


def test_both_engines_map_sources_are_map_sources(rooms):
    from tests.navigator.synthetic import Room, build_map
    from vdsg.doom.mapsource import DoomMapSource
    from vdsg.navigator.mapsource import MapSource
    from vdsg.wolf.mapsource import WolfMapSource

    assert isinstance(WolfMapSource(rooms, wolf_body(UNITS)), MapSource)
    assert isinstance(DoomMapSource(build_map([Room(0, 0, 256, 256)], start=(48, 48))), MapSource)
