"""ZDoom's (Hexen-style) line specials translated into the DOOM numbers the navigator reads.

A UDMF map in the `zdoom` or `hexen` namespace numbers its line specials as Hexen does and says
how each is set off with activation flags (`playeruse`, `playercross`, `impact`) and whether it can
be set off again (`repeatspecial`); its target is `arg0` (a sector tag, 0 for the sector behind the
line), not the line's own tag. The navigator (vdsg/doom/doors.py) knows doors, lifts and exits by
DOOM's numbers, where one number says the action, the trigger and the repeat at once. This module
maps the Hexen specials that have a DOOM equivalent onto it:

  Door_Open (11), Door_Raise (12), Door_LockedRaise (13), Generic_Door (202) — a door: manual
    (arg0 = 0, used on its own line) as DOOM's 1/31/26-28, or tagged as a walk-over (2/4/86/90),
    switch (29/61/63/103, keyed 99/133-137) or shot (46) door;
  Plat_DownWaitUpStay (62), Plat_DownWaitUpStayLip (206) — a lift: walk-over 10/88, switch 21/62;
  Exit_Normal (243), Exit_Secret (244) — an exit: switch 11/51, walk-over 52/124, shot 197/198.

Anything else (a script call, a light, a floor, a teleport, a door closing) has no entry the
navigator would use correctly. It is kept as minus its Hexen number (`UNTRANSLATED`): a line that
still has a special (so a USE ray stops at it, as in the engine) but matches none of DOOM's tables,
and `untranslated(doom_map)` lists them so a caller can say so. Keys: a Hexen lock number names a
key (1-6 one card or skull, 129-131 either of a colour, as in ZDoom's lock definitions for DOOM).
"""

from __future__ import annotations

from dataclasses import dataclass

# Hexen special numbers (ZDoom's actionspecials).
DOOR_OPEN = 11
DOOR_RAISE = 12
DOOR_LOCKED_RAISE = 13
GENERIC_DOOR = 202
PLAT_DOWN_WAIT_UP_STAY = 62
PLAT_DOWN_WAIT_UP_STAY_LIP = 206
EXIT_NORMAL = 243
EXIT_SECRET = 244

# A speed at or above this (in eighths of a map unit per tic) is DOOM's blazing door (speed 64).
BLAZING_DOOR_SPEED = 64

LOCK_COLOURS = {1: "red", 2: "blue", 3: "yellow", 4: "red", 5: "blue", 6: "yellow",
                129: "red", 130: "blue", 131: "yellow"}

# Manual doors by (key colour, opens to stay) → DOOM number; the speed picks the blazing kind.
_MANUAL = {(None, False): 1, (None, True): 31, ("blue", False): 26, ("yellow", False): 27,
           ("red", False): 28, ("blue", True): 32, ("red", True): 33, ("yellow", True): 34}
_MANUAL_BLAZING = {(None, False): 117, (None, True): 118}
# Tagged doors by (trigger, repeatable, opens to stay) → DOOM number.
_WALK_DOORS = {(False, True): 2, (False, False): 4, (True, True): 86, (True, False): 90}
_WALK_DOORS_BLAZING = {(False, True): 109, (False, False): 108, (True, True): 106, (True, False): 105}
_SWITCH_DOORS = {(False, True): 103, (False, False): 29, (True, True): 61, (True, False): 63}
_SWITCH_DOORS_BLAZING = {(False, True): 112, (False, False): 111, (True, True): 115, (True, False): 114}
# Keyed switch doors (Boom's blazing locked doors) by (colour, repeatable).
_KEYED_SWITCH_DOORS = {("blue", False): 133, ("blue", True): 99, ("red", False): 135,
                       ("red", True): 134, ("yellow", False): 137, ("yellow", True): 136}
_LIFTS = {("walk", False): 10, ("walk", True): 88, ("use", False): 21, ("use", True): 62}
_EXITS = {(EXIT_NORMAL, "use"): 11, (EXIT_SECRET, "use"): 51, (EXIT_NORMAL, "walk"): 52,
          (EXIT_SECRET, "walk"): 124, (EXIT_NORMAL, "shoot"): 197, (EXIT_SECRET, "shoot"): 198}


@dataclass(frozen=True)
class Activation:
    """How a line's special is set off, from the UDMF activation flags."""

    use: bool = False
    cross: bool = False
    impact: bool = False
    repeat: bool = False

    @property
    def trigger(self) -> str | None:
        """'use', 'walk' or 'shoot' (the first that is set, in that order), None when none is."""
        if self.use:
            return "use"
        if self.cross:
            return "walk"
        if self.impact:
            return "shoot"
        return None


def to_doom(special: int, args: tuple[int, ...], how: Activation) -> tuple[int, int]:
    """(DOOM special, DOOM tag) for a Hexen special with its args; UNTRANSLATED(special) when none."""
    if special == 0:
        return 0, 0
    args = tuple(args) + (0,) * (5 - len(args))
    trigger = how.trigger
    if special in (DOOR_OPEN, DOOR_RAISE, DOOR_LOCKED_RAISE, GENERIC_DOOR) and trigger is not None:
        door = _door(special, args, how, trigger)
        if door is not None:
            return door
    if special in (PLAT_DOWN_WAIT_UP_STAY, PLAT_DOWN_WAIT_UP_STAY_LIP) and trigger in ("walk", "use") and args[0]:
        return _LIFTS[(trigger, how.repeat)], args[0]
    if special in (EXIT_NORMAL, EXIT_SECRET) and trigger is not None:
        return _EXITS[(special, trigger)], 0
    return untranslated_number(special), args[0]


def untranslated_number(special: int) -> int:
    """What a special without a DOOM equivalent is kept as: minus its Hexen number."""
    return -abs(int(special))


def untranslated(doom_map) -> list[tuple[int, int]]:
    """(linedef index, Hexen special number) of every line whose special was not translated."""
    return [(line.index, -line.special) for line in doom_map.linedefs if line.special < 0]


def _door(special: int, args: tuple[int, ...], how: Activation, trigger: str) -> tuple[int, int] | None:
    tag, speed = args[0], args[1]
    if special == GENERIC_DOOR:
        # Generic_Door (tag, speed, kind, delay, lock): kind 0 open-wait-close, 1 open and stay.
        kind = args[2] & 0x7F
        if kind not in (0, 1):
            return None
        stays, lock = kind == 1, args[4]
    else:
        stays = special == DOOR_OPEN or (special == DOOR_LOCKED_RAISE and args[2] == 0)
        lock = args[3] if special == DOOR_LOCKED_RAISE else 0
    if lock and lock not in LOCK_COLOURS:
        return None
    colour = LOCK_COLOURS.get(lock)
    blazing = speed >= BLAZING_DOOR_SPEED
    if tag == 0:
        if trigger != "use":
            return None
        if blazing and (colour, stays) in _MANUAL_BLAZING:
            return _MANUAL_BLAZING[(colour, stays)], 0
        return _MANUAL[(colour, stays)], 0
    if colour is not None:
        if trigger != "use":
            return None
        return _KEYED_SWITCH_DOORS[(colour, how.repeat)], tag
    if trigger == "walk":
        table = _WALK_DOORS_BLAZING if blazing else _WALK_DOORS
        return table[(how.repeat, stays)], tag
    if trigger == "use":
        table = _SWITCH_DOORS_BLAZING if blazing else _SWITCH_DOORS
        return table[(how.repeat, stays)], tag
    if stays and how.repeat:  # shot: DOOM has only the repeatable open-and-stay gun door
        return 46, tag
    return None
