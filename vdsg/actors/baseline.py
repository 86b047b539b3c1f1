"""The random actor: the baseline every other actor is measured against (not random.py: stdlib)."""

from __future__ import annotations

import numpy as np

from vdsg.actors.base import Proposal
from vdsg.facts import Facts
from vdsg.spec import GOALS, Goal


class RandomActor:
    """Uniform random scores from its own seeded generator; the contract still bounds what runs."""

    name = "random"

    def __init__(self) -> None:
        self._rng = np.random.default_rng(0)
        self._seed = 0

    def reset(self, seed: int) -> None:
        self._seed = seed
        self._rng = np.random.default_rng(seed)

    def propose(self, facts: Facts, domain: frozenset[Goal]) -> Proposal:
        scores = tuple(float(x) for x in self._rng.random(len(GOALS)))
        return Proposal(scores, default_reason=f"random scores (episode seed {self._seed})")
