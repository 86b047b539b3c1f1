"""The door protocol, engine-exact: USE once on the one facing tile while the route's door is shut,
never while it opens, never on a diagonal or farther door; then wait, then walk through."""

from __future__ import annotations

import numpy as np
import pytest

from vdsg.audit import audit
from vdsg.engines.base import Outcome
from vdsg.wolf.engine import UNITS, DoorInfo, TileGrid
from vdsg.wolf.engine.detail import tile_centre
from vdsg.wolf.lane import DOOR_OPEN_TICS, DoorLedger, door_tally_of_record
from vdsg.navigator.sightline import pull_string
from vdsg.wolf.ahead import look_ahead, pull_body
from vdsg.wolf.grid import WolfGrid, wolf_body
from vdsg.wolf.use import UseButton, facing, facing_tile

from .levels import run_on

HERE = (5, 5)
EAST, NORTH, WEST, SOUTH = 0.0, 90.0, 180.0, 270.0


def tiles(doors: dict[tuple[int, int], int] = {}, switch: tuple[int, int] | None = None,
          walls: tuple[tuple[int, int], ...] = ()) -> TileGrid:
    """An open 64×64 floor inside a border of walls, with the given door tiles, switch and walls."""
    wall = np.zeros((64, 64), np.uint8)
    wall[0, :] = wall[-1, :] = wall[:, 0] = wall[:, -1] = 1
    for column, row in walls:
        wall[row, column] = 1
    door_id = np.full((64, 64), -1, np.int8)
    for (column, row), number in doors.items():
        door_id[row, column] = number
    if switch is not None:
        wall[switch[1], switch[0]] = 21
    return TileGrid(wall, door_id, np.zeros((64, 64), bool), np.zeros((64, 64), np.int16),
                    (switch,) if switch else (), (), (), None)


def door(tile: tuple[int, int], state: str, *, number: int = 0, vertical: bool = True, lock: str = "none",
         can_open: bool = True) -> DoorInfo:
    x, y = tile_centre(*tile)
    fraction = {"closed": 0.0, "opening": 0.4, "open": 1.0, "closing": 0.6}[state]
    return DoorInfo(number, tile, x, y, vertical, lock, state, fraction, state == "open", can_open)


def press(button: UseButton, grid: TileGrid, doors: list[DoorInfo], angle: float = EAST, route_door=0,
          tile=HERE) -> bool:
    return button.decide(grid, {d.id: d for d in doors}, tile, angle, route_door).press


@pytest.mark.parametrize("angle, expected", [
    (0, "east"), (44, "east"), (45, "north"), (90, "north"), (134, "north"), (135, "west"), (224, "west"),
    (225, "south"), (315, "south"), (316, "east"), (359, "east"), (360, "east"),
])
def test_facing_follows_cmd_use_quadrants(angle, expected):
    assert facing(angle) == expected


def test_the_facing_tile_is_one_cardinal_step():
    assert [facing_tile(HERE, a) for a in (EAST, NORTH, WEST, SOUTH)] == [(6, 5), (5, 4), (4, 5), (5, 6)]


def test_use_is_pressed_exactly_once_on_a_shut_facing_door_and_never_while_it_opens():
    grid, button = tiles({(6, 5): 0}), UseButton()
    assert press(button, grid, [door((6, 5), "closed")])
    # USE acts on a fresh press only: held on, the next decision would do nothing at all.
    assert not press(button, grid, [door((6, 5), "closed")])
    assert not press(button, grid, [door((6, 5), "opening")])  # a press now would send it back down
    assert not press(button, grid, [door((6, 5), "opening")])
    assert not press(button, grid, [door((6, 5), "open")])
    assert button.door_presses == 1


def test_a_closing_door_on_the_route_is_pressed_again_to_reopen_it():
    grid, button = tiles({(6, 5): 0}), UseButton()
    assert press(button, grid, [door((6, 5), "closing")])
    assert button.door_presses == 1


def test_no_use_on_a_diagonal_or_a_farther_door_or_one_not_faced():
    for tile in ((6, 6), (6, 4), (7, 5), (5, 7)):
        assert not press(UseButton(), tiles({tile: 0}), [door(tile, "closed")])
    grid = tiles({(6, 5): 0})
    for angle in (NORTH, WEST, SOUTH, 46.0, 314.0):
        assert not press(UseButton(), grid, [door((6, 5), "closed")], angle=angle)
    assert press(UseButton(), grid, [door((6, 5), "closed")], angle=44.0)


def test_no_use_on_a_door_the_route_does_not_enter_or_a_locked_one():
    grid = tiles({(6, 5): 0})
    assert not press(UseButton(), grid, [door((6, 5), "closed")], route_door=None)
    assert not press(UseButton(), grid, [door((6, 5), "closed", number=0)], route_door=1)
    assert not press(UseButton(), grid, [door((6, 5), "closed", lock="gold", can_open=False)])


def test_the_elevator_switch_is_used_only_faced_east_or_west():
    assert press(UseButton(), tiles(switch=(6, 5)), [], angle=EAST, route_door=None)
    assert press(UseButton(), tiles(switch=(4, 5)), [], angle=WEST, route_door=None)
    assert not press(UseButton(), tiles(switch=(5, 4)), [], angle=NORTH, route_door=None)
    assert not press(UseButton(), tiles(switch=(5, 6)), [], angle=SOUTH, route_door=None)


def ahead_at(state: str, angle: float, pilot=(5, 5)):
    grid = tiles({(7, 5): 0})
    wg = WolfGrid(grid, [door((7, 5), state)], wolf_body(UNITS))
    doors = {0: door((7, 5), state)}
    path = [wg.flat_of_tile(x, 5) for x in range(pilot[0], 11)]
    pose = tile_centre(*pilot)
    return wg, look_ahead(wg, doors, wg.grid.passable_edges(0), path, pose, pilot, angle)


