"""The causal plan in the loop: which step of the level plan comes next, and which are done.

The level plan (vdsg/doom/levelplan.py) is made once per map at the episode's start. Each
decision this tracker is told the pilot's position and the live sector heights, and marks a step
done when what it was for has happened:

- a key: the key is held;
- a switch or a door to push: USE was pressed facing its line, or a sector it moves has left
  its starting heights (read with `Machinery.state_of`); a press after which nothing it moves has
  moved within `answer_within` observations is undone (the engine did not take it);
- a line to cross, a teleporter: the pilot's centre crossed the line between two decisions (a
  teleporter: or the pilot stands in its destination sector), or a sector it moves has moved;
- a wall to shoot: a sector it moves has moved.

The pending steps become route targets (where to stand, what to look at), in plan order; the
navigator pursues the first it can route to when the exit itself is not routable. A step the
navigator gave up on (its no-progress watchdog) is skipped until the plan is replanned, which
happens whenever a step is done, or until RETRY_AFTER decisions have passed (at most
RETRIES_AT_MOST times).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vdsg.doom.grid import DoomGrid
from vdsg.doom.levelplan import Plan, Step
from vdsg.doom.machinery import Machinery
from vdsg.navigator.navigator import DEFAULT_WATCH_DECISIONS
from vdsg.navigator.route import Target

ACTING_KINDS = ("switch", "push", "walk", "gun", "teleport")  # the steps that set off a line
# How many times a step is set off again because its door or lift went back before the next step
# was done; after that it stays done (the next step is pursued, or exploring finds the way),
# rather than the pilot walking back to the same switch for the rest of the episode.
AGAIN_AT_MOST = 2
# A step given up on is tried again after this many observations (decisions) with no other step
# done — what stopped it (a lift blocked by a monster, a door a fight kept the pilot from) may
# be gone — and at most RETRIES_AT_MOST times; a step done in between clears every skip at once.
RETRY_AFTER = 2 * DEFAULT_WATCH_DECISIONS
RETRIES_AT_MOST = 3


@dataclass
class StepState:
    step: Step
    index: int
    done: bool = False
    how: str = ""  # why it counts as done, in words
    skipped: bool = False  # given up on since the last replan
    seen_moved: bool = False  # its sectors were seen away from their start since it was done
    # The pilot stood in one of its sectors since it was done: the door was passed or the lift
    # boarded, so it is not set off again when it goes back.
    entered: bool = False
    again: int = 0  # times set off again (at most AGAIN_AT_MOST)
    skipped_at: int = 0  # the observation it was last skipped at
    retries: int = 0  # times tried again after a skip with no other step done (at most RETRIES_AT_MOST)
    pressed_at: int | None = None  # the observation a press counted it done, until a sector moved
    pressed_heights: tuple[tuple[float, float], ...] = ()  # its sectors' heights at that press


class PlanProgress:
    """One episode's progress along one level plan."""

    def __init__(self, plan: Plan, machinery: Machinery, dg: DoomGrid, answer_within: int) -> None:
        """`answer_within`: the observations after a press within which a sector it moves must have
        moved (the map source's count: a second of game time and a look at the live heights), or
        the press counts as not taken by the engine (the use ray turned off the line mid-press, or
        fell short) and the switch is pressed again, at most AGAIN_AT_MOST times."""
        self.plan, self.machinery, self.dg = plan, machinery, dg
        self.answer_within = answer_within
        self.states = [StepState(s, i) for i, s in enumerate(plan.steps)]
        self._start = {s.index: (float(s.floor), float(s.ceiling)) for s in dg.map.sectors}
        self._last: tuple[float, float] | None = None
        self.notes: list[str] = []  # what happened since the last `take_notes`
        self._set_off: list[int] = []  # sectors of the steps done since the last `take_set_off`
        self._targets: dict[tuple[int, int], Target] = {}
        self.observations = 0

    # ----- the plan's words --------------------------------------------------------------------

    def sentences(self) -> list[str]:
        """The plan as sentences for the record header: the whole plan first, then one per step."""
        out = [self.plan.sentence()]
        out += [f"step {s.index + 1}: {s.step.kind}: {s.step.words}" for s in self.states]
        return out

    def progress_words(self) -> str:
        """'step 2 of 5 (the switch that lowers a lift, in ...)'; '' without a plan."""
        if not self.plan.reachable or not self.states:
            return ""
        pending = self.pending()
        done = sum(s.done for s in self.states)
        if not pending:
            return f"plan: all {len(self.states)} steps done"
        return f"plan: {done} of {len(self.states)} steps done, next {pending[0].step.words}"

    def take_set_off(self) -> list[int]:
        """The sectors moved by the steps that set off a line since the last call, once."""
        sectors, self._set_off = self._set_off, []
        return sectors

    def take_notes(self) -> list[str]:
        notes, self.notes = self.notes, []
        return notes

    # ----- what the episode tells it -----------------------------------------------------------

    def observe(self, x: float, y: float, keys_held: frozenset[str], pressed_line: int | None) -> None:
        """The pilot at (x, y) holding `keys_held`; `pressed_line`: the line USE was last pressed
        on since the previous call (None: no press)."""
        last, self._last = self._last, (x, y)
        self.observations += 1
        self._note_use(x, y)
        self._undo_returned()
        self._undo_unanswered()
        self._retry_skipped()
        for state in self.states:
            if state.done:
                continue
            how = self._done_how(state.step, last, (x, y), keys_held, pressed_line)
            if how:
                state.done, state.how = True, how
                state.seen_moved = bool(state.step.sectors) and self._moved(state.step.sectors)
                if how == "pressed" and state.step.sectors:
                    state.pressed_at, state.pressed_heights = self.observations, self._heights(state.step.sectors)
                self.notes.append(f"plan step {state.index + 1} done: {state.step.words} ({how})")
                if state.step.kind in ACTING_KINDS:
                    self._set_off.extend(state.step.sectors)
                for other in self.states:  # a step done: replan, skipped steps are tried again
                    other.skipped, other.retries = False, 0

    def _note_use(self, x: float, y: float) -> None:
        """Mark the done steps whose sectors the pilot stands in (the sector is looked up only
        while some done step with sectors is not yet marked)."""
        open_ = [state for state in self.states if state.done and not state.entered and state.step.sectors]
        if not open_:
            return
        here = self.dg.sector_at(x, y)
        for state in open_:
            if here is not None and here in state.step.sectors:
                state.entered = True

    def _undo_returned(self) -> None:
        """A repeatable line whose door or lift has gone back to its start before the next step
        was done (the lift came back up before the pilot got on) is to be set off again. Not a
        door to push (the route opens a door on its way itself), not a step whose door or lift
        the pilot has stood in since it was done (passed it, boarded it): it served, and walking
        back to set it off again would undo the progress it made; and not more than
        AGAIN_AT_MOST times."""
        for i, state in enumerate(self.states):
            step = state.step
            if not state.done or step.kind not in ACTING_KINDS or step.line is None or not step.sectors:
                continue
            if step.kind == "push" or state.entered or state.again >= AGAIN_AT_MOST:
                continue
            mech = self.machinery.mechanisms.get(step.line)
            if mech is None or not mech.special.repeatable or self.machinery.cycle_tics(step.line) is None:
                continue
            later = self.states[i + 1] if i + 1 < len(self.states) else None
            moved = self._moved(step.sectors)
            state.seen_moved |= moved
            if later is not None and not later.done and state.seen_moved and not moved:
                last_time = "; the last time" if state.again + 1 == AGAIN_AT_MOST else ""
                self._again(state, f"its sectors went back before step {later.index + 1} was done{last_time}")

    def _undo_unanswered(self) -> None:
        """A step counted done by a press after which none of its sectors has moved within
        `answer_within` observations is to be pressed again: the engine did not take the press.
        Not once a later step is done (it served), nor more than AGAIN_AT_MOST times."""
        for i, state in enumerate(self.states):
            if not state.done or state.pressed_at is None:
                continue
            if self._heights(state.step.sectors) != state.pressed_heights:
                state.pressed_at = None  # it moved: the press was taken
                continue
            waited = self.observations - state.pressed_at
            later = self.states[i + 1] if i + 1 < len(self.states) else None
            if waited < self.answer_within or (later is not None and later.done):
                continue
            state.pressed_at = None
            if state.again >= AGAIN_AT_MOST:
                continue
            self._again(state, f"pressed, but nothing it moves moved in {waited} decisions "
                               f"(the engine did not take the press)")

    def _again(self, state: StepState, why: str) -> None:
        """The step is to be set off again (counted in `again`), with a note why."""
        state.done, state.how, state.seen_moved, state.entered = False, "", False, False
        state.again += 1
        self.notes.append(f"plan step {state.index + 1} again: {why}")

    def _heights(self, sectors) -> tuple[tuple[float, float], ...]:
        return tuple((float(self.dg.floors[s]), float(self.dg.ceilings[s])) for s in sectors)

    def _done_how(self, step: Step, last, now, keys_held, pressed_line) -> str:
        if step.kind == "key":
            return "taken" if step.key in keys_held else ""
        if step.kind not in ACTING_KINDS:
            return ""
        stacked = any(sector in self.machinery.stacks for sector in step.sectors)
        if self._moved(step.sectors) and not stacked:  # a raise that adds up: another line may have moved it
            return "its sector moved"
        if step.kind in ("switch", "push") and pressed_line is not None and pressed_line == step.line:
            return "pressed"
        if step.kind in ("walk", "teleport") and step.line is not None and last is not None:
            line = self.dg.map.linedefs[step.line]
            if _crosses(last, now, line.v1, line.v2):
                return "crossed"
        if step.kind == "teleport" and step.line is not None:
            mech = self.machinery.mechanisms.get(step.line)
            if mech is not None and mech.destination is not None:
                here = self.dg.sector_at(*now)
                if here is not None and here == mech.destination.sector:
                    return "teleported"
        return ""

    def _moved(self, sectors) -> bool:
        """Whether any of `sectors` is in another state of its machinery than at the map's start."""
        for sector in sectors:
            live = self.machinery.state_of(sector, float(self.dg.floors[sector]),
                                           float(self.dg.ceilings[sector]))
            if live != self.machinery.state_of(sector, *self._start[sector]):
                return True
        return False

    # ----- what the navigator asks -------------------------------------------------------------

    def _retry_skipped(self) -> None:
        for state in self.states:
            if (state.skipped and not state.done and state.retries < RETRIES_AT_MOST
                    and self.observations - state.skipped_at >= RETRY_AFTER):
                state.skipped = False
                state.retries += 1
                last = "; the last time" if state.retries == RETRIES_AT_MOST else ""
                self.notes.append(f"plan step {state.index + 1} tried again, {RETRY_AFTER} decisions "
                                  f"after it was given up on{last}: {state.step.words}")

    def pending(self) -> list[StepState]:
        return [s for s in self.states if not s.done and s.step.kind != "exit"]

    def skip(self, index: int, why: str) -> None:
        for state in self.states:
            if state.index == index and not state.skipped:
                state.skipped, state.skipped_at = True, self.observations
                self.notes.append(f"plan step {index + 1} skipped: {why}")

    def targets(self, x: float, y: float, keys_held: frozenset[str], key_target) -> list[Target]:
        """The route targets of the pending steps, in plan order: a key (`key_target(colour)`, the
        map source's own target for it), a switch, a door, a line to cross, a teleporter; skipped
        steps and steps whose key is not held yet are left out."""
        out = []
        for state in self.pending():
            step = state.step
            if state.skipped:
                continue
            if step.kind == "key":
                target = key_target(step.key) if step.key not in keys_held else None
            elif step.kind not in ACTING_KINDS or (step.key is not None and step.key not in keys_held):
                continue
            else:
                target = self._target(state, x, y)
            if target is not None and target.cells.size:
                out.append(target)
        return out

    def _target(self, state: StepState, x: float, y: float) -> Target | None:
        step = state.step
        side = 0
        if step.kind in ("walk", "teleport") and step.line is not None:
            line = self.dg.map.linedefs[step.line]
            side = 1 if _side(line.v1, line.v2, (x, y)) > 0 else -1
        key = (state.index, side)
        if key not in self._targets:
            self._targets[key] = Target("step", ("step", state.index, side), self._cells(step, side),
                                        step.words, tuple(step.aim),
                                        aim=tuple(step.aim) if step.kind in ("switch", "push", "gun") else None,
                                        payload=state)
        return self._targets[key]

    def _cells(self, step: Step, side: int) -> np.ndarray:
        grid = self.dg.grid
        if step.kind in ("walk", "teleport") and step.line is not None:
            # The free cells just beyond the line from where the pilot is: walking there crosses it.
            line = self.dg.map.linedefs[step.line]
            (x1, y1), (x2, y2) = line.v1, line.v2
            sx, sy = x2 - x1, y2 - y1
            length = math.hypot(sx, sy) or 1.0
            gx, gy = np.meshgrid(grid.centres_x(), grid.centres_y())
            along = ((gx - x1) * sx + (gy - y1) * sy) / length
            across = ((gx - x1) * sy - (gy - y1) * sx) / length
            reach = self.dg.body.radius + grid.cell
            # Beside its length by up to the body's radius: a line cut into pieces (each carrying
            # the special) can have a piece too near a wall for any free cell to face it.
            beside = self.dg.body.radius
            near = ((along >= -beside) & (along <= length + beside) & (np.abs(across) <= reach)
                    & grid.free)
            near &= (across * side < 0) if side else True
            return np.flatnonzero(near.reshape(-1)).astype(np.int64)
        cells = []
        for px, py in step.stand:
            cell = grid.cell_of(px, py)
            if cell is not None and grid.free.reshape(-1)[grid.flat(cell)]:
                cells.append(grid.flat(cell))
        return np.array(sorted(set(cells)), dtype=np.int64)


def _side(a, b, p) -> float:
    return (p[0] - a[0]) * (b[1] - a[1]) - (p[1] - a[1]) * (b[0] - a[0])


def _crosses(p0, p1, a, b) -> bool:
    """Whether the segment p0→p1 crosses the line segment a–b."""
    d1, d2 = _side(a, b, p0), _side(a, b, p1)
    d3 = (p1[0] - p0[0]) * (a[1] - p0[1]) - (p1[1] - p0[1]) * (a[0] - p0[0])
    d4 = (p1[0] - p0[0]) * (b[1] - p0[1]) - (p1[1] - p0[1]) * (b[0] - p0[0])
    return d1 * d2 < 0 and d3 * d4 < 0
