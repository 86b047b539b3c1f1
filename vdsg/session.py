"""Assemble one run — engine, situation report, navigator, senses, actor, actuator, referee — from a config.

`vdsg play`, `vdsg bench` and the examples all build their runs here, so a run is configured in
one place and everything configured goes into the record's header.
"""

from __future__ import annotations

from dataclasses import asdict, dataclass, field, replace
from pathlib import Path
from typing import Any, Sequence

from vdsg.actors.baseline import RandomActor
from vdsg.actors.rules import RuleActor
from vdsg.actuator import Actuator
from vdsg.console import Console
from vdsg.engines.base import Engine, Units
from vdsg.errors import EngineError
from vdsg.intake import Arsenal, StandingOrders
from vdsg.record import RecordWriter
from vdsg.referee import Referee, StageTimer

ENGINES = ("doom", "wolf")  # the games (`vdsg play --engine`)
BUILDABLE_ENGINES = (*ENGINES, "fake")  # and the scripted fake engine, for tests, examples and the API
ACTORS = ("rules", "random", "memory")  # memory: the rules with the evidence memory (--memory PATH)
# The longest game-time limit a run takes: a day of game time. Longer is a typo (1e20), and a limit
# an engine multiplies into tics must stay a whole number it can hold.
TIMEOUT_MAX_S = 86_400.0


@dataclass
class RunConfig:
    engine: str = "doom"
    iwad: str | None = None
    pwads: Sequence[str] = ()
    map: str | None = None  # E1M1 for DOOM, 1 for Wolfenstein
    skill: int | None = None
    resolution: str = "320x240"
    seed: int = 1
    timeout_s: float | None = 180.0  # game time; None: a scenario's own time-out
    # DOOM: replace timeout_s by the limit that fits the map's level plan (`vdsg play`'s default);
    # without a navigator there is no plan, and timeout_s stays.
    fit_timeout: bool = False
    actor: str = "rules"
    scenario: str | None = None  # DOOM: a ViZDoom scenario by name or a path to its .cfg
    memory: str | None = None  # the evidence memory's file (actor `memory`)
    orders: Sequence[str] = ()
    data_dir: str | None = None  # Wolfenstein: a folder with the user's own game data
    visible: bool = False
    navigate: bool = True
    eye: bool = True
    world: Sequence[Any] = ()  # the fake engine's scripted world: vdsg.engines.fake.Thing, in order

    def to_json(self) -> dict[str, Any]:
        """The config as the record's header keeps it (the fake world is written by its lane)."""
        out = {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(self).items() if k != "world"}
        # New keys only where they say something, so a run without them keeps its old header.
        for key in ("scenario", "memory"):
            if out[key] is None:
                del out[key]
        if not out["fit_timeout"]:
            del out["fit_timeout"]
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


def engine_units(engine: str) -> Units:
    """The Units an engine declares, without starting it (for checks made before a run)."""
    if engine == "doom":
        from vdsg.doom.adapter import UNITS as doom_units

        return doom_units
    if engine == "wolf":
        from vdsg.wolf.engine import UNITS as wolf_units

        return wolf_units
    if engine == "fake":
        from vdsg.engines.fake import FAKE_UNITS

        return FAKE_UNITS
    raise EngineError(f"engine `{engine}` is not one of {', '.join(BUILDABLE_ENGINES)}")


def timeout_bounds(engine: str) -> tuple[float, float]:
    """The game-time limits a run of `engine` accepts, in seconds: one decision up to a day."""
    return engine_units(engine).seconds_per_decision, TIMEOUT_MAX_S


def explored_share(header: dict, poses: list[tuple[float, float]]) -> float | None:
    """The explored share of the reachable area for a record's header and its decisions' poses,
    where the engine's lane can tell (DOOM maps); None elsewhere."""
    engine = header.get("engine") or {}
    if engine.get("engine") != "doom" or not engine.get("map") or not engine.get("iwad"):
        return None
    from vdsg.doom.explored import explored_share as doom_explored_share

    return doom_explored_share(engine, poses)


