"""Every linedef special of the DOOM and Doom II engines (the vanilla numbers 1-141), as data.

One row per special: how it is triggered (a switch pressed, a line walked over, a line shot, a
door pushed), whether it can be triggered again, what it moves (the sectors tagged like the line,
the sector behind the line, or nothing), what the move is, its speed in map units per tic, its wait
in tics, the key it needs and whether monsters can set it off. The facts follow the engine's
released source (the door, lift, floor, ceiling, stairs, teleport and exit handlers); the numbers
are the engine's own constants (door speed 2, blazing 8; lift 4, blazing 8; floor 1, turbo 4;
door wait 150 tics, lift wait 105, close-then-open 1050).

Heights a move goes to, in the engine's terms (neighbours share a two-sided line):
  LNF   lowest neighbouring floor, the sector's own floor included (so it never rises)
  HNF   highest neighbouring floor, the own floor not included
  HNF+8 that plus 8
  NHF   the lowest neighbouring floor above the current floor (no move if none)
  LNC   lowest neighbouring ceiling (a floor stops at its own ceiling);  LNC-8 that minus 8
  HNC   highest neighbouring ceiling
  +24 / +32 / +512  up by that much
  SLT   up by the height of the shortest lower wall texture around it
  floor / floor+8   a ceiling coming down to the floor (or 8 above it)

Where ViZDoom's ZDoom-derived engine can differ from vanilla it is said at the row's family below.
"""

from __future__ import annotations

from dataclasses import dataclass

TICS_PER_SECOND = 35

# Trigger classes.
SWITCH = "switch"  # S: pressed with USE from the line's front side
WALK = "walk"  # W: the thing's centre crosses the line (teleports: from the front side only)
GUN = "gun"  # G: hit by a hitscan attack
PUSH = "push"  # D: a manual door, used from the line's front side
NO_TRIGGER = "none"

# Targets.
TAGGED = "tag"  # every sector whose tag equals the line's tag
BACK = "back"  # the sector on the line's back side (a manual door; the tag is ignored)
NOTHING = "none"

# Actions and their motions.
DOOR = "door"  # motions: open, open-wait-close, close, close-wait-open
LIFT = "lift"  # down to LNF, wait, back up
PLATFORM = "platform"  # perpetual, between LNF and HNF (own floor included)
FLOOR = "floor"  # motion: the destination height (see the module's docstring)
CEILING = "ceiling"  # motion: the destination height
STAIRS = "stairs"  # motion: the step height, "8" or "16"
CRUSHER = "crusher"  # motion: "cycle" (down to floor+8 and back, forever)
TELEPORT = "teleport"  # motion: "all" or "monsters"
EXIT = "exit"  # motion: "normal" or "secret"
STOP = "stop"  # motion: what it stops, "crusher" or "platform"
DONUT = "donut"
LIGHT = "light"
SCROLL = "scroll"
NO_ACTION = "none"

OPEN = "open"
OPEN_WAIT_CLOSE = "open-wait-close"
CLOSE = "close"
CLOSE_WAIT_OPEN = "close-wait-open"

KEYS = ("blue", "yellow", "red")

DOOR_WAIT = 150
LIFT_WAIT = 105
CLOSE_WAIT = 1050


