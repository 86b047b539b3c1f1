"""Orders O = (Γ_O, β_O, w_O, pre_O): the clause algebra the grammar compiles to (docs/design.md §1, §2).

An order is a clause kind with its parameters. Its four components are functions of the atoms,
defined here by cases on the kind with `lg.ite`, so an order whose kind and parameters are Z3
variables stands for every order of the algebra at once (proofs/symbolic.py). Standing orders
compose by conjunction: Γ intersected, β united, weapons must agree (narrow.py, mask.py,
consistency.py). NO_ORDER is the identity of that conjunction.
"""

from __future__ import annotations

from dataclasses import dataclass
from enum import IntEnum
from typing import Any, Callable

from .applicable import RULES, applicable_at
from .atoms import Atoms
from .buttons import TRANSLATION, WEAPON_SELECT, Button, ButtonMask
from .goals import GOALS, NO_GOAL, Goal, GoalMask
from .logic import Logic, pick
from .weapons import NO_WEAPON, SLOT_OF, WEAPONS, Weapon, weapon_name


class Kind(IntEnum):
    NONE = 0  # the identity: permits everything, removes nothing, always in force
    HOLD_FIRE = 1
    HOLD_POSITION = 2
    USE_ONLY = 3  # "only use the shotgun": w_O = the weapon
    FORBID_WEAPON = 4  # "don't use the chainsaw"
    ONLY_GOAL = 5  # "only retreat"
    FORBID_GOAL = 6  # "never explore"


KINDS: tuple[Kind, ...] = tuple(Kind)
WEAPON_KINDS = (Kind.USE_ONLY, Kind.FORBID_WEAPON)
GOAL_KINDS = (Kind.ONLY_GOAL, Kind.FORBID_GOAL)
HOLD_POSITION_PERMITS = (Goal.ATTACK, Goal.SEARCH)  # the goals that need no translation


@dataclass(frozen=True)
class Order:
    """One clause. kind, goal and weapon are Python values or Z3 integers alike."""

    kind: Any
    goal: Any = NO_GOAL
    weapon: Any = NO_WEAPON


# --- constructors: the only way the grammar makes orders ---------------------------------------

NO_ORDER = Order(Kind.NONE)


def hold_fire() -> Order:
    return Order(Kind.HOLD_FIRE)


def hold_position() -> Order:
    return Order(Kind.HOLD_POSITION)


def use_only(weapon: Weapon) -> Order:
    return Order(Kind.USE_ONLY, weapon=Weapon(weapon))


def forbid_weapon(weapon: Weapon) -> Order:
    return Order(Kind.FORBID_WEAPON, weapon=Weapon(weapon))


def only_goal(goal: Goal) -> Order:
    return Order(Kind.ONLY_GOAL, goal=Goal(goal))


def forbid_goal(goal: Goal) -> Order:
    return Order(Kind.FORBID_GOAL, goal=Goal(goal))


def well_formed(lg: Logic, order: Order) -> Any:
    """The kind is known and the parameter its kind reads names a real goal or weapon."""
    kind_known = lg.or_(*(order.kind == k for k in KINDS))
    weapon_ok = lg.or_(*(order.weapon == w for w in WEAPONS))
    goal_ok = lg.or_(*(order.goal == g for g in GOALS))
    reads_weapon = lg.or_(*(order.kind == k for k in WEAPON_KINDS))
    reads_goal = lg.or_(*(order.kind == k for k in GOAL_KINDS))
    return lg.and_(kind_known, lg.or_(lg.not_(reads_weapon), weapon_ok), lg.or_(lg.not_(reads_goal), goal_ok))


# --- the four components, by cases on the kind ---------------------------------------------------


def _by_kind(lg: Logic, order: Order, cases: dict[Kind, Callable[[], Any]], default: Callable[[], Any]) -> Any:
    return lg.cases(order.kind, cases, default)


def slot_of(lg: Logic, weapon: Any) -> Any:
    """The selection slot of a (possibly symbolic) weapon; 0 for NO_WEAPON."""
    result: Any = 0
    for w in WEAPONS:
        result = lg.ite(weapon == w, SLOT_OF[w], result)
    return result


def _slot_of_button(button: Button) -> int:
    return int(button) - int(Button.SELECT_1) + 1


