"""A causal plan to a map's exit: which keys to take and which lines to set off, in what order.

State: the regions the pilot can be in, the keys held, the lines already set off. Actions: take a
key, press a switch or push a door, cross a walk-over line, shoot a gun line, take a teleporter,
use the exit; walking (and riding a lift, which is walking through a gate whose sector is at both
ends of its travel) happens between actions, through the regions joined at the current state.
Breadth-first over actions finds the shortest sequence; the normal exit is searched for first and
the secret exit only when no normal exit is reachable.

Modelling choices (each on the side of calling a map finishable): a line that closes a way
(a trap door, a ceiling coming down, a crusher) is not planned at all; a sector once moved is
passable at its start height and at every height a fired line sends it to; the heights a line
sends a sector to are reckoned from the map's starting heights.

The search first admits only actions that widen what is reachable from where the pilot stands
(or give a key, or move the pilot); if that finds no exit it searches again admitting every line
whose effect joins regions anywhere, up to `SEARCH_LIMIT` states.
"""

from __future__ import annotations

import dataclasses
import heapq
import math
import re
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from vdsg.doom import specials as sp
from vdsg.doom.doors import USE_MARGIN, stand_place
from vdsg.doom.grid import DOOM_FRICTION, DOOM_RUN_THRUST, doom_body
from vdsg.doom.machinery import Machinery, Mechanism
from vdsg.doom.regions import Regions
from vdsg.doom.targets import cells_to_take
from vdsg.doom.wad import DoomMap
from vdsg.navigator.geometry import compass

SEARCH_LIMIT = 20000
GUN_RANGE = 1024.0  # map units: how far away a gun line is planned to be shot from
GUN_CANDIDATES = 64  # cells tried for a clear shot at one gun line


@dataclass(frozen=True)
class Step:
    """One action of the plan.

    kind: 'key', 'switch', 'push', 'walk', 'gun', 'teleport', 'exit'.
    line / thing: the linedef or thing it needs (None where it has none); sectors: what it moves.
    stand: where to stand (cell centres, best first); facing_deg: the facing to press or shoot
    (None for walking over or picking up); aim: the point to look at.
    """

    kind: str
    line: int | None
    thing: int | None
    key: str | None
    sectors: tuple[int, ...]
    stand: tuple[tuple[float, float], ...]
    facing_deg: float | None
    aim: tuple[float, float]
    region: int
    words: str


@dataclass
class Plan:
    reachable: bool
    secret: bool
    steps: list[Step] = field(default_factory=list)
    missing: str = ""  # for an unreachable exit: what the search could not get past
    searched: int = 0
    # True when the exit was reached only on the relaxed grid (see `precheck`): some passage on
    # the way is narrower than the grid resolves at the body's full radius.
    relaxed: bool = False
    # What the plan counts on that the navigator's grid does not route, in words: the steps the
    # grid at the body's full radius does not reach (for a relaxed plan), and running jumps across
    # gaps (the navigator's grid has no such move).
    unroutable: list[str] = field(default_factory=list)

    @property
    def keys_needed(self) -> list[str]:
        return [s.key for s in self.steps if s.kind == "key"]

    def sentence(self) -> str:
        if not self.reachable:
            return f"no way to the exit: {self.missing}"
        words = "to the exit: " + " → ".join(s.words for s in self.steps)
        if self.unroutable:
            words += "; not on the navigator's grid: " + "; ".join(self.unroutable)
        return words


@dataclass(frozen=True)
class _Action:
    kind: str
    mech: Mechanism | None
    key: str | None
    thing: int | None
    cells: tuple[int, ...]  # the cells it can be done from
    facing: float | None
    aim: tuple[float, float]


