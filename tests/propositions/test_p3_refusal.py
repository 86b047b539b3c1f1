"""Proposition 3 on random points: receipts are sound and complete, refusals are inert, and an order
comes into force at the first decision its precondition holds.

Mirrors proofs/p3_receipt_iff.py, p3_refused_inert.py and p3_first_decision.py, through the
runtime's concrete `receipt` and `mask_command`.
"""

from __future__ import annotations

import dataclasses

from hypothesis import given, settings
from hypothesis import strategies as st

from vdsg.spec import (
    BOOL,
    BUTTONS,
    RULES,
    SLOT_OF,
    ButtonVector,
    Goal,
    Kind,
    Order,
    Status,
    Weapon,
    mask_command,
    members,
    narrow,
    narrowed,
    only_goal,
    permits,
    precondition,
    receipt,
    removes,
    select_button,
    use_only,
)

from tests.strategies import atoms, button_vectors, order_sets, orders

SETTINGS = settings(max_examples=200, deadline=None)


@SETTINGS
@given(atoms(), orders())
def test_receipt_iff(a, order):
    r = receipt(order, a)
    assert (r.status is Status.IN_FORCE) == bool(precondition(BOOL, order, a))
    assert (r.reason is None) == (r.status is Status.IN_FORCE)  # a refusal always says why


def masked(pressed, a, standing):
    return mask_command(ButtonVector(pressed), a, standing).pressed


@SETTINGS
@given(atoms(), order_sets(), button_vectors())
def test_refused_inert(a, standing, pressed):
    refused = [i for i, o in enumerate(standing) if receipt(o, a).status is Status.REFUSED]
    for i in refused:
        rest = standing[:i] + standing[i + 1 :]  # really withdrawn, not replaced by NO_ORDER
        assert narrow(BOOL, a, standing) == narrow(BOOL, a, rest)
        assert masked(pressed, a, standing) == masked(pressed, a, rest)


def conditional_orders() -> st.SearchStrategy[Order]:
    """Clauses whose precondition can be false: `only use W`, and `only G` for a G that needs an atom."""
    needy = [g for g in Goal if RULES[g].atom is not None]
    return st.one_of(st.sampled_from(list(Weapon)).map(use_only), st.sampled_from(needy).map(only_goal))


def switched(order: Order, a, on: bool):
    """`a` with the one fact the order's precondition reads set to `on`."""
    if order.kind == Kind.USE_ONLY:
        carried = tuple(on if w == order.weapon else c for w, c in enumerate(a.carried))
        return dataclasses.replace(a, carried=carried)
    return dataclasses.replace(a, **{RULES[Goal(order.goal)].atom: on})


@SETTINGS
@given(conditional_orders(), order_sets(max_size=4), atoms(), atoms(), button_vectors(), button_vectors())
def test_first_decision(order, others, a1, a2, pressed1, pressed2):
    s1, s2 = switched(order, a1, False), switched(order, a2, True)  # pre false, then true: nobody acts
    standing = (order, *others)
    rest = tuple(others)
    # s1: refused, and nothing it would do happens
    assert receipt(order, s1).status is Status.REFUSED
    assert narrow(BOOL, s1, standing) == narrow(BOOL, s1, rest)
    assert masked(pressed1, s1, standing) == masked(pressed1, s1, rest)
    # s2: in force, and its effect is applied
    assert receipt(order, s2).status is Status.IN_FORCE
    if members(narrowed(BOOL, s2, standing)):
        assert members(narrow(BOOL, s2, standing)) <= members(permits(BOOL, order, s2))
    out = masked(pressed2, s2, standing)
    assert not any(out[b] for b in BUTTONS if removes(BOOL, order, s2)[b])
    if order.kind == Kind.USE_ONLY and s2.in_hand != order.weapon:
        select = select_button(SLOT_OF[Weapon(order.weapon)])
        removed_by_others = any(removes(BOOL, o, s2)[select] for o in standing if precondition(BOOL, o, s2))
        assert out[select] or removed_by_others
