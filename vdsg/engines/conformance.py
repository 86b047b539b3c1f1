"""Check an engine against the Engine contract (vdsg/engines/base.py), as Gymnasium's `check_env` does.

    from vdsg.engines import check_engine
    report = check_engine(engine)   # ConformanceError at the first check that fails
    print(report.sentence())

What is checked, in this order, on a freshly constructed engine (it is left closed):
  units       `units` is a Units with a named length unit, every amount finite and positive,
              a whole number of tics per decision and a field of view inside (0, 360);
  detail      `detail_type` is a class; `name` is a non-empty string;
  order       a step before any reset is refused with an EngineError;
  typed       every observation: tic a whole number >= 0 and never decreasing within an episode;
              pose finite with its angle in [0, 360); health finite, armour None or finite;
              frame None or an (H, W, 3) uint8 array; terminal a bool, set exactly when an
              outcome is; detail of the declared `detail_type` (None allowed only once terminal);
              counters a dict of names to finite numbers;
  seeded      two resets with the same seed give the same first observation;
  masked      a raw ButtonVector (or anything else not a MaskedCommand) is refused;
  terminal    stepping until the episode ends (within `max_steps`: construct the engine with a
              short timeout), then a further step is refused; a reset after it starts again;
  close       close twice is fine; a step or a reset after close is refused.
The guards behind `order`, `masked`, `terminal` and `close` are written once, in
vdsg/engines/guard.py; an engine that uses its EpisodeGuard passes them.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, fields
from numbers import Real
from typing import Any, Callable

import numpy as np

from vdsg.engines.base import Observation, Outcome, Pose, Units
from vdsg.errors import EngineError, VdsgError
from vdsg.spec import Atoms, Button, ButtonVector, MaskedCommand, Weapon, mask_command
from vdsg.spec.buttons import BUTTONS
from vdsg.spec.weapons import WEAPONS


class ConformanceError(VdsgError):
    """An engine broke the Engine contract; the message names the check and what was seen."""


@dataclass
class ConformanceReport:
    engine: str
    checks: list[str] = field(default_factory=list)
    steps: int = 0

    def sentence(self) -> str:
        return f"engine `{self.engine}` conforms: {len(self.checks)} checks passed over {self.steps} steps"


def walking_command() -> MaskedCommand:
    """Forward and turn left, through the spec's own mask with no orders and nothing in view."""
    atoms = Atoms(False, False, False, True, tuple(w in (Weapon.FIST, Weapon.PISTOL) for w in WEAPONS), Weapon.PISTOL)
    return mask_command(ButtonVector(tuple(b in (Button.FORWARD, Button.TURN_LEFT) for b in BUTTONS)), atoms, [])


def check_engine(engine: Any, *, seed: int = 1, max_steps: int = 2000,
                 command: MaskedCommand | None = None) -> ConformanceReport:
    """Run every check on `engine` (constructed, never reset); it is closed at the end, pass or fail."""
    name = getattr(engine, "name", None)
    report = ConformanceReport(engine=name if isinstance(name, str) else type(engine).__name__)
    command = command or walking_command()
    try:
        _run(engine, report, seed, max_steps, command)
    finally:
        try:
            engine.close()
        except Exception:  # a close that fails is reported by the `close` check when it gets there
            pass
    return report


def _run(engine: Any, report: ConformanceReport, seed: int, max_steps: int, command: MaskedCommand) -> None:
    def passed(check: str) -> None:
        report.checks.append(check)

    units = _check_units(getattr(engine, "units", None))
    passed("units declared and positive")
    if not isinstance(getattr(engine, "name", None), str) or not engine.name:
        _fail("detail", f"`name` is `{getattr(engine, 'name', None)!r}`, not a non-empty string")
    detail_type = getattr(engine, "detail_type", None)
    if not isinstance(detail_type, type):
        _fail("detail", f"`detail_type` is `{detail_type!r}`, not a class")
    passed("name and detail type declared")
    tics = units.tics_per_decision

    _refused("order", "a step before any reset", lambda: engine.step(command, tics))
    passed("step before reset refused")

    first = _typed(engine.reset(seed), detail_type, None, "after the first reset")
    again = _typed(engine.reset(seed), detail_type, None, "after the second reset")
    difference = _difference(first, again)
    if difference:
        _fail("seeded", f"two resets with seed {seed} differ in {difference}")
    passed("seeded resets give the same first observation")

    raw = ButtonVector(command.pressed, command.turn_deg)
    _refused("masked", "a raw ButtonVector", lambda: engine.step(raw, tics))
    _refused("masked", "`None` as a command", lambda: engine.step(None, tics))
    passed("only masked commands accepted")

    obs = first
    while not obs.terminal:
        if report.steps >= max_steps:
            _fail("terminal", f"the episode did not end within {max_steps} steps (construct the engine with a "
                              f"short timeout to check the end of an episode)")
        obs = _typed(engine.step(command, tics), detail_type, obs.tic, f"after step {report.steps + 1}")
        report.steps += 1
    passed("observations typed (pose finite, tic non-decreasing, frame, detail, terminal and outcome)")
    _refused("terminal", "a step after the episode ended", lambda: engine.step(command, tics))
    passed("step after terminal refused")
    _typed(engine.reset(seed), detail_type, None, "after a reset that follows the end of an episode")
    passed("reset after terminal starts again")

    try:
        engine.close()
        engine.close()
    except Exception as exc:
        _fail("close", f"closing twice raised `{type(exc).__name__}: {exc}`")
    _refused("close", "a step after close", lambda: engine.step(command, tics))
    _refused("close", "a reset after close", lambda: engine.reset(seed))
    passed("close twice is fine; step and reset after close refused")


