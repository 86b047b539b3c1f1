"""One admission step through the spec (the record line it leads to is vdsg/record_lines.py DecisionLine).

`admit` is the only place the runtime asks the contract about a decision: A(s), receipts, A_O(s) or
the fallback, and the actor's choice through spec.select. It calls spec functions and nothing else.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Sequence

from vdsg.spec import (
    BOOL,
    GOALS,
    NO_GOAL,
    Atoms,
    Goal,
    Order,
    Receipt,
    applicable,
    combined_removes,
    members,
    narrow,
    orders_met,
    receipt,
    select,
)
from vdsg.spec.mask import MaskedCommand, mask_command

if TYPE_CHECKING:
    from vdsg.record_lines import DecisionLine


@dataclass(frozen=True)
class Admission:
    """What the contract says about one decision before the actor speaks."""

    admissible: frozenset[Goal]  # A(s)
    receipts: tuple[Receipt, ...]
    met: bool  # A_O(s) non-empty: no fallback
    domain: frozenset[Goal]  # A_O(s), or A(s) \ {ATTACK} when A_O(s) is empty
    domain_mask: tuple[bool, ...]
    removed: tuple[bool, ...]  # β of the orders in force


def admit(atoms: Atoms, orders: Sequence[Order]) -> Admission:
    domain_mask = tuple(bool(x) for x in narrow(BOOL, atoms, orders))
    return Admission(
        admissible=members(applicable(BOOL, atoms)),
        receipts=tuple(receipt(o, atoms) for o in orders),
        met=bool(orders_met(BOOL, atoms, orders)),
        domain=members(domain_mask),
        domain_mask=domain_mask,
        removed=tuple(bool(x) for x in combined_removes(BOOL, atoms, orders)),
    )


def choose(admission: Admission, scores: Sequence[float]) -> Goal:
    """The executed goal: spec.select over the domain. The domain is never empty (proved)."""
    chosen = select(BOOL, admission.domain_mask, scores)
    if chosen == NO_GOAL:  # INVARIANT: l_domain_nonempty; a typed error, not an assert
        raise RuntimeError("the narrowed domain was empty, which the spec proves impossible")
    return Goal(chosen)


# --- goals by name, and the command a decision line executes -------------------------------------


def goal_names(goals: frozenset[Goal]) -> list[str]:
    return [g.name for g in GOALS if g in goals]


def goals_from_names(names: Sequence[str]) -> frozenset[Goal]:
    try:
        return frozenset(Goal[n] for n in names)
    except KeyError as exc:
        raise ValueError(f"unknown goal {exc}") from None


def replay_command(line: "DecisionLine", atoms: Atoms, orders: Sequence[Order]) -> MaskedCommand:
    """The command a decision line says to execute: its actuator buttons, parsed back and masked."""
    return mask_command(line.command(), atoms, orders)
