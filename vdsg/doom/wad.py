"""Reading a DOOM-format map out of an IWAD and optional PWADs (with omgifol) into plain records.

Only the map lumps are read (THINGS, LINEDEFS, SIDEDEFS, VERTEXES, SECTORS; or, for a UDMF map,
its TEXTMAP, read by vdsg/doom/udmf.py into the same records), never the graphics,
so loading a map costs a few milliseconds. The records are plain frozen dataclasses with
coordinates in map units; nothing downstream touches omgifol. As in the engine, a map found in a
later WAD replaces the whole map of an earlier one.
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from typing import Sequence

import numpy as np
import omg

from vdsg.errors import WadError

MAP_NAME = re.compile(r"^(E\dM\d|MAP\d\d)$")
MAP_LUMPS = ("THINGS", "LINEDEFS", "SIDEDEFS", "VERTEXES", "SEGS", "SSECTORS", "NODES",
             "SECTORS", "REJECT", "BLOCKMAP", "BEHAVIOR")
NO_SIDE = 0xFFFF

# Linedef flag bits (the vanilla format).
LINE_IMPASSABLE = 0x0001
LINE_BLOCK_MONSTERS = 0x0002
LINE_TWO_SIDED = 0x0004

# Thing flag bits.
THING_EASY = 0x0001
THING_MEDIUM = 0x0002
THING_HARD = 0x0004
THING_DEAF = 0x0008
THING_MULTIPLAYER = 0x0010
DEATHMATCH_START = 11  # the editor number of a deathmatch start


@dataclass(frozen=True)
class Linedef:
    """One line: endpoints in the WAD's v1→v2 order, its flags, its special and tag, its sectors.

    The front side is the right-hand side walking from v1 to v2; `front`/`back` are sector
    indices, None when that side has no sidedef.
    """

    index: int
    v1: tuple[float, float]
    v2: tuple[float, float]
    flags: int
    special: int
    tag: int
    front: int | None
    back: int | None

    @property
    def impassable(self) -> bool:
        return bool(self.flags & LINE_IMPASSABLE)

    @property
    def blocks_monsters(self) -> bool:
        return bool(self.flags & LINE_BLOCK_MONSTERS)

    @property
    def two_sided(self) -> bool:
        """Both sides have a sector (the geometric fact; the WAD flag bit can disagree)."""
        return self.front is not None and self.back is not None

    @property
    def midpoint(self) -> tuple[float, float]:
        return ((self.v1[0] + self.v2[0]) / 2.0, (self.v1[1] + self.v2[1]) / 2.0)


@dataclass(frozen=True)
class Sector:
    """One sector as the WAD defines it: heights at map start, special and tag."""

    index: int
    floor: float
    ceiling: float
    special: int
    tag: int
    floor_texture: str = ""  # the flat's name (stairs follow sectors with the same one)


@dataclass(frozen=True)
class Thing:
    """One placed thing: editor number, position, angle in degrees CCW from east, flags."""

    index: int
    type: int
    x: float
    y: float
    angle_deg: float
    flags: int

    @property
    def multiplayer_only(self) -> bool:
        return bool(self.flags & THING_MULTIPLAYER)

    def present_at(self, skill: int) -> bool:
        """Whether a single-player game at `skill` (1..5) spawns this thing (the vanilla rule)."""
        if self.multiplayer_only:
            return False
        if skill <= 2:
            return bool(self.flags & THING_EASY)
        if skill == 3:
            return bool(self.flags & THING_MEDIUM)
        return bool(self.flags & THING_HARD)


@dataclass(frozen=True)
class DoomMap:
    """A whole map: the records above plus where it came from."""

    name: str
    source: str
    vertices: tuple[tuple[float, float], ...]
    linedefs: tuple[Linedef, ...]
    sectors: tuple[Sector, ...]
    things: tuple[Thing, ...]

    def player_start(self, player: int = 1) -> Thing:
        """The start of player 1..4 (thing types 1..4)."""
        for thing in self.things:
            if thing.type == player:
                return thing
        raise WadError(f"map `{self.name}` in `{self.source}` has no start for player {player}")

    def spawn_start(self) -> Thing:
        """Where a single player starts: player 1's start, or on a map with only deathmatch starts
        (thing type 11, as ViZDoom's duel and competition maps are) the first of those."""
        for thing in self.things:
            if thing.type == 1:
                return thing
        for thing in self.things:
            if thing.type == DEATHMATCH_START:
                return thing
        raise WadError(f"map `{self.name}` in `{self.source}` has no start for player 1 and no deathmatch start")

    def sector_neighbours(self) -> dict[int, set[int]]:
        """Each sector's neighbours: the sectors across its two-sided lines."""
        neighbours: dict[int, set[int]] = {s.index: set() for s in self.sectors}
        for line in self.linedefs:
            if line.two_sided and line.front != line.back:
                neighbours[line.front].add(line.back)
                neighbours[line.back].add(line.front)
        return neighbours

    def sectors_by_tag(self) -> dict[int, list[int]]:
        """The sectors of each tag (tag 0 too), in sector order."""
        by_tag: dict[int, list[int]] = {}
        for sector in self.sectors:
            by_tag.setdefault(sector.tag, []).append(sector.index)
        return by_tag

    def segments(self) -> np.ndarray:
        """All linedefs as an (N, 4) float array x1, y1, x2, y2, in linedef order."""
        return np.array([(*ln.v1, *ln.v2) for ln in self.linedefs], dtype=np.float64).reshape(-1, 4)

    def bounds(self) -> tuple[float, float, float, float]:
        """(min x, min y, max x, max y) over the vertices that linedefs use."""
        seg = self.segments()
        xs = np.concatenate([seg[:, 0], seg[:, 2]])
        ys = np.concatenate([seg[:, 1], seg[:, 3]])
        return float(xs.min()), float(ys.min()), float(xs.max()), float(ys.max())


def normalise_map_name(map_name: str) -> str:
    """`e1m1` → `E1M1`; anything not E#M# / MAP## is refused."""
    name = str(map_name).strip().upper()
    if not MAP_NAME.match(name):
        raise WadError(f"`{map_name}` is not a map name (expected E1M1 or MAP01 style)")
    return name


def load_map(iwad: str, map_name: str, pwads: Sequence[str] = ()) -> DoomMap:
    """Read `map_name` from the last of `iwad`, *pwads that contains it.

    Raises WadError naming the file (missing, not a WAD, unreadable) or the map (absent from every
    file, or in a format this reader does not take).
    """
    name = normalise_map_name(map_name)
    paths = [str(iwad), *(str(p) for p in pwads)]
    for path in reversed(paths):
        lumps = _map_lumps(path, name)
        if lumps is not None and "TEXTMAP" in lumps:
            from vdsg.doom.udmf import build_udmf_map

            return build_udmf_map(name, path, lumps["TEXTMAP"].data.decode("latin-1"))
        if lumps is not None:
            return _build_map(name, path, lumps)
    where = ", ".join(f"`{p}`" for p in paths)
    raise WadError(f"map `{name}` is not in {where}")


def map_names(path: str) -> list[str]:
    """The maps a WAD holds, classic and UDMF alike, in file order (a repeated name once).

    A map is a name of the E1M1 or MAP01 style followed by its first lump (THINGS for a classic
    map, TEXTMAP for a UDMF one). Only the WAD's directory is read.
    """
    wad = _open_wad(str(path))
    try:
        names = [entry.name.upper() for entry in wad.entries]
    finally:
        wad.basefile.close()
        wad.basefile = None
    found: list[str] = []
    for here, after in zip(names, names[1:]):
        if MAP_NAME.match(here) and after in ("THINGS", "TEXTMAP") and here not in found:
            found.append(here)
    return found


def _open_wad(path: str) -> omg.WadIO:
    # WadIO would create an empty WAD at a path that does not exist, so existence is checked first.
    if not os.path.isfile(path):
        raise WadError(f"wad file `{path}` does not exist")
    try:
        return omg.WadIO(path)
    except (OSError, ValueError, EOFError) as exc:
        raise WadError(f"`{path}` is not a wad file ({_first_line(exc)})") from exc
    except Exception as exc:  # ctypes/struct failures on a truncated header
        raise WadError(f"`{path}` is not a wad file ({_first_line(exc)})") from exc


def _map_lumps(path: str, name: str) -> dict[str, omg.Lump] | None:
    """The map's lumps from one file, or None when the file has no such map."""
    wad = _open_wad(path)
    try:
        names = [entry.name.upper() for entry in wad.entries]
        if name not in names:
            return None
        start = len(names) - 1 - names[::-1].index(name)  # the last marker of that name wins
        if start + 1 < len(names) and names[start + 1] == "TEXTMAP":
            return {"TEXTMAP": omg.Lump(wad.read(start + 1))}
        lumps: dict[str, omg.Lump] = {"_HEADER_": omg.Lump(wad.read(start))}
        for index in range(start + 1, len(names)):
            if names[index] not in MAP_LUMPS or names[index] in lumps:
                break
            lumps[names[index]] = omg.Lump(wad.read(index))
        return lumps
    except OSError as exc:
        raise WadError(f"`{path}` could not be read ({_first_line(exc)})") from exc
    finally:
        wad.basefile.close()
        wad.basefile = None


def _build_map(name: str, path: str, lumps: dict[str, omg.Lump]) -> DoomMap:
    missing = [lump for lump in ("THINGS", "LINEDEFS", "SIDEDEFS", "VERTEXES", "SECTORS")
               if lump not in lumps]
    if missing:
        raise WadError(f"map `{name}` in `{path}` lacks the {', '.join(missing)} lump")
    if "BEHAVIOR" in lumps:
        raise WadError(f"map `{name}` in `{path}` is in hexen format, which is not supported")
    try:
        editor = omg.MapEditor(lumps)
    except Exception as exc:  # omgifol raises ValueError or struct/ctypes errors on bad lumps
        raise WadError(f"map `{name}` in `{path}` is corrupt ({_first_line(exc)})") from exc
    vertices = tuple((float(v.x), float(v.y)) for v in editor.vertexes)
    sector_of_side = [int(side.sector) for side in editor.sidedefs]
    linedefs = tuple(_linedef(i, ln, vertices, sector_of_side, name, path)
                     for i, ln in enumerate(editor.linedefs))
    sectors = tuple(Sector(i, float(s.z_floor), float(s.z_ceil), int(s.type), int(s.tag),
                           _flat_name(s.tx_floor))
                    for i, s in enumerate(editor.sectors))
    things = tuple(Thing(i, int(t.type), float(t.x), float(t.y), float(t.angle), int(t.flags))
                   for i, t in enumerate(editor.things))
    return DoomMap(name, path, vertices, linedefs, sectors, things)


def _linedef(index, line, vertices, sector_of_side, name, path) -> Linedef:
    try:
        v1, v2 = vertices[line.vx_a], vertices[line.vx_b]
        front = None if line.front == NO_SIDE else sector_of_side[line.front]
        back = None if line.back == NO_SIDE else sector_of_side[line.back]
    except IndexError as exc:
        raise WadError(f"map `{name}` in `{path}` is corrupt (linedef {index} points nowhere)") from exc
    return Linedef(index, v1, v2, int(line.flags), int(line.action), int(line.tag), front, back)


def _flat_name(raw) -> str:
    text = raw.decode("latin-1") if isinstance(raw, bytes) else str(raw)
    return text.split("\0", 1)[0].strip().upper()


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return text[0].lower().rstrip(".") if text else type(exc).__name__.lower()
