"""The shape of one proof obligation: what it quantifies over and the property, written over `lg`.

The property is written once, over the logic interface, exactly like the spec: discharge.py asserts
its negation on Z3 terms, and replays any model it gets on Python values with `vdsg.spec.BOOL`.
A property is a dict of named parts (all must hold), so a report can say which part failed.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Callable

from vdsg.spec import Logic

from .symbolic import Scenario, Symbols

Parts = dict[str, Any]


@dataclass(frozen=True)
class Obligation:
    """One row of check-spec's table.

    id: the module name (p1_narrow); proposition: P1, P2, P3 or L (a lemma);
    statement: the property in one sentence; quantify: makes the symbolic Scenario and registers its
    domain; parts: the property's named parts over `lg`; details: concrete values worth printing
    next to a counterexample (optional).
    """

    id: str
    proposition: str
    statement: str
    quantify: Callable[[Symbols], Scenario]
    parts: Callable[[Logic, Scenario], Parts]
    details: Callable[[Scenario], dict[str, Any]] | None = None

    def holds(self, lg: Logic, scenario: Scenario) -> Any:
        """The whole property: every part."""
        return lg.and_(*self.parts(lg, scenario).values())