ENGINE_TITLES = {"doom": "DOOM", "wolf": "Wolfenstein 3D", "fake": "the fake engine"}


def arsenal_of(engine: str) -> Arsenal:
    """What intake needs to refuse an order naming a weapon `engine` lacks."""
    return Arsenal(ENGINE_TITLES.get(engine, engine), engine_arsenal(engine))


def engine_arsenal(engine: str) -> frozenset:
    """The spec weapons `engine` has, so orders naming another engine's weapon are refused at intake."""
    if engine == "doom":
        from vdsg.doom.situation import SLOT_WEAPONS

        return frozenset(w for slot in SLOT_WEAPONS.values() for w in slot)
    if engine == "wolf":
        from vdsg.wolf.engine.detail import WOLF_WEAPONS

        return frozenset(WOLF_WEAPONS)
    if engine == "fake":
        from vdsg.engines.fake import FAKE_WEAPONS

        return FAKE_WEAPONS
    raise EngineError(f"engine `{engine}` is not one of {', '.join(BUILDABLE_ENGINES)}")


def build_engine(cfg: RunConfig) -> Engine:
    if cfg.fit_timeout and (cfg.engine != "doom" or cfg.scenario is not None):
        raise EngineError("a time limit fitted to the map needs a DOOM map's level plan "
                          "(not a scenario's or another engine's); give the limit in seconds")
    if cfg.engine == "doom":
        from vdsg.doom.adapter import DEFAULT_MAP, DEFAULT_SKILL, VizDoomEngine

        scenario = None
        if cfg.scenario is not None:
            from vdsg.doom.scenario import resolve_scenario

            scenario = resolve_scenario(cfg.scenario)
        skill = cfg.skill if cfg.skill is not None else (scenario.skill if scenario and scenario.skill else DEFAULT_SKILL)
        return VizDoomEngine(
            iwad=cfg.iwad, pwads=cfg.pwads, map_name=cfg.map or (None if scenario else DEFAULT_MAP),
            skill=skill, resolution=cfg.resolution,
            timeout_s=cfg.timeout_s, visible=cfg.visible, scenario=scenario,
        )
    if cfg.scenario is not None:
        raise EngineError("--scenario is a DOOM option: ViZDoom's scenarios run on the DOOM engine")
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
    if cfg.actor == "memory":
        from vdsg.actors.memory import MemoryActor

        return MemoryActor(engine.units, load_memory(cfg.memory))
    raise EngineError(f"actor `{cfg.actor}` is not one of {', '.join(ACTORS)}")


def load_memory(path: str | None):
    """The evidence memory of `path`: the file's when it exists, an empty one when it does not."""
    from vdsg.actors.memory import EvidenceMemory

    if path is None:
        raise EngineError("the memory actor needs a memory file (--memory PATH)")
    return EvidenceMemory.load(path) if Path(path).exists() else EvidenceMemory()


def memory_sha256(path: str | None) -> str | None:
    """The SHA-256 of the memory file as the run starts (None: there is no file yet)."""
    import hashlib

    if path is None or not Path(path).is_file():
        return None
    return hashlib.sha256(Path(path).read_bytes()).hexdigest()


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
    if cfg.fit_timeout:  # the limit the lane fitted to the map is the one the header holds the run to
        cfg = replace(cfg, timeout_s=engine.timeout_s)
    config = cfg.to_json()
    config["actor"] = getattr(chosen, "name", type(chosen).__name__)
    if cfg.memory is not None:
        config["memory_sha256"] = memory_sha256(cfg.memory)
    referee = Referee(
        engine, lane.situation, chosen, Actuator(engine.units, lane.router, lane.escape),
        StandingOrders(arsenal=arsenal_of(cfg.engine)),
        record=record, console=console, senses=lane.senses, header={"config": config, **lane.header},
        hooks=lane.hooks, timer=timer,
    )
    return Run(cfg, engine, referee, record, {"router": lane.router, **lane.extras})
