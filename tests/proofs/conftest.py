"""Every obligation is posed and proved once per test session (once per xdist worker) on the real spec;
the tests of what `vdsg check-spec` prints and writes (the table, the SMT-LIB files, cvc5's re-check)
reuse those answers instead of proving all of them again (and each posed query's SMT-LIB text is
made once, ~3.6 s for the 21, though two tests write the files). The proofs themselves are asserted
by test_obligations.py::test_obligation_is_proved over the same answers."""

from __future__ import annotations

from contextlib import contextmanager
from typing import Iterator

import pytest


@pytest.fixture(scope="session")
def proved() -> dict:
    """{obligation id: (its posed query, its result)}, on the spec as it is (no mutant in place)."""
    from vdsg.proofs.discharge import discharge, pose
    from vdsg.proofs.registry import OBLIGATIONS

    out = {}
    for ob in OBLIGATIONS:
        query = pose(ob)
        out[ob.id] = (query, discharge(ob, query=query))
    return out


@pytest.fixture(scope="session")
def smt2_texts() -> dict[str, str]:
    """{obligation id: the SMT-LIB text of its query in `proved`}, filled by answers_reused on first use."""
    return {}


@contextmanager
def answers_reused(proved: dict, texts: dict[str, str]) -> Iterator[None]:
    """`vdsg check-spec` answered from `proved`: pose() gives the posed query and discharge() its result
    for a registry obligation, smt2() its text (made once, kept in `texts`); any other obligation (a test's
    own) is posed, proved and written as usual."""
    from vdsg.proofs import discharge as module

    real_pose, real_discharge, real_smt2 = module.pose, module.discharge, module.smt2

    def pose(obligation):
        query, _ = proved.get(obligation.id, (None, None))
        return query if query is not None and query.obligation is obligation else real_pose(obligation)

    def discharge(obligation, timeout_s=module.DEFAULT_TIMEOUT_S, query=None, **kw):
        known, result = proved.get(obligation.id, (None, None))
        if known is not None and query is known and not kw:
            return result
        return real_discharge(obligation, timeout_s, query, **kw)

    def smt2(query):
        known, _ = proved.get(query.obligation.id, (None, None))
        if query is not known:
            return real_smt2(query)
        if query.obligation.id not in texts:
            texts[query.obligation.id] = real_smt2(query)
        return texts[query.obligation.id]

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(module, "pose", pose)
        mp.setattr(module, "discharge", discharge)
        mp.setattr(module, "smt2", smt2)
        yield


@pytest.fixture
def reuse_proofs(proved, smt2_texts) -> Iterator[None]:
    with answers_reused(proved, smt2_texts):
        yield
