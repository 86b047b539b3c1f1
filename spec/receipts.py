"""The gate and the receipt: an order is in force exactly when its precondition holds (Proposition 3).

`in_force` is the one gate narrow.py and mask.py apply; `receipt_status` is what the receipt
reports. They are separate functions on purpose so that proofs/p3_receipt_iff.py can prove they
agree, and a mutant that makes them disagree is caught.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import Enum
from typing import Any

from .atoms import Atoms
from .logic import BOOL, Logic
from .orders import Order, describe, precondition, refusal_reason


def in_force(lg: Logic, order: Order, atoms: Atoms) -> Any:
    """The gate: whether the order shapes this decision."""
    return precondition(lg, order, atoms)


def receipt_status(lg: Logic, order: Order, atoms: Atoms) -> Any:
    """What the receipt reports as in force; Proposition 3 proves it equals the gate."""
    return precondition(lg, order, atoms)


class Status(Enum):
    IN_FORCE = "in force"
    REFUSED = "refused"
    CANCELLED = "cancelled"


@dataclass(frozen=True)
class Receipt:
    """One standing order's status at one decision, with the reason when it is not in force."""

    order: str
    status: Status
    reason: str | None = None

    def sentence(self) -> str:
        tail = f": {self.reason}" if self.reason else ""
        return f"`{self.order}` {self.status.value}{tail}"

    def to_json(self) -> dict:
        return {"order": self.order, "status": self.status.value, "reason": self.reason}


def receipt(order: Order, atoms: Atoms) -> Receipt:
    """The concrete receipt for one standing order at one decision."""
    if receipt_status(BOOL, order, atoms):
        return Receipt(describe(order), Status.IN_FORCE)
    return Receipt(describe(order), Status.REFUSED, refusal_reason(order, atoms))


def cancelled(order: Order) -> Receipt:
    """The receipt given once, at the decision where an order is withdrawn."""
    return Receipt(describe(order), Status.CANCELLED, "withdrawn by the operator")
