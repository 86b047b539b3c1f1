"""The Wolfenstein 3D lane: the bundled engine, its situation report, and the tile-grid navigator.

`build_wolf_engine(cfg)` makes the engine from a RunConfig; `wolf_lane(cfg, engine)` wires the
situation report (vdsg/wolf/situation.py) and the navigator over the tile map (vdsg/wolf/mapsource.py)
behind the same Situation and Router protocols the DOOM lane uses, so everything after the facts
is the runtime both engines share. The lane also keeps the door ledger: how many decisions were
spent at doors (see DoorLedger), counted from the record lines the referee writes.
"""

from __future__ import annotations

import json
import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Mapping

from vdsg.engines.base import Observation
from vdsg.wolf.engine import WolfEngine
from vdsg.wolf.engine.constants import DOOR_OPEN_MAX, DOOR_STEP, TICS_PER_SECOND
from vdsg.errors import EngineError
from vdsg.facts import Facts
from vdsg.lane import Lane
from vdsg.senses.eye.sense import EyeSense
from vdsg.senses.motion import MotionSense
from vdsg.navigator.navigator import Navigator, navigator_header
from vdsg.navigator.steering import NavigatorRouter
from vdsg.wolf.mapsource import wolf_navigator
from vdsg.wolf.sentences import DOOR_PHRASES, is_door_sentence
from vdsg.referee import Hooks
from vdsg.wolf.situation import WolfSituation

DOOR_DEFINITION = ("a decision is spent at a door when the route it executed had, as its next step, a "
                   "door tile not yet fully open (or one opening that the pilot stands beside): the "
                   "pilot turning to the door, pressing USE on it, or holding still while it opens; "
                   "its route sentence then begins 'turning to the door', 'opening the door' or "
                   "'waiting for the door'. The share is those decisions over all decisions")


# The engine's floor for a door: a closed door opens by DOOR_STEP a tic from 0 to DOOR_OPEN_MAX
# (64 tics), and the pilot cannot pass before. A door sentence names its door's tile "at (x, y)".
# A passage is one opening of a door: a run of "opening the door" decisions on one tile. A door
# passed twice (there and back, after it closed again: the engine closes it 300 tics after it
# opened) is two passages, and the floor counts it twice.
DOOR_OPEN_TICS = math.ceil(DOOR_OPEN_MAX / DOOR_STEP)
_DOOR_TILE = re.compile(r" at \((\d+), (\d+)\)")


def build_wolf_engine(cfg) -> WolfEngine:
    """The bundled engine for a RunConfig: map number (default 1), difficulty (the engine's default
    when cfg.skill is None), the user's data folder, and the game-time limit in tics."""
    if cfg.iwad or cfg.pwads:
        raise EngineError("--iwad and --wad are DOOM options; Wolfenstein reads its maps from --data DIR")
    options = {"map_number": _map_number(cfg.map), "data_dir": Path(cfg.data_dir) if cfg.data_dir else None,
               "timeout_tics": _timeout_tics(cfg.timeout_s)}
    if cfg.skill is not None:
        options["difficulty"] = cfg.skill
    return WolfEngine(**options)


def wolf_lane(cfg, engine: WolfEngine) -> Lane:
    nav = None
    if cfg.navigate:
        # The level as the engine reports it at the start of this seed's episode: the navigator's
        # map. The referee resets again before its first decision (resets are deterministic).
        nav = wolf_navigator(engine.reset(cfg.seed).detail, engine.units)
    ledger = DoorLedger(tics_per_decision=engine.units.tics_per_decision)
    report = WolfSituation(engine.units)
    if nav is not None:
        report.set_reachability(lambda pickup_id: pickup_id not in nav.memory.given_up)
    header = {"navigator": None if nav is None else wolf_navigator_header(nav), "doors": DOOR_DEFINITION}
    # The same senses as on DOOM, in tiles: the odometer and the stuck rule as the actuator's
    # escape, and the eye taught by the renderer's own ray per column.
    motion = MotionSense(engine.units, nav)
    senses: list = [motion]
    if cfg.eye:
        from vdsg.wolf.teacher import WolfTeacher

        senses.append(EyeSense(engine.units, WolfTeacher(engine.units), odometer=motion.odometer))
    return Lane(situation=WolfLaneSituation(report, nav, ledger),
                router=NavigatorRouter(nav) if nav is not None else None, escape=motion, senses=tuple(senses),
                header=header, hooks=Hooks(on_decision=[ledger.on_decision]),
                extras={"navigator": nav, "doors": ledger})


