"""The readable text form of a level: a 64x64 character grid and a legend, compiled to MapPlanes.

A file is:

    # comments (anywhere before `map:`)
    name: The Cellar
    legend:
      g: guard stand south          (extra or overriding legend entries, one per line)
    map:
    <64 lines of exactly 64 characters>

Each character stands for a (plane 0, plane 1) pair. Floors carry no area number in the text:
areas are the 4-connected floor regions between walls and doors, numbered in reading order, so
the text says only what a person edits. Legend entries (DEFAULT_LEGEND lists the built-in ones):

    wall N | pushwall N | switch | floor | floor secret (before a secret elevator's switch)
    door vertical|horizontal [gold|silver|elevator]
    player north|east|south|west
    static NAME           (a STATIC_TYPES name with spaces as underscores, e.g. ammo_clip)
    KIND stand|patrol DIR [medium|hard] [ambush]      KIND: guard officer ss dog mutant
    boss hans|gretel | arrow DIR | exit | code P0 P1  (raw plane values; P0 0 means floor)

"Vertical" doors have their slab north-south (walk through east-west), as in WL_GAME.C.
"""

from __future__ import annotations

from dataclasses import dataclass

from vdsg.errors import MapFormatError

from .constants import (
    ALTELEVATORTILE, AMBUSHTILE, AREATILE, ELEVATORTILE, EXITTILE, FIRST_DOOR_CODE, FIRST_STATIC_CODE, ICONARROWS,
    MAPSIZE, MAX_WALL_CODE, NUMAREAS, PUSHABLETILE,
)
from .formats import MapPlanes
from .statinfo import STATIC_TYPES

FLOOR = -1  # plane-0 marker: a floor whose area is computed
AMBUSH_FLOOR = -2

DIRECTIONS = {"east": 0, "north": 1, "west": 2, "south": 3}
ARROW_DIRS = {"east": 0, "northeast": 1, "north": 2, "northwest": 3, "west": 4, "southwest": 5,
              "south": 6, "southeast": 7}
PLAYER_CODES = {"north": 19, "east": 20, "south": 21, "west": 22}
ENEMY_BASES = {"guard": (108, 112), "officer": (116, 120), "ss": (126, 130), "dog": (134, 138),
               "mutant": (216, 220)}
TIER_STEP = {"guard": 36, "officer": 36, "ss": 36, "dog": 36, "mutant": 18}
DOOR_LOCKS = {"": 0, "gold": 1, "silver": 2, "elevator": 5}
BOSS_CODES = {"hans": 214, "gretel": 197}
STATIC_BY_NAME = {}
for _index, _kind in enumerate(STATIC_TYPES):
    STATIC_BY_NAME.setdefault(_kind.name.replace(" ", "_"), FIRST_STATIC_CODE + _index)

DEFAULT_LEGEND = {
    ".": "floor",
    "#": "wall 1", "&": "wall 2", "B": "wall 8", "W": "wall 12", "R": "wall 17", "E": "wall 26",
    "S": "switch", "*": "pushwall 1",
    "|": "door vertical", "-": "door horizontal",
    "[": "door vertical gold", "=": "door horizontal gold",
    "{": "door vertical silver", "~": "door horizontal silver",
    ":": "door vertical elevator", ";": "door horizontal elevator",
    "^": "player north", ">": "player east", "v": "player south", "<": "player west",
    "a": "static ammo_clip", "f": "static food", "h": "static first_aid", "o": "static dog_food",
    "k": "static gold_key", "s": "static silver_key", "m": "static machine_gun", "c": "static chaingun",
    "t": "static cross", "l": "static chalice", "j": "static chest", "w": "static crown",
    "u": "static one_up", "b": "static green_barrel", "L": "static ceiling_light", "T": "static table_and_chairs",
    "A": "static suit_of_armour", "P": "static potted_plant",
    "1": "guard stand east", "2": "guard stand north", "3": "guard stand west", "4": "guard stand south",
    "5": "guard patrol east", "6": "guard patrol north", "7": "guard patrol west", "8": "guard patrol south",
    "X": "exit",
}


@dataclass(frozen=True)
class MapText:
    name: str
    legend: dict[str, str]
    rows: tuple[str, ...]


def _fail(where: str, message: str) -> MapFormatError:
    return MapFormatError(f"{where}: {message}")


def _enemy(words: list[str], where: str) -> tuple[int, int]:
    kind = words[0]
    if len(words) < 3 or words[1] not in ("stand", "patrol") or words[2] not in DIRECTIONS:
        raise _fail(where, f"expected `{kind} stand|patrol east|north|west|south [medium|hard] [ambush]`")
    base = ENEMY_BASES[kind][0 if words[1] == "stand" else 1]
    tier = 0
    ambush = False
    for extra in words[3:]:
        if extra in ("medium", "hard"):
            tier = 1 if extra == "medium" else 2
        elif extra == "ambush":
            ambush = True
        else:
            raise _fail(where, f"unknown enemy option `{extra}`")
    return (AMBUSH_FLOOR if ambush else FLOOR), base + tier * TIER_STEP[kind] + DIRECTIONS[words[2]]


