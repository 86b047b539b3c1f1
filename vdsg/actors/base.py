"""The Actor protocol: anything that proposes goals sits above the same contract (docs/design.md §3).

An actor proposes scores and reasons; it never executes. The referee hands the scores to
spec.select over the narrowed domain, so Proposition 2 holds for every actor — a rule policy, a
learner, a script or a model — as a property of that one spec function.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Mapping, Protocol, runtime_checkable

from vdsg.errors import ActorError
from vdsg.facts import Facts
from vdsg.spec import GOALS, Goal


@dataclass(frozen=True)
class Proposal:
    """One score per goal (any real numbers; higher is preferred) and the reasons behind them."""

    scores: tuple[float, ...]
    reasons: Mapping[Goal, str] = field(default_factory=dict)
    default_reason: str = ""

    def reason_for(self, goal: Goal) -> str:
        return self.reasons.get(goal, self.default_reason) or f"{goal.name.lower()} scored highest in the domain"

    @staticmethod
    def prefer(goal: Goal, reason: str) -> "Proposal":
        """A proposal that asks for one goal (the spec picks by priority if it is not permitted)."""
        return Proposal(tuple(1.0 if g == goal else 0.0 for g in GOALS), {goal: reason}, reason)


@runtime_checkable
class Actor(Protocol):
    name: str

    def reset(self, seed: int) -> None:
        """Called once at the start of every episode with the episode's seed."""

    def propose(self, facts: Facts, domain: frozenset[Goal]) -> Proposal:
        """Given the facts and the goals the contract permits now, propose scores with reasons."""


def checked(proposal: object, actor_name: str) -> Proposal:
    """The proposal, or an ActorError naming what is wrong with it."""
    if not isinstance(proposal, Proposal):
        raise ActorError(f"actor `{actor_name}` returned `{type(proposal).__name__}`, not a Proposal")
    if len(proposal.scores) != len(GOALS):
        raise ActorError(f"actor `{actor_name}` gave {len(proposal.scores)} scores; one per goal ({len(GOALS)}) is needed")
    for s in proposal.scores:
        if isinstance(s, bool) or not isinstance(s, (int, float)):
            raise ActorError(f"actor `{actor_name}` gave a score `{s!r}` that is not a number")
    return proposal
