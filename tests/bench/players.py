"""Episode players over the fake engine for the bench tests, at module level so spawned workers import them.

Each takes a `vdsg.bench.runner.Episode` and returns the referee's summary, as `play_episode` does for
real engines; some misbehave on purpose (raise, kill their worker, play slowly to be interrupted).
"""

from __future__ import annotations

import io
import os
import time
from pathlib import Path

from vdsg.actors.rules import RuleActor
from vdsg.actuator import Actuator, Steer
from vdsg.console import Console
from vdsg.engines.fake import FakeEngine, Thing
from vdsg.errors import EngineError
from vdsg.intake import StandingOrders
from vdsg.record import RecordWriter, header_identity
from vdsg.record_lines import HeaderLine
from vdsg.referee import Referee
from vdsg.engines.fake_situation import FakeSituation

EXIT_AT = (120.0, -60.0)
ARENA = (Thing(1, "enemy", 100, 0, shoots=1.0), Thing(3, "health", -50, 30), Thing(4, "exit", *EXIT_AT))
DEADLY = (Thing(1, "enemy", 60, 0, shoots=40.0, health=10_000.0),)  # in view from the start; kills in 3 decisions
EMPTY = (Thing(3, "health", -150, 150),)  # nothing to do: the episode runs until it is stopped


class ToTheExit:
    """A router that knows where the arena's exit is (the fake world has no navigator)."""

    def steer(self, facts, goal, pickup) -> Steer:
        if pickup is not None:
            return Steer((pickup.x, pickup.y), f"to the {pickup.name}", target=f"pickup {pickup.id}")
        return Steer(EXIT_AT, "to the exit", target="exit")


class SlowEngine:
    """The fake engine, slowed to about a real engine's pace, so an episode is still running when stopped."""

    def __init__(self, inner: FakeEngine, delay_s: float) -> None:
        self.inner, self.delay_s = inner, delay_s

    def __getattr__(self, name):
        return getattr(self.inner, name)

    def step(self, command, tics):
        time.sleep(self.delay_s)
        return self.inner.step(command, tics)


def _play(episode, engine, router=None) -> dict:
    with RecordWriter(Path(episode.record_path)) as record:
        actuator = Actuator(engine.units, router)
        referee = Referee(engine, FakeSituation(engine.units), RuleActor(engine.units), actuator, StandingOrders(),
                          record=record, console=Console("quiet", io.StringIO()))
        return referee.run(episode.seed, list(episode.config.orders))


def play_fake(episode) -> dict:
    """Odd seeds play the arena; even seeds die in front of an enemy that cannot be killed."""
    if episode.seed % 2:
        return _play(episode, FakeEngine(things=ARENA, timeout_tics=600), ToTheExit())
    return _play(episode, FakeEngine(things=DEADLY, timeout_tics=600))


def play_raising(episode) -> dict:
    """Seed 2's engine refuses to start; the others play the arena."""
    if episode.seed == 2:
        raise EngineError("the fake engine refused to start")
    return play_fake(episode)


def play_dying_worker(episode) -> dict:
    """Seed 2 kills its own worker process after its record's header is written."""
    if episode.seed == 2:
        with RecordWriter(Path(episode.record_path)) as record:
            record.write(HeaderLine(**header_identity(), engine={"engine": "fake"}, units={}, seed=episode.seed,
                                    orders=(), actor="none", stages=(), max_decisions=None))
        os._exit(7)
    return play_fake(episode)


def play_dying_at_start(episode) -> dict:
    """Seed 2 kills its worker before writing anything, every time it is tried."""
    if episode.seed == 2:
        os._exit(7)
    return play_fake(episode)


def play_slow(episode) -> dict:
    return _play(episode, SlowEngine(FakeEngine(things=EMPTY, timeout_tics=100_000), delay_s=0.02))