def legend_codes(entry: str, where: str) -> tuple[int, int]:
    """One legend entry to (plane 0, plane 1); plane 0 FLOOR/AMBUSH_FLOOR means a computed area."""
    words = entry.lower().split()
    if not words:
        raise _fail(where, "empty legend entry")
    head, rest = words[0], words[1:]
    try:
        if head == "floor" and not rest:
            return FLOOR, 0
        if head == "floor" and rest == ["secret"]:
            return ALTELEVATORTILE, 0
        if head in ("wall", "pushwall") and len(rest) == 1:
            code = int(rest[0], 0)
            if not 1 <= code <= MAX_WALL_CODE:
                raise _fail(where, f"wall code `{code}` is not in 1..{MAX_WALL_CODE}")
            return code, (PUSHABLETILE if head == "pushwall" else 0)
        if head == "switch" and not rest:
            return ELEVATORTILE, 0
        if head == "door" and rest and rest[0] in ("vertical", "horizontal") and len(rest) <= 2:
            lock = DOOR_LOCKS.get(rest[1] if len(rest) == 2 else "")
            if lock is None:
                raise _fail(where, f"unknown door lock `{rest[1]}`")
            return FIRST_DOOR_CODE + 2 * lock + (0 if rest[0] == "vertical" else 1), 0
        if head == "player" and len(rest) == 1 and rest[0] in PLAYER_CODES:
            return FLOOR, PLAYER_CODES[rest[0]]
        if head == "static" and len(rest) == 1 and rest[0] in STATIC_BY_NAME:
            return FLOOR, STATIC_BY_NAME[rest[0]]
        if head in ENEMY_BASES:
            return _enemy(words, where)
        if head == "boss" and len(rest) == 1 and rest[0] in BOSS_CODES:
            return AMBUSH_FLOOR, BOSS_CODES[rest[0]]
        if head == "arrow" and len(rest) == 1 and rest[0] in ARROW_DIRS:
            return FLOOR, ICONARROWS + ARROW_DIRS[rest[0]]
        if head == "exit" and not rest:
            return FLOOR, EXITTILE
        if head == "code" and len(rest) == 2:
            p0, p1 = int(rest[0], 0), int(rest[1], 0)
            return (FLOOR if p0 == 0 else p0), p1
    except ValueError:
        raise _fail(where, f"bad number in `{entry}`") from None
    raise _fail(where, f"unknown legend entry `{entry}`")


def parse_map_text(text: str, source: str = "map text") -> MapText:
    """Split a text file into name, legend (defaults plus the file's own) and the 64 grid rows."""
    name, legend, rows = None, dict(DEFAULT_LEGEND), []
    section = None
    for number, raw in enumerate(text.splitlines(), start=1):
        where = f"{source} line {number}"
        if section == "map":  # no comments inside the grid: `#` is a wall there
            if raw.strip():
                rows.append((raw.rstrip("\n"), where))
            continue
        line = raw.strip()
        if not line or line.startswith("#"):
            continue
        if line.startswith("name:"):
            name = line[5:].strip()
        elif line == "legend:":
            section = "legend"
        elif line == "map:":
            section = "map"
        elif section == "legend" and len(line) >= 3 and line[1] == ":":
            legend[line[0]] = line[2:].strip()
        else:
            raise _fail(where, f"unexpected line `{line}`")
    if not name:
        raise MapFormatError(f"{source}: no `name:` line")
    if len(rows) != MAPSIZE:
        raise MapFormatError(f"{source}: the map has {len(rows)} rows, not {MAPSIZE}")
    for raw, where in rows:
        if len(raw) != MAPSIZE:
            raise _fail(where, f"row has {len(raw)} characters, not {MAPSIZE}")
    return MapText(name, legend, tuple(raw for raw, _ in rows))


def _assign_areas(plane0: list[int], source: str) -> None:
    """Number the floor regions (4-connected, doors and walls separate them) in reading order.

    Numbering starts at area 1: floor code 107 (area 0) is ALTELEVATORTILE, the floor in front
    of a secret elevator, and is written only where the text asks for `floor secret`.
    """
    area = 1
    for start in range(MAPSIZE * MAPSIZE):
        if plane0[start] != FLOOR:
            continue
        if area >= NUMAREAS:
            raise MapFormatError(f"{source}: more than {NUMAREAS} separate floor areas")
        stack = [start]
        plane0[start] = AREATILE + area
        while stack:
            i = stack.pop()
            y, x = divmod(i, MAPSIZE)
            for nx, ny in ((x + 1, y), (x - 1, y), (x, y + 1), (x, y - 1)):
                j = ny * MAPSIZE + nx
                if 0 <= nx < MAPSIZE and 0 <= ny < MAPSIZE and plane0[j] == FLOOR:
                    plane0[j] = AREATILE + area
                    stack.append(j)
        area += 1
    for i, code in enumerate(plane0):
        if code == AMBUSH_FLOOR:
            plane0[i] = AMBUSHTILE


def compile_map_text(parsed: MapText, source: str = "map text") -> MapPlanes:
    """The grid and legend to planes; the border must be solid so that every ray ends on a wall."""
    codes: dict[str, tuple[int, int]] = {}
    plane0: list[int] = []
    plane1: list[int] = []
    for y, row in enumerate(parsed.rows):
        for x, char in enumerate(row):
            if char not in codes:
                if char not in parsed.legend:
                    raise MapFormatError(f"{source}: character `{char}` at row {y + 1} column {x + 1} has no legend")
                codes[char] = legend_codes(parsed.legend[char], f"{source} legend `{char}`")
            p0, p1 = codes[char]
            border = x in (0, MAPSIZE - 1) or y in (0, MAPSIZE - 1)
            if border and not 1 <= p0 <= MAX_WALL_CODE:
                raise MapFormatError(f"{source}: the map edge at row {y + 1} column {x + 1} is not a wall")
            plane0.append(p0)
            plane1.append(p1)
    _assign_areas(plane0, source)
    return MapPlanes(parsed.name, tuple(plane0), tuple(plane1))


def map_from_text(text: str, source: str = "map text") -> MapPlanes:
    return compile_map_text(parse_map_text(text, source), source)
