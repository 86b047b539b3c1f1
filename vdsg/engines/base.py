"""The engine boundary: the only code that talks to an engine sits behind this protocol (docs/design.md §3).

Call order, the way i_system.h writes it down:
  1. The caller constructs an engine with its configuration; a bad configuration raises EngineError
     (or WadError / MapFormatError) from the constructor, before any episode exists.
  2. `reset(seed)` starts an episode and returns its first Observation. Two resets with the same
     seed return the same first observation.
  3. `step(command, tics)` holds the masked command for `tics` tics and returns what the engine
     observed after them. Only a MaskedCommand (spec.mask.mask_command's type) is accepted. Calling
     step before reset, or after an observation with `terminal` set, raises EngineError.
  4. `close()` releases the engine; calling it again does nothing. Engines are context managers.
The guards of 2–4 are written once, in vdsg/engines/guard.py, and every engine uses them;
vdsg/engines/conformance.py (`check_engine`) checks an engine against this whole contract.
Each engine declares `detail_type`, the class of its Observation's `detail` (DOOM's DoomDetail,
Wolfenstein's WolfDetail, the fake engine's FakeDetail): `Observation[DoomDetail]` is what DOOM's
situation report reads, and its signature says so.
Every threshold outside this package is derived from `units`, never written in one engine's units.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import Enum
from typing import Any, Generic, Protocol, TypeVar, runtime_checkable

import numpy as np

from vdsg.spec import MaskedCommand


@dataclass(frozen=True)
class Units:
    """What an engine declares about its own units; everything else is derived from these."""

    length_unit: str  # "map unit" (DOOM), "tile" (Wolfenstein 3D)
    units_per_metre: float
    tics_per_second: float
    tics_per_decision: int
    player_radius: float  # in the engine's length unit
    fov_deg: float  # horizontal field of view of the rendered frame
    full_health: float = 100.0  # the health a fresh pilot has, in the engine's own points
    coasts: bool = False  # the player keeps momentum after the command stops (DOOM: yes; Wolf3D: no)
    # The renderer blends the whole view toward one colour for a moment when the player is hit or
    # picks something up (DOOM's red and gold palettes: yes; the bundled Wolf3D renderer: no).
    flashes: bool = False

    @property
    def seconds_per_decision(self) -> float:
        return self.tics_per_decision / self.tics_per_second

    def metres(self, length: float) -> float:
        return length / self.units_per_metre


class Outcome(Enum):
    """How an episode ended. Kept apart from the start: one field, one meaning."""

    EXIT_REACHED = "exit reached"
    DIED = "died"
    TIMED_OUT = "timed out"
    SCENARIO_ENDED = "scenario ended"  # a ViZDoom scenario's own script ended the episode (it has no exit)
    INTERRUPTED = "interrupted"
    ENGINE_FAILED = "engine failed"


@dataclass(frozen=True)
class Pose:
    """Right-handed: x east, y north, angle in degrees counter-clockwise from east, in [0, 360)."""

    x: float
    y: float
    angle_deg: float
    z: float = 0.0


DetailT = TypeVar("DetailT")
DetailT_co = TypeVar("DetailT_co", covariant=True)


@dataclass
class Observation(Generic[DetailT]):
    """What the engine observed after a reset or a step. Nothing to report is None, never a zero.

    Generic in its `detail`: `Observation[DoomDetail]` is an observation of DOOM.
    """

    tic: int
    pose: Pose
    health: float
    armour: float | None
    frame: np.ndarray | None  # (H, W, 3) uint8 RGB of the rendered view, or None
    terminal: bool = False
    outcome: Outcome | None = None
    detail: DetailT | None = None  # the engine's own payload (its `detail_type`), read only by its situation report
    counters: dict[str, float] = field(default_factory=dict)  # engine counters (kills, damage, ...)


@runtime_checkable
class Engine(Protocol[DetailT_co]):
    name: str
    units: Units
    detail_type: type  # the class of every non-terminal Observation's `detail`

    def reset(self, seed: int) -> Observation[DetailT_co]: ...
    def step(self, command: MaskedCommand, tics: int) -> Observation[DetailT_co]: ...
    def close(self) -> None: ...
    def describe(self) -> dict[str, Any]: ...
