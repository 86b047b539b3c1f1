"""What each order means, defined a second time, independently of spec/: the yardstick obligations compare to.

DELIBERATELY A RESTATEMENT. Everything else in proofs/ states a property and calls the spec functions
the runtime calls; an obligation that only compares one spec function with another proves nothing
when both are wrong the same way (the receipt and the gate were both `precondition`). The
definitions here are written from the contract's words (docs/design.md §1), not from spec/'s code:
they import only the enumerations (goals, buttons, weapons, kinds) and read only the atoms and an
order's raw fields, and they are written as conjunctions of implications where spec/ uses chains of
`ite`, so a slip in one is unlikely to be repeated in the other. The tables below (which goal needs
which atom, π_R's priority, which slot each weapon answers to, which button selects each slot) are
pinned here on purpose: changing one in spec/ alone is a counterexample.

Over the logic interface like the spec, so the same definition runs on Z3 terms and on Python values.
"""

from __future__ import annotations

from typing import Any, Sequence

from vdsg.spec.atoms import Atoms
from vdsg.spec.buttons import Button
from vdsg.spec.goals import Goal
from vdsg.spec.logic import Logic
from vdsg.spec.orders import Kind, Order
from vdsg.spec.weapons import Weapon

# --- the tables --------------------------------------------------------------------------------

# A goal is admissible when its object exists: this atom holds (None: always).
NEEDS: dict[Goal, str | None] = {
    Goal.HEAL: "health_in_view",
    Goal.DODGE: None,
    Goal.RETREAT: "ground_behind",
    Goal.ATTACK: "enemy_in_view",
    Goal.SEARCH: None,
    Goal.RESUPPLY: "resupply_on_radar",
    Goal.EXPLORE: None,
}

# π_R: survival, then self-defence, then engagement, then progress. Earlier wins.
PRIORITY: tuple[Goal, ...] = (
    Goal.HEAL,
    Goal.RETREAT,
    Goal.DODGE,
    Goal.ATTACK,
    Goal.SEARCH,
    Goal.RESUPPLY,
    Goal.EXPLORE,
)

# The selection slot each weapon answers to (DOOM's and Wolfenstein 3D's numbering agree).
SLOT: dict[Weapon, int] = {
    Weapon.FIST: 1,
    Weapon.CHAINSAW: 1,
    Weapon.KNIFE: 1,
    Weapon.PISTOL: 2,
    Weapon.SHOTGUN: 3,
    Weapon.SUPER_SHOTGUN: 3,
    Weapon.MACHINE_GUN: 3,
    Weapon.CHAINGUN: 4,
    Weapon.ROCKET_LAUNCHER: 5,
    Weapon.PLASMA_RIFLE: 6,
    Weapon.BFG: 7,
}

SELECT_OF_SLOT: dict[int, Button] = {
    1: Button.SELECT_1,
    2: Button.SELECT_2,
    3: Button.SELECT_3,
    4: Button.SELECT_4,
    5: Button.SELECT_5,
    6: Button.SELECT_6,
    7: Button.SELECT_7,
}

MOVEMENT: tuple[Button, ...] = (Button.FORWARD, Button.BACK, Button.STRAFE_LEFT, Button.STRAFE_RIGHT)
UNTOUCHED: tuple[Button, ...] = (Button.USE, Button.TURN_LEFT, Button.TURN_RIGHT, Button.SPEED)  # no order clears these
STILL_GOALS: tuple[Goal, ...] = (Goal.ATTACK, Goal.SEARCH)  # what "hold position" leaves: the goals that need no walking


# --- small helpers -----------------------------------------------------------------------------


def implies(lg: Logic, a: Any, b: Any) -> Any:
    return lg.or_(lg.not_(a), b)


def iff(lg: Logic, a: Any, b: Any) -> Any:
    return lg.and_(implies(lg, a, b), implies(lg, b, a))


def is_one_of(lg: Logic, value: Any, options: Sequence[Any]) -> Any:
    return lg.or_(*(value == int(x) for x in options))


