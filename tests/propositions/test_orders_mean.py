"""What each order means, on random points, through the runtime's own entry points (BOOL, mask_command,
select): mirrors proofs/o_*.py, p2_select.py and l_mask_exact.py, each property stated afresh in
plain Python over the executed goal and the buttons that reach the engine."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from vdsg.proofs.meaning import MOVEMENT, NEEDS, PRIORITY, SELECT_OF_SLOT, SLOT, STILL_GOALS, UNTOUCHED
from vdsg.spec import (
    BOOL,
    GOALS,
    Button,
    ButtonVector,
    Goal,
    Kind,
    mask_command,
    narrow,
    precondition,
    rule_choice,
    select,
)

from tests.strategies import atoms, button_vectors, finite_score, order_sets, scores

SETTINGS = settings(max_examples=300, deadline=None)


def outcome(a, standing, pressed, points):
    chosen = Goal(select(BOOL, narrow(BOOL, a, standing), points))
    return chosen, mask_command(ButtonVector(pressed), a, standing).pressed


def rule(a, g: Goal) -> bool:
    return NEEDS[g] is None or bool(getattr(a, NEEDS[g]))


def in_force(o, a) -> bool:
    if o.kind == Kind.USE_ONLY:
        return bool(a.carried[o.weapon])
    if o.kind == Kind.ONLY_GOAL:
        return rule(a, Goal(o.goal))
    return True


def permits(o, a, g: Goal) -> bool:
    return {
        Kind.HOLD_FIRE: g != Goal.ATTACK,
        Kind.HOLD_POSITION: g in STILL_GOALS,
        Kind.USE_ONLY: g != Goal.ATTACK or a.in_hand == o.weapon,
        Kind.FORBID_WEAPON: g != Goal.ATTACK or a.in_hand != o.weapon,
        Kind.ONLY_GOAL: g == o.goal,
        Kind.FORBID_GOAL: g != o.goal,
    }.get(Kind(o.kind), True)


def cannot_be_met(a, standing) -> bool:
    return not any(rule(a, g) and all(permits(o, a, g) for o in standing if in_force(o, a)) for g in GOALS)


@SETTINGS
@given(atoms(), order_sets(), button_vectors(), scores(finite_score()))
def test_each_standing_order_means_what_it_says(a, standing, pressed, points):
    chosen, out = outcome(a, standing, pressed, points)
    assert rule(a, chosen)  # A(s): the executed goal's rule holds
    for o in standing:
        kind = Kind(o.kind)
        if kind == Kind.HOLD_FIRE:
            assert chosen != Goal.ATTACK and not out[Button.TRIGGER]
        elif kind == Kind.HOLD_POSITION:
            assert not any(out[b] for b in MOVEMENT)
            assert all(out[b] == pressed[b] for b in UNTOUCHED)  # turning is still the actor's
            assert chosen in STILL_GOALS or cannot_be_met(a, standing)
        elif kind == Kind.USE_ONLY and a.carried[o.weapon]:
            own = SELECT_OF_SLOT[SLOT[o.weapon]]
            assert not out[Button.TRIGGER] or a.in_hand == o.weapon
            assert not any(out[b] for b in SELECT_OF_SLOT.values() if b != own)
            assert chosen != Goal.ATTACK or a.in_hand == o.weapon
        elif kind == Kind.FORBID_WEAPON:
            assert not out[SELECT_OF_SLOT[SLOT[o.weapon]]]
            if a.in_hand == o.weapon:
                assert not out[Button.TRIGGER] and chosen != Goal.ATTACK
        elif kind == Kind.ONLY_GOAL and rule(a, Goal(o.goal)):
            forbidden = not all(permits(p, a, Goal(o.goal)) for p in standing if in_force(p, a))
            assert chosen == o.goal or (forbidden and chosen != Goal.ATTACK)
        elif kind == Kind.FORBID_GOAL:
            assert chosen != o.goal or (cannot_be_met(a, standing) and o.goal != Goal.ATTACK)
            if o.goal == Goal.ATTACK:
                assert not out[Button.TRIGGER]


@SETTINGS
@given(atoms(), order_sets())
def test_the_precondition_is_the_one_each_kind_has(a, standing):
    for o in standing:
        assert bool(precondition(BOOL, o, a)) == in_force(o, a)


domains = st.tuples(*(st.booleans() for _ in GOALS)).filter(any)


@SETTINGS
@given(domains, scores(finite_score()))
def test_select_takes_a_highest_score_and_ties_go_to_the_earlier_goal(domain, points):
    chosen = Goal(select(BOOL, domain, points))
    assert domain[chosen]
    best = [g for g in GOALS if domain[g] and points[g] == max(points[h] for h in GOALS if domain[h])]
    assert chosen == min(best, key=PRIORITY.index)


@SETTINGS
@given(domains)
def test_pi_r_takes_the_highest_priority_member(domain):
    assert rule_choice(BOOL, domain) == next(g for g in PRIORITY if domain[g])
