"""One admission step through the spec, and its record line (written by the referee, read by the audit).

`admit` is the only place the runtime asks the contract about a decision: A(s), receipts, A_O(s) or
the fallback, and the actor's choice through spec.select. It calls spec functions and nothing else.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping, Sequence

from vdsg.record import decode_number, encode_number
from vdsg.spec import (
    BOOL,
    GOALS,
    NO_GOAL,
    NO_WEAPON,
    Atoms,
    Goal,
    Kind,
    Order,
    Receipt,
    Weapon,
    applicable,
    combined_removes,
    describe,
    members,
    narrow,
    orders_met,
    receipt,
    select,
    weapon_name,
)
from vdsg.spec.buttons import from_names, pressed_names
from vdsg.spec.mask import ButtonVector, MaskedCommand, mask_command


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


# --- orders in the record ------------------------------------------------------------------------


def order_to_json(order: Order, order_id: int | None = None, text: str | None = None) -> dict:
    return {
        "id": order_id,
        "text": text if text is not None else describe(order),
        "kind": Kind(order.kind).name.lower(),
        "goal": None if order.goal == NO_GOAL else Goal(order.goal).name,
        "weapon": None if order.weapon == NO_WEAPON else weapon_name(order.weapon),
    }


def order_from_json(data: Mapping[str, Any]) -> Order:
    try:
        kind = Kind[str(data["kind"]).upper()]
        goal = NO_GOAL if data["goal"] is None else Goal[str(data["goal"])]
        weapon = NO_WEAPON if data["weapon"] is None else Weapon[str(data["weapon"]).upper().replace(" ", "_")]
    except (KeyError, TypeError) as exc:
        raise ValueError(f"unknown order field {exc}") from None
    return Order(kind, int(goal), int(weapon))


def goal_names(goals: frozenset[Goal]) -> list[str]:
    return [g.name for g in GOALS if g in goals]


def goals_from_names(names: Sequence[str]) -> frozenset[Goal]:
    try:
        return frozenset(Goal[n] for n in names)
    except KeyError as exc:
        raise ValueError(f"unknown goal {exc}") from None


def scores_to_json(scores: Sequence[float]) -> list:
    return [encode_number(float(s)) for s in scores]


def scores_from_json(values: Sequence[Any]) -> tuple[float, ...]:
    return tuple(decode_number(v) for v in values)


def command_to_json(command: ButtonVector | MaskedCommand) -> dict:
    return {"pressed": pressed_names(command.pressed), "turn_deg": command.turn_deg}


def command_from_json(data: Mapping[str, Any]) -> ButtonVector:
    turn = data.get("turn_deg")
    return ButtonVector(tuple(bool(x) for x in from_names(data["pressed"])), None if turn is None else float(turn))


def replay_command(line: Mapping[str, Any], atoms: Atoms, orders: Sequence[Order]) -> MaskedCommand:
    """The command a decision line says to execute: its actuator buttons, parsed back and masked."""
    return mask_command(command_from_json(line["buttons"]), atoms, orders)


# --- button-level steps (a learner that acts on buttons, not goals) -------------------------------


def action_line(n: int, tic: int, atoms: Atoms, standing: Sequence[Any], admission: Admission,
                requested: ButtonVector, masked: MaskedCommand, sent: Sequence[str], sent_as: Sequence[str]) -> dict:
    """The record line of one button-level step: what was asked, what the mask leaves, what was sent.

    `standing` holds the standing orders (with `.order`, `.id`, `.text`); `masked` is
    `mask_command(requested, atoms, orders)` (the caller has it already); `sent` names the engine's
    own buttons that reached it and `sent_as` the contract buttons they act as (the header's
    `acts_as` table maps one to the other, so the audit can recompute it).
    """
    return {
        "type": "action",
        "n": n,
        "tic": tic,
        "atoms": atoms.to_json(),
        "A": goal_names(admission.admissible),
        "orders": [order_to_json(s.order, s.id, s.text) for s in standing],
        "receipts": [r.to_json() for r in admission.receipts],
        "removed": pressed_names(admission.removed),
        "buttons": command_to_json(requested),
        "masked": command_to_json(masked),
        "sent": list(sent),
        "sent_as": list(sent_as),
    }
