"""Proposition 2 on random points: whatever scores any actor hands over, select stays in the domain.

Mirrors proofs/p2_bounded.py and p2_bounded_ieee.py; scores include NaN, ±inf, ±0, huge and tiny.
"""

from __future__ import annotations

from hypothesis import given, settings

from vdsg.spec import BOOL, GOALS, NO_GOAL, Goal, applicable, members, narrow, narrowed, rule_choice, select

from tests.strategies import atoms, order_sets, scores

SETTINGS = settings(max_examples=200, deadline=None)


@SETTINGS
@given(atoms(), order_sets(), scores())
def test_bounded(a, standing, given_scores):
    met = members(narrowed(BOOL, a, standing))
    domain = members(narrow(BOOL, a, standing))
    assert domain == (met or members(applicable(BOOL, a)) - {Goal.ATTACK})
    chosen = select(BOOL, narrow(BOOL, a, standing), given_scores)
    assert chosen != NO_GOAL
    assert Goal(chosen) in domain


@SETTINGS
@given(atoms(), order_sets())
def test_rule_policy_bounded(a, standing):
    """π_R is select with fixed scores, so it is bounded too."""
    assert Goal(rule_choice(BOOL, narrow(BOOL, a, standing))) in members(narrow(BOOL, a, standing))


@SETTINGS
@given(atoms(), order_sets(), scores())
def test_select_prefers_the_best_finite_score(a, standing, given_scores):
    """Not a proposition, but what makes select useful: no member strictly beats the chosen one."""
    domain = narrow(BOOL, a, standing)
    chosen = select(BOOL, domain, given_scores)
    best = given_scores[chosen]
    if best == best:  # a NaN winner happens only when it was the first member found
        assert not any(domain[g] and given_scores[g] > best for g in GOALS)
