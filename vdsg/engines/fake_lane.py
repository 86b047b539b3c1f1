"""The fake engine's lane: what `RunConfig(engine="fake")` builds (tests, examples, quick starts).

The scripted world comes from the config's `world` (a sequence of vdsg.engines.fake.Thing); the
game-time limit from `timeout_s` in the fake engine's own tics. There is no map to navigate and no
rendered frame, so the lane has a situation report and nothing else.
"""

from __future__ import annotations

from vdsg.engines.fake import FAKE_UNITS, FakeEngine, Thing
from vdsg.engines.fake_situation import FakeSituation
from vdsg.errors import EngineError
from vdsg.lane import Lane


def build_fake_engine(cfg) -> FakeEngine:
    if cfg.iwad or cfg.pwads or cfg.data_dir or cfg.map:
        raise EngineError("the fake engine takes no game data: its world is the config's `world`")
    world = tuple(cfg.world)
    for thing in world:
        if not isinstance(thing, Thing):
            raise EngineError(f"the fake world holds `{type(thing).__name__}`, not a vdsg Thing")
    if cfg.timeout_s <= 0:
        raise EngineError(f"timeout `{cfg.timeout_s}` seconds is not positive")
    return FakeEngine(things=world, timeout_tics=int(cfg.timeout_s * FAKE_UNITS.tics_per_second))


def fake_lane(cfg, engine: FakeEngine) -> Lane:
    return Lane(situation=FakeSituation(engine.units), header={"world": [thing_to_json(t) for t in engine.things]})


def thing_to_json(thing: Thing) -> dict:
    return {"id": thing.id, "kind": thing.kind, "x": thing.x, "y": thing.y, "appears_tic": thing.appears_tic,
            "weapon": thing.weapon.name if thing.weapon is not None else None, "key": thing.key,
            "health": thing.health, "shoots": thing.shoots}
