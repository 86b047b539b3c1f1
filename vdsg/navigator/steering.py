"""The navigator as the actuator's Router (vdsg/actuator.py): one plan per decision, for the goal in hand.

Both engines' lanes use this one adapter; what differs between engines lives in their map sources.
"""

from __future__ import annotations

from vdsg.actuator import Steer
from vdsg.facts import Facts, Pickup
from vdsg.navigator import pickups as nav_pickups
from vdsg.navigator.navigator import Navigator, Plan
from vdsg.spec import Goal

PAUSING_KINDS = ("door", "lift")  # the next step is a door or a lift: progress stalls by design


class NavigatorRouter:
    """Steers for the navigator's plan; `last_plan` keeps the latest for the lane and the tests."""

    def __init__(self, nav: Navigator) -> None:
        self.nav = nav
        self.last_plan: Plan | None = None

    def steer(self, facts: Facts, goal: Goal, pickup: Pickup | None) -> Steer:
        wanted = [] if pickup is None else [nav_pickups.Pickup(pickup.id, pickup.x, pickup.y, pickup.name)]
        plan = self.nav.plan(facts.pose.x, facts.pose.y, facts.pose.angle_deg, wanted=wanted, now_tic=facts.tic)
        self.last_plan = plan
        return Steer(plan.waypoint, plan.reason, plan.use_now, f"{plan.target_kind}:{plan.target_id}", plan.wait,
                     pausing=plan.target_kind in PAUSING_KINDS)
