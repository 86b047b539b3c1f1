"""Each deliberately broken spec (proofs/mutants.py) is caught by its obligation with a
counterexample that replays: it fails on the mutant and holds on the real spec."""

from __future__ import annotations

import pytest

from vdsg.proofs.discharge import COUNTEREXAMPLE, discharge
from vdsg.proofs.registry import BY_ID, OBLIGATIONS
from vdsg.spec import BOOL

from vdsg.proofs.mutants import MUTANTS


CAUGHT = [m for m in MUTANTS if m.caught_by is not None]


@pytest.mark.parametrize("mutant", CAUGHT, ids=[m.name for m in CAUGHT])
def test_mutant_is_caught(mutant, monkeypatch):
    obligation = BY_ID[mutant.caught_by]
    mutant.inject(monkeypatch)
    result = discharge(obligation, readable=False)  # not shrunk: test_obligations.py tests the shrinking
    assert result.status == COUNTEREXAMPLE, result.status
    example = result.counterexample
    assert example.reproduced and example.failed
    assert not obligation.holds(BOOL, example.scenario)  # fails on the mutant, concretely
    monkeypatch.undo()
    assert obligation.holds(BOOL, example.scenario)  # and the real spec passes the same point


def test_every_obligation_has_a_mutant_it_catches():
    assert {m.caught_by for m in CAUGHT} == {ob.id for ob in OBLIGATIONS}


def test_an_equivalent_mutant_says_why():
    assert all(bool(m.equivalent) == (m.caught_by is None) for m in MUTANTS)


def test_every_target_is_a_spec_name_in_use():
    for m in MUTANTS:
        for module, attribute, value in m.patches():
            current = getattr(module, attribute)  # raises if the name is not there
            assert callable(current) == callable(value) and (callable(value) or type(current) is type(value)), attribute


def test_applied_restores_the_spec():
    m = next(m for m in MUTANTS if m.more)
    before = [getattr(mod, a) for mod, a, _ in m.patches()]
    with m.applied():
        assert [getattr(mod, a) for mod, a, _ in m.patches()] == [v for _, _, v in m.patches()]
    assert [getattr(mod, a) for mod, a, _ in m.patches()] == before
