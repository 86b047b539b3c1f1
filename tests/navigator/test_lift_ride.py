"""Riding a lift: never half on it under a ceiling too low for the top of its travel.

A lift rising into a body that overlaps a lower ceiling meets its head and goes back down, so the
pilot steps fully onto the lift before it waits for the ride.
"""

from __future__ import annotations

from vdsg.doom.mapsource import DoomMapSource
from vdsg.navigator.navigator import Navigator
from tests.navigator.synthetic import Room, Special, build_map

EXIT_SWITCH = 11
LIFT = 62  # SR: lower, wait, rise


def _lift_under_a_low_ceiling() -> Navigator:
    rooms = [Room(0, 0, 256, 256, ceiling=72), Room(256, 0, 320, 256, floor=96, ceiling=256, tag=5),
             Room(320, 0, 576, 256, floor=96, ceiling=256)]
    specials = (Special(256, 96, 256, 160, LIFT, tag=5, front=0),
                Special(576, 112, 576, 144, EXIT_SWITCH, front=2))
    nav = Navigator(DoomMapSource(build_map(rooms, specials, start=(64, 128))))
    down = [(1, 0.0, 256.0)]
    nav.source.update_heights(down)
    nav.source.update_heights(down)  # looked at twice: down and still
    return nav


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
