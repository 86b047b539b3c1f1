"""A scripted walk through a DOOM map with the senses attached: the eye's integration test and benchmarks.

The walker runs, turns every few seconds, steers away from walls it is about to meet, presses USE
so doors open, fires at an enemy in the middle of the view, and hands the wheel to the stuck
escape whenever the stuck rule fires. Each decision the DOOM teacher makes a lesson from the
state; the eye looks *first* and is scored against that lesson, then learns from it.

Doors for the teacher come from the map's own linedefs, as the runtime finds them: the navigator's
door sectors (vdsg.doom.doors.analyse) and its ray query (vdsg.doom.door_rays.DoorRays),
which answers the teacher's `door_along(bearing, distance)`: does a door face lie where the column's
ray stopped (within a player radius plus the depth buffer's resolution)?
"""

from __future__ import annotations

import math
import os
import time
from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from vdsg.engines.base import Pose, Units
from vdsg.doom.adapter import UNITS
from vdsg.doom.door_rays import DoorRays
from vdsg.doom.doors import analyse
from vdsg.doom.wad import load_map
from vdsg.senses.eye.classes import Seen
from vdsg.senses.eye.model import Eye
from vdsg.senses.odometer import Odometer
from vdsg.doom.teacher import DoomTeacher, door_tolerance
from vdsg.stuck import StuckGuard

# DOOM through ViZDoom, as the adapter declares it (docs/doom.md §2.1: 32 units ≈ 1 m, radius 16).
DOOM_UNITS = UNITS
RUN_COMMAND = 50.0  # ViZDoom's forward delta for running (docs/doom.md §1.6)


def iwad_path() -> str:
    import vizdoom

    return os.path.join(os.path.dirname(vizdoom.__file__), "freedoom1.wad")


def make_game(seed: int, resolution: str = "320X240", map_name: str = "E1M1", skill: int = 3):
    """A headless ViZDoom game with depth, labels and objects on (docs/doom.md §0)."""
    import vizdoom as vd

    game = vd.DoomGame()
    game.set_doom_game_path(iwad_path())
    game.set_doom_map(map_name)
    game.set_doom_skill(skill)
    game.set_screen_format(vd.ScreenFormat.RGB24)
    game.set_screen_resolution(getattr(vd.ScreenResolution, f"RES_{resolution}"))
    game.set_depth_buffer_enabled(True)
    game.set_labels_buffer_enabled(True)
    game.set_objects_info_enabled(True)
    game.set_render_hud(False)
    game.set_render_crosshair(False)
    game.set_window_visible(False)
    game.set_sound_enabled(False)
    game.set_episode_start_time(10)
    game.set_available_buttons([
        vd.Button.MOVE_FORWARD_BACKWARD_DELTA, vd.Button.MOVE_LEFT_RIGHT_DELTA,
        vd.Button.TURN_LEFT_RIGHT_DELTA, vd.Button.USE, vd.Button.ATTACK,
    ])
    game.set_available_game_variables([vd.GameVariable.POSITION_X, vd.GameVariable.POSITION_Y, vd.GameVariable.ANGLE])
    game.add_game_args("+vid_forcesurface 0 +snd_efx 0")
    game.set_seed(seed)
    game.init()
    return game


def pose_of(state) -> Pose:
    x, y, angle = state.game_variables[:3]
    return Pose(float(x), float(y), float(angle) % 360.0)


@dataclass
class WalkResult:
    decisions: int = 0
    episodes: int = 0
    deaths: int = 0
    stuck_events: int = 0
    escape_sentences: list[str] = field(default_factory=list)
    look_ms: list[float] = field(default_factory=list)
    teach_ms: list[float] = field(default_factory=list)
    paces: list[float] = field(default_factory=list)  # clean full-run displacement per decision
    named: list[int] = field(default_factory=list)  # per look: columns the teacher named
    agreed: list[int] = field(default_factory=list)  # per look: of those, where the eye agreed
    frames: list[np.ndarray] = field(default_factory=list)  # every `keep_every`-th frame, if asked

    def agreement(self, first: int = 0, end: int | None = None) -> float:
        """Agreement over looks [first, end): e.g. after the eye's first seconds of learning."""
        named = sum(self.named[first:end])
        return sum(self.agreed[first:end]) / named if named else float("nan")