@dataclass(frozen=True)
class Special:
    """One linedef special: its trigger, its target, its action and the action's parameters."""

    number: int
    trigger: str
    repeatable: bool
    target: str
    action: str
    motion: str = ""
    speed: float = 0.0  # map units per tic (0: instant or not a mover)
    wait: int = 0  # tics
    key: str | None = None
    monsters: bool = False  # a monster can trigger it
    crushes: bool = False
    changes_texture: bool = False  # the floor takes another sector's texture (and maybe special)

    @property
    def code(self) -> str:
        """The usual short name of the trigger class: W1, WR, S1, SR, G1, GR, D1, DR ('' if none)."""
        if self.trigger == NO_TRIGGER:
            return ""
        letter = {SWITCH: "S", WALK: "W", GUN: "G", PUSH: "D"}[self.trigger]
        return letter + ("R" if self.repeatable else "1")

    @property
    def moves_sectors(self) -> bool:
        """Whether it changes any sector's floor or ceiling (and so can open or close a way)."""
        return self.action in (DOOR, LIFT, PLATFORM, FLOOR, CEILING, STAIRS, CRUSHER, DONUT)

    @property
    def player_can_trigger(self) -> bool:
        return self.trigger != NO_TRIGGER and not (self.action == TELEPORT and self.motion == "monsters")

    @property
    def words(self) -> str:
        """A short description in plain words, e.g. 'door opens and stays open (blue key)'."""
        text = {
            DOOR: {OPEN: "door opens and stays open", OPEN_WAIT_CLOSE: "door opens, waits, closes",
                   CLOSE: "door closes", CLOSE_WAIT_OPEN: "door closes, waits, reopens"}.get(self.motion, "door"),
            LIFT: "lift lowers, waits, returns",
            PLATFORM: "platform moves up and down for good",
            FLOOR: f"floor moves to {self.motion}",
            CEILING: f"ceiling moves to {self.motion}",
            STAIRS: f"stairs build ({self.motion}-unit steps)",
            CRUSHER: "crusher starts",
            TELEPORT: "teleporter" + (" (monsters only)" if self.motion == "monsters" else ""),
            EXIT: "secret exit" if self.motion == "secret" else "exit",
            STOP: f"stops the {self.motion}",
            DONUT: "donut (floor lowers, ring rises)",
            LIGHT: "light changes",
            SCROLL: "wall texture scrolls",
            NO_ACTION: "no effect",
        }[self.action]
        if self.key:
            text += f" ({self.key} key)"
        return text


def _row(number: int, code: str, target: str, action: str, motion: str = "", speed: float = 0.0,
         wait: int = 0, key: str | None = None, monsters: bool = False, crushes: bool = False,
         changes_texture: bool = False) -> Special:
    trigger = {"S": SWITCH, "W": WALK, "G": GUN, "D": PUSH, "-": NO_TRIGGER}[code[0]]
    return Special(number, trigger, code.endswith("R"), target, action, motion, speed, wait, key,
                   monsters, crushes, changes_texture)