@dataclass
class DoorLedger:
    """Decisions of the episode, those spent at doors (DOOR_DEFINITION), and USE presses on doors.

    Counted from each decision's record line (`count`), live through the referee's on_decision
    hook or afterwards from a record (`door_tally_of_record`): the same lines give the same figures.
    """

    decisions: int = 0
    at_doors: int = 0
    door_presses: int = 0
    passages: int = 0
    doors: set[tuple[int, int]] = field(default_factory=set)  # the door tiles the pilot was at
    tics_per_decision: int | None = None
    _opening: tuple[int, int] | None = None  # the door of the previous decision's "opening" sentence

    def reset(self) -> None:
        self.decisions = self.at_doors = self.door_presses = self.passages = 0
        self.doors = set()
        self._opening = None

    def count(self, line: Mapping) -> None:
        """One decision line: at a door when its route sentence says so; a USE press on a door when
        USE was pressed while "opening the door"."""
        self.decisions += 1
        sentence = line.get("route") or ""
        opening = None
        if is_door_sentence(sentence):
            self.at_doors += 1
            found = _DOOR_TILE.search(sentence)
            tile = (int(found.group(1)), int(found.group(2))) if found else None
            if tile is not None:
                self.doors.add(tile)
                if DOOR_PHRASES["door-open"] in sentence:
                    opening = tile
                    if tile != self._opening:
                        self.passages += 1
            if DOOR_PHRASES["door-open"] in sentence and "use" in line.get("buttons", {}).get("pressed", ()):
                self.door_presses += 1
        self._opening = opening

    def on_decision(self, obs: Observation, facts: Facts, line: dict) -> None:
        self.count(line)

    @property
    def share(self) -> float:
        return self.at_doors / self.decisions if self.decisions else 0.0

    @property
    def floor(self) -> float | None:
        """The engine's floor in decisions: DOOR_OPEN_TICS for each passage through a door."""
        if not self.tics_per_decision:
            return None
        return self.passages * DOOR_OPEN_TICS / self.tics_per_decision

    @property
    def over_floor(self) -> float | None:
        """Decisions at doors over the engine's floor (1.0: not a decision more than the doors take)."""
        floor = self.floor
        return self.at_doors / floor if floor else None

    def to_json(self) -> dict:
        over = self.over_floor
        return {"decisions": self.decisions, "at_doors": self.at_doors, "door_presses": self.door_presses,
                "share": round(self.share, 4), "doors": len(self.doors), "passages": self.passages,
                "floor": self.floor,
                "over_floor": None if over is None else round(over, 3)}


class WolfLaneSituation:
    """The Wolfenstein situation report, after telling the navigator what the engine reports now."""

    def __init__(self, report: WolfSituation, nav: Navigator | None, ledger: DoorLedger) -> None:
        self.inner = report
        self.nav = nav
        self.ledger = ledger
        self._last_tic: int | None = None

    def report(self, obs: Observation) -> Facts:
        new_episode = self._last_tic is None or obs.tic < self._last_tic
        self._last_tic = obs.tic
        if new_episode:
            self.ledger.reset()
        if self.nav is not None:
            if new_episode:
                self.nav.reset(obs.detail)
            else:
                self.nav.update(obs.detail)
        return self.inner.report(obs)


def door_tally_of_record(path: str | Path) -> DoorLedger:
    """The door ledger of a recorded run, from its decision lines alone."""
    ledger = DoorLedger()
    with open(path, encoding="utf-8") as lines:
        for text in lines:
            line = json.loads(text)
            if line.get("type") == "header":
                ledger.tics_per_decision = (line.get("units") or {}).get("tics_per_decision")
            elif line.get("type") == "decision":
                ledger.count(line)
    return ledger


def wolf_navigator_header(nav: Navigator) -> dict:
    doors = nav.source.doors
    return navigator_header(
        nav, [{"tile": list(t.key[1]), "what": t.label} for t in nav.source.exit_targets],
        doors=len(doors), locked_doors=sorted({d.lock for d in doors.values() if d.lock not in ("none", "elevator")}))


def _map_number(text: str | None) -> int:
    if text is None:
        return 1
    try:
        return int(str(text).strip())
    except ValueError:
        raise EngineError(f"map `{text}` is not a Wolfenstein map number (1, 2, 3, ...)") from None


def _timeout_tics(seconds: float) -> int:
    if not (isinstance(seconds, (int, float)) and math.isfinite(seconds) and seconds > 0):
        raise EngineError(f"timeout `{seconds}` s is not a positive number of seconds")
    return max(1, int(round(seconds * TICS_PER_SECOND)))
