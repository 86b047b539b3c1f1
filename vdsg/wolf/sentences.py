"""Wolfenstein's words in a plan's sentence, and the one test of whether a sentence is "at a door".

The sentence itself is written once for every engine (vdsg/navigator/sentences.py); this module
gives the door words and the locked door at hand.

The door sentences begin with one of DOOR_PHRASES, so a recorded decision can be classified from
its route sentence alone (`is_door_sentence`): the door share of a run is computed from its record.
"""

from __future__ import annotations

from typing import Mapping

from vdsg.wolf.engine.detail import DoorInfo
from vdsg.wolf.ahead import Ahead
from vdsg.wolf.grid import LOCK_BITS

DOOR_PHRASES = {
    "door-turn": "turning to the door",
    "door-open": "opening the door",
    "door-wait": "waiting for the door",
}
NEAR_LOCKED_TILES = 1.5  # "at a locked door" when its centre is this close (the adjacent tile)


def way(ahead: Ahead) -> tuple[str, str] | None:
    """("door", "opening the door at (12, 5)") while the next step enters a door not yet open;
    None when walking or arriving."""
    if not ahead.at_door:
        return None
    which = f"{DOOR_PHRASES[ahead.mode]} at {tuple(ahead.door.tile)}"
    if ahead.mode == "door-wait":
        which += " to open"
    return "door", which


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