# Doors. Manual doors (D) move the sector behind the line; the others the tagged sectors. Open
# height: 4 below the lowest neighbouring ceiling. ViZDoom (ZDoom) keeps the same door speeds and
# waits for these numbers; a manual door used with a tag of 0 is the normal case in both engines.
_DOORS = [
    _row(1, "DR", BACK, DOOR, OPEN_WAIT_CLOSE, 2, DOOR_WAIT, monsters=True),
    _row(2, "W1", TAGGED, DOOR, OPEN, 2),
    _row(3, "W1", TAGGED, DOOR, CLOSE, 2),
    _row(4, "W1", TAGGED, DOOR, OPEN_WAIT_CLOSE, 2, DOOR_WAIT, monsters=True),
    _row(16, "W1", TAGGED, DOOR, CLOSE_WAIT_OPEN, 2, CLOSE_WAIT),
    _row(26, "DR", BACK, DOOR, OPEN_WAIT_CLOSE, 2, DOOR_WAIT, key="blue"),
    _row(27, "DR", BACK, DOOR, OPEN_WAIT_CLOSE, 2, DOOR_WAIT, key="yellow"),
    _row(28, "DR", BACK, DOOR, OPEN_WAIT_CLOSE, 2, DOOR_WAIT, key="red"),
    _row(29, "S1", TAGGED, DOOR, OPEN_WAIT_CLOSE, 2, DOOR_WAIT),
    _row(31, "D1", BACK, DOOR, OPEN, 2),
    _row(32, "D1", BACK, DOOR, OPEN, 2, key="blue"),
    _row(33, "D1", BACK, DOOR, OPEN, 2, key="red"),
    _row(34, "D1", BACK, DOOR, OPEN, 2, key="yellow"),
    _row(42, "SR", TAGGED, DOOR, CLOSE, 2),
    _row(46, "GR", TAGGED, DOOR, OPEN, 2, monsters=True),
    _row(50, "S1", TAGGED, DOOR, CLOSE, 2),
    _row(61, "SR", TAGGED, DOOR, OPEN, 2),
    _row(63, "SR", TAGGED, DOOR, OPEN_WAIT_CLOSE, 2, DOOR_WAIT),
    _row(75, "WR", TAGGED, DOOR, CLOSE, 2),
    _row(76, "WR", TAGGED, DOOR, CLOSE_WAIT_OPEN, 2, CLOSE_WAIT),
    _row(86, "WR", TAGGED, DOOR, OPEN, 2),
    _row(90, "WR", TAGGED, DOOR, OPEN_WAIT_CLOSE, 2, DOOR_WAIT),
    _row(99, "SR", TAGGED, DOOR, OPEN, 8, key="blue"),
    _row(103, "S1", TAGGED, DOOR, OPEN, 2),
    _row(105, "WR", TAGGED, DOOR, OPEN_WAIT_CLOSE, 8, DOOR_WAIT),
    _row(106, "WR", TAGGED, DOOR, OPEN, 8),
    _row(107, "WR", TAGGED, DOOR, CLOSE, 8),
    _row(108, "W1", TAGGED, DOOR, OPEN_WAIT_CLOSE, 8, DOOR_WAIT),
    _row(109, "W1", TAGGED, DOOR, OPEN, 8),
    _row(110, "W1", TAGGED, DOOR, CLOSE, 8),
    _row(111, "S1", TAGGED, DOOR, OPEN_WAIT_CLOSE, 8, DOOR_WAIT),
    _row(112, "S1", TAGGED, DOOR, OPEN, 8),
    _row(113, "S1", TAGGED, DOOR, CLOSE, 8),
    _row(114, "SR", TAGGED, DOOR, OPEN_WAIT_CLOSE, 8, DOOR_WAIT),
    _row(115, "SR", TAGGED, DOOR, OPEN, 8),
    _row(116, "SR", TAGGED, DOOR, CLOSE, 8),
    _row(117, "DR", BACK, DOOR, OPEN_WAIT_CLOSE, 8, DOOR_WAIT),
    _row(118, "D1", BACK, DOOR, OPEN, 8),
    _row(133, "S1", TAGGED, DOOR, OPEN, 8, key="blue"),
    _row(134, "SR", TAGGED, DOOR, OPEN, 8, key="red"),
    _row(135, "S1", TAGGED, DOOR, OPEN, 8, key="red"),
    _row(136, "SR", TAGGED, DOOR, OPEN, 8, key="yellow"),
    _row(137, "S1", TAGGED, DOOR, OPEN, 8, key="yellow"),
]

# Lifts: down to LNF, wait 105 tics, back to the start height; perpetual platforms run between
# LNF and HNF until stopped.
_LIFTS = [
    _row(10, "W1", TAGGED, LIFT, "", 4, LIFT_WAIT, monsters=True),
    _row(21, "S1", TAGGED, LIFT, "", 4, LIFT_WAIT),
    _row(53, "W1", TAGGED, PLATFORM, "", 1, LIFT_WAIT),
    _row(54, "W1", TAGGED, STOP, "platform"),
    _row(62, "SR", TAGGED, LIFT, "", 4, LIFT_WAIT),
    _row(87, "WR", TAGGED, PLATFORM, "", 1, LIFT_WAIT),
    _row(88, "WR", TAGGED, LIFT, "", 4, LIFT_WAIT, monsters=True),
    _row(89, "WR", TAGGED, STOP, "platform"),
    _row(120, "WR", TAGGED, LIFT, "", 8, LIFT_WAIT),
    _row(121, "W1", TAGGED, LIFT, "", 8, LIFT_WAIT),
    _row(122, "S1", TAGGED, LIFT, "", 8, LIFT_WAIT),
    _row(123, "SR", TAGGED, LIFT, "", 8, LIFT_WAIT),
]

