"""The ViZDoom adapter: DOOM through the `vizdoom` package, behind the Engine protocol (docs/design.md §4).

The embedded default is Freedoom's `freedoom1.wad`, shipped inside the vizdoom package, map E1M1,
skill 3. A user's own IWAD is taken with `iwad`, PWADs with `pwads`. Every configuration error is
found before the engine starts and raised as a one-line WadError / EngineError.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import Any, NamedTuple, Sequence

import numpy as np

from vdsg.engines.base import Observation, Outcome, Pose, Units
from vdsg.engines.guard import EpisodeGuard
from vdsg.errors import EngineError, WadError
from vdsg.spec import Button, MaskedCommand

from .reaper import Reaper
from .wadcheck import validate_wad

ENGINE_PROCESS = "vizdoom"  # the command name of the engine process ViZDoom's init() forks

RESOLUTIONS = {"320x240": "RES_320X240", "640x480": "RES_640X480"}
DEFAULT_MAP = "E1M1"
DEFAULT_SKILL = 3
TICS_PER_SECOND = 35
TICS_PER_DECISION = 4
# The usual rough convention (Doom Wiki "Map unit"): 32 map units to the metre, from the 56-unit
# player. There is no official scale; every threshold elsewhere goes through this one number.
UNITS_PER_METRE = 32.0
PLAYER_RADIUS = 16.0
FOV_DEG = 90.0
# What the adapter declares about DOOM's units (every engine-derived threshold starts here; the
# eye's walks and benchmarks, which drive ViZDoom directly, take the same declaration).
UNITS = Units(
    length_unit="map unit",
    units_per_metre=UNITS_PER_METRE,
    tics_per_second=TICS_PER_SECOND,
    tics_per_decision=TICS_PER_DECISION,
    player_radius=PLAYER_RADIUS,
    fov_deg=FOV_DEG,
    full_health=100.0,
    coasts=True,  # P_XYMovement keeps momentum, shed by friction each tic
    flashes=True,  # the red (hurt) and gold (pickup) palettes tint the whole view
)
# episode_start_time below 8 silently drops the first inputs of every episode (docs/doom.md §0).
EPISODE_START_TIC = 10

# Variables read every decision, in this order (vizdoom.GameVariable names).
VARIABLES: tuple[str, ...] = (
    "POSITION_X", "POSITION_Y", "POSITION_Z", "ANGLE", "HEALTH", "ARMOR", "DEAD",
    "SELECTED_WEAPON", "SELECTED_WEAPON_AMMO", "ATTACK_READY",
    "AMMO2", "AMMO3", "AMMO5", "AMMO6",
    "WEAPON1", "WEAPON2", "WEAPON3", "WEAPON4", "WEAPON5", "WEAPON6", "WEAPON7",
    "KILLCOUNT", "ITEMCOUNT", "HITCOUNT", "DAMAGECOUNT", "HITS_TAKEN", "DAMAGE_TAKEN",
)


def embedded_iwad() -> Path:
    """Freedoom Phase 1 as shipped inside the vizdoom package."""
    import vizdoom

    return Path(os.path.dirname(vizdoom.__file__)) / "freedoom1.wad"


def wad_maps(path: Path) -> list[str]:
    """The map names a WAD holds; WadError for a missing, unreadable or corrupt file."""
    import omg

    if not path.is_file():
        raise WadError(f"no WAD file at `{path}`")
    try:
        return [name.upper() for name in omg.WAD(str(path)).maps.keys()]
    except Exception as exc:  # omgifol raises OSError, struct.error, ValueError on bad data
        raise WadError(f"`{path}` is not a readable WAD ({str(exc).rstrip('.').lower() or type(exc).__name__})") from None


# LabelInfo and ObjectInfo are named tuples, not dataclasses: some 200 objects are built every
# decision, and a tuple is built several times faster than a frozen dataclass (same fields, same reads).
class LabelInfo(NamedTuple):
    """One sprite visible this frame, from the labels buffer's side list."""

    value: int
    object_id: int
    name: str
    category: str
    x: int
    y: int
    width: int
    height: int


class ObjectInfo(NamedTuple):
    """One actor of the level as ViZDoom reports it (position in map units, angle in degrees)."""

    id: int
    name: str
    category: str
    x: float
    y: float
    z: float
    angle: float
    vx: float
    vy: float
    sector_id: int


@dataclass(frozen=True)
class DoomDetail:
    """Everything DOOM's situation report and the eye's teacher may read from one state."""

    depth: np.ndarray  # (H, W) uint8
    labels_buffer: np.ndarray  # (H, W) uint8
    labels: tuple[LabelInfo, ...]
    objects: tuple[ObjectInfo, ...]
    sector_heights: tuple[tuple[int, float, float], ...]  # (WAD sector index, floor, ceiling), live
    variables: dict[str, float]
    notifications: str


