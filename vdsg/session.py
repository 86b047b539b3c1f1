"""Assemble one run — engine, situation report, navigator, senses, actor, actuator, referee — from a config.

`vdsg play`, `vdsg bench` and the examples all build their runs here, so a run is configured in
one place and everything configured goes into the record's header.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import Any, Sequence

from vdsg.actors.baseline import RandomActor
from vdsg.actors.rules import RuleActor
from vdsg.actuator import Actuator
from vdsg.console import Console
from vdsg.engines.base import Engine
from vdsg.errors import EngineError
from vdsg.intake import StandingOrders
from vdsg.record import RecordWriter
from vdsg.referee import Referee, StageTimer

ENGINES = ("doom", "wolf")  # the games (`vdsg play --engine`)
BUILDABLE_ENGINES = (*ENGINES, "fake")  # and the scripted fake engine, for tests, examples and the API
ACTORS = ("rules", "random")


@dataclass
class RunConfig:
    engine: str = "doom"
    iwad: str | None = None
    pwads: Sequence[str] = ()
    map: str | None = None  # E1M1 for DOOM, 1 for Wolfenstein
    skill: int | None = None
    resolution: str = "320x240"
    seed: int = 1
    timeout_s: float = 180.0  # game time
    actor: str = "rules"
    orders: Sequence[str] = ()
    data_dir: str | None = None  # Wolfenstein: a folder with the user's own game data
    visible: bool = False
    navigate: bool = True
    eye: bool = True
    world: Sequence[Any] = ()  # the fake engine's scripted world: vdsg.engines.fake.Thing, in order

    def to_json(self) -> dict[str, Any]:
        """The config as the record's header keeps it (the fake world is written by its lane)."""
        out = {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(self).items() if k != "world"}
        if self.world:
            out["world_things"] = len(self.world)
        return out


@dataclass
class Run:
    """A built run: call `play()` once; it closes the engine and the record whatever happens."""

    config: RunConfig
    engine: Engine
    referee: Referee
    record: RecordWriter | None
    extras: dict[str, Any] = field(default_factory=dict)

    def play(self) -> dict:
        try:
            return self.referee.run(self.config.seed, list(self.config.orders))
        finally:
            self.close()

    def close(self) -> None:
        """Close the engine and the record (both idempotent)."""
        self.engine.close()
        if self.record is not None:
            self.record.close()


def build_engine(cfg: RunConfig) -> Engine:
    if cfg.engine == "doom":
        from vdsg.doom.adapter import DEFAULT_MAP, DEFAULT_SKILL, VizDoomEngine

        return VizDoomEngine(
            iwad=cfg.iwad, pwads=cfg.pwads, map_name=cfg.map or DEFAULT_MAP,
            skill=DEFAULT_SKILL if cfg.skill is None else cfg.skill, resolution=cfg.resolution,
            timeout_s=cfg.timeout_s, visible=cfg.visible,
        )
    if cfg.engine == "wolf":
        from vdsg.wolf.lane import build_wolf_engine

        return build_wolf_engine(cfg)
    if cfg.engine == "fake":
        from vdsg.engines.fake_lane import build_fake_engine

        return build_fake_engine(cfg)
    raise EngineError(f"engine `{cfg.engine}` is not one of {', '.join(BUILDABLE_ENGINES)}")


def build_actor(cfg: RunConfig, engine: Engine):
    if cfg.actor == "rules":
        return RuleActor(engine.units)
    if cfg.actor == "random":
        return RandomActor()
    raise EngineError(f"actor `{cfg.actor}` is not one of {', '.join(ACTORS)}")


def build_run(cfg: RunConfig, *, record_path: Path | None = None, console: Console | None = None,
              actor: Any = None, timer: StageTimer | None = None, signer: Any = None) -> Run:
    """Everything for one episode. The engine is closed again if anything after it fails.

    `actor`: any object with the Actor protocol (vdsg/actors/base.py); default: cfg.actor's.
    `console`: default a quiet one. `timer`: a StageTimer the referee reports each stage's end to
    (benchmarks); none by default, and then the referee times nothing. `signer`: a
    vdsg.signing.Signer that signs the record's end (`--sign`); none by default.
    """
    console = console if console is not None else Console("quiet")
    engine = build_engine(cfg)
    try:
        if cfg.engine == "doom":
            from vdsg.doom.lane import doom_lane

            lane = doom_lane(cfg, engine)
        elif cfg.engine == "fake":
            from vdsg.engines.fake_lane import fake_lane

            lane = fake_lane(cfg, engine)
        else:
            from vdsg.wolf.lane import wolf_lane

            lane = wolf_lane(cfg, engine)
        record = RecordWriter(record_path, signer=signer) if record_path is not None else None
    except BaseException:
        engine.close()
        raise
    chosen = actor if actor is not None else build_actor(cfg, engine)
    config = cfg.to_json()
    config["actor"] = getattr(chosen, "name", type(chosen).__name__)
    referee = Referee(
        engine, lane.situation, chosen, Actuator(engine.units, lane.router, lane.escape), StandingOrders(),
        record=record, console=console, senses=lane.senses, header={"config": config, **lane.header},
        hooks=lane.hooks, timer=timer,
    )
    return Run(cfg, engine, referee, record, {"router": lane.router, **lane.extras})
