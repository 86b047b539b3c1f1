"""The ViZDoom adapter: DOOM through the `vizdoom` package, behind the Engine protocol (docs/design.md §4).

The embedded default is Freedoom's `freedoom1.wad`, shipped inside the vizdoom package, map E1M1,
skill 3. A user's own IWAD is taken with `iwad`, PWADs with `pwads`. A ViZDoom scenario
(`scenario`, vdsg/doom/scenario.py) is loaded by ViZDoom itself: its buttons, time-out, living
reward, death penalty and skill are the scenario's, its reward is counted (`return`), and the
runtime's buttons the scenario lacks are never pressed (docs/doom.md §6). Every
configuration error is found before the engine starts and raised as a one-line WadError / EngineError.
"""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, NamedTuple, Sequence

import numpy as np

from vdsg.engines.base import Observation, Outcome, Pose, Units
from vdsg.engines.guard import EpisodeGuard
from vdsg.errors import EngineError, WadError
from vdsg.spec import Button, MaskedCommand

from .reaper import Reaper
from .wadcheck import validate_wad

ENGINE_PROCESS = "vizdoom"  # the command name of the engine process ViZDoom's init() forks

if TYPE_CHECKING:
    from vdsg.doom.scenario import Scenario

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
# A scenario with no time-out of its own (it ends on death, or never) gets this one.
SCENARIO_FALLBACK_TIMEOUT_S = 180.0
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


def embedded_doom2_iwad() -> Path:
    """Freedoom Phase 2 as shipped inside the vizdoom package: ViZDoom's IWAD when a scenario names none."""
    import vizdoom

    return Path(os.path.dirname(vizdoom.__file__)) / "freedoom2.wad"


def wad_maps(path: Path) -> list[str]:
    """The map names a WAD holds, classic and UDMF alike; WadError for a missing, unreadable or corrupt file."""
    from vdsg.doom.wad import map_names

    if not path.is_file():
        raise WadError(f"no WAD file at `{path}`")
    try:
        return map_names(str(path))
    except WadError:
        raise
    except Exception as exc:  # omgifol raises OSError, struct.error, ValueError on bad data
        raise WadError(f"`{path}` is not a readable WAD ({str(exc).rstrip('.').lower() or type(exc).__name__})") from None


