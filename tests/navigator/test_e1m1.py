"""Freedoom E1M1 from the WAD itself: the exit, the blue key and doors, the lifts, the route."""

from __future__ import annotations

import math

import numpy as np

from vdsg.navigator.navigator import Navigator


def test_the_exit_switch_is_found_and_reachable_from_the_spawn(e1m1_nav: Navigator):
    nav = e1m1_nav
    check = nav.exit_check
    line = nav.source.map.linedefs[check.exits[0]]
    assert check.exits == (407,) and (line.v1, line.v2) == ((-400.0, 1280.0), (-400.0, 1312.0))
    assert nav.source.spawn == (-416.0, 256.0)
    assert check.reachable_without_keys and check.reachable_with_map_keys
    stand = check.stand[0]
    assert stand.facing_deg == 180.0 and stand.cells
    for cell in stand.cells:  # east of the line (its front), inside the use range
        x, y = nav.grid.centre(cell)
        assert -400.0 + 16 <= x <= -400.0 + 64 and 1280 < y < 1312


def test_the_blue_key_and_the_blue_doors(e1m1_nav: Navigator):
    nav = e1m1_nav
    keys = nav.source.features.keys
    assert [(k.colour, k.name, k.x, k.y) for k in keys] == [("blue", "BlueCard", 2192.0, 576.0)]
    blue = {s: d for s, d in nav.source.features.doors.items() if d.key == "blue"}
    assert sorted(blue) == [51, 71]
    boxes = []
    for door in blue.values():
        points = [p for i in door.use_lines for p in (nav.source.map.linedefs[i].v1, nav.source.map.linedefs[i].v2)]
        xs, ys = [p[0] for p in points], [p[1] for p in points]
        boxes.append((min(xs), max(xs), min(ys), max(ys)))
    assert sorted(boxes) == [(-192.0, -64.0, 1736.0, 1752.0), (768.0, 896.0, 1480.0, 1496.0)]
    assert nav.source.key_targets["blue"].cells.size > 0  # cells to stand in and take it


def test_the_lifts_and_their_travel(e1m1_nav: Navigator):
    lifts = e1m1_nav.source.features.lifts
    assert (lifts[98].low, lifts[98].high) == (-124.0, 12.0) and lifts[98].switch_lines == (594,)
    assert (lifts[103].low, lifts[103].high) == (8.0, 136.0)


def test_the_route_from_the_spawn_goes_down_the_lift_and_through_three_doors(e1m1_nav: Navigator):
    nav = e1m1_nav
    start = nav._start_cells(*nav.source.spawn, 0)[0]
    route = nav.router.route(nav.source.exit_targets[0], start, 0)
    cells = nav.router.path(route, start, 10_000)
    sectors = {int(s) for c in cells for s in nav.source.doom_grid.sectors_of(c)}  # touched by the body
    assert 98 in sectors  # the lift
    assert {10, 34, 64} <= sectors  # the three doors on the way (docs/doom.md §4)
    assert not sectors & {51, 71}  # the blue doors are optional
    assert 3000 < route.cost(start) * nav.grid.cell / 2 < 4500


def test_replanning_along_a_walk(e1m1_nav: Navigator):
    """A teleporting walk along the plans: the distance falls, and learned blocks reroute."""
    nav = e1m1_nav
    x, y = nav.source.spawn
    distances = []
    for _ in range(12):
        plan = nav.plan(x, y, 0.0)
        distances.append(plan.distance)
        x, y = plan.path[min(6, len(plan.path) - 1)]
    assert all(math.isfinite(d) for d in distances) and distances[-1] < distances[0] - 500
    before = nav.plan(x, y, 0.0)
    version = nav.grid.version
    blocked = nav.learn_blocked(before.path[1:4])
    after = nav.plan(x, y, 0.0)
    assert blocked and nav.grid.version > version and after.target_kind == before.target_kind
    assert math.isfinite(after.distance)
    assert all(nav.grid.cell_of(*p) not in blocked for p in after.path)


def test_a_bogus_pose_far_outside_is_answered_not_raised(e1m1_nav: Navigator):
    plan = e1m1_nav.plan(-5000.0, 9000.0, 45.0)
    assert plan.waypoint is None and "off the map" in plan.reason


def test_live_heights_from_the_wad_change_nothing(e1m1_nav: Navigator):
    nav = e1m1_nav
    version = nav.grid.version
    assert not nav.source.update_heights([(s.index, s.floor, s.ceiling) for s in nav.source.map.sectors])
    assert nav.grid.version == version
    # The first lift down (as ViZDoom reports it while it moves): planning holds, walking changes.
    nav.source.update_heights([(98, -124.0, 128.0)])
    assert nav.grid.version == version
    assert np.isclose(nav.source.doom_grid.floors[98], -124.0)


def test_a_door_opened_from_a_far_walk_over_line_is_not_planned_through(iwad):
    """A walk-over door is assumed to open as the pilot walks up to it only when a line that opens
    it lies within a use range of the door. E1M2's sector 318 opens from a line 1,762 units away:
    planning through it had the pilot wait at it for the rest of the episode."""
    from vdsg.doom.doors import DOOM_USE_RANGE, analyse
    from vdsg.doom.wad import load_map

    doors = analyse(load_map(iwad, "E1M2"), skill=3).doors
    far, near = doors[318], doors[30]
    assert far.opened_by == near.opened_by == "walk"
    assert far.walk_trigger_distance > 1700 and not far.assumed_passable
    assert near.walk_trigger_distance <= DOOM_USE_RANGE and near.assumed_passable
    assert all(d.assumed_passable for d in doors.values() if d.opened_by == "use")
    assert not any(d.assumed_passable for d in doors.values() if d.opened_by in ("switch", "shoot"))
    assert all(d.walk_trigger_distance is None for d in doors.values() if d.opened_by != "walk")