class LevelPlanner:
    """Regions and machinery of one map, and the search over them."""

    def __init__(self, doom_map: DoomMap, skill: int = 3, body=None, touch_edge: bool = False,
                 jumps: bool = False):
        self.machinery = Machinery(doom_map, skill)
        self.regions = Regions(self.machinery, skill, body, touch_edge, jumps)
        self.map = doom_map
        start = doom_map.spawn_start()  # player 1, or a deathmatch-only map's first start
        self.start_point = (start.x, start.y)
        self.start_cells = self.regions.nearest_free(start.x, start.y)
        self.actions = self._actions()
        self._reach_cache: dict = {}

    # ----- actions -----------------------------------------------------------------------------

    def _actions(self) -> list[_Action]:
        grid, body = self.regions.grid, self.regions.body
        out: list[_Action] = []
        for key in self.machinery.keys:
            cells = self._take_cells(key.x, key.y)
            out.append(_Action("key", None, key.colour, key.thing, cells, None, (key.x, key.y)))
        for mech in self.machinery.mechanisms.values():
            row = mech.special
            if not (mech.opens_way or mech.is_exit or mech.is_teleport):
                continue
            if mech.is_teleport and mech.destination is None:
                continue
            if row.trigger == "kill":  # bosses die wherever they are met: planned from the start
                out.append(_Action("kill", mech, None, None, tuple(self.start_cells), None,
                                   self.start_point))
                continue
            line = self.map.linedefs[mech.line]
            if row.trigger in (sp.SWITCH, sp.PUSH):
                place = stand_place(grid, line, body, "switch")
                cells = tuple(c.iy * grid.nx + c.ix for c in place.cells)
                cells += tuple(c for c in self._use_cells(line) if c not in set(cells))
                out.append(_Action(row.trigger, mech, row.key, None, cells, place.facing_deg, place.aim))
            elif row.trigger == sp.WALK:
                cells = self._walk_cells(line, front_only=mech.is_teleport)
                out.append(_Action("teleport" if mech.is_teleport else "walk", mech, None, None, cells,
                                   None, line.midpoint))
            elif row.trigger == sp.GUN:
                cells = self._gun_cells(line)
                out.append(_Action("gun", mech, None, None, cells, None, line.midpoint))
        return out

    def _take_cells(self, x: float, y: float) -> tuple[int, ...]:
        """The free cells a key at (x, y) is taken from, nearest first, by the navigator's own rule
        (vdsg/doom/targets.py: per axis, and at a height the engine hands it over; from below a
        ledge too). With the map's start heights: a key on a floor that must first be lowered is
        taken from that floor's own cells, which the search reaches once the line that lowers it
        has been set off."""
        grid = self.regions.grid
        cells = [int(c) for c in cells_to_take(self.regions.doom_grid, x, y) if self.regions.free[c]]
        return tuple(sorted(cells, key=lambda c: math.dist(grid.centre(c), (x, y))))

    def _use_cells(self, line) -> tuple[int, ...]:
        """Free cells on the line's front side whose centre is within the use range of some point
        of it (a USE aimed at that point reaches it: the cells beside a short switch in a recess,
        which the square-on stand place misses), nearest first."""
        grid, body = self.regions.grid, self.regions.body
        free = np.flatnonzero(self.regions.free)
        xs = grid.origin[0] + (free % grid.nx + 0.5) * grid.cell
        ys = grid.origin[1] + (free // grid.nx + 0.5) * grid.cell
        (x1, y1), (x2, y2) = line.v1, line.v2
        sx, sy = x2 - x1, y2 - y1
        length2 = (sx * sx + sy * sy) or 1.0
        t = np.clip(((xs - x1) * sx + (ys - y1) * sy) / length2, 0.0, 1.0)
        dist = np.hypot(xs - (x1 + t * sx), ys - (y1 + t * sy))
        across = ((xs - x1) * sy - (ys - y1) * sx) / math.sqrt(length2)
        near = (across > 0) & (dist <= body.use_range - USE_MARGIN)
        order = np.argsort(dist[near])
        return tuple(int(c) for c in free[near][order])

    def _walk_cells(self, line, front_only: bool) -> tuple[int, ...]:
        """Free cells from which one step takes the body's centre over the line (within the body's
        radius plus half a cell of it, beside its length), nearest first; a teleporter fires only
        when crossed from its front side."""
        grid, body = self.regions.grid, self.regions.body
        free = np.flatnonzero(self.regions.free)
        xs = grid.origin[0] + (free % grid.nx + 0.5) * grid.cell
        ys = grid.origin[1] + (free // grid.nx + 0.5) * grid.cell
        (x1, y1), (x2, y2) = line.v1, line.v2
        sx, sy = x2 - x1, y2 - y1
        length = math.hypot(sx, sy) or 1.0
        along = ((xs - x1) * sx + (ys - y1) * sy) / length
        across = ((xs - x1) * sy - (ys - y1) * sx) / length  # > 0 on the front side
        near = (along >= 0) & (along <= length) & (np.abs(across) <= body.radius + grid.cell / 2)
        if front_only:
            near &= across > 0
        order = np.argsort(np.abs(across[near]))
        return tuple(int(c) for c in free[near][order])

    def _gun_cells(self, line) -> tuple[int, ...]:
        """Cells with a clear straight shot at the line's middle, nearest first."""
        grid = self.regions.grid
        mx, my = line.midpoint
        free = np.flatnonzero(self.regions.free)
        xs = grid.origin[0] + (free % grid.nx + 0.5) * grid.cell
        ys = grid.origin[1] + (free // grid.nx + 0.5) * grid.cell
        dist = np.hypot(xs - mx, ys - my)
        order = np.argsort(dist)
        order = order[dist[order] <= GUN_RANGE]
        walls = np.array([(*ln.v1, *ln.v2) for ln in self.map.linedefs
                          if (not ln.two_sided or ln.impassable) and ln.index != line.index]).reshape(-1, 4)
        found = []
        for i in order[:GUN_CANDIDATES * 8: 8]:
            if not _blocked(xs[i], ys[i], mx, my, walls):
                found.append(int(free[i]))
        return tuple(found)

    # ----- reach -------------------------------------------------------------------------------

    def _available(self, fired: frozenset[int]) -> dict[int, tuple]:
        avail: dict[int, set] = {}
        for line in fired:
            for sector, states in self.machinery.mechanisms[line].heights.items():
                avail.setdefault(sector, set()).update(states)
        for sector in self.machinery.stacks:  # fixed-amount raises add up
            if sector in avail:
                avail[sector].update(self.machinery.stacked_heights(sector, fired))
        floors = {sector: {f for f, _ in states} for sector, states in avail.items()}
        for line in fired:  # a lift goes down to a neighbour lowered before it is called
            for sector, states in self.machinery.lift_low_ends(line, floors).items():
                avail[sector].update(states)
        return {s: tuple(sorted(v)) for s, v in avail.items()}

    def _effective(self, fired: frozenset[int]) -> frozenset[int]:
        """The fired lines that move sectors (teleports and exits change no heights)."""
        return frozenset(line for line in fired if self.machinery.mechanisms[line].heights)

    def _reach_uncached(self, pos, fired):
        """The regions reachable from `pos` with lines `fired`, the gate cells reachable, and the
        tree of the search (region → the region it was entered from; ('cell', c) → likewise)."""
        avail = self._available(fired)
        seen, queue = set(pos), deque(sorted(pos))
        gate_cells: set[int] = set()
        tree: dict = {}
        touching = self._gates_of_region()
        jumps_from = self._gate_jumps_by_cell()
        while queue:
            r = queue.popleft()
            nexts = set(self.regions.static_links[r])
            jumped: dict[int, object] = {}
            for g in touching.get(r, ()):
                links, cells = self.regions.gate_links(self.regions.gates[g], avail)
                nexts |= links.get(r, set())
                for c in cells.get(r, ()):
                    if c not in gate_cells:
                        gate_cells.add(c)
                        tree[("cell", c)] = r
                    for jump in jumps_from.get(c, ()):  # a running jump off a moved floor
                        if all(f in {h for h, _ in avail.get(s, ())} for s, f in jump.needs):
                            landing = int(self.regions.region_of[jump.landing])
                            nexts.add(landing)
                            jumped.setdefault(landing, jump)
            for n in sorted(nexts):
                if n not in seen:
                    seen.add(n)
                    tree[n] = r
                    jump = jumped.get(n) if n not in self.regions.static_links[r] else None
                    jump = jump or self.regions.jump_links.get((r, n))
                    if jump is not None:
                        tree[("jump", n)] = jump
                    queue.append(n)
        return frozenset(seen), frozenset(gate_cells), tree

    def _gate_jumps_by_cell(self) -> dict[int, list]:
        if not hasattr(self, "_jumps_by_cell"):
            self._jumps_by_cell: dict[int, list] = {}
            for jump in self.regions.gate_jumps:
                self._jumps_by_cell.setdefault(jump.takeoff, []).append(jump)
        return self._jumps_by_cell

    def _gates_of_region(self) -> dict[int, list[int]]:
        if not hasattr(self, "_touching"):
            self._touching: dict[int, list[int]] = {}
            for gate in self.regions.gates:
                for r in gate.border:
                    self._touching.setdefault(r, []).append(gate.index)
        return self._touching

    def _entry(self, cells, fired) -> frozenset[int]:
        """The regions a pilot standing in one of `cells` can be in (a gate cell: those it reaches)."""
        for c in cells:
            place = self.regions.place_of(c)
            if place is None:
                continue
            if place[0] == "region":
                return frozenset({place[1]})
            found = self.regions.regions_from(self.regions.gates[place[1]], c, self._available(fired))
            if found:
                return frozenset(found)
        return frozenset()

    # ----- planning ----------------------------------------------------------------------------

    def plan(self) -> Plan:
        """A sequence to the normal exit, else to the secret exit, else what is missing."""
        start = self._entry(self.start_cells, frozenset())
        if not start:
            return Plan(False, False, missing="the player start is not on walkable ground")
        normal = {m.line for m in self.machinery.exits if not m.secret_exit}
        secret = {m.line for m in self.machinery.exits if m.secret_exit}
        if not normal and not secret:
            bosses = sorted({sp.LEVEL_ENDING_BOSSES[t.type] for t in self.map.things
                             if t.type in sp.LEVEL_ENDING_BOSSES and t.present_at(self.machinery.skill)})
            if not bosses:
                return Plan(False, False, missing="the map has no exit line")
            # A map with no exit line ends when its bosses die (met wherever they roam).
            region = next(iter(sorted(start)))
            words = f"kill the {' and the '.join(bosses)} (the map has no exit line: their death ends it)"
            return Plan(True, False, [Step("kill", None, None, None, (), (self.start_point,), None,
                                           self.start_point, region, words)])
        result = self._closure(start, normal or secret)
        if result.reachable:
            result.secret = not normal
            return result
        if normal and secret:
            second = self._closure(start, secret)
            if second.reachable:
                second.secret = True
                second.searched += result.searched
                return second
        return result

    def _closure(self, start: frozenset[int], exit_lines: set[int]) -> Plan:
        """Grow what is reachable one action at a time until an exit is reachable or nothing helps.

        Each round takes every reachable key and teleporter, then sets off one line that widens
        the reach (the first in map order), or, when none does by itself, every line that moves a
        sector at all. The plan is then cut back to the actions the exit depends on: the action
        that first let the pilot into each region on the way, the keys the locks on it need."""
        origins, keys, fired = set(start), set(), set()
        done: list[tuple[_Action, int, int]] = []  # (action, cell, region) in the order done
        adders: dict[int, tuple[int, ...]] = {r: () for r in start}  # region → actions that let it in
        parent: dict[int, int | None] = {r: None for r in start}
        entered: dict[int, tuple[frozenset[int], frozenset[int]]] = {}  # region → (origins, fired) then
        jumped_into: dict[int, object] = {}  # region → the running jump it was first entered by
        # A gate cell (on a moving sector) → the actions that let it in and (origins, fired) then:
        # a key or a switch on a floor that must first be lowered depends on the line lowering it.
        cell_adders: dict[int, tuple[int, ...]] = {}
        cell_entered: dict[int, tuple[frozenset[int], frozenset[int]]] = {}
        key_by: dict[str, int] = {}
        used: set[int] = set()
        rounds = 0
        last: tuple[int, ...] = ()
        while True:
            rounds += 1
            reach, gate_cells, tree = self._reach_tree(frozenset(origins), frozenset(fired))
            for r in reach:
                if r not in adders:
                    adders[r], parent[r] = last, tree.get(r)
                    entered[r] = (frozenset(origins), frozenset(fired))
                    if ("jump", r) in tree:
                        jumped_into[r] = tree[("jump", r)]
            for c in gate_cells:
                if c not in cell_adders:
                    cell_adders[c] = last
                    cell_entered[c] = (frozenset(origins), frozenset(fired))
            for i, action in enumerate(self.actions):
                if action.mech is not None and action.mech.is_exit and action.mech.line in exit_lines:
                    where = self._doable(action, reach, gate_cells)
                    if where is not None:
                        return self._extract(done + [(action, *where)], adders, parent, key_by, tree,
                                             rounds, entered, jumped_into, (cell_adders, cell_entered))
            progressed = False
            for i, action in enumerate(self.actions):
                if i in used or action.kind not in ("key", "teleport"):
                    continue
                if action.kind == "key" and action.key in keys:
                    used.add(i)
                    continue
                where = self._doable(action, reach, gate_cells)
                if where is None:
                    continue
                used.add(i)
                done.append((action, *where))
                if action.kind == "key":
                    keys.add(action.key)
                    key_by[action.key] = len(done) - 1
                    progressed = True
                else:
                    dest = action.mech.destination
                    landing = self._entry(self.regions.nearest_free(dest.x, dest.y), frozenset(fired))
                    for r in landing - reach:
                        adders[r], parent[r] = (len(done) - 1,), self._from_region(where, tree)
                    if not landing <= reach:
                        origins |= landing
                        progressed = True
            if progressed:
                last = ()
                continue
            candidates = []
            for i, action in enumerate(self.actions):
                if i in used or action.mech is None or not action.mech.opens_way:
                    continue
                if action.key and action.key not in keys:
                    continue
                where = self._doable(action, reach, gate_cells)
                if where is None:
                    continue
                new_fired = frozenset(fired | {action.mech.line})
                if self._available(new_fired) == self._available(frozenset(fired)):
                    used.add(i)
                    continue
                candidates.append((i, action, where, new_fired))
            if not candidates:
                missing = self._missing(reach, keys)
                piece = self._missing_piece(frozenset(origins), frozenset(fired), reach, gate_cells,
                                            exit_lines, keys)
                return Plan(False, False, missing=f"{missing}; {piece}" if piece else missing,
                            searched=rounds)
            widening = None
            for i, action, where, new_fired in candidates:
                new_reach, new_cells, _ = self._reach_tree(frozenset(origins), new_fired)
                if not (new_reach <= reach and new_cells <= gate_cells):
                    widening = [(i, action, where)]
                    break
            if widening is None:  # every line that moves something new (one piece of a cut line)
                widening, together = [], frozenset(fired)
                for i, action, where, _ in candidates:
                    more = together | {action.mech.line}
                    if self._available(more) != self._available(together):
                        widening.append((i, action, where))
                        together = more
                    else:
                        used.add(i)
            chosen = widening
            last = ()
            for i, action, where in chosen:
                used.add(i)
                fired.add(action.mech.line)
                done.append((action, *where))
                last += (len(done) - 1,)

    def _from_region(self, where, tree) -> int | None:
        cell, region = where
        return region if region >= 0 else tree.get(("cell", cell))

    def _extract(self, done, adders, parent, key_by, tree, rounds, entered, jumped_into,
                 gate_cells_entered) -> Plan:
        """The actions the last one (the exit) depends on, in the order they were done: the
        actions that let the pilot into each region on the way, the keys their locks need, the
        lines fired earlier that the way into such a region still needs (a lift that comes
        down only to a floor another line lowered first), and for an action done from a moving
        sector's cell, the lines that let the pilot onto that cell."""
        cell_adders, cell_entered = gate_cells_entered
        needed: set[int] = set()
        jumps: dict[int, object] = {}
        stack = [len(done) - 1]
        fired_by = {action.mech.line: i for i, (action, _, _) in enumerate(done)
                    if action.mech is not None and action.mech.heights}
        while stack:
            index = stack.pop()
            if index in needed:
                continue
            needed.add(index)
            action, cell, region = done[index]
            if action.key and action.kind != "key" and action.key in key_by:
                stack.append(key_by[action.key])
            if region < 0:
                stack.extend(cell_adders.get(cell, ()))
                stack.extend(fired_by[line] for line in self._still_needed_cell(cell, cell_entered, cell_adders, done))
            region = region if region >= 0 else tree.get(("cell", cell))
            seen = set()
            while region is not None and region not in seen:
                seen.add(region)
                stack.extend(adders.get(region, ()))
                stack.extend(fired_by[line] for line in self._still_needed(region, entered, adders, done))
                if region in jumped_into:
                    jumps.setdefault(region, jumped_into[region])
                region = parent.get(region)
        steps = [self._step(*done[i]) for i in sorted(needed)]
        unroutable = [f"{jump.words()} into {self.region_words(region)}" for region, jump in jumps.items()]
        return Plan(True, False, steps, searched=rounds, unroutable=unroutable)

    def _still_needed(self, region, entered, adders, done) -> list[int]:
        """The lines fired before `region` was first reached, other than the ones that let it in,
        without which it is not reached: only lines moving a sector of a gate beside it."""
        if region not in entered:
            return []
        beside = {s for g in self._gates_of_region().get(region, ()) for s in self.regions.gates[g].sectors}
        return self._lines_without_which(entered[region], adders.get(region, ()), done, beside,
                                         lambda tree: region in tree[0])

    def _still_needed_cell(self, cell, cell_entered, cell_adders, done) -> list[int]:
        """The lines fired before gate cell `cell` was first reached, other than the ones that let
        it in, without which it is not reached: only lines moving a sector the cell touches."""
        if cell not in cell_entered:
            return []
        touched = set(self.regions.doom_grid.sectors_of(cell).tolist())
        return self._lines_without_which(cell_entered[cell], cell_adders.get(cell, ()), done, touched,
                                         lambda tree: cell in tree[1])

    def _lines_without_which(self, entered, adders, done, sectors, still_reached) -> list[int]:
        """Of the lines fired when a place was first entered (`entered`: its origins and fired
        lines), other than the ones its `adders` fired to let it in, those moving one of `sectors`
        without which the reach tree no longer gets there (`still_reached(tree)` is False)."""
        origins, fired = entered
        letting_in = {done[i][0].mech.line for i in adders if done[i][0].mech is not None}
        out = []
        for line in sorted(self._effective(fired) - letting_in):
            if not sectors & set(self.machinery.mechanisms[line].heights):
                continue
            if not still_reached(self._reach_tree(origins, fired - {line})):
                out.append(line)
        return out

    def _reach_tree(self, pos: frozenset[int], fired: frozenset[int]):
        key = (pos, self._effective(fired))
        hit = self._reach_cache.get(key)
        if hit is None:
            hit = self._reach_cache[key] = self._reach_uncached(pos, fired)
        return hit

    def _doable(self, action: _Action, reach, gate_cells):
        """(cell, region) to do the action from, or None. region -1: a gate cell."""
        for c in action.cells:
            r = self.regions.region_of[c]
            if r >= 0 and int(r) in reach:
                return c, int(r)
            if c in gate_cells:
                return c, -1
        return None

    def _missing(self, reach, keys) -> str:
        """Why the exit stays out of reach once nothing more helps."""
        parts: list[str] = []
        for ex in self.machinery.exits:
            action = next(a for a in self.actions if a.mech is ex)
            if not action.cells:
                parts.append(f"no cell to stand at to use exit line {ex.line}")
                continue
            r = int(self.regions.region_of[action.cells[0]])
            place = self.region_words(r) if r >= 0 else "a moving sector"
            locked = sorted({a.key for a in self.actions if a.key and a.kind != "key"} - set(keys))
            lacking = f"; keys never reached: {', '.join(locked)}" if locked else ""
            parts.append(f"no way into {place} (exit line {ex.line}) from the {len(reach)} regions "
                         f"reached{lacking}")
        return "; ".join(dict.fromkeys(re.sub(r" \(exit line \d+\)", " (an exit line)", p)
                                       if len(parts) > 3 else p for p in parts))

    def _missing_piece(self, origins, fired, reach, gate_cells, exit_lines, keys=frozenset()) -> str:
        """The piece the plan lacks, in words. With every line's heights available (as if all had
        fired, keys aside), either the exit is reachable, and then the lines that joins it needs
        but that stand beyond what was reached are named; or it is not, and the first move on the
        cheapest way there that the body cannot make at any height is named (a climb too high,
        too little headroom), or the walls all round."""
        moving = frozenset(line for line, mech in self.machinery.mechanisms.items() if mech.heights)
        everything = fired | moving
        exits = [a for a in self.actions if a.mech is not None and a.mech.line in exit_lines]

        def exit_joined(lines) -> bool:
            r, c, _ = self._reach_tree(origins, frozenset(lines))
            return any(self._doable(a, r, c) is not None for a in exits)

        if exit_joined(everything):
            need = set(moving - fired)
            for line in sorted(need):
                if exit_joined((need - {line}) | fired):
                    need.discard(line)
            beyond = [a for a in self.actions if a.mech is not None and a.mech.line in need
                      and (self._doable(a, reach, gate_cells) is None or (a.key and a.key not in keys))]
            if not beyond:
                return ""
            named = "; ".join(f"{_mechanism_words(a.mech, a.kind, 'line ' + str(a.mech.line))}"
                              f"{' (' + a.key + ' key)' if a.key else ''}" for a in beyond[:4])
            return (f"with every line set off the exit is joined; missing: a way to {named}, "
                    "which stands beyond what it opens or beyond the regions reached, or whose key "
                    "was never reached")
        return self._blocking_move(reach, exits)

    def _blocking_move(self, reach, exits) -> str:
        """The first move the body cannot make on the cheapest way from the reached regions to an
        exit's cells over free cells (a move through a sector some line moves costs little, a
        move that fails at the map's heights costs much), in words."""
        regions, m = self.regions, self.machinery
        goal = {int(c) for a in exits for c in a.cells}
        edges = regions.grid.edges.reshape(8, -1)
        moved = np.zeros(len(self.map.sectors), dtype=bool)
        moved[list(m.moved_sectors())] = True
        dist: dict[int, int] = {}
        queue: list[tuple[int, int]] = []
        for r in reach:
            for c in regions.regions[r].cells:
                dist[int(c)] = 0
                queue.append((0, int(c)))
        heapq.heapify(queue)
        prev: dict[int, tuple[int, int]] = {}
        end = None
        while queue:
            d, c = heapq.heappop(queue)
            if d > dist.get(c, d):
                continue
            if c in goal:
                end = c
                break
            for k in range(8):
                if not regions._valid[k, c]:
                    continue
                n = int(regions._dest[k, c])
                if not regions.free[n]:
                    continue
                if edges[k, c]:
                    w = 1
                elif moved[regions.doom_grid.sectors_of(c)].any() or moved[regions.doom_grid.sectors_of(n)].any():
                    w = 20
                else:
                    w = 1000
                if d + w < dist.get(n, 1 << 60):
                    dist[n], prev[n] = d + w, (c, k)
                    heapq.heappush(queue, (d + w, n))
        if end is None:
            return ("even with every line set off the exit's area is walled off from the regions "
                    "reached: only a teleporter or a way the map does not show leads in")
        steps, c = [], end
        while c in prev:
            p, k = prev[c]
            steps.append((p, c, k))
            c = p
        dg = regions.doom_grid
        for p, c, k in reversed(steps):
            if edges[k, p] or moved[dg.sectors_of(p)].any() or moved[dg.sectors_of(c)].any():
                continue
            f0, f1 = float(m.floors[dg.sectors_of(p)].max()), float(m.floors[dg.sectors_of(c)].max())
            c1 = float(m.ceilings[dg.sectors_of(c)].min())
            x, y = regions.grid.centre(c)
            what = (f"a climb of {f1 - f0:.0f} units" if f1 - f0 > regions.body.climb
                    else f"{c1 - max(f0, f1):.0f} units of headroom")
            return (f"even with every line set off the exit's area is not joined to the regions "
                    f"reached: the way there needs {what} at ({x:.0f}, {y:.0f}), which no line changes")
        return ""

    def steps_out_of_reach(self, plan: Plan) -> list[str]:
        """The steps of a plan made on another grid (the relaxed one) that this planner's grid
        does not reach when the plan's steps before them are done in order, in words: where the
        plan counts on a passage narrower than this grid resolves."""
        origins = set(self._entry(self.start_cells, frozenset()))
        fired: set[int] = set()
        keys: set[str] = set()
        out = []
        for step in plan.steps:
            action = next((a for a in self.actions if (step.kind == "key" and a.kind == "key"
                                                       and a.thing == step.thing)
                           or (step.kind != "key" and a.mech is not None and a.mech.line == step.line)),
                          None)
            if action is None:
                continue
            reach, cells, _ = self._reach_tree(frozenset(origins), frozenset(fired))
            locked = action.key is not None and action.kind != "key" and action.key not in keys
            if locked or self._doable(action, reach, cells) is None:
                out.append(f"{step.words} (reached only on the relaxed grid)")
            if action.kind == "key":
                keys.add(action.key)
            elif action.mech.is_teleport:
                dest = action.mech.destination
                origins |= self._entry(self.regions.nearest_free(dest.x, dest.y), frozenset(fired))
            elif action.mech.heights:
                fired.add(action.mech.line)
        return out

    # ----- words -------------------------------------------------------------------------------

    def region_words(self, region: int) -> str:
        """A region in general words: its size and where it lies from the start."""
        if region < 0:
            return "the area of a moving floor"
        reg = self.regions.regions[region]
        per_metre = self.regions.body.units_per_metre
        side = math.sqrt(reg.area) / per_metre
        size = "small area" if side < 6 else "room" if side < 20 else "large area"
        dx, dy = reg.centre[0] - self.start_point[0], reg.centre[1] - self.start_point[1]
        metres = math.hypot(dx, dy) / per_metre
        if metres < 8:
            return f"the {size} at the start"
        return f"the {size} {metres:.0f} m {compass(dx, dy)} of the start"

    def _step(self, action: _Action, cell: int, region: int) -> Step:
        grid = self.regions.grid
        stand = tuple(grid.centre(c) for c in action.cells[:8])
        mech = action.mech
        where = self.region_words(region)
        if action.kind == "key":
            words = f"the {action.key} key in {where}"
        elif mech.is_exit:
            words = "the secret exit" if mech.secret_exit else "the exit"
        elif action.kind == "teleport":
            words = f"the teleporter in {where}"
        elif action.kind == "kill":
            words = "kill the bosses (their death lowers a floor or opens a door)"
        else:
            words = _mechanism_words(mech, action.kind, where)
        kind = "exit" if mech is not None and mech.is_exit else action.kind
        facing = action.facing
        if facing is not None and cell is not None:  # face the line's middle from where one stands
            cx, cy = grid.centre(cell)
            facing = math.degrees(math.atan2(action.aim[1] - cy, action.aim[0] - cx)) % 360.0
        stand = (grid.centre(cell), *(p for p in stand if p != grid.centre(cell)))
        return Step(kind, mech.line if mech and mech.line >= 0 else None, action.thing, action.key,
                    tuple(mech.heights) if mech else (), stand, facing, action.aim, region, words)


def relaxed_body(body=None):
    """The body with its radius reduced by half a cell: on a grid of cell centres a passage the body
    fits through can still have no centre a full radius from both walls; this one never closes such
    a passage (and may open a slightly narrower one)."""
    body = body or doom_body()
    return dataclasses.replace(body, radius=body.radius - body.cell / 2.0)


def precheck(doom_map: DoomMap, skill: int = 3, body=None) -> tuple[Plan, LevelPlanner]:
    """The plan on the grid at the body's full radius; when that finds no exit, on the relaxed grid,
    then on the full and the relaxed grids whose cells also touch the sectors exactly a radius
    away (a strip two radii wide between higher floors is bridged: see vdsg/doom/grid.py); a plan
    found on any of those has `plan.relaxed` True. Last, the full grid and the most relaxed one
    with running jumps across gaps (vdsg/doom/jumps.py): a plan that needs one names it in
    `plan.unroutable`. The planner that made the plan comes with it."""
    planner = LevelPlanner(doom_map, skill, body)
    plan = planner.plan()
    if plan.reachable:
        return plan, planner
    searched = plan.searched
    for wide_body, touch_edge, jumps in ((relaxed_body(body), False, False), (body, True, False),
                                         (relaxed_body(body), True, False), (body, False, True),
                                         (relaxed_body(body), True, True)):
        wide = LevelPlanner(doom_map, skill, wide_body, touch_edge, jumps)
        second = wide.plan()
        searched += second.searched
        if second.reachable:
            second.relaxed = wide_body is not body or touch_edge
            second.searched = searched
            if second.relaxed:  # which steps the grid at the body's full radius does not reach
                second.unroutable = planner.steps_out_of_reach(second) + second.unroutable
            return second, wide
    return plan, planner


def _mechanism_words(mech: Mechanism, kind: str, where: str) -> str:
    row = mech.special
    what = {sp.DOOR: "opens a door", sp.LIFT: "lowers a lift", sp.PLATFORM: "starts a moving platform",
            sp.FLOOR: "lowers a floor" if row.motion in ("LNF", "HNF", "HNF+8") else "raises a floor",
            sp.CEILING: "raises a ceiling", sp.STAIRS: "builds stairs", sp.DONUT: "lowers a floor"}.get(
        row.action, "moves a sector")
    key = f"{row.key} " if row.key else ""
    if kind == "push":
        return f"the {key}door in {where}"
    if kind == "switch":
        return f"the {key}switch that {what}, in {where}"
    if kind == "gun":
        return f"the wall to shoot that {what}, in {where}"
    return f"the line to cross that {what}, in {where}"


def _blocked(x0, y0, x1, y1, walls: np.ndarray) -> bool:
    """Whether the segment (x0, y0)-(x1, y1) crosses any wall segment."""
    if walls.size == 0:
        return False
    ax, ay, bx, by = walls[:, 0], walls[:, 1], walls[:, 2], walls[:, 3]
    d1 = (bx - ax) * (y0 - ay) - (by - ay) * (x0 - ax)
    d2 = (bx - ax) * (y1 - ay) - (by - ay) * (x1 - ax)
    d3 = (x1 - x0) * (ay - y0) - (y1 - y0) * (ax - x0)
    d4 = (x1 - x0) * (by - y0) - (y1 - y0) * (bx - x0)
    return bool(np.any((d1 * d2 < 0) & (d3 * d4 < 0)))


# A time limit that fits the map: FIT_FACTOR times what the plan takes at the pilot's running pace
# (its legs in straight lines between where each step is done, plus one door or lift cycle per
# step), never less than FIT_FLOOR_S. The factor allows for the route's detours round walls, the
# fights on the way and the items fetched; the floor is the limit E1M1's runs were measured under.
FIT_FACTOR = 3.0
FIT_FLOOR_S = 180.0
# The player's top running speed, map units per tic: the engine's run thrust (forwardmove 50 × 2048)
# against its friction (0xE800/0x10000) settles at 50 × 2048 / 65536 / (1 − 0.90625) ≈ 16.7; the
# odometer measures 66.3 per 4-tic decision in play (docs/measurements.md).
RUN_UNITS_PER_TIC = DOOM_RUN_THRUST / (1 - DOOM_FRICTION)


def plan_walk_length(plan: Plan, start: tuple[float, float]) -> float:
    """Map units along the plan in straight legs: the start, then each step's first stand place."""
    length, here = 0.0, start
    for step in plan.steps:
        there = step.stand[0] if step.stand else step.aim
        length += math.hypot(there[0] - here[0], there[1] - here[1])
        here = there
    return length


def fitting_time_limit_s(plan: Plan, start: tuple[float, float], pace_per_decision: float,
                         tics_per_decision: int, tics_per_second: float, cycle_tics: int) -> float:
    """The game-time limit (seconds) that fits the plan: FIT_FACTOR × (its walk at the pilot's
    `pace_per_decision` map units + one `cycle_tics` per step), at least FIT_FLOOR_S. An
    unreachable exit gets the floor (the plan cannot say how long the way is)."""
    if not plan.reachable:
        return FIT_FLOOR_S
    tics = plan_walk_length(plan, start) / pace_per_decision * tics_per_decision
    tics += len(plan.steps) * cycle_tics
    return max(FIT_FLOOR_S, math.ceil(FIT_FACTOR * tics / tics_per_second))