# The runtime's buttons (spec/buttons.py) and the ViZDoom button each one presses, in the order of
# the action vector of a run without a scenario; a scenario's own button set is mapped onto these.
RUNTIME_BUTTONS: tuple[tuple[Button, str], ...] = (
    (Button.TRIGGER, "ATTACK"), (Button.USE, "USE"), (Button.FORWARD, "MOVE_FORWARD"),
    (Button.BACK, "MOVE_BACKWARD"), (Button.STRAFE_LEFT, "MOVE_LEFT"), (Button.STRAFE_RIGHT, "MOVE_RIGHT"),
    (Button.TURN_LEFT, "TURN_LEFT"), (Button.TURN_RIGHT, "TURN_RIGHT"), (Button.SPEED, "SPEED"),
    (Button.SELECT_1, "SELECT_WEAPON1"), (Button.SELECT_2, "SELECT_WEAPON2"), (Button.SELECT_3, "SELECT_WEAPON3"),
    (Button.SELECT_4, "SELECT_WEAPON4"), (Button.SELECT_5, "SELECT_WEAPON5"), (Button.SELECT_6, "SELECT_WEAPON6"),
    (Button.SELECT_7, "SELECT_WEAPON7"),
)
TURN_DELTA = "TURN_LEFT_RIGHT_DELTA"  # an exact turn, degrees per tic
# DOOM's keyboard turn (G_BuildTiccmd's angleturn): 640 of 65536 angle units per tic at walking
# pace, 3.516°/tic as measured (docs/doom.md §1.6): the rate a held TURN_LEFT/TURN_RIGHT turns at,
# used when a scenario has no exact-turn button.
KEY_TURN_DEG_PER_TIC = 640 * 360.0 / 65536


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
        map_name: str | None = None,
        skill: int = DEFAULT_SKILL,
        resolution: str = "320x240",
        timeout_s: float | None = None,
        visible: bool = False,
        scenario: "Scenario | None" = None,
    ) -> None:
        self.scenario = scenario
        if scenario is not None:
            # The scenario's own IWAD, WAD, map and skill unless the caller names them.
            if iwad is None:
                iwad = scenario.game_wad or embedded_doom2_iwad()
            if scenario.scenario_wad is not None:
                pwads = (scenario.scenario_wad, *pwads)
        if not isinstance(skill, int) or not 1 <= skill <= 5:
            raise EngineError(f"skill `{skill}` is outside 1..5")
        if resolution not in RESOLUTIONS:
            raise EngineError(f"resolution `{resolution}` is not one of {', '.join(RESOLUTIONS)}")
        self.iwad = Path(iwad) if iwad is not None else embedded_iwad()
        self.pwads = tuple(Path(p) for p in pwads)
        if scenario is None and not map_name:
            map_name = DEFAULT_MAP
        self.map_name = (map_name or "").upper()
        self.skill = skill
        self.resolution = resolution
        self.timeout_s = timeout_s
        maps: list[str] = []
        for wad in (self.iwad, *self.pwads):
            validate_wad(wad)  # ViZDoom dies with SIGSEGV on a lump past the end of the file
            maps.extend(m for m in wad_maps(wad) if m not in maps)
        if scenario is not None and not map_name:
            # The scenario's map; ViZDoom's default when it names none is the scenario WAD's first.
            own = wad_maps(self.pwads[0]) if self.pwads else maps
            self.map_name = scenario.map_name or (own[0] if own else "MAP01")
            map_name = self.map_name
        if self.map_name not in maps:
            raise WadError(f"map `{map_name}` is not in {', '.join(f'`{w}`' for w in (self.iwad, *self.pwads))}")
        self.units = UNITS
        self.doom_map = None  # a scenario's map, read once here for the start check and the navigator
        self.deathmatch = False
        if scenario is not None:
            from vdsg.doom.wad import load_map

            self.doom_map = load_map(str(self.iwad), self.map_name, [str(p) for p in self.pwads])
            # A map with deathmatch starts only (no player 1 start) is started as a deathmatch game,
            # which spawns the player at one of them; a single-player start there crashes the engine.
            self.deathmatch = not any(t.type == 1 for t in self.doom_map.things)
        self._guard = EpisodeGuard()
        self._game = self._start(visible)
        try:
            self._vd = __import__("vizdoom")
            self._variables = [getattr(self._vd.GameVariable, v) for v in VARIABLES]
            self._tic = 0
            self._map_buttons()
        except BaseException:
            self.close()
            raise

    # --- configuration -------------------------------------------------------------------------

    def _start(self, visible: bool) -> Any:
        import vizdoom as vd

        game = vd.DoomGame()
        if self.scenario is not None:
            try:
                game.load_config(str(self.scenario.config))
            except Exception as exc:
                raise EngineError(f"vizdoom could not read scenario `{self.scenario.config}`: {_first_line(exc)}") from None
            self.scenario_timeout_tics = int(game.get_episode_timeout())
            self.scenario_start_tic = int(game.get_episode_start_time())
            self.living_reward = float(game.get_living_reward())
            self.death_penalty = float(game.get_death_penalty())
            # Synchronous play whatever the scenario's mode: the runtime decides between steps.
            game.set_mode(vd.Mode.PLAYER)
            if hasattr(game, "set_audio_buffer_enabled"):
                game.set_audio_buffer_enabled(False)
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
        # A scenario's own start time is kept unless it is below the tic the first inputs need.
        start = EPISODE_START_TIC if self.scenario is None else max(EPISODE_START_TIC, self.scenario_start_tic)
        game.set_episode_start_time(start)
        if self.timeout_s is not None:
            game.set_episode_timeout(int(self.timeout_s * TICS_PER_SECOND))
        elif self.scenario is not None and self.scenario_timeout_tics <= 0:
            game.set_episode_timeout(int(SCENARIO_FALLBACK_TIMEOUT_S * TICS_PER_SECOND))
        if self.scenario is None:
            game.set_available_buttons([getattr(vd.Button, name) for _, name in RUNTIME_BUTTONS]
                                       + [getattr(vd.Button, TURN_DELTA)])
        if self.deathmatch:
            game.add_game_args("-deathmatch")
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

    def _map_buttons(self) -> None:
        """Where each runtime button goes in the action vector: the engine's available buttons, in
        its order; a runtime button the engine lacks has no slot and is never pressed."""
        names = [b.name for b in self._game.get_available_buttons()]
        self._width = len(names)
        self._slots = tuple((b, names.index(n)) for b, n in RUNTIME_BUTTONS if n in names)
        self.buttons_unavailable = tuple(b.name.lower() for b, n in RUNTIME_BUTTONS if n not in names)
        self._delta = names.index(TURN_DELTA) if TURN_DELTA in names else None
        self._turn_slots = tuple(i for b, i in self._slots if b in (Button.TURN_LEFT, Button.TURN_RIGHT))
        self._turn_left = dict(self._slots).get(Button.TURN_LEFT)
        self._turn_right = dict(self._slots).get(Button.TURN_RIGHT)
        self.exact_turn = "delta" if self._delta is not None else (
            "turn buttons" if self._turn_left is not None or self._turn_right is not None else "none")
        self.scenario_buttons = tuple(names)

    def describe(self) -> dict[str, Any]:
        scenario = {}
        if self.scenario is not None:
            scenario = {"scenario": {
                "name": self.scenario.name,
                "config": str(self.scenario.config),
                "mode": "PLAYER" + (f" (the scenario asks {self.scenario.mode})"
                                    if self.scenario.mode and self.scenario.mode.upper() != "PLAYER" else ""),
                "deathmatch": self.deathmatch,
                "buttons": list(self.scenario_buttons),
                "buttons_unavailable": list(self.buttons_unavailable),
                "exact_turn": self.exact_turn,
                "episode_timeout_tics": int(self._game.get_episode_timeout()),
                "scenario_timeout_tics": self.scenario_timeout_tics,
                "episode_start_tic": int(self._game.get_episode_start_time()),
                "scenario_start_tic": self.scenario_start_tic,
                "living_reward": self.living_reward,
                "death_penalty": self.death_penalty,
            }}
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
            **scenario,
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

    def set_timeout(self, seconds: float) -> None:
        """The game-time limit of the episodes started from now on (ViZDoom takes it after init)."""
        self.timeout_s = float(seconds)
        self._game.set_episode_timeout(int(self.timeout_s * TICS_PER_SECOND))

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

    def _action(self, command: MaskedCommand, tics: int) -> list[float]:
        """The action vector over the engine's available buttons (a button it lacks is not pressed)."""
        p = command.pressed
        action = [0.0] * self._width
        for button, slot in self._slots:
            action[slot] = float(p[button])
        if command.turn_deg is not None:
            for slot in self._turn_slots:
                action[slot] = 0.0
            if self._delta is not None:
                # An exact turn: ViZDoom's delta is degrees per tic, positive = clockwise.
                action[self._delta] = -command.turn_deg / max(1, tics)
            elif abs(command.turn_deg) >= 0.5 * KEY_TURN_DEG_PER_TIC * max(1, tics):
                # No exact turn in this scenario: the held turn button, when the turn is at least
                # half of what it turns over the step (positive turn_deg = counter-clockwise = left).
                slot = self._turn_left if command.turn_deg > 0 else self._turn_right
                if slot is not None:
                    action[slot] = 1.0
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
        if self.scenario is not None:
            counters["return"] = float(game.get_total_reward())  # the scenario's reward so far
        if game.is_episode_finished():
            if game.is_player_dead() or values["DEAD"] > 0:
                outcome = Outcome.DIED
            elif game.is_episode_timeout_reached():
                outcome = Outcome.TIMED_OUT
            elif self.scenario is not None:
                outcome = Outcome.SCENARIO_ENDED  # a scenario has no exit: its own script ended it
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


def _first_line(exc: BaseException) -> str:
    text = str(exc).strip()
    return text.splitlines()[0] if text else type(exc).__name__


_CONTROLS = dict.fromkeys(range(0x1C, 0x20))


def _strip_controls(text: str) -> str:
    """ZDoom wraps messages in colour/separator control characters 0x1c–0x1f."""
    return text.translate(_CONTROLS) if text else text
