"""The console sentence of a plan: where it is going and what it is doing on the way."""

from __future__ import annotations

import numpy as np

from vdsg.doom.ahead import Ahead
from vdsg.doom.grid import DoomGrid
from vdsg.doom.doors import Features
from vdsg.navigator.geometry import compass, point_segment_distance
from vdsg.navigator.grid import KEY_BITS
from vdsg.navigator.route import Target

NEAR_LOCKED = 1.5  # × the use range: "at a door" when this close to a locked door's line
WAYS = {"door": None, "lift-call": "calling the lift", "lift-board": "boarding the lift",
        "lift-ride": "riding the lift", "lift-wait": "waiting for the lift"}


def describe(target: Target, ahead: Ahead, distance_m: float, x: float, y: float, lap: int,
             exit_known: bool) -> tuple[str, str]:
    """(target_kind, sentence) for a plan heading for `target`, `distance_m` metres away."""
    where = compass(target.point[0] - x, target.point[1] - y)
    goal = f"{target.label} the exit needs" if target.kind == "key" and exit_known else target.label
    if ahead.mode == "door":
        which = f"the {ahead.door.key} door" if ahead.door.key else "a door"
        doing = "waiting for" if ahead.rising else "opening"
        return "door", f"{doing} {which} on the way to {goal}"
    if ahead.mode in WAYS:
        return "lift", f"{WAYS[ahead.mode]} on the way to {goal}"
    if target.kind == "unvisited":
        return "unvisited", f"exploring: nearest unvisited area {distance_m:.0f} m {where}"
    if target.kind == "coverage":
        return "coverage", f"coverage lap {lap}: nearest unvisited area {distance_m:.0f} m {where}"
    if ahead.mode == "arrive" and target.kind == "exit":
        return "exit", f"at {goal}: using it"
    return target.kind, f"to {goal}, {distance_m:.0f} m {where}"


def locked_door_near(dg: DoomGrid, features: Features, x: float, y: float, keys: int) -> str | None:
    """'at a blue door without the blue key' when the pilot is at a door it cannot open."""
    reach = dg.body.use_range * NEAR_LOCKED
    for door in features.doors.values():
        if not door.key or KEY_BITS[door.key] & keys:
            continue
        for index in door.use_lines or door.trigger_lines:
            line = dg.map.linedefs[index]
            if point_segment_distance(np.array(x), np.array(y), np.array([*line.v1, *line.v2])) <= reach:
                return f"at a {door.key} door without the {door.key} key"
    return None
