"""A scripted pilot for the Wolfenstein engine tests: route on the tile grid, open doors, fight, exit.

It reads only the Observation and its WolfDetail (no engine internals), which is what a runtime
has: breadth-first routes over the grid (doors it may open count as floor), one USE press when
the faced tile is a shut door on the route, keys before the locked doors that need them, turn
and fire at the nearest visible enemy, and USE on the elevator switch from the tile beside it.
"""

from __future__ import annotations

import math
from collections import deque

from vdsg.engines.base import Observation
from vdsg.wolf.engine.detail import WolfDetail, tile_centre
from vdsg.spec import Button, ButtonVector, MaskedCommand, concrete_atoms, mask_command


def command(*buttons: Button, turn_deg: float | None = None) -> MaskedCommand:
    """A masked command with no order in force, exactly as the runtime would hand it over."""
    return mask_command(ButtonVector(tuple(b in buttons for b in Button), turn_deg), concrete_atoms(), [])

STEPS = ((1, 0), (-1, 0), (0, 1), (0, -1))


def angle_to(dx: float, dy: float, heading: float) -> float:
    """Signed turn (degrees, CCW positive) from `heading` to the direction (dx, dy)."""
    return (math.degrees(math.atan2(dy, dx)) - heading + 180) % 360 - 180


def _turn(diff: float, limit: float = 40.0) -> tuple[list[Button], float | None]:
    amount = max(-limit, min(limit, diff))
    if abs(amount) < 0.5:
        return [], None
    return [Button.TURN_LEFT if amount > 0 else Button.TURN_RIGHT], amount


class Pilot:
    """Decides one command per observation; counts the decisions it spent at doors."""

    def __init__(self) -> None:
        self.fired_last = False
        self.door_decisions = 0
        self.decisions = 0

    # --- routing ----------------------------------------------------------------------------------

    def _passable(self, d: WolfDetail, col: int, row: int) -> bool:
        if not (0 <= col < 64 and 0 <= row < 64):
            return False
        door = d.door_at(col, row)
        if door is not None:
            return door.can_open
        return not d.grid.wall_code[row, col] and not d.grid.obstacle[row, col]

    def route(self, d: WolfDetail, goal: tuple[int, int]) -> list[tuple[int, int]] | None:
        start = d.player.tile
        previous = {start: start}
        queue = deque([start])
        while queue:
            tile = queue.popleft()
            if tile == goal:
                path = [tile]
                while path[-1] != start:
                    path.append(previous[path[-1]])
                return path[::-1]
            for dx, dy in STEPS:
                nxt = (tile[0] + dx, tile[1] + dy)
                if nxt not in previous and self._passable(d, *nxt):
                    previous[nxt] = tile
                    queue.append(nxt)
        return None

    def goal(self, d: WolfDetail) -> tuple[tuple[int, int], float | None]:
        """The tile to reach and, at the exit, the heading to face the switch."""
        for col, row in d.grid.elevator_switches:
            for side, heading in ((-1, 0.0), (1, 180.0)):
                stand = (col + side, row)
                if self._passable(d, *stand) and self.route(d, stand) is not None:
                    return stand, heading
        keys = [s for s in d.statics if s.kind == "key" and not s.taken and self.route(d, s.tile)]
        if keys:
            return min(keys, key=lambda s: len(self.route(d, s.tile))).tile, None
        return d.player.tile, None

    # --- deciding --------------------------------------------------------------------------------

    def decide(self, obs: Observation):
        self.decisions += 1
        d: WolfDetail = obs.detail
        p = d.player
        enemies = [a for a in d.actors if a.alive and a.visible]
        if enemies:
            target = min(enemies, key=lambda a: a.distance)
            diff = angle_to(target.x - p.x, target.y - p.y, p.angle_deg)
            buttons, turn = _turn(diff, 30.0)
            if abs(diff) < 6 and not self.fired_last and not p.attacking:
                buttons.append(Button.TRIGGER)
                self.fired_last = True
            else:
                self.fired_last = False
            return command(*buttons, turn_deg=turn)
        self.fired_last = False
        goal, final_heading = self.goal(d)
        path = self.route(d, goal)
        if path is None or len(path) == 1:
            if final_heading is not None:
                diff = angle_to(math.cos(math.radians(final_heading)), math.sin(math.radians(final_heading)),
                                p.angle_deg)
                buttons, turn = _turn(diff)
                if abs(diff) < 30 and d.use_target.elevator_ok:
                    buttons.append(Button.USE)
                return command(*buttons, turn_deg=turn)
            return command(Button.TURN_LEFT, turn_deg=20.0)
        nxt = path[1]
        door = d.door_at(*nxt)
        if door is not None and not door.passable:
            self.door_decisions += 1
            cx, cy = tile_centre(*nxt)
            diff = angle_to(cx - p.x, cy - p.y, p.angle_deg)
            buttons, turn = _turn(diff)
            if d.use_target.door_id == door.id and door.state in ("closed", "closing") and abs(diff) < 40:
                buttons.append(Button.USE)
            return command(*buttons, turn_deg=turn)
        aim = path[2] if len(path) > 2 and self._straight(path[0], path[1], path[2]) else nxt
        cx, cy = tile_centre(*aim)
        diff = angle_to(cx - p.x, cy - p.y, p.angle_deg)
        buttons, turn = _turn(diff)
        if abs(diff) < 35:
            buttons.append(Button.FORWARD)
        return command(*buttons, turn_deg=turn)

    @staticmethod
    def _straight(a: tuple[int, int], b: tuple[int, int], c: tuple[int, int]) -> bool:
        return (b[0] - a[0], b[1] - a[1]) == (c[0] - b[0], c[1] - b[1])


def fly(engine, seed: int, decisions: int) -> tuple[Observation, Pilot]:
    """Reset with `seed` and let the pilot play up to `decisions` decisions."""
    pilot = Pilot()
    obs = engine.reset(seed)
    for _ in range(decisions):
        if obs.terminal:
            break
        obs = engine.step(pilot.decide(obs), engine.units.tics_per_decision)
    return obs, pilot
