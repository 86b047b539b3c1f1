"""Doors, keys, lifts, switches and exits, read from a DOOM map's line specials and things.

`analyse(doom_map, skill)` is pure WAD data (which sectors are doors and which key opens them,
which are lifts and how far they travel, which lines are switches and exits, where the keys lie).
`stand_cells` adds the grid's view: the cells to stand in and the facing for using a line.
`use_target` applies the engine's USE rule to a pose (a ray of the use range; the first line with
a special, or a closed line, stops it; only a line's front side can be used). `KeyWitness` infers a
key taken from a key that vanished from the radar while the pilot stood on it.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Iterable

import numpy as np

from vdsg.navigator.geometry import point_segment_distance, ray_hits, side_of
from vdsg.navigator.grid import Body, Cell, Grid
from vdsg.doom.wad import DoomMap, Linedef

# Manual doors (used on the door's own line; act on the sector behind it) and their key colour.
MANUAL_DOORS = {1: None, 26: "blue", 27: "yellow", 28: "red", 31: None, 32: "blue", 33: "red",
                34: "yellow", 117: None, 118: None}
# Doors opened by crossing a line, by a switch, or by a shot; they act on the tagged sectors.
WALK_DOORS = {2, 4, 86, 90, 105, 106, 108, 109}
SWITCH_DOORS = {29: None, 61: None, 63: None, 103: None, 111: None, 112: None, 114: None,
                115: None, 99: "blue", 133: "blue", 134: "red", 135: "red", 136: "yellow",
                137: "yellow"}
GUN_DOORS = {46}
# Lifts: walk-over or switch triggers, acting on the tagged sectors.
WALK_LIFTS = {10, 88, 120, 121}
SWITCH_LIFTS = {21, 62, 122, 123}
# Exits: switch, walk-over, shoot; the secret kinds end the map as well.
EXITS = {11: ("switch", False), 51: ("switch", True), 52: ("walk", False), 124: ("walk", True),
         197: ("shoot", False), 198: ("shoot", True)}
# Every special a player activates by USE: the vanilla S (switch) and D (door) triggers.
USE_SPECIALS = frozenset(set(MANUAL_DOORS) | {
    7, 9, 11, 14, 15, 18, 20, 21, 23, 29, 41, 42, 43, 45, 49, 50, 51, 55, 60, 61, 62, 63, 64, 65,
    66, 67, 68, 69, 70, 71, 99, 101, 102, 103, 111, 112, 113, 114, 115, 116, 122, 123, 127, 131,
    132, 133, 134, 135, 136, 137, 138, 139, 140})
KEY_THINGS = {5: ("blue", "BlueCard"), 40: ("blue", "BlueSkull"), 6: ("yellow", "YellowCard"),
              39: ("yellow", "YellowSkull"), 13: ("red", "RedCard"), 38: ("red", "RedSkull")}
KEY_NAMES = {name.lower(): colour for colour, name in KEY_THINGS.values()}
DOOR_OPEN_GAP = 4.0  # a vanilla door stops this far below the lowest neighbouring ceiling
DOOM_USE_RANGE = 64.0  # USERANGE (p_local.h): how far a USE reaches, in map units
USE_MARGIN = 6.0  # stand this much inside the use range, so a small drift does not lose the switch


@dataclass(frozen=True)
class Door:
    """A door sector: its key (None: none), how it opens, the lines to use, its open ceiling."""

    sector: int
    key: str | None
    opened_by: str  # "use" (its own line), "walk", "switch" (a line elsewhere), "shoot"
    use_lines: tuple[int, ...]  # linedefs whose USE opens it (its faces, or a remote switch)
    trigger_lines: tuple[int, ...]  # every line whose special acts on it
    open_ceiling: float
    # For a door opened by walking over a line: how far the nearest such line lies from the door's
    # own lines, in map units (None for other doors).
    walk_trigger_distance: float | None = None

    @property
    def assumed_passable(self) -> bool:
        """Planned through while closed: opened on arrival by USE, or by walking up to it — when a
        line that opens it lies on the approach, within a use range of the door. A door whose
        walk-over line is elsewhere (E1M2's sector 318 opens from a line 1,762 units away) is closed
        to the plan until it opens; the navigator re-reads the sectors' heights every decision."""
        if self.opened_by == "use":
            return True
        return (self.opened_by == "walk" and self.walk_trigger_distance is not None
                and self.walk_trigger_distance <= DOOM_USE_RANGE)


@dataclass(frozen=True)
class Lift:
    """A lift sector, the floors it travels between, and how it is called."""

    sector: int
    low: float
    high: float
    walk_lines: tuple[int, ...]
    switch_lines: tuple[int, ...]


@dataclass(frozen=True)
class Switch:
    """A line used by USE (or shot, for the G exits): what it does and to which tag."""

    line: int
    special: int
    kind: str  # "exit", "door", "lift", "other"
    tag: int


@dataclass(frozen=True)
class Exit:
    """An exit line: 'switch', 'walk' or 'shoot', and whether it is the secret exit."""

    line: int
    special: int
    trigger: str
    secret: bool


@dataclass(frozen=True)
class Key:
    """A key placed on the map (present at the analysed skill)."""

    colour: str
    name: str
    x: float
    y: float
    thing: int


@dataclass(frozen=True)
class StandPlace:
    """Where to stand to use (or cross) a line: the cells, and the facing in degrees CCW from east."""

    line: int
    cells: tuple[Cell, ...]
    facing_deg: float
    aim: tuple[float, float]  # the point of the line to look at (its middle)


@dataclass
class Features:
    """Everything the line specials and things say about a map at one skill."""

    doors: dict[int, Door] = field(default_factory=dict)
    lifts: dict[int, Lift] = field(default_factory=dict)
    switches: list[Switch] = field(default_factory=list)
    exits: list[Exit] = field(default_factory=list)
    keys: list[Key] = field(default_factory=list)
    line_doors: dict[int, list[int]] = field(default_factory=dict)  # use line → door sectors
    line_lifts: dict[int, list[int]] = field(default_factory=dict)  # switch line → lift sectors

    def door_keys(self) -> set[str]:
        return {door.key for door in self.doors.values() if door.key}

    def exit_lines(self) -> set[int]:
        return {ex.line for ex in self.exits}


def analyse(doom_map: DoomMap, skill: int) -> Features:
    """Doors, lifts, switches, exits and keys of a map from its specials and things."""
    by_tag = {tag: sectors for tag, sectors in doom_map.sectors_by_tag().items() if tag}
    neighbours = doom_map.sector_neighbours()
    features = Features()
    _find_doors(doom_map, by_tag, neighbours, features)
    _find_lifts(doom_map, by_tag, neighbours, features)
    for line in doom_map.linedefs:
        if line.special in EXITS:
            trigger, secret = EXITS[line.special]
            features.exits.append(Exit(line.index, line.special, trigger, secret))
        if line.special in USE_SPECIALS and line.special not in MANUAL_DOORS:
            features.switches.append(Switch(line.index, line.special, _switch_kind(line.special),
                                            line.tag))
    for sector, door in features.doors.items():
        for line in door.use_lines:
            features.line_doors.setdefault(line, []).append(sector)
    for sector, lift in features.lifts.items():
        for line in lift.switch_lines:
            features.line_lifts.setdefault(line, []).append(sector)
    for thing in doom_map.things:
        if thing.type in KEY_THINGS and thing.present_at(skill):
            colour, name = KEY_THINGS[thing.type]
            features.keys.append(Key(colour, name, thing.x, thing.y, thing.index))
    return features


def _switch_kind(special: int) -> str:
    if special in EXITS:
        return "exit"
    if special in MANUAL_DOORS or special in SWITCH_DOORS:
        return "door"
    if special in SWITCH_LIFTS:
        return "lift"
    return "other"


def _find_doors(doom_map, by_tag, neighbours, features: Features) -> None:
    acting: dict[int, list[tuple[Linedef, str, str | None]]] = {}
    for line in doom_map.linedefs:
        special = line.special
        if special in MANUAL_DOORS and line.back is not None:
            acting.setdefault(line.back, []).append((line, "use", MANUAL_DOORS[special]))
        elif special in WALK_DOORS or special in GUN_DOORS:
            how = "walk" if special in WALK_DOORS else "shoot"
            for sector in by_tag.get(line.tag, []):
                acting.setdefault(sector, []).append((line, how, None))
        elif special in SWITCH_DOORS:
            for sector in by_tag.get(line.tag, []):
                # A switch on the door's own face is used like a manual door.
                own_face = sector in (line.front, line.back)
                acting.setdefault(sector, []).append(
                    (line, "use" if own_face else "switch", SWITCH_DOORS[special]))
    ceilings = [s.ceiling for s in doom_map.sectors]
    for sector, entries in acting.items():
        hows = [how for _, how, _ in entries]
        opened_by = next(h for h in ("use", "walk", "switch", "shoot") if h in hows)
        keys = [key for _, _, key in entries if key]
        around = [ceilings[n] for n in neighbours[sector]]
        open_ceiling = (min(around) - DOOR_OPEN_GAP) if around else ceilings[sector]
        use_lines = tuple(ln.index for ln, how, _ in entries if how in ("use", "switch"))
        walking = [ln for ln, how, _ in entries if how == "walk"]
        reach = min((_lines_apart(doom_map, ln, sector) for ln in walking), default=None)
        features.doors[sector] = Door(sector, keys[0] if keys else None, opened_by, use_lines,
                                      tuple(ln.index for ln, _, _ in entries), open_ceiling, reach)


def _lines_apart(doom_map: DoomMap, trigger: Linedef, sector: int) -> float:
    """The least distance between a trigger line and any line of `sector` (ends against segments:
    exact unless the two cross, which a trigger in front of a door does not)."""
    seg = np.array([*trigger.v1, *trigger.v2], dtype=float)
    best = math.inf
    for line in doom_map.linedefs:
        if sector not in (line.front, line.back):
            continue
        other = np.array([*line.v1, *line.v2], dtype=float)
        ends = np.array([seg[:2], seg[2:], other[:2], other[2:]])
        against = [other, other, seg, seg]
        for (px, py), s in zip(ends, against):
            best = min(best, float(point_segment_distance(np.array(px), np.array(py), s)))
    return best


def _find_lifts(doom_map, by_tag, neighbours, features: Features) -> None:
    walk: dict[int, list[int]] = {}
    switch: dict[int, list[int]] = {}
    for line in doom_map.linedefs:
        table = walk if line.special in WALK_LIFTS else switch if line.special in SWITCH_LIFTS else None
        if table is None:
            continue
        for sector in by_tag.get(line.tag, []):
            table.setdefault(sector, []).append(line.index)
    floors = [s.floor for s in doom_map.sectors]
    for sector in set(walk) | set(switch):
        low = min([floors[sector]] + [floors[n] for n in neighbours[sector]])
        features.lifts[sector] = Lift(sector, low, floors[sector], tuple(walk.get(sector, ())),
                                      tuple(switch.get(sector, ())))


def stand_place(grid: Grid, line: Linedef, body: Body, trigger: str = "switch") -> StandPlace:
    """The free cells from which `line` can be used (front side, inside the use range) or crossed.

    For a walk-over line the cells are those the body's centre passes when crossing it.
    """
    seg = np.array([*line.v1, *line.v2], dtype=float)
    sx, sy = seg[2] - seg[0], seg[3] - seg[1]
    length = math.hypot(sx, sy) or 1.0
    facing = math.degrees(math.atan2(sx, -sy)) % 360.0  # against the front side's normal
    gx, gy = np.meshgrid(grid.centres_x(), grid.centres_y())
    distance = point_segment_distance(gx, gy, seg)
    if trigger == "walk":
        near = distance < grid.cell * 0.75
    else:
        along = ((gx - seg[0]) * sx + (gy - seg[1]) * sy) / length
        across = ((gx - seg[0]) * sy - (gy - seg[1]) * sx) / length  # > 0 on the front side
        inside = (along > 2.0) & (along < length - 2.0)
        near = inside & (across >= body.radius) & (across <= body.use_range - USE_MARGIN)
    rows, cols = np.nonzero(near & grid.free)
    order = np.argsort(distance[rows, cols])
    cells = tuple(Cell(int(cols[i]), int(rows[i])) for i in order)
    return StandPlace(line.index, cells, facing, line.midpoint)


@dataclass(frozen=True)
class UseHit:
    """The line a USE would reach now, from which side, and how far."""

    line: int
    special: int
    distance: float
    from_front: bool


def use_target(doom_map: DoomMap, segments: np.ndarray, x: float, y: float, angle_deg: float,
               reach: float, floors: np.ndarray, ceilings: np.ndarray) -> UseHit | None:
    """The engine's USE trace from a pose: the first line with a special within `reach`, unless a
    line without one that is closed (one-sided, or no opening between its sectors) comes first."""
    distance, from_front = ray_hits(x, y, angle_deg, reach, segments)
    for index in np.argsort(distance):
        if not np.isfinite(distance[index]):
            return None
        line = doom_map.linedefs[int(index)]
        if line.special:
            return UseHit(line.index, line.special, float(distance[index]), bool(from_front[index]))
        if not line.two_sided:
            return None
        opening = min(ceilings[line.front], ceilings[line.back]) - max(floors[line.front],
                                                                       floors[line.back])
        if opening <= 0:
            return None
    return None


def on_front_side(line: Linedef, x: float, y: float) -> bool:
    return side_of(x, y, (*line.v1, *line.v2)) > 0


def key_colour(name_or_type) -> str | None:
    """'blue'/'yellow'/'red' for a key's ViZDoom class name or editor number, else None."""
    if isinstance(name_or_type, int):
        entry = KEY_THINGS.get(name_or_type)
        return entry[0] if entry else None
    text = str(name_or_type).strip().lower()
    if text in ("blue", "yellow", "red"):
        return text
    return KEY_NAMES.get(text)


class KeyWitness:
    """Infers keys taken: a key seen on the radar that vanished while the pilot stood next to it.

    `observe` is called once per decision with the keys on the radar now (colour, x, y) and the
    pilot's position; it returns the colours newly inferred taken.
    """

    def __init__(self, beside: float):
        self.beside = beside  # how close (map units) the pilot must be to the key's last position
        self._last: dict[tuple[str, int, int], tuple[float, float]] = {}
        self.taken: set[str] = set()

    def observe(self, keys_now: Iterable[tuple[str, float, float]], px: float, py: float) -> list[str]:
        now = {(c, int(round(x)), int(round(y))): (x, y) for c, x, y in keys_now}
        newly = []
        for (colour, _, _), (kx, ky) in self._last.items():
            still = any(c == colour and math.hypot(x - kx, y - ky) < 1.0 for (c, _, _), (x, y)
                        in now.items())
            if not still and math.hypot(px - kx, py - ky) <= self.beside and colour not in self.taken:
                self.taken.add(colour)
                newly.append(colour)
        self._last = now
        return newly
