"""Riding a lift: wholly on it where the path crosses a cell that is, and never half on it under
a ceiling too low for the top of its travel.

A lift rising into a body that overlaps a lower ceiling meets its head and goes back down, so the
pilot steps fully onto the lift before it waits for the ride; half on it under open sky, the
pilot's centre may stand on the floor beside (a floor that hurts, in a pit) and a step aside
leaves the lift, so it steps fully on there too.
"""

from __future__ import annotations

from vdsg.doom.mapsource import DoomMapSource
from vdsg.navigator.navigator import Navigator
from tests.navigator.synthetic import Room, Special, build_map

EXIT_SWITCH = 11
LIFT = 62  # SR: lower, wait, rise


def _with_the_lift_down(rooms, specials, start) -> Navigator:
    """A navigator on the built map whose lift (sector 1) has been looked at twice: down and still."""
    nav = Navigator(DoomMapSource(build_map(rooms, specials, start=start)))
    down = [(1, 0.0, 256.0)]
    nav.source.update_heights(down)
    nav.source.update_heights(down)
    return nav


def _lift_under_a_low_ceiling() -> Navigator:
    rooms = [Room(0, 0, 256, 256, ceiling=72), Room(256, 0, 320, 256, floor=96, ceiling=256, tag=5),
             Room(320, 0, 576, 256, floor=96, ceiling=256)]
    specials = (Special(256, 96, 256, 160, LIFT, tag=5, front=0),
                Special(576, 112, 576, 144, EXIT_SWITCH, front=2))
    return _with_the_lift_down(rooms, specials, (64, 128))


def test_half_on_a_lift_under_a_low_ceiling_the_pilot_steps_onto_it_first():
    nav = _lift_under_a_low_ceiling()
    nav.plan(262.0, 128.0, 0.0)  # its box reaches back under the low room's ceiling
    ahead = nav._last_ahead
    assert ahead.mode == "lift-board" and not ahead.wait
    assert ahead.waypoint[0] - nav.body.radius >= 256.0  # the box wholly on the lift


def test_wholly_on_the_lift_the_pilot_waits_for_the_ride():
    nav = _lift_under_a_low_ceiling()
    nav.plan(288.0, 128.0, 0.0)
    assert nav._last_ahead.mode == "lift-ride" and nav._last_ahead.wait


def _lift_in_a_pit() -> Navigator:
    rooms = [Room(0, 0, 256, 256, ceiling=256), Room(256, 0, 320, 256, floor=96, ceiling=256, tag=5),
             Room(320, 0, 576, 256, floor=96, ceiling=256)]
    specials = (Special(256, 96, 256, 160, LIFT, tag=5, front=0),
                Special(576, 112, 576, 144, EXIT_SWITCH, front=2))
    return _with_the_lift_down(rooms, specials, (64, 128))


def test_half_on_a_lift_under_open_sky_the_pilot_still_steps_wholly_onto_it():
    nav = _lift_in_a_pit()
    nav.plan(262.0, 128.0, 0.0)  # centre on the lift, its box over the pit's floor
    ahead = nav._last_ahead
    assert ahead.mode == "lift-board" and not ahead.wait
    assert ahead.waypoint[0] - nav.body.radius >= 256.0
    nav.plan(288.0, 128.0, 0.0)
    assert nav._last_ahead.mode == "lift-ride" and nav._last_ahead.wait


def _lift_beside_the_high_ground() -> Navigator:
    """A lift up from a pit at its corner: the way on steps off the lift's side onto the high ground
    beside it, so the route runs along the lift's edge and crosses no cell wholly on it."""
    rooms = [Room(0, 0, 320, 128, ceiling=256, special=5), Room(0, 128, 64, 256, floor=96, ceiling=256, tag=5),
             Room(64, 128, 320, 256, floor=96, ceiling=256)]
    specials = (Special(0, 128, 64, 128, LIFT, tag=5, front=0), Special(320, 176, 320, 208, EXIT_SWITCH, front=2))
    return _with_the_lift_down(rooms, specials, (160, 64))


def test_a_route_along_the_lifts_edge_still_rides_it_wholly_on_it():
    nav = _lift_beside_the_high_ground()
    nav.plan(48.0, 136.0, 0.0)  # at its edge, the centre over the pit (a floor that hurts)
    dg = nav.source.doom_grid
    assert not any(set(dg.sectors_of(c).tolist()) == {1} for c in nav._last_path[:4])
    ahead = nav._last_ahead
    assert ahead.mode == "lift-board" and not ahead.wait
    x, y = ahead.waypoint
    r = nav.body.radius
    assert 0 + r <= x <= 64 - r and 128 + r <= y <= 256 - r  # the box wholly on the lift
    nav.plan(x, y, 0.0)
    assert nav._last_ahead.mode == "lift-ride" and nav._last_ahead.wait
