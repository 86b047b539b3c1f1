"""A wandering walk on a shipped Wolfenstein map with the eye attached (its test and benchmark share it).

The walker (`Wanderer`, built on the scripted pilot of vdsg/wolf/pilot.py) picks a random reachable
tile, routes there over the tile grid, opens the doors on the way, fires at the enemies it sees, and
picks another tile when it arrives or after a while; it never takes the exit, and a new episode
starts after a death. Every decision the eye looks *first* and is scored against that frame's
lesson, then learns from it. Deterministic for a seed (the engine's RndT index, a seeded generator).
"""

from __future__ import annotations

import time
from collections import deque
from dataclasses import dataclass, field

import numpy as np

from vdsg.engines.base import Outcome
from vdsg.senses.eye.classes import Seen
from vdsg.senses.eye.model import Eye
from vdsg.senses.eye.quantiser import WORKING_ROWS, sample_indices
from vdsg.wolf.engine import WolfEngine
from vdsg.wolf.engine.detail import WolfDetail
from vdsg.wolf.pilot import STEPS, Pilot
from vdsg.wolf.teacher import WolfTeacher, pack, predicted_k_rows, sprite_class


class Wanderer(Pilot):
    """The scripted pilot with a random reachable tile as its goal instead of the exit."""

    def __init__(self, rng: np.random.Generator, patience: int = 60) -> None:
        super().__init__()
        self.rng = rng
        self.patience = patience  # decisions before it gives up on a tile it cannot reach
        self.target: tuple[int, int] | None = None
        self.since = 0

    def _passable(self, d: WolfDetail, col: int, row: int) -> bool:
        return super()._passable(d, col, row) and (col, row) not in d.grid.exit_tiles

    def reachable(self, d: WolfDetail) -> list[tuple[int, int]]:
        start = d.player.tile
        seen, queue = {start}, deque([start])
        while queue:
            x, y = queue.popleft()
            for dx, dy in STEPS:
                nxt = (x + dx, y + dy)
                if nxt not in seen and self._passable(d, *nxt):
                    seen.add(nxt)
                    queue.append(nxt)
        return sorted(t for t in seen if d.door_at(*t) is None)

    def goal(self, d: WolfDetail) -> tuple[tuple[int, int], float | None]:
        self.since += 1
        here = d.player.tile
        if self.target is None or here == self.target or self.since > self.patience:
            far = [t for t in self.reachable(d) if abs(t[0] - here[0]) + abs(t[1] - here[1]) > 3]
            self.target = far[int(self.rng.integers(len(far)))] if far else here
            self.since = 0
        return self.target, None


@dataclass
class WalkResult:
    decisions: int = 0
    episodes: int = 1
    deaths: int = 0
    named: list[int] = field(default_factory=list)  # per look: columns the teacher named
    agreed: list[int] = field(default_factory=list)  # per look: of those, where the eye agreed
    look_ms: list[float] = field(default_factory=list)
    teach_ms: list[float] = field(default_factory=list)
    wall_px_tiles: list[float] = field(default_factory=list)  # frame-measured wall height × d⊥ (px·tiles)
    frames: list[np.ndarray] = field(default_factory=list)  # every `keep_every`-th frame, if asked
    sprite_columns: int = 0  # sample columns showing an enemy or a pickup, by the engine's teacher
    sprite_placed: int = 0  # of those, the columns the lesson names (the teacher placed the sprite)
    sprite_rangeable: int = 0  # of those, the columns whose sprite's whole height the teacher knows

    def agreement(self) -> float:
        return sum(self.agreed) / sum(self.named) if sum(self.named) else float("nan")


def frame_wall_heights(frame: np.ndarray, detail: WolfDetail, teacher: WolfTeacher) -> list[float]:
    """Wall height × d⊥ counted on the rendered frame itself: in the eye's sample columns that show
    no sprite, the pixels that are neither the flat ceiling nor the flat floor (walls cut by the
    view's edges left out). The projection law's witness, independent of the teacher's own law."""
    if teacher.ceiling_colour is None or teacher.floor_colour is None:
        return []
    _, cols = sample_indices(*frame.shape[:2])
    t = detail.teacher
    clear = cols[np.asarray(t.sprite_id)[cols] < 0]
    packed = pack(frame[:, clear])
    height = ((packed != teacher.ceiling_colour) & (packed != teacher.floor_colour)).sum(axis=0)
    whole = (height > 0) & (height < frame.shape[0] - 2)
    return (height[whole] * np.asarray(t.hit_distance, float)[clear][whole]).tolist()


def count_sprites(result: WalkResult, detail: WolfDetail, lesson, frame_shape: tuple[int, ...]) -> None:
    """How many of the engine's sprite columns the teacher could place in the working image."""
    _, cols = sample_indices(*frame_shape[:2])
    shown = np.array([sprite_class(detail.teacher.sprite_kind[c]) is not None for c in cols.tolist()])
    placed = shown & np.isin(lesson.column_label, (int(Seen.ENEMY), int(Seen.PICKUP)))
    result.sprite_columns += int(shown.sum())
    result.sprite_placed += int(placed.sum())
    result.sprite_rangeable += int((placed & lesson.rangeable).sum())


def walk(map_number: int, seed: int, decisions: int, *, keep_every: int = 0,
         measure_law: bool = False) -> tuple[WalkResult, Eye, WolfTeacher]:
    """Wander `decisions` decisions on a shipped map; the eye looks, is scored, then learns."""
    engine = WolfEngine(map_number=map_number)
    eye, teacher = Eye(engine.units), WolfTeacher(engine.units)
    rng = np.random.default_rng(seed)
    pilot, result = Wanderer(rng), WalkResult()
    obs = engine.reset(seed)
    try:
        while result.decisions < decisions:
            t0 = time.perf_counter()
            lesson = teacher.lesson(obs)
            t1 = time.perf_counter()
            look = eye.look(obs.frame)
            t2 = time.perf_counter()
            comparison = eye.compare(look, lesson)
            eye.learn(look, lesson)
            result.named.append(comparison.labelled)
            result.agreed.append(comparison.agreed)
            result.teach_ms.append(1e3 * (t1 - t0))
            result.look_ms.append(1e3 * (t2 - t1))
            if keep_every and result.decisions % keep_every == 0:
                result.frames.append(obs.frame.copy())
            if measure_law:
                result.wall_px_tiles += frame_wall_heights(obs.frame, obs.detail, teacher)
            count_sprites(result, obs.detail, lesson, obs.frame.shape)
            obs = engine.step(pilot.decide(obs), engine.units.tics_per_decision)
            result.decisions += 1
            if obs.terminal:
                result.deaths += int(obs.outcome == Outcome.DIED)
                obs = engine.reset(seed + 1000 * result.episodes)
                result.episodes += 1
                pilot = Wanderer(rng)
    finally:
        engine.close()
    return result, eye, teacher
