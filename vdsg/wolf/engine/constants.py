"""Wolfenstein 3D's numbers: units, speeds, map codes, hit points (WL_DEF.H, WL_ACT1/2.C, WL_AGENT.C).

Every value here is a fact of the 1992 v1.4 source (see docs/wolf.md); the
rest of the package names these constants instead of writing numbers. Positions are 16.16 fixed
point "global units" (one tile = TILEGLOBAL), map y grows south, angles are integer degrees
counter-clockwise from east.
"""

from __future__ import annotations

# --- time and space ---------------------------------------------------------------------------
TICS_PER_SECOND = 70
MAPSIZE = 64
TILESHIFT = 16
TILEGLOBAL = 1 << TILESHIFT
UNSIGNEDSHIFT = 8  # positions >> 8 give the 1/256-tile units of CheckLine
MINDIST = 0x5800  # player half-width; nearest a wall may be drawn
PLAYERSIZE = MINDIST
MINACTORDIST = 0x10000  # player centre to a shootable actor centre, per axis
ANGLES = 360
FOCALLENGTH = 0x5700  # the eye sits this far behind the player's centre
ACTORSIZE = 0x4000  # sprite fudge toward the viewer (actors)
STATICSIZE = 0x2000  # same for statics
MINSIGHT = 0x18000  # closer than this on both axes, an actor notices regardless of facing

# --- player movement (WL_PLAY.C, WL_AGENT.C) --------------------------------------------------
BASEMOVE = 35
RUNMOVE = 70
CONTROL_LIMIT = 100  # |controlx|, |controly| <= 100 * tics
MOVESCALE = 150
BACKMOVESCALE = 100
ANGLESCALE = 20
RUNSPEED = 6000  # thrustspeed at or above this counts as running for enemy aim
THRUST_CAP = MINDIST * 2 - 1  # 0xAFFF per Thrust call

# --- doors (WL_ACT1.C) ------------------------------------------------------------------------
DOOR_STEP = 1 << 10  # door position change per tic
DOOR_OPEN_MAX = 0xFFFF
OPENTICS = 300
MAXDOORS = 64

# door actions
DR_OPEN, DR_CLOSED, DR_OPENING, DR_CLOSING = 0, 1, 2, 3
DOOR_STATE_NAMES = {DR_OPEN: "open", DR_CLOSED: "closed", DR_OPENING: "opening", DR_CLOSING: "closing"}

# door locks
LOCK_NONE, LOCK_GOLD, LOCK_SILVER, LOCK_3, LOCK_4, LOCK_ELEVATOR = 0, 1, 2, 3, 4, 5
LOCK_NAMES = {0: "none", 1: "gold", 2: "silver", 3: "key3", 4: "key4", 5: "elevator"}
KEY_NAMES = ("gold", "silver", "key3", "key4")  # key bit i opens lock i+1

# --- plane codes ------------------------------------------------------------------------------
FIRST_DOOR_CODE = 90
LAST_DOOR_CODE = 101
AMBUSHTILE = 106
AREATILE = 107  # first floor code; area = code - AREATILE
ALTELEVATORTILE = 107
NUMAREAS = 37
ELEVATORTILE = 21  # plane-0 wall code of the switch; becomes 22 when thrown
MAX_WALL_CODE = 63

PLAYER_START_CODES = {19: 90, 20: 0, 21: 270, 22: 180}  # plane-1 code -> initial angle
ICONARROWS = 90  # plane-1 90..97 turn patrols: east, NE, north, NW, west, SW, south, SE
PUSHABLETILE = 98
EXITTILE = 99
DEAD_GUARD_CODE = 124
FIRST_STATIC_CODE = 23

# --- pickups (WL_AGENT.C GetBonus) -------------------------------------------------------------
MAX_HEALTH = 100
MAX_AMMO = 99
MAX_LIVES = 9
STARTAMMO = 8
START_LIVES = 3
EXTRAPOINTS = 40000

# --- weapons -----------------------------------------------------------------------------------
WP_KNIFE, WP_PISTOL, WP_MACHINEGUN, WP_CHAINGUN = 0, 1, 2, 3
ATTACK_FRAME_TICS = 6
KNIFE_REACH = 0x18000

