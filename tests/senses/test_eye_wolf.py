"""The eye on the bundled Wolfenstein engine: a wandering walk on map 1, taught by the Wolf teacher.

The walker (`Wanderer`, built on the engine tests' scripted pilot) picks a random reachable tile,
routes there over the tile grid, opens the doors on the way, fires at the enemies it sees, and
picks another tile when it arrives or after a while; it never takes the exit, and a new episode
starts after a death. Every decision the eye looks *first* and is scored against that frame's
lesson, then learns from it. `walk` (vdsg/wolf/walk.py) is shared with benchmarks/senses_eye_wolf.py.

Floors, from what was measured when they were set (600 decisions ≈ 69 s of game time, map 1):
agreement 0.982–0.991 over seeds 1–6 → floor 0.95; the walls' k̂ 43.00–43.10 rows·tiles against the
43.6 the height law predicts (1–2% low: the law's integer truncations) → within 5%, as issue 6 asks.
The run is deterministic for a seed (the engine's RndT index, the walker's seeded generator).
"""

from __future__ import annotations

import numpy as np
import pytest

from vdsg.senses.eye.classes import Seen
from vdsg.senses.eye.quantiser import WORKING_ROWS
from vdsg.wolf.teacher import predicted_k_rows
from vdsg.wolf.walk import walk

AGREEMENT_FLOOR = 0.95
K_TOLERANCE = 0.05


@pytest.fixture(scope="module")
def map1_walk():
    return walk(1, seed=1, decisions=600, measure_law=True)


def test_the_eye_agrees_with_its_teacher_on_a_short_walk_on_map_1(map1_walk):
    result, eye, _ = map1_walk
    assert result.decisions == 600
    assert eye.score.agreement == pytest.approx(result.agreement())
    assert eye.score.agreement >= AGREEMENT_FLOOR, eye.describe()
    assert eye.score.class_agreement(Seen.WALL) >= AGREEMENT_FLOOR
    assert eye.score.class_agreement(Seen.DOOR) >= AGREEMENT_FLOOR
    assert eye.score.confusion[Seen.PICKUP, Seen.PICKUP] > 0, "it saw pickups where the teacher did"
    assert eye.score.epsilon(Seen.WALL) < 0.05, eye.describe()


def test_the_walls_learned_k_is_the_one_the_projection_law_predicts(map1_walk):
    result, eye, _ = map1_walk
    predicted = predicted_k_rows(218, 200)
    k_walls = eye.ranger.k(Seen.WALL) * WORKING_ROWS  # k̂ is kept per view height; in rows·tiles
    assert k_walls == pytest.approx(predicted, rel=K_TOLERANCE)
    k_doors = eye.ranger.k(Seen.DOOR) * WORKING_ROWS
    assert k_doors == pytest.approx(predicted, rel=K_TOLERANCE), "doors are one tile high too"
    on_frames = float(np.median(result.wall_px_tiles)) * WORKING_ROWS / 200
    assert len(result.wall_px_tiles) > 1000 and on_frames == pytest.approx(predicted, rel=K_TOLERANCE)
