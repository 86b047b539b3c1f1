"""Differential: each spec function evaluated on Python values (BOOL) and as a Z3 term agree.

The symbolic term is built once per shape, over fresh variables; a random concrete point is then
substituted into it and Z3 simplifies the result to a constant, which must equal what BOOL computes
at that point. Both Z3 backends are checked: the spec's own z3_logic() and the proofs' ProofLogic.
Orders include malformed ones, because the proofs' opaque order quantifies over them too.
"""

from __future__ import annotations

from functools import lru_cache
from typing import Any, Callable

import pytest
import z3
from hypothesis import given, settings
from hypothesis import strategies as st

from vdsg.proofs.symbolic import (
    ProofLogic,
    Scenario,
    Symbols,
    as_term,
    atoms,
    bindings,
    button_vector,
    double_scores,
    opaque_order,
    real_scores,
)
from vdsg.spec import (
    BOOL,
    BUTTONS,
    GOALS,
    Logic,
    applicable,
    apply_mask,
    can_be_met,
    in_force,
    narrow,
    receipt_status,
    select,
    z3_logic,
)
from vdsg.spec import concrete_atoms as spec_atoms

from tests.strategies import atoms as concrete_atoms
from tests.strategies import button_vectors, finite_score, malformed_orders, orders, scores

SETTINGS = settings(max_examples=60, deadline=None)
MAX_ORDERS = 3
BACKENDS: dict[str, Callable[[], Logic]] = {"z3_logic": z3_logic, "ProofLogic": ProofLogic}

# Each spec function as a map from a scenario to a tuple of values (structured, never rendered).
FUNCTIONS: dict[str, Callable[[Logic, Scenario], tuple]] = {
    "applicable": lambda lg, sc: tuple(applicable(lg, sc.atoms)),
    "narrow": lambda lg, sc: tuple(narrow(lg, sc.atoms, sc.orders)),
    "apply_mask": lambda lg, sc: tuple(apply_mask(lg, sc.buttons[0], sc.atoms, sc.orders)),
    "select": lambda lg, sc: (select(lg, narrow(lg, sc.atoms, sc.orders), sc.scores),),
    "select_any_domain": lambda lg, sc: (select(lg, tuple(sc.buttons[0][:7]), sc.scores),),
    "receipt_status": lambda lg, sc: tuple(receipt_status(lg, o, sc.atoms) for o in sc.orders),
    "in_force": lambda lg, sc: tuple(in_force(lg, o, sc.atoms) for o in sc.orders),
    "can_be_met": lambda lg, sc: (can_be_met(lg, sc.atoms, sc.orders),),
}


@lru_cache(maxsize=None)
def symbolic(backend: str, function: str, count: int, doubles: bool) -> tuple[Scenario, tuple]:
    """The scenario over fresh variables and the function's terms on it (built once per shape)."""
    sym = Symbols()
    scenario = Scenario(
        situations=(atoms(sym, "s"),),
        orders=tuple(opaque_order(sym, f"o{i}") for i in range(count)),
        scores=double_scores(sym) if doubles else real_scores(sym),
        buttons=(button_vector(sym, "b"),),
    )
    terms = tuple(as_term(t) for t in FUNCTIONS[function](BACKENDS[backend](), scenario))
    return scenario, terms


def value(term: Any) -> Any:
    folded = z3.simplify(term)
    if z3.is_true(folded) or z3.is_false(folded):
        return z3.is_true(folded)
    if z3.is_int_value(folded):
        return folded.as_long()
    raise AssertionError(f"the term did not fold to a constant: {folded}")


def point(doubles: bool) -> st.SearchStrategy[Scenario]:
    return st.builds(
        lambda a, os, sc, b: Scenario(situations=(a,), orders=tuple(os), scores=sc, buttons=(b,)),
        concrete_atoms(),
        st.lists(st.one_of(orders(), malformed_orders()), max_size=MAX_ORDERS),
        scores() if doubles else scores(finite_score()),
        button_vectors(),
    )


def substituted(terms: tuple, pairs: list[tuple[Any, Any]]) -> list[Any]:
    """`z3.substitute(t, *pairs)` for every term t, through the same C call: the pairs' sorts are
    checked and the pairs marshalled once rather than once per term (which was most of this file's time)."""
    assert all(z3.is_expr(a) and z3.is_expr(b) and a.sort().eq(b.sort()) for a, b in pairs), "mismatching sorts"
    n = len(pairs)
    froms, tos = (z3.Ast * n)(), (z3.Ast * n)()
    for i, (a, b) in enumerate(pairs):
        froms[i], tos[i] = a.as_ast(), b.as_ast()
    return [z3.z3._to_expr_ref(z3.Z3_substitute(t.ctx.ref(), t.as_ast(), n, froms, tos), t.ctx) for t in terms]


def agree(backend: str, function: str, concrete: Scenario, doubles: bool) -> None:
    scenario, terms = symbolic(backend, function, len(concrete.orders), doubles)
    pairs = bindings(scenario, concrete)
    expected = tuple(FUNCTIONS[function](BOOL, concrete))
    got = tuple(value(t) for t in substituted(terms, list(pairs)))
    assert got == tuple(int(v) if not isinstance(v, bool) else v for v in expected)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("function", [f for f in FUNCTIONS if not f.startswith("select")])
@SETTINGS
@given(concrete=point(doubles=False))
def test_spec_function(backend, function, concrete):
    agree(backend, function, concrete, doubles=False)


@pytest.mark.parametrize("backend", BACKENDS)
@pytest.mark.parametrize("function", ["select", "select_any_domain"])
@pytest.mark.parametrize("doubles", [False, True], ids=["reals", "doubles"])
@SETTINGS
@given(data=st.data())
def test_select(backend, function, doubles, data):
    agree(backend, function, data.draw(point(doubles)), doubles)


def test_harness_sees_a_divergence():
    """The harness can fail: `x == x` on a NaN score is False in Python but True in Z3, whose `=`
    on floating point is structural. The spec never compares scores with ==; select uses only >."""
    FUNCTIONS["nan_equality"] = lambda lg, sc: (sc.scores[0] == sc.scores[0],)
    nan_point = Scenario(
        situations=(spec_atoms(),), orders=(), scores=(float("nan"),) * len(GOALS), buttons=((False,) * len(BUTTONS),)
    )
    try:
        with pytest.raises(AssertionError):
            agree("z3_logic", "nan_equality", nan_point, doubles=True)
    finally:
        del FUNCTIONS["nan_equality"]
