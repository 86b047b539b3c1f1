"""Every obligation is posed and proved once per test session (once per xdist worker) on the real spec;
the tests of what `vdsg check-spec` prints and writes (the table, the SMT-LIB files, cvc5's re-check)
reuse those answers instead of proving all of them again. The proofs themselves are asserted by
test_obligations.py::test_obligation_is_proved over the same answers."""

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


@contextmanager
def answers_reused(proved: dict) -> Iterator[None]:
    """`vdsg check-spec` answered from `proved`: pose() gives the posed query and discharge() its result
    for a registry obligation; any other obligation (a test's own) is posed and proved as usual."""
    from vdsg.proofs import discharge as module

    real_pose, real_discharge = module.pose, module.discharge

    def pose(obligation):
        query, _ = proved.get(obligation.id, (None, None))
        return query if query is not None and query.obligation is obligation else real_pose(obligation)

    def discharge(obligation, timeout_s=module.DEFAULT_TIMEOUT_S, query=None, **kw):
        known, result = proved.get(obligation.id, (None, None))
        if known is not None and query is known and not kw:
            return result
        return real_discharge(obligation, timeout_s, query, **kw)

    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(module, "pose", pose)
        mp.setattr(module, "discharge", discharge)
        yield


@pytest.fixture
def reuse_proofs(proved) -> Iterator[None]:
    with answers_reused(proved):
        yield