def _fail(check: str, problem: str) -> None:
    raise ConformanceError(f"engine check `{check}` failed: {problem}")


def _refused(check: str, what: str, call: Callable[[], Any]) -> None:
    try:
        call()
    except EngineError:
        return
    except Exception as exc:
        _fail(check, f"{what} raised `{type(exc).__name__}`, not an EngineError")
    _fail(check, f"{what} was accepted")


def _finite(x: Any) -> bool:
    return isinstance(x, Real) and not isinstance(x, bool) and math.isfinite(x)


def _check_units(units: Any) -> Units:
    if not isinstance(units, Units):
        _fail("units", f"`units` is `{type(units).__name__}`, not a Units")
    if not isinstance(units.length_unit, str) or not units.length_unit.strip():
        _fail("units", "the length unit has no name")
    for f in fields(Units):
        value = getattr(units, f.name)
        if f.name == "length_unit" or isinstance(value, bool):
            continue
        if not _finite(value) or value <= 0:
            _fail("units", f"`{f.name}` is `{value!r}`, not a finite positive number")
    if not isinstance(units.tics_per_decision, int):
        _fail("units", f"`tics_per_decision` is `{units.tics_per_decision!r}`, not a whole number")
    if not units.fov_deg < 360:
        _fail("units", f"`fov_deg` is `{units.fov_deg}`, not inside (0, 360)")
    return units


def _typed(obs: Any, detail_type: type, previous_tic: int | None, when: str) -> Observation:
    def bad(problem: str) -> None:
        _fail("typed", f"{when}: {problem}")

    if not isinstance(obs, Observation):
        bad(f"the engine returned `{type(obs).__name__}`, not an Observation")
    if isinstance(obs.tic, bool) or not isinstance(obs.tic, (int, np.integer)) or obs.tic < 0:
        bad(f"tic `{obs.tic!r}` is not a whole number >= 0")
    if previous_tic is not None and obs.tic < previous_tic:
        bad(f"tic went back from {previous_tic} to {obs.tic}")
    pose = obs.pose
    if not isinstance(pose, Pose):
        bad(f"pose is `{type(pose).__name__}`, not a Pose")
    for axis in ("x", "y", "z", "angle_deg"):
        if not _finite(getattr(pose, axis)):
            bad(f"pose.{axis} is `{getattr(pose, axis)!r}`, not finite")
    if not 0.0 <= pose.angle_deg < 360.0:
        bad(f"pose.angle_deg is {pose.angle_deg}, outside [0, 360)")
    if not _finite(obs.health):
        bad(f"health `{obs.health!r}` is not finite")
    if obs.armour is not None and not _finite(obs.armour):
        bad(f"armour `{obs.armour!r}` is neither None nor finite")
    frame = obs.frame
    if frame is not None and not (isinstance(frame, np.ndarray) and frame.ndim == 3 and frame.shape[2] == 3
                                  and frame.dtype == np.uint8 and frame.shape[0] > 0 and frame.shape[1] > 0):
        bad(f"frame is {_describe_array(frame)}, neither None nor an (H, W, 3) uint8 array")
    if not isinstance(obs.terminal, bool):
        bad(f"terminal is `{obs.terminal!r}`, not a bool")
    if obs.outcome is not None and not isinstance(obs.outcome, Outcome):
        bad(f"outcome is `{obs.outcome!r}`, not an Outcome")
    if obs.terminal != (obs.outcome is not None):
        bad(f"terminal is {obs.terminal} but the outcome is {obs.outcome}")
    if obs.detail is None:
        if not obs.terminal:
            bad(f"detail is None before the episode ended (declared `{detail_type.__name__}`)")
    elif not isinstance(obs.detail, detail_type):
        bad(f"detail is `{type(obs.detail).__name__}`, not the declared `{detail_type.__name__}`")
    if not isinstance(obs.counters, dict):
        bad(f"counters is `{type(obs.counters).__name__}`, not a dict")
    for key, value in obs.counters.items():
        if not isinstance(key, str) or not _finite(value):
            bad(f"counter `{key!r}` is `{value!r}`, not a finite number under a name")
    return obs


def _describe_array(x: Any) -> str:
    if isinstance(x, np.ndarray):
        return f"an array of shape {x.shape} and dtype {x.dtype}"
    return f"`{type(x).__name__}`"


def _difference(a: Observation, b: Observation) -> str | None:
    """The first field in which two observations differ (detail is the engine's and not compared)."""
    for name in ("tic", "pose", "health", "armour", "terminal", "outcome", "counters"):
        if getattr(a, name) != getattr(b, name):
            return f"`{name}` ({getattr(a, name)!r} against {getattr(b, name)!r})"
    if (a.frame is None) != (b.frame is None) or (a.frame is not None and not np.array_equal(a.frame, b.frame)):
        return "`frame`"
    return None