def test_the_look_ahead_stops_in_front_of_a_shut_door_then_turns_presses_and_waits():
    wg, far = ahead_at("closed", EAST, pilot=(4, 5))
    assert far.mode == "walk" and wg.tile_of_point(*far.waypoint) == (6, 5)  # never past the shut door
    _, turn = ahead_at("closed", NORTH, pilot=(6, 5))
    assert (turn.mode, turn.wait, turn.waypoint) == ("door-turn", False, tile_centre(7, 5))
    _, use = ahead_at("closed", EAST, pilot=(6, 5))
    assert use.mode == "door-open" and use.door.id == 0
    _, wait = ahead_at("opening", EAST, pilot=(6, 5))
    assert (wait.mode, wait.wait) == ("door-wait", True)
    wg, through = ahead_at("open", EAST, pilot=(6, 5))
    assert through.mode == "walk" and wg.tile_of_point(*through.waypoint)[0] > 7


def test_an_open_door_is_walked_through_close_to_its_middle_line():
    # A wall along x = 7 with an open door at (7, 5); the pilot in front of it, near the tile's
    # south edge: its box would catch the wall (7, 6) on a straight line to a far waypoint.
    wall = tuple((7, row) for row in range(1, 63) if row != 5)
    grid = tiles({(7, 5): 0}, walls=wall)
    wg = WolfGrid(grid, [door((7, 5), "open")], wolf_body(UNITS))
    path = [wg.flat_of_tile(x, 5) for x in range(6, 12)]
    edges = wg.grid.passable_edges(0)
    off_middle = (6.5, -5.84)  # 0.34 south of the door's middle line
    assert pull_string(wg.grid, edges, off_middle, path) == len(path) - 1  # a point would go straight on
    assert pull_body(wg, edges, off_middle, path) == 0  # not even the door tile in a straight slide
    doors = {0: door((7, 5), "open")}
    ahead = look_ahead(wg, doors, edges, path, off_middle, (6, 5), EAST)
    assert ahead.mode == "walk" and ahead.waypoint == tile_centre(7, 5)  # so: the door's middle first
    assert pull_body(wg, edges, (6.5, -5.5), path) == len(path) - 1  # on the middle line: straight through


CORRIDOR = ("##########", "#>..|...S#", "##########")


def test_a_real_door_is_opened_with_one_press_and_the_elevator_reached(tmp_path):
    record = tmp_path / "door.jsonl"
    run = run_on(tmp_path / "data", CORRIDOR, record=record)
    seen, steers = [], []
    run.referee.hooks.on_decision.append(lambda obs, facts, line: seen.append((obs.detail, line)))
    router = run.extras["router"]
    plain_steer = router.steer
    router.steer = lambda *args: steers.append(plain_steer(*args)) or steers[-1]
    summary = run.play()
    assert steers and all(s.pausing == s.reason.startswith(("turning to the door", "opening the door",
                                                             "waiting for the door")) for s in steers)
    assert summary["outcome"] == Outcome.EXIT_REACHED.value
    door_uses, following = [], []
    for i, (detail, line) in enumerate(seen):
        used = "use" in line["buttons"]["pressed"]
        faced = detail.door_at(*detail.use_target.tile) if detail.use_target.what == "door" else None
        if faced is not None and faced.state in ("opening", "open"):
            assert not used, f"USE pressed on an {faced.state} door at decision {i}"
        if used and faced is not None:
            assert faced.state == "closed" and faced.tile == (4, 1)
            door_uses.append(i)
            following.append(seen[i + 1][0].last_use)
    assert len(door_uses) == 1 and "door" in following[0]  # the engine says USE operated the door
    last = seen[-1][0]
    assert "use" in seen[-1][1]["buttons"]["pressed"] and last.use_target.what == "elevator"
    ledger = run.extras["doors"]
    assert ledger.door_presses == 1 and 0 < ledger.at_doors < ledger.decisions
    assert ledger.passages == 1 and ledger.floor == DOOR_OPEN_TICS / run.engine.units.tics_per_decision
    assert door_tally_of_record(record) == ledger
    assert audit(record).passed
    waits = [line for _, line in seen if line["route"].startswith("waiting for the door")]
    assert len(waits) >= 7  # 64 tics to open: about eight decisions of 8 tics held still


def test_the_door_floor_counts_each_opening_of_a_door_once():
    """A door passed there and back (it closed between) is two passages; a wait interrupted by a
    fight and resumed is still one; the floor is 64 tics a passage, in decisions."""
    def line(route, use=False):
        return {"route": route, "buttons": {"pressed": ["use"] if use else []}}

    ledger = DoorLedger(tics_per_decision=8)
    for entry in [line("turning to the door at (9, 3) on the way"), line("opening the door at (9, 3)", True),
                  line("opening the door at (9, 3)"), *[line("waiting for the door at (9, 3) to open")] * 6,
                  line("to the machine gun, 4 m north"), line("waiting for the door at (9, 3) to open"),
                  line("opening the door at (13, 7)", True), *[line("waiting for the door at (13, 7)")] * 7,
                  line("to the clip"), line("opening the door at (9, 3)", True)]:
        ledger.count(entry)
    assert DOOR_OPEN_TICS == 64
    assert ledger.doors == {(9, 3), (13, 7)} and ledger.passages == 3 and ledger.door_presses == 3
    assert ledger.floor == 24.0 and ledger.at_doors == 19 and ledger.over_floor == 19 / 24