# Floors. The "texture" rows also take a floor texture (and some a sector special) from another
# sector; that matters for damage floors, not for the way through. SLT (30, 96) needs the wall
# textures' heights, which the planner does not read: it plans them as rising to NHF.
_FLOORS = [
    _row(5, "W1", TAGGED, FLOOR, "LNC", 1),
    _row(14, "S1", TAGGED, FLOOR, "+32", 0.5, changes_texture=True),
    _row(15, "S1", TAGGED, FLOOR, "+24", 0.5, changes_texture=True),
    _row(18, "S1", TAGGED, FLOOR, "NHF", 1),
    _row(19, "W1", TAGGED, FLOOR, "HNF", 1),
    _row(20, "S1", TAGGED, FLOOR, "NHF", 0.5, changes_texture=True),
    _row(22, "W1", TAGGED, FLOOR, "NHF", 0.5, changes_texture=True),
    _row(23, "S1", TAGGED, FLOOR, "LNF", 1),
    _row(24, "G1", TAGGED, FLOOR, "LNC", 1),
    _row(30, "W1", TAGGED, FLOOR, "SLT", 1),
    _row(36, "W1", TAGGED, FLOOR, "HNF+8", 4),
    _row(37, "W1", TAGGED, FLOOR, "LNF", 1, changes_texture=True),
    _row(38, "W1", TAGGED, FLOOR, "LNF", 1),
    _row(45, "SR", TAGGED, FLOOR, "HNF", 1),
    _row(47, "G1", TAGGED, FLOOR, "NHF", 0.5, changes_texture=True),
    _row(55, "S1", TAGGED, FLOOR, "LNC-8", 1, crushes=True),
    _row(56, "W1", TAGGED, FLOOR, "LNC-8", 1, crushes=True),
    _row(58, "W1", TAGGED, FLOOR, "+24", 1),
    _row(59, "W1", TAGGED, FLOOR, "+24", 1, changes_texture=True),
    _row(60, "SR", TAGGED, FLOOR, "LNF", 1),
    _row(64, "SR", TAGGED, FLOOR, "LNC", 1),
    _row(65, "SR", TAGGED, FLOOR, "LNC-8", 1, crushes=True),
    _row(66, "SR", TAGGED, FLOOR, "+24", 0.5, changes_texture=True),
    _row(67, "SR", TAGGED, FLOOR, "+32", 0.5, changes_texture=True),
    _row(68, "SR", TAGGED, FLOOR, "NHF", 0.5, changes_texture=True),
    _row(69, "SR", TAGGED, FLOOR, "NHF", 1),
    _row(70, "SR", TAGGED, FLOOR, "HNF+8", 4),
    _row(71, "S1", TAGGED, FLOOR, "HNF+8", 4),
    _row(82, "WR", TAGGED, FLOOR, "LNF", 1),
    _row(83, "WR", TAGGED, FLOOR, "HNF", 1),
    _row(84, "WR", TAGGED, FLOOR, "LNF", 1, changes_texture=True),
    _row(91, "WR", TAGGED, FLOOR, "LNC", 1),
    _row(92, "WR", TAGGED, FLOOR, "+24", 1),
    _row(93, "WR", TAGGED, FLOOR, "+24", 1, changes_texture=True),
    _row(94, "WR", TAGGED, FLOOR, "LNC-8", 1, crushes=True),
    _row(95, "WR", TAGGED, FLOOR, "NHF", 0.5, changes_texture=True),
    _row(96, "WR", TAGGED, FLOOR, "SLT", 1),
    _row(98, "WR", TAGGED, FLOOR, "HNF+8", 4),
    _row(101, "S1", TAGGED, FLOOR, "LNC", 1),
    _row(102, "S1", TAGGED, FLOOR, "HNF", 1),
    _row(119, "W1", TAGGED, FLOOR, "NHF", 1),
    _row(128, "WR", TAGGED, FLOOR, "NHF", 1),
    _row(129, "WR", TAGGED, FLOOR, "NHF", 4),
    _row(130, "W1", TAGGED, FLOOR, "NHF", 4),
    _row(131, "S1", TAGGED, FLOOR, "NHF", 4),
    _row(132, "SR", TAGGED, FLOOR, "NHF", 4),
    _row(140, "S1", TAGGED, FLOOR, "+512", 1),
    _row(9, "S1", TAGGED, DONUT, "", 0.5),
]

