"""A small UDMF writer for the tests: a DoomMap as TEXTMAP text, and a PWAD holding it.

It writes what the classic format holds in the words UDMF uses for it, in either of two
namespaces: `doom` (DOOM's special numbers, the tag in arg0) or `zdoom` (Hexen's numbers with
activation flags: DOOM's doors, lifts and exits are written as the Hexen special that means the
same, the way ZDoom translates a classic map; any other special is written as it is in `doom` and
so reads back as untranslated).
"""

from __future__ import annotations

from pathlib import Path

import omg

from vdsg.doom.hexen_specials import (DOOR_LOCKED_RAISE, DOOR_OPEN, DOOR_RAISE, EXIT_NORMAL, EXIT_SECRET,
                                      PLAT_DOWN_WAIT_UP_STAY)
from vdsg.doom.udmf import LINE_FLAG_BITS, LINE_PASSUSE
from vdsg.doom.wad import (THING_DEAF, THING_EASY, THING_HARD, THING_MEDIUM, THING_MULTIPLAYER,
                           DoomMap)

# DOOM special → (Hexen special, args without the tag, activation flags). Speeds: 16 normal, 64 blazing.
_BLUE, _YELLOW, _RED = 130, 131, 129
TO_HEXEN = {
    1: (DOOR_RAISE, (16, 150), ("playeruse", "repeatspecial")),
    31: (DOOR_OPEN, (16,), ("playeruse",)),
    117: (DOOR_RAISE, (64, 150), ("playeruse", "repeatspecial")),
    118: (DOOR_OPEN, (64,), ("playeruse",)),
    26: (DOOR_LOCKED_RAISE, (16, 150, _BLUE), ("playeruse", "repeatspecial")),
    27: (DOOR_LOCKED_RAISE, (16, 150, _YELLOW), ("playeruse", "repeatspecial")),
    28: (DOOR_LOCKED_RAISE, (16, 150, _RED), ("playeruse", "repeatspecial")),
    2: (DOOR_OPEN, (16,), ("playercross",)),
    4: (DOOR_RAISE, (16, 150), ("playercross",)),
    86: (DOOR_OPEN, (16,), ("playercross", "repeatspecial")),
    90: (DOOR_RAISE, (16, 150), ("playercross", "repeatspecial")),
    29: (DOOR_RAISE, (16, 150), ("playeruse",)),
    63: (DOOR_RAISE, (16, 150), ("playeruse", "repeatspecial")),
    103: (DOOR_OPEN, (16,), ("playeruse",)),
    61: (DOOR_OPEN, (16,), ("playeruse", "repeatspecial")),
    46: (DOOR_OPEN, (16,), ("impact", "repeatspecial")),
    10: (PLAT_DOWN_WAIT_UP_STAY, (32, 105), ("playercross",)),
    88: (PLAT_DOWN_WAIT_UP_STAY, (32, 105), ("playercross", "repeatspecial")),
    21: (PLAT_DOWN_WAIT_UP_STAY, (32, 105), ("playeruse",)),
    62: (PLAT_DOWN_WAIT_UP_STAY, (32, 105), ("playeruse", "repeatspecial")),
    11: (EXIT_NORMAL, (), ("playeruse",)),
    51: (EXIT_SECRET, (), ("playeruse",)),
    52: (EXIT_NORMAL, (), ("playercross",)),
    124: (EXIT_SECRET, (), ("playercross",)),
}
EXITS = {11, 51, 52, 124}


def textmap(doom_map: DoomMap, namespace: str = "zdoom") -> str:
    """The map as TEXTMAP text (one sidedef per used side, in linedef order)."""
    out = [f'namespace = "{namespace}";', "// written by the tests' UDMF writer", ""]
    for thing in doom_map.things:
        out += _block("thing", _thing_fields(thing))
    for x, y in doom_map.vertices:
        out += _block("vertex", [("x", _float(x)), ("y", _float(y))])
    index = {v: i for i, v in enumerate(doom_map.vertices)}
    sides: list[int] = []
    for line in doom_map.linedefs:
        fields = [("v1", index[line.v1]), ("v2", index[line.v2])]
        sides.append(line.front)
        fields.append(("sidefront", len(sides) - 1))
        if line.back is not None:
            sides.append(line.back)
            fields.append(("sideback", len(sides) - 1))
        fields += [(key, "true") for key, bit in LINE_FLAG_BITS.items() if line.flags & bit]
        fields += _special_fields(line.special, line.tag, line.flags, namespace)
        out += _block("linedef", fields)
    for sector in sides:
        out += _block("sidedef", [("sector", sector), ("texturemiddle", '"-"')])
    for sector in doom_map.sectors:
        fields = [("heightfloor", int(sector.floor)), ("heightceiling", int(sector.ceiling)),
                  ("texturefloor", f'"{sector.floor_texture or "FLOOR4_8"}"'), ("textureceiling", '"CEIL3_5"')]
        if sector.special:
            fields.append(("special", sector.special))
        if sector.tag:
            fields.append(("id", sector.tag))
        out += _block("sector", fields)
    return "\n".join(out) + "\n"


def write_pwad(doom_map: DoomMap, path: Path, namespace: str = "zdoom", name: str | None = None) -> Path:
    """A PWAD holding the map as its marker, TEXTMAP and ENDMAP (omgifol's WadIO writes the lumps)."""
    wad = omg.WadIO(str(path))
    try:
        wad.insert(name or doom_map.name, b"")
        wad.insert("TEXTMAP", textmap(doom_map, namespace).encode("latin-1"))
        wad.insert("ENDMAP", b"")
        wad.save()
    finally:
        wad.close()
    return Path(path)


def _special_fields(special: int, tag: int, flags: int, namespace: str) -> list[tuple[str, object]]:
    if namespace != "zdoom":
        fields: list[tuple[str, object]] = [("special", special)] if special else []
        if tag:
            fields.append(("arg0", tag))
        if flags & LINE_PASSUSE:
            fields.append(("passuse", "true"))
        return fields
    if not special:
        return [("arg0", tag)] if tag else []
    if special not in TO_HEXEN:
        return [("special", special), ("arg0", tag)]
    hexen, rest, activation = TO_HEXEN[special]
    args = rest if special in EXITS else (tag, *rest)
    fields = [("special", hexen)] + [(f"arg{k}", a) for k, a in enumerate(args) if a]
    return fields + [(flag, "true") for flag in activation]


def _thing_fields(thing) -> list[tuple[str, object]]:
    f = thing.flags
    fields: list[tuple[str, object]] = [("x", _float(thing.x)), ("y", _float(thing.y)),
                                        ("angle", int(thing.angle_deg)), ("type", thing.type)]
    skills = {"skill1": THING_EASY, "skill2": THING_EASY, "skill3": THING_MEDIUM,
              "skill4": THING_HARD, "skill5": THING_HARD}
    fields += [(key, "true") for key, bit in skills.items() if f & bit]
    if f & THING_DEAF:
        fields.append(("ambush", "true"))
    if not f & THING_MULTIPLAYER:
        fields.append(("single", "true"))
    if not f & 0x20:
        fields.append(("dm", "true"))
    if not f & 0x40:
        fields.append(("coop", "true"))
    if f & 0x80:
        fields.append(("friend", "true"))
    return fields


def _block(name: str, fields) -> list[str]:
    return [name, "{", *(f"{key} = {value};" for key, value in fields), "}", ""]


def _float(x: float) -> str:
    return f"{x:.3f}"
