"""The console sentence of a Wolfenstein plan, and the one test of whether a sentence is "at a door".

The door sentences begin with one of DOOR_PHRASES, so a recorded decision can be classified from
its route sentence alone (`is_door_sentence`): the door share of a run is computed from its record.
"""

from __future__ import annotations

from typing import Mapping

from vdsg.wolf.engine.detail import DoorInfo
from vdsg.navigator.geometry import compass
from vdsg.navigator.route import Target
from vdsg.wolf.ahead import Ahead
from vdsg.wolf.grid import LOCK_BITS

DOOR_PHRASES = {
    "door-turn": "turning to the door",
    "door-open": "opening the door",
    "door-wait": "waiting for the door",
}
NEAR_LOCKED_TILES = 1.5  # "at a locked door" when its centre is this close (the adjacent tile)


def describe(target: Target, ahead: Ahead, distance_m: float, x: float, y: float, lap: int,
             exit_known: bool) -> tuple[str, str]:
    """(target_kind, sentence) for a plan heading for `target`, `distance_m` metres away."""
    where = compass(target.point[0] - x, target.point[1] - y)
    goal = f"{target.label} the exit needs" if target.kind == "key" and exit_known else target.label
    if ahead.at_door:
        door = ahead.door
        which = f"{DOOR_PHRASES[ahead.mode]} at {tuple(door.tile)}"
        if ahead.mode == "door-wait":
            which += " to open"
        return "door", f"{which} on the way to {goal}"
    if target.kind == "unvisited":
        return "unvisited", f"exploring: nearest unvisited area {distance_m:.0f} m {where}"
    if target.kind == "coverage":
        return "coverage", f"coverage lap {lap}: nearest unvisited area {distance_m:.0f} m {where}"
    if ahead.mode == "arrive" and target.kind == "exit":
        return "exit", f"at {goal}: using it"
    return target.kind, f"to {goal}, {distance_m:.0f} m {where}"


def locked_door_near(doors: Mapping[int, DoorInfo], x: float, y: float, keys: int) -> str | None:
    """'at a gold-locked door without the gold key' when the pilot is beside a door it cannot open."""
    for door in doors.values():
        bit = LOCK_BITS[door.lock]
        if not bit or bit & keys:
            continue
        if max(abs(door.x - x), abs(door.y - y)) <= NEAR_LOCKED_TILES:
            return f"at a {door.lock}-locked door without the {door.lock} key"
    return None


def is_door_sentence(sentence: str) -> bool:
    """Whether a route sentence says the pilot is at a door (any '; '-separated clause of it)."""
    return any(clause.strip().startswith(tuple(DOOR_PHRASES.values())) for clause in sentence.split(";"))
