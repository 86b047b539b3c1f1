"""A crude scripted follower of the navigator's Plan on real ViZDoom (for the engine check only).

It turns toward the waypoint with the exact-turn delta button, runs when roughly facing it, presses
USE when the plan says so, and, when it makes no progress for a while, tells the navigator the
cell ahead is blocked (what the real stuck rule will do). Monsters are switched off (-nomonsters):
this checks that the grid matches the game's geometry, not fighting.
"""

from __future__ import annotations

import math
import os
from dataclasses import dataclass, field

from vdsg.navigator.navigator import Navigator

TICS = 4
MAX_TURN_PER_TIC = 30.0
STUCK_WINDOW = 8  # decisions
STUCK_DISTANCE = 24.0  # map units moved over the window below which the pilot counts as stuck


@dataclass
class FollowResult:
    decisions: int
    exited: bool
    cells_visited: int
    positions: list[tuple[float, float]] = field(default_factory=list)
    reasons: list[tuple[int, str]] = field(default_factory=list)
    stuck_points: list[tuple[float, float]] = field(default_factory=list)
    plan_ms: list[float] = field(default_factory=list)  # wall-clock time of each plan()
    plan_cpu_ms: list[float] = field(default_factory=list)  # this thread's CPU time of each plan()
    heights_cpu_ms: list[float] = field(default_factory=list)  # CPU time of each look at the live heights


def embedded_iwad() -> str:
    import vizdoom

    return os.path.join(os.path.dirname(vizdoom.__file__), "freedoom1.wad")


def make_game(map_name: str = "E1M1", skill: int = 3, seed: int = 1):
    import vizdoom

    game = vizdoom.DoomGame()
    game.set_doom_game_path(embedded_iwad())
    game.set_doom_map(map_name)
    game.set_doom_skill(skill)
    game.set_seed(seed)
    game.set_screen_resolution(vizdoom.ScreenResolution.RES_160X120)
    game.set_screen_format(vizdoom.ScreenFormat.RGB24)
    game.set_render_hud(False)
    game.set_window_visible(False)
    game.set_episode_start_time(10)
    game.set_episode_timeout(35 * 300)
    game.set_sectors_info_enabled(True)
    game.set_objects_info_enabled(True)
    game.add_game_args("-nomonsters")
    game.set_available_buttons([vizdoom.Button.USE, vizdoom.Button.SPEED,
                                vizdoom.Button.MOVE_FORWARD, vizdoom.Button.MOVE_BACKWARD,
                                vizdoom.Button.TURN_LEFT_RIGHT_DELTA])
    game.set_available_game_variables([vizdoom.GameVariable.POSITION_X,
                                       vizdoom.GameVariable.POSITION_Y,
                                       vizdoom.GameVariable.ANGLE])
    game.init()
    return game


def follow(nav: Navigator, game, decisions: int, stop_at_exit: bool = True) -> FollowResult:
    """Drive `game` with `nav`'s plans for at most `decisions` decisions."""
    import time

    game.new_episode()
    nav.reset()
    result = FollowResult(0, False, 0)
    last_reason = None
    for n in range(decisions):
        if game.is_episode_finished():
            result.exited = not game.is_player_dead() and not game.is_episode_timeout_reached()
            break
        state = game.get_state()
        x, y, angle = (float(v) for v in state.game_variables)
        c0 = time.thread_time()
        if nav.source.observe_heights(((s.id, s.floor_height, s.ceiling_height) for s in state.sectors),
                                      nav.decision):
            result.heights_cpu_ms.append((time.thread_time() - c0) * 1000.0)
        t0, c0 = time.perf_counter(), time.thread_time()
        plan = nav.plan(x, y, angle)
        result.plan_ms.append((time.perf_counter() - t0) * 1000.0)
        result.plan_cpu_ms.append((time.thread_time() - c0) * 1000.0)
        result.positions.append((x, y))
        if plan.reason != last_reason:
            result.reasons.append((n, plan.reason))
            last_reason = plan.reason
        if _stuck(result.positions) and not plan.wait:
            result.stuck_points.append((x, y))
            nav.learn_blocked_ahead()
            nav.forget_route()
        moving = len(result.positions) > 1 and math.dist(result.positions[-1], result.positions[-2]) > 8.0
        game.make_action(_buttons(plan, brake=plan.wait and moving), TICS)
        result.decisions = n + 1
    else:
        result.exited = game.is_episode_finished() and not game.is_player_dead()
    if game.is_episode_finished():
        result.exited = not game.is_player_dead() and not game.is_episode_timeout_reached()
    result.cells_visited = int(nav.coverage.visited.sum())
    return result


def _buttons(plan, brake: bool = False) -> list[float]:
    """USE, SPEED, forward, backward, turn delta. Waiting while still moving brakes (a run
    coasts about 150 map units, enough to roll off a lift)."""
    if plan.waypoint is None:
        return [0.0, 0.0, 0.0, 0.0, 30.0]
    error = plan.heading_error_deg
    turn = max(-MAX_TURN_PER_TIC, min(MAX_TURN_PER_TIC, -error / TICS))  # + turns clockwise
    forward = 0.0 if plan.wait or abs(error) > 60.0 or plan.waypoint_distance < 4.0 else 1.0
    return [1.0 if plan.use_now else 0.0, 1.0, forward, 1.0 if brake else 0.0, turn]


def _stuck(positions: list[tuple[float, float]]) -> bool:
    if len(positions) <= STUCK_WINDOW:
        return False
    (x0, y0), (x1, y1) = positions[-STUCK_WINDOW - 1], positions[-1]
    return math.hypot(x1 - x0, y1 - y0) < STUCK_DISTANCE
