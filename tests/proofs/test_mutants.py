"""Each deliberately broken spec (tests/proofs/mutants.py) is caught by its obligation with a
counterexample that replays: it fails on the mutant and holds on the real spec."""

from __future__ import annotations

import pytest

from vdsg.proofs.discharge import COUNTEREXAMPLE, discharge
from vdsg.proofs.registry import BY_ID, OBLIGATIONS
from vdsg.spec import BOOL

from tests.proofs.mutants import MUTANTS


@pytest.mark.parametrize("mutant", MUTANTS, ids=[m.name for m in MUTANTS])
def test_mutant_is_caught(mutant, monkeypatch):
    obligation = BY_ID[mutant.caught_by]
    mutant.inject(monkeypatch)
    result = discharge(obligation)
    assert result.status == COUNTEREXAMPLE, result.status
    example = result.counterexample
    assert example.reproduced and example.failed
    assert not obligation.holds(BOOL, example.scenario)  # fails on the mutant, concretely
    monkeypatch.undo()
    assert obligation.holds(BOOL, example.scenario)  # and the real spec passes the same point


def test_every_obligation_has_a_mutant_it_catches():
    assert {m.caught_by for m in MUTANTS} == {ob.id for ob in OBLIGATIONS}


def test_every_target_is_a_spec_name_in_use():
    import importlib

    for m in MUTANTS:
        for target in m.targets:
            module, attribute = target.split(".")
            assert callable(getattr(importlib.import_module(f"vdsg.spec.{module}"), attribute)), target