def carried(lg: Logic, s: Atoms, weapon: Any) -> Any:
    """The (possibly symbolic) weapon is carried; false for anything that is not a weapon."""
    return lg.or_(*(lg.and_(weapon == int(w), s.carried[w]) for w in Weapon))


def slot_is(lg: Logic, weapon: Any, slot: int) -> Any:
    """The weapon answers to this slot (false for anything that is not a weapon)."""
    return lg.or_(*(weapon == int(w) for w, k in SLOT.items() if k == slot))


def select_slot(button: Button) -> int | None:
    """The slot a button selects, or None."""
    return next((k for k, b in SELECT_OF_SLOT.items() if b == button), None)


# --- A(s) --------------------------------------------------------------------------------------


def admissible(lg: Logic, s: Atoms, goal: Goal) -> Any:
    atom = NEEDS[goal]
    return lg.true() if atom is None else getattr(s, atom)


def admissible_at(lg: Logic, s: Atoms, goal: Any) -> Any:
    """A (possibly symbolic) goal index is admissible; false for anything that is not a goal."""
    return lg.or_(*(lg.and_(goal == int(g), admissible(lg, s, g)) for g in Goal))


# --- one order: when it is in force, what it permits, what it clears ----------------------------


def in_force(lg: Logic, o: Order, s: Atoms) -> Any:
    """`only use W` needs W carried; `only G` needs G admissible; every other order is always in force."""
    return lg.and_(
        implies(lg, o.kind == int(Kind.USE_ONLY), carried(lg, s, o.weapon)),
        implies(lg, o.kind == int(Kind.ONLY_GOAL), admissible_at(lg, s, o.goal)),
    )


def permits(lg: Logic, o: Order, s: Atoms, goal: Goal) -> Any:
    """Whether the order, when in force, leaves `goal` to the actor."""
    attack = goal == Goal.ATTACK
    return lg.and_(
        implies(lg, o.kind == int(Kind.HOLD_FIRE), not attack),
        implies(lg, o.kind == int(Kind.HOLD_POSITION), goal in STILL_GOALS),
        implies(lg, lg.and_(o.kind == int(Kind.USE_ONLY), attack), s.in_hand == o.weapon),
        implies(lg, lg.and_(o.kind == int(Kind.FORBID_WEAPON), attack), lg.not_(s.in_hand == o.weapon)),
        implies(lg, o.kind == int(Kind.ONLY_GOAL), o.goal == int(goal)),
        implies(lg, o.kind == int(Kind.FORBID_GOAL), lg.not_(o.goal == int(goal))),
    )


def clears(lg: Logic, o: Order, s: Atoms, button: Button) -> Any:
    """Whether the order, when in force, clears `button`."""
    trigger = button == Button.TRIGGER
    slot = select_slot(button)
    own_slot = lg.false() if slot is None else slot_is(lg, o.weapon, slot)
    return lg.or_(
        lg.and_(o.kind == int(Kind.HOLD_FIRE), trigger),
        lg.and_(o.kind == int(Kind.HOLD_POSITION), button in MOVEMENT),
        lg.and_(o.kind == int(Kind.USE_ONLY), slot is not None, lg.not_(own_slot)),
        lg.and_(o.kind == int(Kind.USE_ONLY), trigger, lg.not_(s.in_hand == o.weapon)),
        lg.and_(o.kind == int(Kind.FORBID_WEAPON), slot is not None, own_slot),
        lg.and_(o.kind == int(Kind.FORBID_WEAPON), trigger, s.in_hand == o.weapon),
        lg.and_(o.kind == int(Kind.FORBID_GOAL), trigger, o.goal == int(Goal.ATTACK)),
    )


def asks_select(lg: Logic, o: Order, s: Atoms, button: Button) -> Any:
    """Whether the order, when in force, presses `button`: `only use W`, W carried, not in hand, W's select."""
    slot = select_slot(button)
    if slot is None:
        return lg.false()
    return lg.and_(
        o.kind == int(Kind.USE_ONLY),
        carried(lg, s, o.weapon),
        lg.not_(s.in_hand == o.weapon),
        slot_is(lg, o.weapon, slot),
    )


