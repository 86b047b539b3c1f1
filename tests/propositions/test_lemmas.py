"""The lemmas on random points: the final mask, the non-empty domain, contradictions.

Mirrors proofs/l_final_mask.py, l_domain_nonempty.py and l_contradiction.py.
"""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from vdsg.spec import (
    BOOL,
    BUTTONS,
    NO_GOAL,
    WEAPONS,
    ButtonVector,
    Goal,
    can_be_met,
    concrete_atoms,
    forbid_goal,
    forbid_weapon,
    hold_fire,
    hold_position,
    in_force,
    mask_command,
    names_weapon,
    narrow,
    only_goal,
    removes,
    select,
    use_only,
)

from tests.strategies import atoms, button_vectors, order_sets, orders, scores

SETTINGS = settings(max_examples=200, deadline=None)


@SETTINGS
@given(atoms(), order_sets(), button_vectors())
def test_final_mask(a, standing, pressed):
    out = mask_command(ButtonVector(pressed), a, standing).pressed
    for o in standing:
        if in_force(BOOL, o, a):
            assert not any(out[b] for b in BUTTONS if removes(BOOL, o, a)[b]), o


@SETTINGS
@given(atoms(), order_sets(), scores())
def test_domain_nonempty(a, standing, given_scores):
    domain = narrow(BOOL, a, standing)
    assert any(domain)
    assert select(BOOL, domain, given_scores) != NO_GOAL


def contradictory_pairs() -> st.SearchStrategy[list]:
    """The patterns l_contradiction proves, with their parameters drawn."""
    movers = [g for g in Goal if g not in (Goal.ATTACK, Goal.SEARCH)]
    two_weapons = st.lists(st.sampled_from(WEAPONS), min_size=2, max_size=2, unique=True)
    return st.one_of(
        st.sampled_from(list(Goal)).map(lambda g: [only_goal(g), forbid_goal(g)]),
        st.sampled_from(WEAPONS).map(lambda w: [use_only(w), forbid_weapon(w)]),
        two_weapons.map(lambda ws: [use_only(ws[0]), use_only(ws[1])]),
        st.just([hold_fire(), only_goal(Goal.ATTACK)]),
        st.sampled_from(movers).map(lambda g: [hold_position(), only_goal(g)]),
    )


@SETTINGS
@given(contradictory_pairs(), atoms(), st.permutations([0, 1]))
def test_contradictions_are_met_nowhere(pair, a, order):
    assert not can_be_met(BOOL, a, [pair[i] for i in order])


@SETTINGS
@given(orders())
def test_every_single_clause_is_met_somewhere(order):
    generous = concrete_atoms(
        enemy_in_view=True,
        health_in_view=True,
        resupply_on_radar=True,
        ground_behind=True,
        carried=frozenset(WEAPONS),
        in_hand=names_weapon(BOOL, order),  # the weapon it names already in hand, or none
    )
    assert can_be_met(BOOL, generous, [order])
