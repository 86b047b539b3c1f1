"""select(domain, scores) — the one chooser every actor goes through — and π_R (Proposition 2)."""

from __future__ import annotations

from typing import Any, Sequence

from .goals import GOALS, NO_GOAL, PRIORITY, GoalMask
from .logic import Logic

# π_R's scores: a strictly falling value along PRIORITY, so the highest-priority member wins.
PRIORITY_SCORES: tuple[float, ...] = tuple(float(len(GOALS) - PRIORITY.index(g)) for g in GOALS)


def select(lg: Logic, domain: GoalMask, scores: Sequence[Any]) -> Any:
    """The member of `domain` with the highest score; ties go to the earlier goal in PRIORITY.

    Scores are any real numbers (a NaN never displaces a member already found). Returns NO_GOAL
    only for an empty domain, which narrowing never produces (proofs/l_domain_nonempty.py).
    """
    best: Any = NO_GOAL
    best_score: Any = 0
    found: Any = lg.false()
    for g in PRIORITY:
        take = lg.and_(domain[g], lg.or_(lg.not_(found), scores[g] > best_score))
        best = lg.ite(take, g, best)
        best_score = lg.ite(take, scores[g], best_score)
        found = lg.or_(found, domain[g])
    return best


def rule_choice(lg: Logic, domain: GoalMask) -> Any:
    """π_R: the highest-priority goal of the domain. No state, no fitted parameters."""
    return select(lg, domain, PRIORITY_SCORES)
