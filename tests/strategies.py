"""Shared Hypothesis strategies for the contract: atoms, orders of the whole algebra, scores, buttons.

Orders are made through spec.orders' constructors only, as the grammar makes them; `malformed_orders`
is the exception, for tests that must also cover what the proofs' opaque order stands for.
"""

from __future__ import annotations

from hypothesis import strategies as st

from vdsg.spec import (
    BUTTONS,
    GOALS,
    NO_ORDER,
    WEAPONS,
    Atoms,
    Order,
    forbid_goal,
    forbid_weapon,
    hold_fire,
    hold_position,
    only_goal,
    use_only,
)
from vdsg.spec.weapons import NO_WEAPON

WEAPON_OR_NONE = (NO_WEAPON, *(int(w) for w in WEAPONS))


def atoms() -> st.SearchStrategy[Atoms]:
    """Any situation: four free flags, any carried set, any weapon or none in hand (not tied to carried)."""
    return st.builds(
        Atoms,
        enemy_in_view=st.booleans(),
        health_in_view=st.booleans(),
        resupply_on_radar=st.booleans(),
        ground_behind=st.booleans(),
        carried=st.tuples(*(st.booleans() for _ in WEAPONS)),
        in_hand=st.sampled_from(WEAPON_OR_NONE),
    )


def orders() -> st.SearchStrategy[Order]:
    """Every clause of the algebra: each Kind, with each goal or weapon it can take."""
    return st.one_of(
        st.just(NO_ORDER),
        st.just(hold_fire()),
        st.just(hold_position()),
        st.sampled_from(WEAPONS).map(use_only),
        st.sampled_from(WEAPONS).map(forbid_weapon),
        st.sampled_from(GOALS).map(only_goal),
        st.sampled_from(GOALS).map(forbid_goal),
    )


def malformed_orders() -> st.SearchStrategy[Order]:
    """Raw (kind, goal, weapon) integers, in range or not: what the proofs' opaque order covers."""
    return st.builds(Order, kind=st.integers(-2, 9), goal=st.integers(-3, 9), weapon=st.integers(-3, 13))


def order_sets(max_size: int = 6) -> st.SearchStrategy[tuple[Order, ...]]:
    """A standing set: any number of clauses, repeats allowed, in any order."""
    return st.lists(orders(), max_size=max_size).map(tuple)


def score() -> st.SearchStrategy[float]:
    """One score as an actor might hand it over: any double, NaN and ±inf included, edges favoured."""
    edges = st.sampled_from([0.0, -0.0, 1.0, -1.0, 1e308, -1e308, 5e-324, float("inf"), float("-inf"), float("nan")])
    return st.one_of(edges, st.floats(allow_nan=True, allow_infinity=True), st.integers(-3, 3).map(float))


def finite_score() -> st.SearchStrategy[float]:
    """A score that is a real number (for comparison with the proofs' Real-valued scores)."""
    return st.one_of(st.floats(allow_nan=False, allow_infinity=False), st.integers(-3, 3).map(float))


def scores(element: st.SearchStrategy[float] | None = None) -> st.SearchStrategy[tuple[float, ...]]:
    """One score per goal, indexed by Goal."""
    one = score() if element is None else element
    return st.tuples(*(one for _ in GOALS))


def button_vectors() -> st.SearchStrategy[tuple[bool, ...]]:
    """Whatever an actuator produced: any combination of buttons."""
    return st.tuples(*(st.booleans() for _ in BUTTONS))