class Walker:
    """Run, turn every few seconds, steer off near walls, use doors, fire at centred enemies."""

    def __init__(self, units: Units, rng: np.random.Generator) -> None:
        self.units = units
        self.rng = rng
        self.turn_every = max(1, round(3.0 / units.seconds_per_decision))
        self.omega = 180.0 * units.seconds_per_decision
        self.near = 1.5 * units.units_per_metre
        self._turn_left = 0.0
        self.t = 0

    def act(self, lesson) -> tuple[float, float, bool, bool]:
        """(forward, turn_deg, use, attack) for this decision."""
        self.t += 1
        centre = slice(28, 36)
        ahead = np.nanmin(lesson.profile.distances[centre])
        if self._turn_left == 0.0 and ahead < self.near:
            deepest = int(np.argmax(np.nan_to_num(lesson.profile.distances)))
            self._turn_left = float(lesson.profile.bearings_deg[deepest]) or 90.0
        elif self._turn_left == 0.0 and self.t % self.turn_every == 0:
            self._turn_left = float(self.rng.choice([-1, 1]) * self.rng.uniform(30, 150))
        turn = float(np.clip(self._turn_left, -self.omega, self.omega))
        self._turn_left -= turn
        if abs(self._turn_left) < 1e-6:
            self._turn_left = 0.0
        attack = bool(np.any(lesson.column_label[centre] == int(Seen.ENEMY)))
        return 1.0, turn, self.t % 4 == 0, attack


def walk(
    seed: int,
    decisions: int,
    *,
    eye: Eye | None = None,
    resolution: str = "320X240",
    map_name: str = "E1M1",
    units: Units = DOOM_UNITS,
    on_state: Callable[[object, Pose], None] | None = None,
    keep_every: int = 0,
) -> tuple[WalkResult, Eye, Odometer]:
    """Walk `decisions` decisions (new episodes after deaths); the eye looks, is scored, learns.

    on_state(state, pose), when given, sees every ViZDoom state before the decision is taken;
    keep_every > 0 keeps every keep_every-th frame in the result (to time looks without the engine).
    """
    game = make_game(seed, resolution, map_name)
    odometer = Odometer(units)
    eye = eye or Eye(units, odometer=odometer)
    eye.odometer = odometer
    teacher = DoomTeacher(units)
    doom_map = load_map(iwad_path(), map_name)
    doors = DoorRays(doom_map, list(analyse(doom_map, skill=3).doors), door_tolerance(units))
    guard = StuckGuard(units, odometer)
    walker = Walker(units, np.random.default_rng(seed))
    result = WalkResult()
    tics = units.tics_per_decision
    try:
        game.new_episode()
        result.episodes = 1
        while result.decisions < decisions:
            state = game.get_state()
            before = pose_of(state)
            if on_state is not None:
                on_state(state, before)
            t0 = time.perf_counter()
            lesson = teacher.teach_state(state, doors.along(before))
            t1 = time.perf_counter()
            look = eye.look(state.screen_buffer)
            t2 = time.perf_counter()
            if keep_every and result.decisions % keep_every == 0:
                result.frames.append(state.screen_buffer.copy())
            comparison = eye.compare(look, lesson)
            eye.learn(look, lesson)
            result.named.append(comparison.labelled)
            result.agreed.append(comparison.agreed)
            result.teach_ms.append(1e3 * (t1 - t0))
            result.look_ms.append(1e3 * (t2 - t1))
            forward, turn, use, attack = walker.act(lesson)
            escape = guard.command()
            if escape is not None:
                forward, turn = escape.forward, escape.turn_deg
            game.make_action([RUN_COMMAND * forward, 0.0, -turn / tics, float(use), float(attack)], tics)
            result.decisions += 1
            if game.is_episode_finished():
                result.deaths += int(game.is_player_dead())
                game.new_episode()
                result.episodes += 1
                continue
            after = pose_of(game.get_state())
            odometer.observe(forward, 0.0, turn, before, after)
            if forward == 1.0:
                result.paces.append(math.hypot(after.x - before.x, after.y - before.y))
            plan = guard.observe(forward, 0.0, before, after, lesson.profile)
            if plan is not None:
                result.stuck_events += 1
                result.escape_sentences.append(plan.sentence)
    finally:
        game.close()
    return result, eye, odometer
