"""Short real episodes on every shipped map with the scripted pilot, and map 1 cleared on every seed."""

from __future__ import annotations

import numpy as np
import pytest

from vdsg.engines.base import Outcome
from vdsg.wolf.engine import WolfEngine

from vdsg.wolf.pilot import Pilot, fly


@pytest.mark.parametrize("map_number", [1, 2, 3])
def test_a_short_episode_opens_doors_and_keeps_the_detail_consistent(map_number: int) -> None:
    with WolfEngine(map_number=map_number) as engine:
        pilot = Pilot()
        obs = engine.reset(map_number)
        opened = set()
        for _ in range(200):
            if obs.terminal:
                break
            obs = engine.step(pilot.decide(obs), engine.units.tics_per_decision)
            d = obs.detail
            opened |= {door.id for door in d.doors if door.state != "closed"}
            assert obs.frame.shape == (200, 320, 3)
            assert d.tic == obs.tic and d.player.health == obs.health
            assert (d.player.x, d.player.y) == (obs.pose.x, obs.pose.y)
            drawn = set(d.teacher.sprite_id[d.teacher.sprite_id >= 0].tolist())
            known = {a.id for a in d.actors} | {s.id for s in d.statics}
            assert drawn <= known
            assert all(a.visible for a in d.actors if a.id in drawn)
            finite = np.isfinite(d.teacher.hit_distance)
            assert finite.all() and (d.teacher.hit_distance > 0).all()
        assert opened, "the walk touched doors"
        assert pilot.door_decisions > 0


def test_map_one_is_cleared_by_the_scripted_pilot_on_ten_seeds() -> None:
    with WolfEngine(map_number=1) as engine:
        outcomes = [fly(engine, seed, 600)[0].outcome for seed in range(10)]
    assert outcomes.count(Outcome.EXIT_REACHED) == 10
