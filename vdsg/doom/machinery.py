"""The machinery of one DOOM map: every special line resolved to what it moves, how, and what sets it off.

`Machinery(doom_map, skill)` reads the WAD records only. For each line whose special the player
can trigger it gives a `Mechanism`: the special's row (see `specials`), the sectors it moves (the
tagged ones, or the sector behind the line for a manual door), the heights each of them can take
once it has fired, the key it needs, and for a teleporter where it lands. Heights a move goes to
(LNF, NHF, LNC ...) are worked out from the map's starting heights, as the engine does at the
moment the line fires when nothing else has moved first.

`state_of(sector, floor, ceiling)` joins the machinery with live heights: which of a door's or
lift's (or a moving floor's) states the sector is in now.

Differences from ViZDoom (ZDoom-derived) that matter here, planned the vanilla way:
- a tagged special with tag 0 moves every untagged sector in vanilla; ZDoom's translation differs
  (a door takes the line's back sector). The planner moves nothing for such a line, except for a
  teleporter: with tag 0 it looks for its destination among the untagged sectors, as vanilla does
  (Freedoom has maps whose start is left only through such teleporters).
- special 40 raises the ceiling only in vanilla (the floor request is refused by the busy sector).
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from vdsg.doom import specials as sp
from vdsg.doom.specials import KEY_THINGS, TELEPORT_DESTINATION, Special
from vdsg.doom.wad import DoomMap, Linedef
from vdsg.doom.grid import sectors_on_row

BOSS_TAGS = (666, 667)
BOSS_DEATH = Special(0, "kill", False, sp.TAGGED, sp.FLOOR, "LNF")
DOOR_OPEN_GAP = 4.0  # a door stops this far below its lowest neighbouring ceiling
HEIGHT_TOLERANCE = 1.0  # live heights within this of a state's height are at that state


@dataclass(frozen=True)
class Destination:
    """Where a teleporter lands: the destination thing, its sector, and the facing it gives."""

    thing: int
    x: float
    y: float
    angle_deg: float
    sector: int


@dataclass(frozen=True)
class Mechanism:
    """One triggerable line and its effect.

    heights: per moved sector, the (floor, ceiling) pairs it can be at once the line has fired
    (for a door that opens and closes again, or a lift, both ends of its travel).
    """

    line: int
    special: Special
    sectors: tuple[int, ...]
    heights: dict[int, tuple[tuple[float, float], ...]] = field(default_factory=dict)
    destination: Destination | None = None
    front_sector: int | None = None
    back_sector: int | None = None

    @property
    def trigger(self) -> str:
        return self.special.trigger

    @property
    def key(self) -> str | None:
        return self.special.key

    @property
    def is_exit(self) -> bool:
        return self.special.action == sp.EXIT

    @property
    def secret_exit(self) -> bool:
        return self.is_exit and self.special.motion == "secret"

    @property
    def is_teleport(self) -> bool:
        return self.special.action == sp.TELEPORT and self.special.motion == "all"

    @property
    def opens_way(self) -> bool:
        """Whether it can make a way passable: it moves a sector to a height other than its start."""
        return bool(self.heights)


@dataclass(frozen=True)
class KeyItem:
    colour: str
    thing: int
    x: float
    y: float


class Machinery:
    """Every special line of a map resolved to its effect (WAD data only; no engine needed)."""

    def __init__(self, doom_map: DoomMap, skill: int = 3):
        self.map = doom_map
        self.skill = skill
        self.segments = doom_map.segments()
        self.floors = np.array([s.floor for s in doom_map.sectors], dtype=float)
        self.ceilings = np.array([s.ceiling for s in doom_map.sectors], dtype=float)
        self.neighbours = doom_map.sector_neighbours()
        self.by_tag = doom_map.sectors_by_tag()
        self.mechanisms: dict[int, Mechanism] = {}
        for line in doom_map.linedefs:
            row = sp.special(line.special)
            if row is None or not row.player_can_trigger:
                continue
            self.mechanisms[line.index] = self._resolve(line, row)
        self._stack_relative_floors()
        self._boss_sectors()
        self.keys = tuple(KeyItem(KEY_THINGS[t.type], t.index, t.x, t.y) for t in doom_map.things
                          if t.type in KEY_THINGS and t.present_at(skill))
        # Per sector, the lines that move it, and what it is (for state_of).
        self.movers: dict[int, list[int]] = {}
        for mech in self.mechanisms.values():
            for sector in mech.heights:
                self.movers.setdefault(sector, []).append(mech.line)

    def _stack_relative_floors(self) -> None:
        """A floor raised by a fixed amount (+24, +32, +512) moves from wherever it is when the
        line fires, so several such lines on one sector (or one that can be fired again) add up:
        two S1 "+32" switches take a floor 64 up. Each line's own `heights` stay one step from the
        start; `stacks` keeps, per such sector, its triggers (lines cut into pieces count once)
        for `stacked_heights`."""
        raising: dict[int, list[Mechanism]] = {}
        for mech in self.mechanisms.values():
            row = mech.special
            if row.action == sp.FLOOR and row.motion.startswith("+"):
                for sector in mech.heights:
                    raising.setdefault(sector, []).append(mech)
        self.stacks: dict[int, list[tuple[frozenset[int], float, bool]]] = {}
        for sector, mechs in raising.items():
            triggers = self._pieces(mechs)
            if len(triggers) < 2 and not any(m.special.repeatable for m in mechs):
                continue
            self.stacks[sector] = [(frozenset(m.line for m in group), float(group[0].special.motion[1:]),
                                    group[0].special.repeatable) for group in triggers]

    def lift_low_ends(self, line: int, floors: dict[int, set[float]]) -> dict[int, set[tuple[float, float]]]:
        """The low ends a lift fired by `line` can reach when its neighbours' floors can be at
        `floors` (per sector, the heights other fired lines send it to): the engine reckons LNF
        when the lift is called, so a floor beside it lowered first (one that drops into a pit)
        takes the lift down with it. Only heights below the low end reckoned at the start."""
        mech = self.mechanisms[line]
        if mech.special.action not in (sp.LIFT, sp.PLATFORM):
            return {}
        out: dict[int, set[tuple[float, float]]] = {}
        for sector, states in mech.heights.items():
            low = min(f for f, _ in states)
            lower = {f for n in self.neighbours[sector] if n not in mech.heights
                     for f in floors.get(n, ()) if f < low}
            if lower:
                out[sector] = {(f, float(self.ceilings[sector])) for f in lower}
        return out

    def stacked_heights(self, sector: int, fired: frozenset[int]) -> tuple[tuple[float, float], ...]:
        """The heights a floor in `stacks` can reach once the lines `fired` have fired: every sum
        of their steps (a repeatable trigger's any number of times), up to its ceiling."""
        floor, ceiling = float(self.floors[sector]), float(self.ceilings[sector])
        sums = {0.0}
        for lines, step, repeatable in self.stacks.get(sector, ()):
            if not lines & fired:
                continue
            times = int((ceiling - floor) // step) if repeatable else 1
            sums = {total + k * step for total in sums for k in range(times + 1)
                    if floor + total + k * step <= ceiling}
        return tuple(sorted((floor + total, ceiling) for total in sums if total > 0))

    def _pieces(self, mechs: list[Mechanism]) -> list[list[Mechanism]]:
        """The lines grouped into triggers: lines with the same special that share a vertex are one
        line cut into pieces (crossing or pressing it sets the move off once; the engine refuses a
        second mover on a sector that is already moving)."""
        groups: list[list[Mechanism]] = []
        for mech in sorted(mechs, key=lambda m: m.line):
            line = self.map.linedefs[mech.line]
            ends = {line.v1, line.v2}
            joined = [g for g in groups if g[0].special.number == mech.special.number
                      and any(ends & {self.map.linedefs[m.line].v1, self.map.linedefs[m.line].v2}
                              for m in g)]
            merged = [mech] + [m for g in joined for m in g]
            groups = [g for g in groups if not any(g is j for j in joined)] + [merged]
        return groups

    def _boss_sectors(self) -> None:
        """Sectors tagged 666 or 667: the engine moves them when a map's bosses all die (a floor
        lowers to LNF; a closed door with nothing lower around opens), whatever lines also do. Planned as a mechanism keyed by the
        negated tag, set off by killing the bosses."""
        for tag in BOSS_TAGS:
            heights = {}
            for sector in self.by_tag.get(tag, []):
                floor, ceiling = float(self.floors[sector]), float(self.ceilings[sector])
                if self.lnf(sector) < floor:
                    heights[sector] = ((self.lnf(sector), ceiling),)
                elif ceiling - floor <= HEIGHT_TOLERANCE:
                    heights[sector] = ((floor, max(ceiling, self.door_open_ceiling(sector))),)
            if heights:
                self.mechanisms[-tag] = Mechanism(-tag, BOSS_DEATH, tuple(heights), heights)

    # ----- resolution --------------------------------------------------------------------------

    def _resolve(self, line: Linedef, row: Special) -> Mechanism:
        if row.target == sp.BACK:
            sectors = () if line.back is None else (line.back,)
        elif row.target == sp.TAGGED and (line.tag != 0 or row.action == sp.TELEPORT):
            sectors = tuple(self.by_tag.get(line.tag, ()))
        else:
            sectors = ()
        heights: dict[int, tuple[tuple[float, float], ...]] = {}
        destination = None
        if row.action == sp.STAIRS:
            heights = self._stairs(sectors, float(row.motion))
        elif row.action == sp.DONUT:
            heights = self._donut(sectors)
        elif row.moves_sectors:
            for sector in sectors:
                states = self._states(sector, row)
                if states:
                    heights[sector] = states
        elif row.action == sp.TELEPORT:
            destination = self._destination(sectors)
        return Mechanism(line.index, row, sectors, heights, destination, line.front, line.back)

    def _states(self, sector: int, row: Special) -> tuple[tuple[float, float], ...]:
        """The (floor, ceiling) heights `sector` can be at after `row` fires, other than its start."""
        floor, ceiling = float(self.floors[sector]), float(self.ceilings[sector])
        start = (floor, ceiling)
        if row.action == sp.DOOR:
            if row.motion in (sp.OPEN, sp.OPEN_WAIT_CLOSE):
                opened = (floor, max(ceiling, self.door_open_ceiling(sector)))
                return () if opened == start else (opened,) if row.motion == sp.OPEN else (opened, start)
            return ()  # closing a way never opens one
        if row.action in (sp.LIFT, sp.PLATFORM):
            low = self.lnf(sector)
            high = max(floor, self.hnf(sector)) if row.action == sp.PLATFORM else floor
            states = {(low, ceiling), (high, ceiling)} - {start}
            return tuple(sorted(states | ({start} if states else set())))
        if row.action == sp.FLOOR:
            target = self.floor_destination(sector, row.motion)
            return () if target is None or target == floor else ((target, ceiling),)
        if row.action == sp.CEILING:
            target = self.ceiling_destination(sector, row.motion)
            return () if target is None or target <= ceiling else ((floor, target),)
        return ()  # crushers: the ceiling comes down and goes back; no new way

    def door_open_ceiling(self, sector: int) -> float:
        around = [self.ceilings[n] for n in self.neighbours[sector]]
        return float(min(around) - DOOR_OPEN_GAP) if around else float(self.ceilings[sector])

    def lnf(self, sector: int) -> float:
        return float(min([self.floors[sector], *(self.floors[n] for n in self.neighbours[sector])]))

    def hnf(self, sector: int) -> float:
        around = [self.floors[n] for n in self.neighbours[sector]]
        return float(max(around)) if around else float(self.floors[sector])

    def nhf(self, sector: int) -> float | None:
        above = [self.floors[n] for n in self.neighbours[sector] if self.floors[n] > self.floors[sector]]
        return float(min(above)) if above else None

    def lnc(self, sector: int) -> float:
        around = [self.ceilings[n] for n in self.neighbours[sector]]
        return float(min(around)) if around else float(self.ceilings[sector])

    def hnc(self, sector: int) -> float:
        around = [self.ceilings[n] for n in self.neighbours[sector]]
        return float(max(around)) if around else float(self.ceilings[sector])

    def floor_destination(self, sector: int, motion: str) -> float | None:
        floor, ceiling = float(self.floors[sector]), float(self.ceilings[sector])
        if motion == "LNF":
            return self.lnf(sector)
        if motion == "HNF":
            return self.hnf(sector)
        if motion == "HNF+8":
            target = self.hnf(sector)
            return target + 8.0 if target != floor else target  # the engine adds 8 unless level
        if motion in ("NHF", "SLT"):
            return self.nhf(sector)
        if motion == "LNC":
            return min(self.lnc(sector), ceiling)
        if motion == "LNC-8":
            return min(self.lnc(sector), ceiling) - 8.0
        if motion.startswith("+"):
            return floor + float(motion[1:])
        return None

    def ceiling_destination(self, sector: int, motion: str) -> float | None:
        if motion == "HNC":
            return self.hnc(sector)
        return None  # down to the floor: closes, never opens

    def _stairs(self, sectors, step: float) -> dict[int, tuple[tuple[float, float], ...]]:
        """Each stair sector's final floor: the builder walks from a tagged sector across lines whose
        front faces the current step and whose back has the same floor texture."""
        heights: dict[int, tuple[tuple[float, float], ...]] = {}
        for first in sectors:
            texture = self.map.sectors[first].floor_texture
            height = float(self.floors[first]) + step
            current, seen = first, {first}
            while True:
                heights.setdefault(current, ((height, float(self.ceilings[current])),))
                after = None
                for line in self.map.linedefs:
                    if (line.two_sided and line.front == current and line.back not in seen
                            and self.map.sectors[line.back].floor_texture == texture):
                        after = line.back
                        break
                if after is None:
                    break
                seen.add(after)
                current = after
                height += step
        return heights

    def _donut(self, sectors) -> dict[int, tuple[tuple[float, float], ...]]:
        heights: dict[int, tuple[tuple[float, float], ...]] = {}
        for pillar in sectors:
            rings = [n for n in self.neighbours[pillar]]
            for ring in rings:
                outside = [n for n in self.neighbours[ring] if n != pillar]
                if not outside:
                    continue
                target = float(self.floors[outside[0]])
                heights[pillar] = ((target, float(self.ceilings[pillar])),)
                heights[ring] = ((target, float(self.ceilings[ring])),)
                break
        return heights

    def _destination(self, sectors) -> Destination | None:
        """The engine's rule: the first tagged sector (by index) holding a destination thing, and the
        first such thing in it."""
        tagged = set(sectors)
        found: dict[int, Destination] = {}
        for thing in self.map.things:
            if thing.type != TELEPORT_DESTINATION:
                continue
            # A thing on a sector's edge (common for destinations) belongs to whichever side the
            # engine's BSP puts it on; any sector touching it within a unit is accepted.
            for sector in self._sectors_near(thing.x, thing.y):
                if sector in tagged and sector not in found:
                    found[sector] = Destination(thing.index, thing.x, thing.y, thing.angle_deg, sector)
        for sector in sorted(found):
            return found[sector]
        return None

    # ----- queries -----------------------------------------------------------------------------

    def sector_at(self, x: float, y: float) -> int | None:
        """The sector containing a point (see `grid.sectors_on_row`)."""
        sector = int(sectors_on_row(self.map, self.segments, np.array([float(x)]), float(y))[0])
        return None if sector < 0 else sector

    def _sectors_near(self, x: float, y: float) -> list[int]:
        out = []
        for dx, dy in ((0, 0), (1, 0), (-1, 0), (0, 1), (0, -1)):
            sector = self.sector_at(x + dx, y + dy)
            if sector is not None and sector not in out:
                out.append(sector)
        return out

    @property
    def exits(self) -> list[Mechanism]:
        return [m for m in self.mechanisms.values() if m.is_exit]

    @property
    def teleports(self) -> list[Mechanism]:
        return [m for m in self.mechanisms.values() if m.is_teleport]

    def moved_sectors(self) -> set[int]:
        return set(self.movers)

    def state_of(self, sector: int, floor: float, ceiling: float) -> str:
        """Which state of its machinery a sector is in at these live heights.

        Doors: 'closed', 'open' or 'partly open'. Lifts: 'up', 'down' or 'moving'. Other moved
        floors and ceilings: 'at start', 'moved' (at a height a line sends it to) or 'moving'.
        A sector no line moves: 'static'.
        """
        lines = self.movers.get(sector)
        if not lines:
            return "static"
        rows = [self.mechanisms[line].special for line in lines]
        near = lambda a, b: abs(a - b) <= HEIGHT_TOLERANCE  # noqa: E731
        if any(row.action == sp.DOOR for row in rows):
            if near(ceiling, self.door_open_ceiling(sector)) or ceiling > self.door_open_ceiling(sector):
                return "open"
            if ceiling - floor <= HEIGHT_TOLERANCE:
                return "closed"
            return "partly open"
        if any(row.action in (sp.LIFT, sp.PLATFORM) for row in rows):
            if near(floor, self.floors[sector]) and not near(floor, self.lnf(sector)):
                return "up"
            if near(floor, self.lnf(sector)):
                return "down"
            return "moving"
        start = (float(self.floors[sector]), float(self.ceilings[sector]))
        if near(floor, start[0]) and near(ceiling, start[1]):
            return "at start"
        for line in lines:
            for f, c in self.mechanisms[line].heights.get(sector, ()):
                if near(floor, f) and near(ceiling, c):
                    return "moved"
        return "moving"

    def cycle_tics(self, line: int) -> int | None:
        """How many tics a door or lift fired by `line` takes to go and come back (travel at its
        speed, both ways, plus its wait); None for one-way moves."""
        mech = self.mechanisms[line]
        row = mech.special
        if row.wait == 0 or row.speed == 0 or not mech.heights:
            return None
        travel = 0.0
        for sector, states in mech.heights.items():
            start = (float(self.floors[sector]), float(self.ceilings[sector]))
            for f, c in states:
                travel = max(travel, abs(f - start[0]) + abs(c - start[1]))
        return int(math.ceil(2 * travel / row.speed)) + row.wait