def permits(lg: Logic, order: Order, atoms: Atoms) -> GoalMask:
    """Γ_O(s): the goals the order still permits in this situation."""

    def goal_permitted(g: Goal) -> Any:
        is_attack = g == Goal.ATTACK
        return _by_kind(
            lg,
            order,
            {
                Kind.HOLD_FIRE: lambda: not is_attack,
                Kind.HOLD_POSITION: lambda: g in HOLD_POSITION_PERMITS,
                Kind.USE_ONLY: lambda: lg.or_(not is_attack, atoms.in_hand == order.weapon),
                Kind.FORBID_WEAPON: lambda: lg.or_(not is_attack, lg.not_(atoms.in_hand == order.weapon)),
                Kind.ONLY_GOAL: lambda: g == order.goal,
                Kind.FORBID_GOAL: lambda: lg.not_(g == order.goal),
            },
            lg.true,
        )

    return tuple(goal_permitted(g) for g in GOALS)


def removes(lg: Logic, order: Order, atoms: Atoms) -> ButtonMask:
    """β_O(s): the buttons the order clears in this situation."""
    own_slot = slot_of(lg, order.weapon)

    def removed(b: Button) -> Any:
        is_trigger = b == Button.TRIGGER
        is_select = b in WEAPON_SELECT
        slot = _slot_of_button(b) if is_select else 0
        return _by_kind(
            lg,
            order,
            {
                Kind.HOLD_FIRE: lambda: is_trigger,
                Kind.HOLD_POSITION: lambda: b in TRANSLATION,
                Kind.USE_ONLY: lambda: lg.or_(
                    lg.and_(is_select, lg.not_(own_slot == slot)),
                    lg.and_(is_trigger, lg.not_(atoms.in_hand == order.weapon)),
                ),
                Kind.FORBID_WEAPON: lambda: lg.or_(
                    lg.and_(is_select, own_slot == slot),
                    lg.and_(is_trigger, atoms.in_hand == order.weapon),
                ),
                Kind.FORBID_GOAL: lambda: lg.and_(is_trigger, order.goal == Goal.ATTACK),
            },
            lg.false,
        )

    return tuple(removed(b) for b in Button)


def names_weapon(lg: Logic, order: Order) -> Any:
    """w_O: the weapon the order names for use, or NO_WEAPON."""
    return lg.ite(order.kind == Kind.USE_ONLY, order.weapon, NO_WEAPON)


def precondition(lg: Logic, order: Order, atoms: Atoms) -> Any:
    """pre_O(s): when the order can be in force. Only this decides it (receipts.in_force)."""
    return _by_kind(
        lg,
        order,
        {
            Kind.USE_ONLY: lambda: pick(lg, atoms.carried, order.weapon),
            Kind.ONLY_GOAL: lambda: applicable_at(lg, atoms, order.goal),
        },
        lg.true,
    )


# --- words (concrete orders only) ----------------------------------------------------------------


def describe(order: Order) -> str:
    """The canonical phrase of a concrete order, e.g. `only use the shotgun`."""
    kind = Kind(order.kind)
    if kind in WEAPON_KINDS:
        verb = "only use" if kind == Kind.USE_ONLY else "don't use"
        return f"{verb} the {weapon_name(order.weapon)}"
    if kind in GOAL_KINDS:
        verb = "only" if kind == Kind.ONLY_GOAL else "never"
        return f"{verb} {Goal(order.goal).name.lower()}"
    return {Kind.NONE: "no order", Kind.HOLD_FIRE: "hold fire", Kind.HOLD_POSITION: "hold position"}[kind]


def precondition_words(order: Order) -> str:
    """What pre_O asks for, in words: `the shotgun carried`, `ATTACK applicable (an enemy in view)`."""
    kind = Kind(order.kind)
    if kind == Kind.USE_ONLY:
        return f"the {weapon_name(order.weapon)} carried"
    if kind == Kind.ONLY_GOAL and RULES[Goal(order.goal)].atom is not None:
        return f"{Goal(order.goal).name} applicable ({RULES[Goal(order.goal)].needs})"
    return "always"


def refusal_reason(order: Order, atoms: Atoms) -> str:
    """Why a concrete order's precondition fails in this situation (call only when it does)."""
    kind = Kind(order.kind)
    if kind == Kind.USE_ONLY:
        return f"no {weapon_name(order.weapon)} carried"
    if kind == Kind.ONLY_GOAL:
        rule = RULES[Goal(order.goal)]
        return f"not applicable now: {Goal(order.goal).name} needs {rule.needs} (`{rule.atom}` is false)"
    return "precondition false"