class VizDoomEngine:
    """DOOM at the wheel. Construct, reset(seed), step(...) until terminal, close()."""

    name = "doom"
    detail_type = DoomDetail

    def __init__(
        self,
        *,
        iwad: str | Path | None = None,
        pwads: Sequence[str | Path] = (),
        map_name: str = DEFAULT_MAP,
        skill: int = DEFAULT_SKILL,
        resolution: str = "320x240",
        timeout_s: float | None = None,
        visible: bool = False,
    ) -> None:
        if not isinstance(skill, int) or not 1 <= skill <= 5:
            raise EngineError(f"skill `{skill}` is outside 1..5")
        if resolution not in RESOLUTIONS:
            raise EngineError(f"resolution `{resolution}` is not one of {', '.join(RESOLUTIONS)}")
        self.iwad = Path(iwad) if iwad is not None else embedded_iwad()
        self.pwads = tuple(Path(p) for p in pwads)
        self.map_name = map_name.upper()
        self.skill = skill
        self.resolution = resolution
        self.timeout_s = timeout_s
        maps: set[str] = set()
        for wad in (self.iwad, *self.pwads):
            validate_wad(wad)  # ViZDoom dies with SIGSEGV on a lump past the end of the file
            maps.update(wad_maps(wad))
        if self.map_name not in maps:
            raise WadError(f"map `{map_name}` is not in {', '.join(f'`{w}`' for w in (self.iwad, *self.pwads))}")
        self.units = UNITS
        self._guard = EpisodeGuard()
        self._game = self._start(visible)
        try:
            self._vd = __import__("vizdoom")
            self._variables = [getattr(self._vd.GameVariable, v) for v in VARIABLES]
            self._tic = 0
        except BaseException:
            self.close()
            raise

    # --- configuration -------------------------------------------------------------------------

    def _start(self, visible: bool) -> Any:
        import vizdoom as vd

        game = vd.DoomGame()
        game.set_doom_game_path(str(self.iwad))
        if self.pwads:
            game.set_doom_scenario_path(str(self.pwads[0]))
            for extra in self.pwads[1:]:
                game.add_game_args(f"-file {extra}")
        game.set_doom_map(self.map_name)
        game.set_doom_skill(self.skill)
        game.set_screen_format(vd.ScreenFormat.RGB24)
        game.set_screen_resolution(getattr(vd.ScreenResolution, RESOLUTIONS[self.resolution]))
        game.set_depth_buffer_enabled(True)
        game.set_labels_buffer_enabled(True)
        game.set_objects_info_enabled(True)
        game.set_sectors_info_enabled(True)
        game.set_notifications_buffer_enabled(True)
        game.set_notifications_buffer_size(TICS_PER_DECISION)
        game.set_render_hud(False)
        game.set_render_crosshair(False)
        game.set_window_visible(visible)
        game.set_sound_enabled(False)
        game.set_episode_start_time(EPISODE_START_TIC)
        if self.timeout_s is not None:
            game.set_episode_timeout(int(self.timeout_s * TICS_PER_SECOND))
        game.set_available_buttons(
            [
                vd.Button.ATTACK, vd.Button.USE, vd.Button.MOVE_FORWARD, vd.Button.MOVE_BACKWARD,
                vd.Button.MOVE_LEFT, vd.Button.MOVE_RIGHT, vd.Button.TURN_LEFT, vd.Button.TURN_RIGHT,
                vd.Button.SPEED,
                vd.Button.SELECT_WEAPON1, vd.Button.SELECT_WEAPON2, vd.Button.SELECT_WEAPON3,
                vd.Button.SELECT_WEAPON4, vd.Button.SELECT_WEAPON5, vd.Button.SELECT_WEAPON6,
                vd.Button.SELECT_WEAPON7,
                vd.Button.TURN_LEFT_RIGHT_DELTA,
            ]
        )
        game.add_game_args("+vid_forcesurface 0 +snd_efx 0")
        # The engine process ViZDoom forks must not outlive us, however we end (reaper.py).
        self._reaper = Reaper(ENGINE_PROCESS)
        try:
            game.init()
        except Exception as exc:
            self._abandon(game)
            raise EngineError(f"vizdoom failed to start: {str(exc).strip().splitlines()[0] if str(exc).strip() else type(exc).__name__}") from None
        except BaseException:  # SIGTERM or Ctrl-C while the engine started: close it, then go
            self._abandon(game)
            raise
        return game

    def _abandon(self, game: Any) -> None:
        try:
            game.close()
        except Exception:  # noqa: BLE001 - a half-started engine has little to close
            pass
        self._reaper.release()

    def describe(self) -> dict[str, Any]:
        return {
            "engine": "doom",
            "adapter": "vizdoom",
            "vizdoom_version": getattr(self._vd, "__version__", "unknown"),
            "iwad": str(self.iwad),
            "iwad_embedded": self.iwad == embedded_iwad(),
            "pwads": [str(p) for p in self.pwads],
            "map": self.map_name,
            "skill": self.skill,
            "resolution": self.resolution,
            "timeout_s": self.timeout_s,
        }

    # --- the protocol --------------------------------------------------------------------------

    def reset(self, seed: int) -> Observation[DoomDetail]:
        self._guard.reset()
        try:
            self._game.set_seed(int(seed) & 0x7FFFFFFF)
            self._game.new_episode()
        except Exception as exc:
            raise EngineError(f"vizdoom failed to start an episode: {exc}") from None
        return self._guard.observed(self._observe())

    def step(self, command: MaskedCommand, tics: int) -> Observation[DoomDetail]:
        self._guard.step(command, tics)
        try:
            self._game.make_action(self._action(command, tics), int(tics))
        except Exception as exc:
            raise EngineError(f"vizdoom stopped: {type(exc).__name__}") from None
        return self._guard.observed(self._observe(self._tic + int(tics)))

    def console_command(self, text: str) -> None:
        """Send a console command (`give shotgun`). It changes the game: for tests, never in a measured run."""
        self._game.send_game_command(text)

    def close(self) -> None:
        if self._guard.close():
            try:
                self._game.close()
            except Exception:  # a dead engine process has nothing left to close
                pass
            self._reaper.release()

    def __enter__(self) -> "VizDoomEngine":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # --- translation ---------------------------------------------------------------------------

    @staticmethod
    def _action(command: MaskedCommand, tics: int) -> list[float]:
        p = command.pressed
        order = (
            Button.TRIGGER, Button.USE, Button.FORWARD, Button.BACK, Button.STRAFE_LEFT,
            Button.STRAFE_RIGHT, Button.TURN_LEFT, Button.TURN_RIGHT, Button.SPEED,
            Button.SELECT_1, Button.SELECT_2, Button.SELECT_3, Button.SELECT_4, Button.SELECT_5,
            Button.SELECT_6, Button.SELECT_7,
        )
        action = [float(p[b]) for b in order] + [0.0]
        if command.turn_deg is not None:
            # An exact turn: ViZDoom's delta is degrees per tic, positive = clockwise.
            action[6] = action[7] = 0.0
            action[-1] = -command.turn_deg / max(1, tics)
        return action

    def _observe(self, tic_expected: int | None = None) -> Observation[DoomDetail]:
        game = self._game
        values = {name: float(game.get_game_variable(v)) for name, v in zip(VARIABLES, self._variables)}
        tic = int(game.get_episode_time())
        if tic == 0 and tic_expected is not None:
            # After an exit ViZDoom reports episode time 0 (docs/doom.md §1.7): keep our own count.
            # SPEC: an exit mid-step is counted as if the step's tics all ran.
            tic = tic_expected
        self._tic = tic
        pose = Pose(values["POSITION_X"], values["POSITION_Y"], values["ANGLE"] % 360.0, values["POSITION_Z"])
        counters = {
            "kills_map": values["KILLCOUNT"],
            "items": values["ITEMCOUNT"],
            "shots_on_target": values["HITCOUNT"],
            "damage_dealt": values["DAMAGECOUNT"],
            "hits_taken": values["HITS_TAKEN"],
            "damage_taken": values["DAMAGE_TAKEN"],
        }
        if game.is_episode_finished():
            if game.is_player_dead() or values["DEAD"] > 0:
                outcome = Outcome.DIED
            elif game.is_episode_timeout_reached():
                outcome = Outcome.TIMED_OUT
            else:
                outcome = Outcome.EXIT_REACHED
            return Observation(tic, pose, values["HEALTH"], values["ARMOR"], None, True, outcome, None, counters)
        state = game.get_state()
        # The buffers are ViZDoom's own arrays, handed on without a copy; the lists are built with
        # list comprehensions (no generator frames) into the detail's tuples.
        label, obj = LabelInfo, ObjectInfo
        detail = DoomDetail(
            depth=state.depth_buffer,
            labels_buffer=state.labels_buffer,
            labels=tuple([label(l.value, l.object_id, l.object_name, l.object_category, l.x, l.y, l.width, l.height)
                          for l in state.labels]),
            objects=tuple([obj(o.id, o.name, o.category, o.position_x, o.position_y, o.position_z,
                               o.angle, o.velocity_x, o.velocity_y, o.sector_id) for o in state.objects]),
            sector_heights=tuple([(s.id, s.floor_height, s.ceiling_height) for s in state.sectors]),
            variables=values,
            notifications=_strip_controls(state.notifications_buffer or ""),
        )
        return Observation(tic, pose, values["HEALTH"], values["ARMOR"], state.screen_buffer, False, None, detail, counters)


_CONTROLS = dict.fromkeys(range(0x1C, 0x20))


def _strip_controls(text: str) -> str:
    """ZDoom wraps messages in colour/separator control characters 0x1c–0x1f."""
    return text.translate(_CONTROLS) if text else text
