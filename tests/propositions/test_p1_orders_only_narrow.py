"""Proposition 1 on random points: orders only narrow goals, the mask only clears, selects need the weapon.

Mirrors proofs/p1_narrow.py, p1_mask_clears.py and p1_weapon_carried.py, but states each property
afresh with Python sets over the runtime's own entry points (BOOL, mask_command).
"""

from __future__ import annotations

from hypothesis import given, settings

from vdsg.spec import (
    BOOL,
    SLOT_OF,
    WEAPON_SELECT,
    Button,
    ButtonVector,
    Goal,
    applicable,
    in_force,
    mask_command,
    members,
    names_weapon,
    narrow,
    narrowed,
    permits,
)
from vdsg.spec.weapons import NO_WEAPON

from tests.strategies import atoms, button_vectors, order_sets

SETTINGS = settings(max_examples=200, deadline=None)


def permitted_by_all(a, standing) -> set[Goal]:
    """∩ Γ_O over the orders in force, as a Python set."""
    allowed = set(Goal)
    for o in standing:
        if in_force(BOOL, o, a):
            allowed &= members(permits(BOOL, o, a))
    return allowed


@SETTINGS
@given(atoms(), order_sets())
def test_narrow(a, standing):
    admissible = members(applicable(BOOL, a))
    domain = members(narrow(BOOL, a, standing))
    assert domain <= admissible
    assert members(narrowed(BOOL, a, standing)) == admissible & permitted_by_all(a, standing)
    if Goal.ATTACK in domain:
        assert Goal.ATTACK in permitted_by_all(a, standing)


@SETTINGS
@given(atoms(), order_sets(), button_vectors())
def test_mask_clears(a, standing, pressed):
    out = mask_command(ButtonVector(pressed), a, standing).pressed
    for b in Button:
        if b not in WEAPON_SELECT:
            assert not out[b] or pressed[b], b


def slot_of_select(b: Button) -> int:
    return int(b) - int(Button.SELECT_1) + 1


@SETTINGS
@given(atoms(), order_sets(), button_vectors())
def test_weapon_carried(a, standing, pressed):
    out = mask_command(ButtonVector(pressed), a, standing).pressed
    for b in WEAPON_SELECT:
        if out[b] and not pressed[b]:
            named = [names_weapon(BOOL, o) for o in standing if in_force(BOOL, o, a)]
            assert any(w != NO_WEAPON and a.carried[w] and SLOT_OF[w] == slot_of_select(b) for w in named), b
