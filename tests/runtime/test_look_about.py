"""Holding position for the route: after LOOK_AFTER_S the pilot looks about, half its field of
view to each side of the way on in turn; before then, and when it moves again, it does not."""

from __future__ import annotations

import math

from vdsg.actuator import LOOK_AFTER_S, LOOK_HOLD_S, LOOKING_WORDS, Actuator, Steer
from vdsg.engines.base import Pose
from vdsg.facts import wrap_deg
from vdsg.spec import Goal
from tests.runtime.test_actuator import DOOM_LIKE, admission_for, facts


class Holding:
    """A router that holds position (a lift on its way) with the way on due north."""

    def __init__(self) -> None:
        self.wait = True

    def steer(self, f, goal, pickup):
        return Steer((0.0, 500.0), "waiting for the lift", wait=self.wait, pausing=True)


def _turns(act, router, decisions, pose):
    out = []
    for _ in range(decisions):
        a = act.act(Goal.EXPLORE, facts(pose=pose, clearance=None), admission_for(Goal.EXPLORE))
        out.append(a)
        pose = Pose(pose.x, pose.y, wrap_deg(pose.angle_deg + a.motion.turn_deg))  # the turn is made
    return out, pose


def test_a_long_wait_looks_to_each_side_of_the_way_on_in_turn():
    router = Holding()
    act = Actuator(DOOM_LIKE, router=router)
    per = DOOM_LIKE.seconds_per_decision
    after, hold = math.ceil(LOOK_AFTER_S / per), round(LOOK_HOLD_S / per)
    out, pose = _turns(act, router, after, Pose(0.0, 0.0, 0.0))
    assert all(a.motion.turn_deg == 0.0 and not a.motion.moving for a in out)  # a short wait: still
    facings = []
    looking, pose = _turns(act, router, 4 * hold, pose)
    for a in looking:
        assert LOOKING_WORDS in a.detail and not a.motion.moving
    # the facing after each hold: 90 + 45 (left of north), then 90 - 45, then left again
    pose_now = Pose(0.0, 0.0, 0.0)
    for a in out + looking:
        pose_now = Pose(0.0, 0.0, wrap_deg(pose_now.angle_deg + a.motion.turn_deg))
        facings.append(round(pose_now.angle_deg, 6))
    half = DOOM_LIKE.fov_deg / 2
    assert facings[after] == 90 + half and facings[after + hold] == 90 - half
    assert facings[after + 2 * hold] == 90 + half
    longest_still = max(len(run) for run in "".join("t" if a.motion.turn_deg else "." for a in looking).split("t"))
    assert longest_still < hold  # never a dead stare longer than one hold


def test_moving_on_ends_the_looking_and_a_new_wait_starts_still():
    router = Holding()
    act = Actuator(DOOM_LIKE, router=router)
    after = math.ceil(LOOK_AFTER_S / DOOM_LIKE.seconds_per_decision)
    _turns(act, router, after + 3, Pose(0.0, 0.0, 90.0))
    router.wait = False
    moving, _ = _turns(act, router, 1, Pose(0.0, 0.0, 90.0))
    assert moving[0].motion.forward > 0 and LOOKING_WORDS not in moving[0].detail
    router.wait = True
    again, _ = _turns(act, router, after, Pose(0.0, 0.0, 90.0))
    assert all(a.motion.turn_deg == 0.0 for a in again)