# Ceilings and crushers. Note on 40: vanilla starts the ceiling mover and then asks for a floor
# mover on the same sectors, which a busy sector refuses, so only the ceiling rises; ZDoom's
# translation may move both (the planner plans the ceiling rise alone, as vanilla does).
_CEILINGS = [
    _row(40, "W1", TAGGED, CEILING, "HNC", 1),
    _row(41, "S1", TAGGED, CEILING, "floor", 1),
    _row(43, "SR", TAGGED, CEILING, "floor", 1),
    _row(44, "W1", TAGGED, CEILING, "floor+8", 1, crushes=True),
    _row(72, "WR", TAGGED, CEILING, "floor+8", 1, crushes=True),
    _row(6, "W1", TAGGED, CRUSHER, "cycle", 2, crushes=True),
    _row(25, "W1", TAGGED, CRUSHER, "cycle", 1, crushes=True),
    _row(49, "S1", TAGGED, CRUSHER, "cycle", 1, crushes=True),
    _row(73, "WR", TAGGED, CRUSHER, "cycle", 1, crushes=True),
    _row(77, "WR", TAGGED, CRUSHER, "cycle", 2, crushes=True),
    _row(141, "W1", TAGGED, CRUSHER, "cycle", 1, crushes=True),
    _row(57, "W1", TAGGED, STOP, "crusher"),
    _row(74, "WR", TAGGED, STOP, "crusher"),
]

# Stairs: from each tagged sector, step by step across lines whose front faces the current step
# and whose back sector has the same floor texture; each step 8 (or 16) above the one before.
_STAIRS = [
    _row(7, "S1", TAGGED, STAIRS, "8", 0.25),
    _row(8, "W1", TAGGED, STAIRS, "8", 0.25),
    _row(100, "W1", TAGGED, STAIRS, "16", 4),
    _row(127, "S1", TAGGED, STAIRS, "16", 4),
]

# Teleporters (to the teleport-destination thing in the first tagged sector that holds one) and
# exits. Where an exit leads is the game's business (ViZDoom reads it from its MAPINFO).
_MOVES = [
    _row(39, "W1", TAGGED, TELEPORT, "all", monsters=True),
    _row(97, "WR", TAGGED, TELEPORT, "all", monsters=True),
    _row(125, "W1", TAGGED, TELEPORT, "monsters", monsters=True),
    _row(126, "WR", TAGGED, TELEPORT, "monsters", monsters=True),
    _row(11, "S1", NOTHING, EXIT, "normal"),
    _row(51, "S1", NOTHING, EXIT, "secret"),
    _row(52, "W1", NOTHING, EXIT, "normal"),
    _row(124, "W1", NOTHING, EXIT, "secret"),
]

# Lights (no effect on the way) and the rest.
_OTHER = [
    *(_row(n, "W1", TAGGED, LIGHT) for n in (12, 13, 17, 35, 104)),
    *(_row(n, "WR", TAGGED, LIGHT) for n in (79, 80, 81)),
    *(_row(n, "SR", TAGGED, LIGHT) for n in (138, 139)),
    _row(48, "-", NOTHING, SCROLL),
    _row(78, "-", NOTHING, NO_ACTION),
    _row(85, "-", NOTHING, NO_ACTION),
]

SPECIALS: dict[int, Special] = {row.number: row for row in
                                (*_DOORS, *_LIFTS, *_FLOORS, *_CEILINGS, *_STAIRS, *_MOVES, *_OTHER)}

# Key things by editor number: the card and the skull of a colour open the same locks.
KEY_THINGS = {5: "blue", 40: "blue", 6: "yellow", 39: "yellow", 13: "red", 38: "red"}
TELEPORT_DESTINATION = 14
# The bosses whose death ends a map that has no exit line (Doom's E2M8 and E3M8: the engine's
# boss-death rule, in ViZDoom the map's MAPINFO special), by editor number.
LEVEL_ENDING_BOSSES = {16: "Cyberdemon", 7: "Spider Mastermind"}


def special(number: int) -> Special | None:
    """The special with this number, or None for 0 and for numbers the vanilla engines lack."""
    return SPECIALS.get(int(number))
