"""A referee over the fake engine, for runtime tests that need no real game."""

from __future__ import annotations

from pathlib import Path
from typing import Sequence

from vdsg.actors.rules import RuleActor
from vdsg.actuator import Actuator
from vdsg.console import Console
from vdsg.engines.fake import FakeEngine, Thing
from vdsg.intake import StandingOrders
from vdsg.record import RecordWriter
from vdsg.referee import Referee
from vdsg.engines.fake_situation import FakeSituation
from vdsg.spec import Weapon

ARENA = (
    Thing(1, "enemy", 100, 0, shoots=1.0),
    Thing(2, "enemy", -60, -40, appears_tic=30, shoots=1.0),
    Thing(3, "health", -50, 30),
    Thing(4, "exit", 150, -150),
)


def fake_run(tmp: Path, orders: Sequence[str] = (), *, things=ARENA, give_at=None, seed: int = 1,
             actor=None, max_decisions: int | None = None, timeout_tics: int = 800) -> tuple[dict, Path]:
    engine = FakeEngine(things=tuple(things), give_at=dict(give_at or {}), timeout_tics=timeout_tics)
    path = tmp / "record.jsonl"
    with RecordWriter(path) as record:
        referee = Referee(
            engine, FakeSituation(engine.units), actor or RuleActor(engine.units), Actuator(engine.units), StandingOrders(),
            record=record, console=Console("quiet"), max_decisions=max_decisions,
        )
        summary = referee.run(seed, list(orders))
    return summary, path


SHOTGUN_AT = {40: Weapon.SHOTGUN}
