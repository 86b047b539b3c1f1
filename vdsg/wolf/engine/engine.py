"""WolfEngine: the bundled Wolfenstein 3D engine behind the vdsg Engine protocol (vdsg/engines/base.py).

Construct with a map number (1-based slot of the map file), an optional data directory holding a
user's own MAPHEAD/GAMEMAPS (and VSWAP), a difficulty 0..3 and an optional timeout in tics; then
`reset(seed)`, `step(command, tics)` as often as wanted, `close()`. Each step runs exactly `tics`
single-tic world updates holding the command (fewer only when the episode ends inside them) and
renders one frame. Death ends the episode (DIED): the level is not restarted. The seed sets
RndT's starting index (seed mod 256; the original takes it from the clock), the only randomness
of the world, so one seed always plays the same episode for the same commands.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from vdsg.engines.base import Observation, Outcome, Pose, Units
from vdsg.engines.guard import EpisodeGuard
from vdsg.errors import EngineError
from vdsg.spec import MaskedCommand

from .constants import DIFFICULTY_NAMES, MINDIST, TICS_PER_SECOND, TILEGLOBAL
from .controls import tic_inputs
from .data import LevelSource, load_source
from .detail import GridCache, WolfDetail, build_detail, wolf_to_pose
from .formats import MapPlanes
from .level import setup_level
from .palette import FLOOR_COLOUR, ceiling_colour, vga_palette
from .projection import FOV_DEG
from .render import render
from .textures import Textures
from .tic import run_tic
from .world import World

TICS_PER_DECISION = 8
METRES_PER_TILE = 2.4384  # a tile is commonly taken as 8 feet; walls are one tile high, so 8-foot rooms

UNITS = Units(
    length_unit="tile",
    units_per_metre=1 / METRES_PER_TILE,
    tics_per_second=TICS_PER_SECOND,
    tics_per_decision=TICS_PER_DECISION,
    player_radius=MINDIST / TILEGLOBAL,
    fov_deg=FOV_DEG,
)
OUTCOMES = {"completed": Outcome.EXIT_REACHED, "secretlevel": Outcome.EXIT_REACHED,
            "victorious": Outcome.EXIT_REACHED, "died": Outcome.DIED}


class WolfEngine:
    """The Engine protocol over the bundled engine; see the module docstring for the call order."""

    name = "wolf"
    units = UNITS
    detail_type = WolfDetail

    def __init__(self, map_number: int = 1, data_dir: Path | None = None, difficulty: int = 2,
                 timeout_tics: int | None = None) -> None:
        if not isinstance(difficulty, int) or not 0 <= difficulty <= 3:
            raise EngineError(f"difficulty `{difficulty}` is not one of 0, 1, 2, 3")
        if timeout_tics is not None and timeout_tics <= 0:
            raise EngineError(f"timeout `{timeout_tics}` tics is not positive")
        self.source: LevelSource = load_source(data_dir)
        slots = self.source.map_file.slots
        if not isinstance(map_number, int) or map_number - 1 not in slots:
            raise EngineError(f"map `{map_number}` is not in the map file (it has {len(slots)} maps: "
                              f"{', '.join(str(s + 1) for s in slots)})")
        self.map_number = map_number
        self.difficulty = difficulty
        self.timeout_tics = timeout_tics
        self._planes: MapPlanes = self.source.map_file.load(map_number - 1)
        setup_level(self._planes, difficulty, 0, map_number - 1)  # validate now: bad maps fail at construction
        self._textures = Textures(self.source.vswap)
        palette = vga_palette()
        slot = map_number - 1 if self.source.origin != "shipped" else None
        self._atlas = self._textures.atlas(tuple(palette[ceiling_colour(slot)]), tuple(palette[FLOOR_COLOUR]))
        self._grids = GridCache()
        self._world: World | None = None
        self._guard = EpisodeGuard()

    # --- protocol ---------------------------------------------------------------------------------

    def reset(self, seed: int) -> Observation[WolfDetail]:
        self._guard.reset()
        self._world = setup_level(self._planes, self.difficulty, int(seed), self.map_number - 1)
        return self._observe(())

    def step(self, command: MaskedCommand, tics: int) -> Observation[WolfDetail]:
        self._guard.step(command, tics)
        world = self._world
        used = []
        for tic_input in tic_inputs(command, tics):
            result = run_tic(world, tic_input)
            if result is not None:
                used.append(result)
            if world.game.playstate is not None or self._timed_out():
                break
        return self._observe(tuple(used))

    def close(self) -> None:
        self._guard.close()
        self._world = None

    def describe(self) -> dict[str, Any]:
        return {
            "engine": "wolf (bundled Wolfenstein 3D rules engine)",
            "map_number": self.map_number,
            "map_name": self._planes.name,
            "data_source": self.source.origin,
            "data_files": self.source.extension or "shipped",
            "graphics": "vswap" if self.source.vswap is not None else "generated",
            "difficulty": self.difficulty,
            "difficulty_name": DIFFICULTY_NAMES[self.difficulty],
            "timeout_tics": self.timeout_tics,
            "tics_per_decision": TICS_PER_DECISION,
            "fov_deg": FOV_DEG,
        }

    def __enter__(self) -> WolfEngine:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- observing --------------------------------------------------------------------------------

    @property
    def world(self) -> World:
        """The live world (for tests and tools; a runtime reads only observations)."""
        if self._world is None:
            raise EngineError("no episode: reset first")
        return self._world

    def _timed_out(self) -> bool:
        return self.timeout_tics is not None and self._world is not None and self._world.tic >= self.timeout_tics

    def _outcome(self) -> Outcome | None:
        world = self._world
        if world.game.playstate in OUTCOMES:
            return OUTCOMES[world.game.playstate]
        return Outcome.TIMED_OUT if self._timed_out() else None

    def _observe(self, used: tuple[str, ...]) -> Observation[WolfDetail]:
        world = self._world
        frame = render(world, self._textures, self._atlas)
        outcome = self._outcome()
        terminal = outcome is not None
        x, y = wolf_to_pose(world.player.x, world.player.y)
        detail: WolfDetail = build_detail(world, self._grids.grid(world), frame.teacher, frame.drawn,
                                          self.map_number, used)
        g, c = world.game, world.counters
        counters = {
            "kills": float(g.killcount), "kill_total": float(g.killtotal),
            # the runtime's names: the map's kill count, which is the pilot's own (Wolf3D enemies
            # never kill each other: killcount rises only in the player's attacks), and shots that hit
            "kills_map": float(g.killcount), "kills_by_pilot": float(g.killcount),
            "shots_on_target": float(c.shots_hit),
            "damage_dealt": float(c.damage_dealt), "damage_taken": float(c.damage_taken),
            "shots_fired": float(c.shots_fired), "shots_hit": float(c.shots_hit),
            "treasure": float(g.treasurecount), "treasure_total": float(g.treasuretotal),
            "secrets": float(g.secretcount), "score": float(g.score),
        }
        return self._guard.observed(Observation(
            tic=world.tic, pose=Pose(x, y, float(world.player.angle)), health=float(g.health), armour=None,
            frame=frame.image, terminal=terminal, outcome=outcome, detail=detail, counters=counters))


__all__ = ["WolfEngine", "UNITS"]
