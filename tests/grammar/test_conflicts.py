"""The conflict table is exactly what Z3 says of spec.can_be_met, and current with the spec."""

from __future__ import annotations

import ast

import pytest
import z3
from hypothesis import given, settings

from vdsg.intake import conflict_table as shipped
from vdsg.intake.conflicts import (
    UNIVERSE,
    ConflictTable,
    _without_docstrings,
    Z3Judge,
    conflict_oracle,
    decode,
    encode,
    spec_fingerprint,
)
from vdsg.spec import BOOL, NO_ORDER, can_be_met

from tests.strategies import order_sets


@pytest.fixture(scope="module")
def judge() -> Z3Judge:
    return Z3Judge()


@pytest.fixture(scope="module")
def table() -> ConflictTable:
    return ConflictTable(decode(shipped.MINIMAL_CONFLICTS), "shipped")


def test_shipped_table_was_computed_from_this_spec():
    assert shipped.FINGERPRINT == spec_fingerprint(), (
        "spec/ changed since vdsg/intake/conflict_table.py was generated: "
        "run `python -m vdsg.intake.build_table --write`"
    )


def test_fingerprint_sees_code_not_docstrings():
    def dump(source: str) -> str:
        return ast.dump(_without_docstrings(ast.parse(source)))

    base = dump('"""Module."""\ndef f(x):\n    """Doc."""\n    return x  # note\n')
    assert base == dump('"""Other words."""\ndef f(x):\n    """New doc."""\n    return x\n')
    assert base != dump('def f(x):\n    return not x\n')


def test_can_be_met_is_monotone(judge):
    # The table is exact only because adding orders never makes a situation easier to meet.
    assert judge.is_monotone()


def test_monotonicity_proof_can_fail():
    broken = Z3Judge()
    broken._build()
    broken.met = broken.switches[0]  # "met only when clause 0 is given": not downward closed
    assert not broken.is_monotone()


def test_each_conflict_is_minimal(judge, table):
    for conflict in table.minimal_conflicts:
        assert not judge.can_be_met(conflict.orders)
        for order in conflict.orders:
            assert judge.can_be_met(conflict.orders - {order}), (conflict, order)


@settings(max_examples=150, deadline=None)
@given(order_sets(max_size=8))
def test_table_and_z3_agree_on_any_clause_set(judge, table, orders):
    met = judge.can_be_met(orders)
    assert table.can_be_met(orders) == met
    if met:
        # The witness Z3 found is replayed through the concrete spec the runtime calls.
        situation = judge.witness(orders)
        assert can_be_met(BOOL, situation, orders)


def test_no_order_is_the_identity(table):
    assert table.conflicts_among([NO_ORDER]) == ()
    assert table.conflicts_among(UNIVERSE) == table.conflicts_among([*UNIVERSE, NO_ORDER])


def test_a_stale_table_is_recomputed_and_the_shipped_one_is_what_z3_enumerates_now(monkeypatch, table):
    # One enumeration (seconds of Z3) answers both: the stale path computes the table afresh, and
    # what it computes, reasons included, is the shipped table row for row.
    monkeypatch.setattr(shipped, "FINGERPRINT", "stale")
    conflict_oracle.cache_clear()
    try:
        with pytest.warns(UserWarning, match="predates the spec"):
            recomputed = conflict_oracle()
    finally:
        conflict_oracle.cache_clear()
    assert recomputed.source == "computed"
    assert encode(recomputed.minimal_conflicts) == list(shipped.MINIMAL_CONFLICTS)
    assert recomputed.minimal_conflicts == table.minimal_conflicts


def test_the_solver_is_z3_over_every_clause(judge):
    judge.can_be_met([])
    assert len(judge.switches) == len(UNIVERSE) == 38
    assert all(isinstance(s, z3.BoolRef) for s in judge.switches)
