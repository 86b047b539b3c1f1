"""A second, independent solver agrees: cvc5 reads every obligation's SMT-LIB file (written by
`vdsg check-spec --smt2`) with its own parser and answers unsat, each within check-spec's timeout."""

from __future__ import annotations

import pytest

from vdsg.cli import main
from vdsg.proofs.discharge import DEFAULT_TIMEOUT_S
from vdsg.proofs.registry import OBLIGATIONS
from vdsg.proofs.second_solver import available, check

from .conftest import answers_reused


@pytest.fixture(scope="module")
def smt2_dir(tmp_path_factory, proved, smt2_texts):
    """The files check-spec writes, the obligations proved once per session (conftest.py)."""
    folder = tmp_path_factory.mktemp("smt2")
    ids = [arg for ob in OBLIGATIONS for arg in ("--only", ob.id)]
    with answers_reused(proved, smt2_texts):
        assert main(["check-spec", "--json", "--smt2", str(folder), *ids]) == 0
    return folder


def test_cvc5_is_installed_with_the_test_extra():
    assert available()


@pytest.mark.parametrize("obligation", [ob.id for ob in OBLIGATIONS])
def test_cvc5_proves_the_written_obligation(smt2_dir, obligation, capsys):
    path = smt2_dir / f"{obligation}.smt2"
    assert path.read_text(encoding="utf-8").count("(set-logic ") == 1  # a named logic, not cvc5's ALL
    verdict, _seconds = check(path, timeout_s=DEFAULT_TIMEOUT_S)
    assert verdict == "unsat"


def test_cvc5_finds_a_negation_that_is_satisfiable(tmp_path):
    """The check can fail: a script whose assertions have a model gets `sat`, not `unsat`."""
    path = tmp_path / "sat.smt2"
    path.write_text("(set-logic QF_LIA)\n(declare-fun x () Int)\n(assert (> x 3))\n(check-sat)\n", encoding="utf-8")
    assert check(path)[0] == "sat"
