"""check_engine on the three engines, and one broken fake engine per check to prove each can fail."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import pytest

from vdsg.engines import ConformanceError, check_engine
from vdsg.engines.base import Observation, Outcome
from vdsg.engines.fake import FAKE_UNITS, FakeEngine, Thing
from vdsg.errors import EngineError

SHORT = 60  # fake tics: the fake episode times out after 30 decisions


def test_the_fake_engine_conforms() -> None:
    report = check_engine(FakeEngine(things=(Thing(1, "enemy", 100, 0),), timeout_tics=SHORT))
    assert report.steps == SHORT // FAKE_UNITS.tics_per_decision
    assert "step before reset refused" in report.checks and "step after terminal refused" in report.checks
    assert report.sentence().startswith("engine `fake` conforms: 9 checks passed")


def test_the_wolf_engine_conforms() -> None:
    from vdsg.wolf.engine import WolfEngine

    report = check_engine(WolfEngine(timeout_tics=64))
    assert report.engine == "wolf" and report.steps == 64 // WolfEngine.units.tics_per_decision
    assert len(report.checks) == 9


@pytest.mark.engine
def test_the_doom_engine_conforms() -> None:
    from vdsg.doom.adapter import VizDoomEngine

    report = check_engine(VizDoomEngine(timeout_s=1.0))
    assert report.engine == "doom" and 0 < report.steps <= 35 // 4 + 1
    assert len(report.checks) == 9


def test_a_check_that_fails_closes_the_engine() -> None:
    engine = DetailOfAnotherType(timeout_tics=SHORT)
    with pytest.raises(ConformanceError):
        check_engine(engine)
    with pytest.raises(EngineError, match="closed"):
        engine.reset(1)


# --- broken engines: each breaks one rule of the contract ------------------------------------------


class TakesRawCommands(FakeEngine):
    def step(self, command, tics):
        if not hasattr(command, "pressed"):
            return super().step(command, tics)
        return super().step(replace_masked(command), tics)


def replace_masked(command):
    from vdsg.spec import MaskedCommand

    return command if isinstance(command, MaskedCommand) else MaskedCommand(command.pressed, command.turn_deg)


class StepsBeforeReset(FakeEngine):
    def step(self, command, tics):
        if not self._guard.started:
            self.reset(0)
        return super().step(command, tics)


class StepsAfterTheEnd(FakeEngine):
    def step(self, command, tics):
        self._guard.terminal = False
        return super().step(command, tics)


class FailsOnSecondClose(FakeEngine):
    def close(self):
        if self._guard.closed:
            raise RuntimeError("already closed")
        super().close()


class StepsAfterClose(FakeEngine):
    def close(self):
        pass


class UnseededReset(FakeEngine):
    resets = 0

    def reset(self, seed):
        obs = super().reset(seed)
        UnseededReset.resets += 1
        return replace(obs, pose=replace(obs.pose, x=float(UnseededReset.resets)))


class Tampered(FakeEngine):
    """Every observation passes through `tamper` (a subclass's) before it is returned."""

    def tamper(self, obs: Observation) -> Observation:
        return obs

    def reset(self, seed):
        return self.tamper(super().reset(seed))

    def step(self, command, tics):
        return self.tamper(super().step(command, tics))


class PoseNotFinite(Tampered):
    def tamper(self, obs):
        return replace(obs, pose=replace(obs.pose, y=math.nan)) if obs.tic > 10 else obs


class TicGoesBack(Tampered):
    def tamper(self, obs):
        return replace(obs, tic=obs.tic - 5) if obs.tic == 20 else obs


class FrameNotRgb(Tampered):
    def tamper(self, obs):
        return replace(obs, frame=np.zeros((4, 4, 3), dtype=np.float32))


class TerminalWithoutOutcome(Tampered):
    def tamper(self, obs):
        return replace(obs, outcome=None) if obs.terminal else obs


class OutcomeWithoutTerminal(Tampered):
    def tamper(self, obs):
        return replace(obs, outcome=Outcome.DIED) if obs.tic == 8 else obs


@dataclass
class NotFakeDetail:
    note: str = "not what the engine declares"


class DetailOfAnotherType(Tampered):
    def tamper(self, obs):
        return replace(obs, detail=NotFakeDetail()) if obs.detail is not None else obs


class NoDetailBeforeTheEnd(Tampered):
    def tamper(self, obs):
        return replace(obs, detail=None)


class CounterNotFinite(Tampered):
    def tamper(self, obs):
        return replace(obs, counters={**obs.counters, "kills_map": math.inf})


class NeverEnds(FakeEngine):
    def step(self, command, tics):
        self._tic = 0
        return super().step(command, tics)


class NoDetailType(FakeEngine):
    detail_type = None


BROKEN = [
    (TakesRawCommands, {}, "masked", "a raw ButtonVector was accepted"),
    (StepsBeforeReset, {}, "order", "a step before any reset was accepted"),
    (StepsAfterTheEnd, {}, "terminal", "a step after the episode ended was accepted"),
    (FailsOnSecondClose, {}, "close", "closing twice raised"),
    (StepsAfterClose, {}, "close", "a step after close was accepted"),
    (UnseededReset, {}, "seeded", "two resets with seed 1 differ in `pose`"),
    (PoseNotFinite, {}, "typed", "pose.y is `nan`, not finite"),
    (TicGoesBack, {}, "typed", "tic went back from 18 to 15"),
    (FrameNotRgb, {}, "typed", "frame is an array of shape (4, 4, 3) and dtype float32"),
    (TerminalWithoutOutcome, {}, "typed", "terminal is True but the outcome is None"),
    (OutcomeWithoutTerminal, {}, "typed", "terminal is False but the outcome is Outcome.DIED"),
    (DetailOfAnotherType, {}, "typed", "detail is `NotFakeDetail`, not the declared `FakeDetail`"),
    (NoDetailBeforeTheEnd, {}, "typed", "detail is None before the episode ended"),
    (CounterNotFinite, {}, "typed", "counter `'kills_map'` is `inf`"),
    (NeverEnds, {}, "terminal", "the episode did not end within 2000 steps"),
    (NoDetailType, {}, "detail", "`detail_type` is `None`, not a class"),
    (FakeEngine, {"units": replace(FAKE_UNITS, player_radius=-1.0)}, "units", "`player_radius` is `-1.0`"),
    (FakeEngine, {"units": replace(FAKE_UNITS, tics_per_second=math.nan)}, "units", "`tics_per_second` is `nan`"),
    (FakeEngine, {"units": replace(FAKE_UNITS, length_unit=" ")}, "units", "the length unit has no name"),
    (FakeEngine, {"units": replace(FAKE_UNITS, fov_deg=400.0)}, "units", "`fov_deg` is `400.0`"),
    (FakeEngine, {"name": ""}, "detail", "`name` is `''`"),
]


@pytest.mark.parametrize("cls, options, check, problem", BROKEN,
                         ids=[f"{c.__name__}-{check}-{i}" for i, (c, _, check, _) in enumerate(BROKEN)])
def test_each_check_can_fail(cls, options, check, problem) -> None:
    with pytest.raises(ConformanceError) as caught:
        check_engine(cls(timeout_tics=SHORT, **options))
    message = str(caught.value)
    assert message.startswith(f"engine check `{check}` failed: "), message
    assert problem in message, message
