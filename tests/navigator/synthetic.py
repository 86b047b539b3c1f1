"""Small DOOM maps built in code from axis-aligned rectangular sectors, for the navigator's tests.

Rooms that share an edge become two-sided lines; an edge with nothing on the other side becomes a
one-sided (impassable) wall, as in Freedoom. A special is put on an edge by giving its endpoints
and the room its front side must face; every piece of the edge between them carries it.
"""

from __future__ import annotations

from dataclasses import dataclass

from vdsg.doom.wad import LINE_IMPASSABLE, LINE_TWO_SIDED, DoomMap, Linedef, Sector, Thing

ALL_SKILLS = 0x0007


@dataclass(frozen=True)
class Room:
    x0: float
    y0: float
    x1: float
    y1: float
    floor: float = 0.0
    ceiling: float = 128.0
    tag: int = 0
    special: int = 0  # the sector's special (5: a floor that hurts 10 a beat)

    def contains(self, x: float, y: float) -> bool:
        return self.x0 < x < self.x1 and self.y0 < y < self.y1


@dataclass(frozen=True)
class Special:
    """A line special on the edge (x1, y1)–(x2, y2), with its front side facing room `front`."""

    x1: float
    y1: float
    x2: float
    y2: float
    special: int
    tag: int = 0
    front: int | None = None


def build_map(rooms: list[Room], specials: tuple[Special, ...] = (), things: tuple = (),
              start: tuple[float, float] = (0.0, 0.0), name: str = "MAP01") -> DoomMap:
    """A DoomMap from rooms, specials on their edges, and things (type, x, y) plus a player start."""
    xs = sorted({v for r in rooms for v in (r.x0, r.x1)} | {v for sp in specials for v in (sp.x1, sp.x2)})
    ys = sorted({v for r in rooms for v in (r.y0, r.y1)} | {v for sp in specials for v in (sp.y1, sp.y2)})
    segments: set[tuple[float, float, float, float]] = set()
    for r in rooms:
        for y in (r.y0, r.y1):
            cuts = [x for x in xs if r.x0 <= x <= r.x1]
            segments |= {(a, y, b, y) for a, b in zip(cuts, cuts[1:])}
        for x in (r.x0, r.x1):
            cuts = [y for y in ys if r.y0 <= y <= r.y1]
            segments |= {(x, a, x, b) for a, b in zip(cuts, cuts[1:])}
    linedefs = []
    for seg in sorted(segments):
        line = _line(len(linedefs), seg, rooms, specials)
        if line is not None:
            linedefs.append(line)
    sectors = tuple(Sector(i, r.floor, r.ceiling, r.special, r.tag) for i, r in enumerate(rooms))
    placed = [Thing(0, 1, start[0], start[1], 0.0, ALL_SKILLS)]
    placed += [Thing(i + 1, t, x, y, 0.0, ALL_SKILLS) for i, (t, x, y) in enumerate(things)]
    vertices = tuple(sorted({ln.v1 for ln in linedefs} | {ln.v2 for ln in linedefs}))
    return DoomMap(name, "<synthetic>", vertices, tuple(linedefs), sectors, tuple(placed))


def _room_at(rooms: list[Room], x: float, y: float) -> int | None:
    for i, r in enumerate(rooms):
        if r.contains(x, y):
            return i
    return None


def _line(index: int, seg, rooms: list[Room], specials) -> Linedef | None:
    x1, y1, x2, y2 = seg
    mx, my = (x1 + x2) / 2, (y1 + y2) / 2
    dx, dy = x2 - x1, y2 - y1
    length = (dx * dx + dy * dy) ** 0.5
    # Right-hand side walking x1→x2 is the front: normal (dy, -dx).
    right = _room_at(rooms, mx + 0.5 * dy / length, my - 0.5 * dx / length)
    left = _room_at(rooms, mx - 0.5 * dy / length, my + 0.5 * dx / length)
    if right is None and left is None:
        return None
    special, tag, want_front = 0, 0, None
    for sp in specials:
        if _within(sp, x1, y1) and _within(sp, x2, y2):
            special, tag, want_front = sp.special, sp.tag, sp.front
    if right is None or (want_front is not None and left == want_front):
        x1, y1, x2, y2 = x2, y2, x1, y1
        right, left = left, right
    two_sided = left is not None and left != right
    flags = LINE_TWO_SIDED if two_sided else LINE_IMPASSABLE
    back = left if two_sided else None
    if left == right:
        return None
    return Linedef(index, (x1, y1), (x2, y2), flags, special, tag, right, back)


def _within(sp: Special, x: float, y: float) -> bool:
    """Whether (x, y) lies on the special's (axis-aligned) edge."""
    return (min(sp.x1, sp.x2) <= x <= max(sp.x1, sp.x2)
            and min(sp.y1, sp.y2) <= y <= max(sp.y1, sp.y2))
