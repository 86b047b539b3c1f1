"""When to press USE: facing, within the use range, the front of a line worth using right now.

Worth using: an exit switch; a closed door (never a rising one: a second USE on a rising door
sends it back down) whose key is held; a lift switch with its lift resting at the top. DOOM's USE
acts on the press (held down it acts once), so after a decision with USE the next one releases
it; and a line is pressed again only once the live heights have been looked at since, so a press
whose effect the navigator has not seen yet is never repeated on top of it.
"""

from __future__ import annotations

from vdsg.doom.grid import DoomGrid
from vdsg.doom.doors import EXITS, SWITCH_LIFTS, Features, use_target


class UseButton:
    """The USE decisions of one episode."""

    def __init__(self, dg: DoomGrid, features: Features):
        self.dg, self.features = dg, features
        self._pressed_last = False
        self._pressed_at: dict[int, int] = {}  # line → the height look it was last pressed at
        self.wanted_lines: frozenset[int] = frozenset()  # switches the level plan wants pressed
        self.pressed_line: int | None = None  # the line the last press was aimed at

    def decide(self, x: float, y: float, angle_deg: float, keys_held: frozenset[str]) -> bool:
        line = self._worth_using(x, y, angle_deg, keys_held)
        press = line is not None and not self._pressed_last
        self._pressed_last = press
        if press:
            self.pressed_line = line
        return press

    def take_pressed_line(self) -> int | None:
        """The line of the last press since the previous call (None: none), once."""
        line, self.pressed_line = self.pressed_line, None
        return line

    def _worth_using(self, x: float, y: float, angle_deg: float, keys_held) -> int | None:
        """The line worth pressing USE on now, None when there is none."""
        dg, features = self.dg, self.features
        hit = use_target(dg.map, dg.segments, x, y, angle_deg, dg.body.use_range, dg.floors,
                         dg.ceilings)
        if hit is None or not hit.from_front:
            return None
        if hit.special in EXITS and EXITS[hit.special][0] == "switch":
            return hit.line
        if self._pressed_at.get(hit.line, -1) >= dg.height_looks:
            return None
        wanted = hit.line in self.wanted_lines and hit.line not in features.line_doors
        for sector in features.line_doors.get(hit.line, ()):
            key = features.doors[sector].key
            if key is None or key in keys_held:
                wanted |= dg.door_closed(sector)
        if hit.special in SWITCH_LIFTS:
            for sector in features.line_lifts.get(hit.line, ()):
                wanted |= dg.lift_waiting_up(sector, features.lifts[sector].high)
        if wanted:
            self._pressed_at[hit.line] = dg.height_looks
        return hit.line if wanted else None