# --- directions (WL_DEF.H dirtype) ---------------------------------------------------------------
EAST, NORTHEAST, NORTH, NORTHWEST, WEST, SOUTHWEST, SOUTH, SOUTHEAST, NODIR = range(9)
OPPOSITE = (WEST, SOUTHWEST, SOUTH, SOUTHEAST, EAST, NORTHEAST, NORTH, NORTHWEST, NODIR)
DIR_ANGLE = (0, 45, 90, 135, 180, 225, 270, 315, 360)
# unit step of each direction in map axes (y grows south)
DIR_STEP = ((1, 0), (1, -1), (0, -1), (-1, -1), (-1, 0), (-1, 1), (0, 1), (1, 1), (0, 0))

# controldir_t used by USE and pushwalls
DI_NORTH, DI_EAST, DI_SOUTH, DI_WEST = 0, 1, 2, 3
DI_STEP = ((0, -1), (1, 0), (0, 1), (-1, 0))

# --- actor flags (WL_DEF.H) ------------------------------------------------------------------------
FL_SHOOTABLE = 1
FL_BONUS = 2
FL_NEVERMARK = 4
FL_VISABLE = 8
FL_ATTACKMODE = 16
FL_FIRSTATTACK = 32
FL_AMBUSH = 64
FL_NONMARK = 128

# --- enemies ---------------------------------------------------------------------------------------
SPDPATROL = 512
SPDDOG = 1500

GUARD, OFFICER, SS, DOG, MUTANT, HANS, GRETEL, DEAD_GUARD = (
    "guard", "officer", "ss", "dog", "mutant", "hans", "gretel", "dead guard")

# starthitpoints[difficulty] for the kinds this engine runs (WL_ACT2.C)
START_HITPOINTS = {
    GUARD: (25, 25, 25, 25),
    OFFICER: (50, 50, 50, 50),
    SS: (100, 100, 100, 100),
    DOG: (1, 1, 1, 1),
    MUTANT: (45, 55, 55, 65),
    HANS: (850, 950, 1050, 1200),
    GRETEL: (850, 950, 1050, 1200),
}
KILL_POINTS = {GUARD: 100, OFFICER: 400, SS: 500, DOG: 200, MUTANT: 700, HANS: 5000, GRETEL: 5000}
CHASE_SPEED_FACTOR = {GUARD: 3, OFFICER: 5, SS: 4, DOG: 2, MUTANT: 3, HANS: 3, GRETEL: 3}

# plane-1 enemy codes: (kind, standing?, first code of the "all skills" group); harder tiers add 36
# (mutants 18) and spawn only at difficulty >= 2 (medium) and 3 (hard).
ENEMY_CODE_GROUPS = (
    (GUARD, True, 108), (GUARD, False, 112),
    (OFFICER, True, 116), (OFFICER, False, 120),
    (SS, True, 126), (SS, False, 130),
    (DOG, True, 134), (DOG, False, 138),
)
MUTANT_CODE_GROUPS = ((MUTANT, True, 216), (MUTANT, False, 220))
BOSS_CODES = {214: (HANS, SOUTH), 197: (GRETEL, NORTH)}
# bosses and ghosts this engine does not run (they use projectiles or special motion code)
UNSUPPORTED_ENEMY_CODES = {196: "schabbs", 160: "fake hitler", 178: "mecha hitler", 215: "giftmacher",
                           179: "fettgesicht", 224: "blinky", 225: "clyde", 226: "pinky", 227: "inky"}

DIFFICULTY_NAMES = ("baby", "easy", "medium", "hard")


def enemy_code_table() -> dict[int, tuple[str, bool, int, int]]:
    """plane-1 code -> (kind, standing, direction 0..3 = E,N,W,S, minimum difficulty)."""
    table: dict[int, tuple[str, bool, int, int]] = {}
    for groups, step in ((ENEMY_CODE_GROUPS, 36), (MUTANT_CODE_GROUPS, 18)):
        for kind, standing, first in groups:
            for tier, min_skill in enumerate((0, 2, 3)):
                for d in range(4):
                    table[first + tier * step + d] = (kind, standing, d, min_skill)
    return table


ENEMY_CODES = enemy_code_table()