# --- a standing set ----------------------------------------------------------------------------
# Each function below evaluates every order's gate once and folds over the set (the same term would
# otherwise be rebuilt per goal and per button, and posing the obligations would take seconds).


def _gates(lg: Logic, s: Atoms, orders: Sequence[Order]) -> list[Any]:
    return [in_force(lg, o, s) for o in orders]


def cleared_mask(lg: Logic, s: Atoms, orders: Sequence[Order]) -> tuple:
    """Per button: some order in force clears it."""
    gates = _gates(lg, s, orders)
    return tuple(lg.or_(*(lg.and_(on, clears(lg, o, s, b)) for on, o in zip(gates, orders))) for b in Button)


def cleared_by_some(lg: Logic, s: Atoms, orders: Sequence[Order], button: Button) -> Any:
    gates = _gates(lg, s, orders)
    return lg.or_(*(lg.and_(on, clears(lg, o, s, button)) for on, o in zip(gates, orders)))


def permitted_mask(lg: Logic, s: Atoms, orders: Sequence[Order]) -> tuple:
    """Per goal: every order in force permits it."""
    gates = _gates(lg, s, orders)
    return tuple(lg.and_(*(implies(lg, on, permits(lg, o, s, g)) for on, o in zip(gates, orders))) for g in Goal)


def met_mask(lg: Logic, s: Atoms, orders: Sequence[Order]) -> tuple:
    """A_O(s): per goal, admissible and permitted by every order in force."""
    allowed = permitted_mask(lg, s, orders)
    return tuple(lg.and_(admissible(lg, s, g), allowed[g]) for g in Goal)


def cannot_be_met(lg: Logic, s: Atoms, orders: Sequence[Order]) -> Any:
    """A_O(s) is empty: the orders in force leave no admissible goal."""
    return lg.not_(lg.or_(*met_mask(lg, s, orders)))


def domain_mask(lg: Logic, s: Atoms, orders: Sequence[Order]) -> tuple:
    """The domain the actor chooses in: A_O(s), or A(s) without ATTACK when A_O(s) is empty."""
    inside = met_mask(lg, s, orders)
    empty = lg.not_(lg.or_(*inside))
    return tuple(
        lg.or_(inside[g], lg.and_(empty, admissible(lg, s, g), g != Goal.ATTACK)) for g in Goal
    )


def after_mask(lg: Logic, s: Atoms, orders: Sequence[Order], pressed: Sequence[Any]) -> tuple:
    """What reaches the engine: (pressed or an ordered select) and not cleared by an order in force."""
    gates = _gates(lg, s, orders)
    cleared = cleared_mask(lg, s, orders)
    ordered = [lg.or_(*(lg.and_(on, asks_select(lg, o, s, b)) for on, o in zip(gates, orders))) for b in Button]
    return tuple(lg.and_(lg.or_(pressed[b], ordered[b]), lg.not_(cleared[b])) for b in Button)


def some_order(lg: Logic, orders: Sequence[Order], kind: Kind, goal: Any = None, weapon: Any = None) -> Any:
    """Some standing order is of this kind (with this goal or weapon, when given)."""
    return lg.or_(
        *(
            lg.and_(
                o.kind == int(kind),
                lg.true() if goal is None else o.goal == goal,
                lg.true() if weapon is None else o.weapon == weapon,
            )
            for o in orders
        )
    )


def rank_at(lg: Logic, goal: Any) -> Any:
    """π_R's rank of a (possibly symbolic) goal: 0 for HEAL ... 6 for EXPLORE."""
    result: Any = len(PRIORITY)
    for i, g in enumerate(PRIORITY):
        result = lg.ite(goal == int(g), i, result)
    return result


def first_in_priority(lg: Logic, members: Sequence[Any]) -> Any:
    """The earliest goal of π_R's priority in a mask (indexed by Goal); -1 for an empty mask."""
    result: Any = -1
    for g in reversed(PRIORITY):
        result = lg.ite(members[g], int(g), result)
    return result
