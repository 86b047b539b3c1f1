"""SEARCH on the move (unit, no engine): turning toward the likely shooter while the route goes on.

Hit with no enemy in view, the pilot used to stop and turn toward the nearest unseen monster facing
it; standing still is standing still under fire. Now it keeps running toward the route's next
waypoint while it turns, and stands only where the route itself holds position (a lift, a door) or
an order removes moving.
"""

from __future__ import annotations

import math

from tests.runtime.test_actuator import DOOM_LIKE, M, admission_for, facts
from vdsg.actuator import Actuator, Steer
from vdsg.decision import admit
from vdsg.engines.base import Pose
from vdsg.facts import Enemy, relative_bearing
from vdsg.spec import Goal
from vdsg.spec.atoms import concrete_atoms
from vdsg.spec.orders import hold_position

WAYPOINT = (0.0, 10.0 * M)  # 10 m to the pilot's left (it faces east)


class Route:
    def __init__(self, *, wait: bool = False, waypoint=WAYPOINT) -> None:
        self.wait, self.waypoint, self.asked = wait, waypoint, []

    def steer(self, f, goal, pickup):
        self.asked.append(goal)
        return Steer(self.waypoint, "to the door in the room ahead", wait=self.wait)


def unseen(bearing_deg: float, distance_m: float = 15.0) -> Enemy:
    d, a = distance_m * M, math.radians(bearing_deg)
    return Enemy(3, "ShotgunGuy", d * math.cos(a), d * math.sin(a), d, bearing_deg, in_view=False, faces_pilot=True,
                 radius=20.0, hitscan=True)


def heading(motion) -> float:
    return math.degrees(math.atan2(motion.strafe, motion.forward))


def test_search_turns_toward_the_suspect_while_running_toward_the_waypoint() -> None:
    route = Route()
    f = facts(enemies=[unseen(-90.0)])  # the suspect to the right, the way on to the left
    out = Actuator(DOOM_LIKE, router=route).act(Goal.SEARCH, f, admission_for(Goal.SEARCH))
    assert out.motion.turn_deg == -90.0, "it turns toward the suspect"
    assert out.motion.moving, "and does not stand still to do it"
    # The step is aimed from the heading half-way through the turn: it points at the waypoint then.
    mid_turn = Pose(f.pose.x, f.pose.y, f.pose.angle_deg - 45.0)
    assert abs(heading(out.motion) - relative_bearing(mid_turn, *WAYPOINT)) <= 45.0
    assert route.asked == [Goal.EXPLORE]
    assert "moving on along the route as it turns (to the door in the room ahead)" in out.detail
    assert out.target.startswith("toward ShotgunGuy #3")


def test_with_no_suspect_it_scans_on_the_move() -> None:
    out = Actuator(DOOM_LIKE, router=Route()).act(Goal.SEARCH, facts(), admission_for(Goal.SEARCH))
    assert abs(out.motion.turn_deg) == 45.0 and out.motion.moving
    assert out.detail.startswith("scanning")


def test_where_the_route_holds_position_search_stands_and_turns() -> None:
    out = Actuator(DOOM_LIKE, router=Route(wait=True)).act(Goal.SEARCH, facts(enemies=[unseen(60.0)]),
                                                            admission_for(Goal.SEARCH))
    assert out.motion.turn_deg == 60.0 and not out.motion.moving
    at_feet = Actuator(DOOM_LIKE, router=Route(waypoint=(1.0, 0.0))).act(Goal.SEARCH, facts(enemies=[unseen(60.0)]),
                                                                           admission_for(Goal.SEARCH))
    assert not at_feet.motion.moving, "a waypoint under its feet is nowhere to go"


def test_without_a_route_search_stands_and_turns() -> None:
    out = Actuator(DOOM_LIKE).act(Goal.SEARCH, facts(enemies=[unseen(60.0)]), admission_for(Goal.SEARCH))
    assert out.motion.turn_deg == 60.0 and not out.motion.moving


def test_under_hold_position_search_does_not_ask_to_move() -> None:
    holding = admit(concrete_atoms(), (hold_position(),))
    route = Route()
    out = Actuator(DOOM_LIKE, router=route).act(Goal.SEARCH, facts(enemies=[unseen(60.0)]), holding)
    assert out.motion.turn_deg == 60.0 and not out.motion.moving
    assert route.asked == [], "the route is not even asked"
