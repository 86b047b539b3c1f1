"""The eye on a real ViZDoom run: a short scripted walk on E1M1 at 320×240, taught by the DOOM teacher.

The floor: agreement ≥ 0.88 on seed 1 over 600 decisions (≈ 69 s of game time), every look scored
before the eye learns from that frame. Measured when the floor was raised from 0.85 (with the veil
and the texture cue): 0.914 on seed 1, and 0.88–0.97 over seeds 1–6 at this length (before them:
0.896 on seed 1, 0.86–0.96). The agreement of a short run depends on what the walk happens to see
while the eye is still learning; benchmarks/senses_eye.py gives the 120 s figures.
The run is deterministic for a seed (ViZDoom's seeded episodes, the walker's seeded generator).
"""

import pytest

from vdsg.doom.walk import DOOM_UNITS, walk
from vdsg.senses.eye.classes import Seen

AGREEMENT_FLOOR = 0.88


@pytest.mark.engine
def test_the_eye_agrees_with_its_teacher_on_a_short_e1m1_walk():
    result, eye, odometer = walk(seed=1, decisions=600)
    assert result.decisions == 600
    assert eye.score.agreement == pytest.approx(result.agreement())
    assert eye.score.agreement >= AGREEMENT_FLOOR, eye.describe()
    assert eye.score.confusion[Seen.ENEMY, Seen.ENEMY] > 0, "it saw at least one enemy where the teacher did"
    assert eye.can_range(Seen.WALL) and eye.score.epsilon(Seen.WALL) is not None
    speed = DOOM_UNITS.metres(odometer.pace) / DOOM_UNITS.seconds_per_decision
    assert 5.0 < speed < 30.0, f"running pace {speed:.1f} m/s"
    assert result.stuck_events == len(result.escape_sentences) > 0
    assert all(s.startswith("deepest open space") for s in result.escape_sentences)
