"""DOOM's words in a plan's sentence: the door or lift on the way, and a locked door at hand.

The sentence itself is written once for every engine (vdsg/navigator/sentences.py).
"""

from __future__ import annotations

import numpy as np

from vdsg.doom.ahead import Ahead
from vdsg.doom.grid import DoomGrid
from vdsg.doom.doors import Features
from vdsg.navigator.geometry import point_segment_distance
from vdsg.navigator.grid import KEY_BITS

NEAR_LOCKED = 1.5  # × the use range: "at a door" when this close to a locked door's line
LIFT_WAYS = {"lift-call": "calling the lift", "lift-board": "boarding the lift",
             "lift-ride": "riding the lift", "lift-wait": "waiting for the lift"}


def way(ahead: Ahead) -> tuple[str, str] | None:
    """("door", "opening the blue door") or ("lift", "riding the lift") while the look-ahead deals
    with one; None when walking or arriving."""
    if ahead.mode == "door":
        which = f"the {ahead.door.key} door" if ahead.door.key else "a door"
        if ahead.shut_cells:
            return "door", f"at {which} that opens only from its other side"
        doing = "waiting for" if ahead.rising else "opening"
        return "door", f"{doing} {which}"
    if ahead.mode in LIFT_WAYS:
        return "lift", LIFT_WAYS[ahead.mode]
    return None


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
