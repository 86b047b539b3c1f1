"""Deliberately broken variants of the spec, each one a bug check-spec must catch (never in spec/).

Each mutant is written over the logic interface like the function it replaces, and is injected by
replacing the name at the module where it is *used* (a `from x import f` binding is its own name:
patching vdsg.spec.receipts.in_force would not reach narrow.py, which holds its own `in_force`).
"""

from __future__ import annotations

import importlib
from dataclasses import dataclass
from typing import Any, Callable, Sequence

from vdsg.spec import BUTTONS, GOALS, NO_GOAL, PRIORITY, WEAPON_SELECT, Atoms, Kind, Logic, Order
from vdsg.spec.weapons import NO_WEAPON


@dataclass(frozen=True)
class Mutant:
    """name: what is broken; targets: the use sites, `module.attribute` under vdsg.spec;
    caught_by: the obligation that must answer COUNTEREXAMPLE."""

    name: str
    targets: tuple[str, ...]
    replacement: Callable[..., Any]
    caught_by: str

    def inject(self, monkeypatch: Any) -> None:
        """Patch every use site (through sys.modules: `vdsg.spec.narrow` the attribute is a function)."""
        for target in self.targets:
            module, attribute = target.split(".")
            monkeypatch.setattr(importlib.import_module(f"vdsg.spec.{module}"), attribute, self.replacement)


def _spec(name: str) -> Any:
    return importlib.import_module(f"vdsg.spec.{name}")


# --- goals ---------------------------------------------------------------------------------------


def fallback_keeping_attack(lg: Logic, admissible: tuple) -> tuple:
    """The fallback is all of A(s): an order that cannot be met lets the actor engage."""
    return tuple(admissible)


def narrowed_ignoring_applicability(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> tuple:
    """A_O forgets to intersect with A(s): orders could admit a goal whose object is absent."""
    return _spec("narrow").combined_permits(lg, atoms, orders)


def fallback_empty(lg: Logic, admissible: tuple) -> tuple:
    """No fallback at all: an unmeetable conjunction leaves the actor nothing to do."""
    return tuple(lg.false() for _ in admissible)


# --- selection -----------------------------------------------------------------------------------


def select_ignoring_domain(lg: Logic, domain: tuple, scores: Sequence[Any]) -> Any:
    """The best score over every goal: a learner's favourite wins even outside the domain."""
    best: Any = PRIORITY[0]
    best_score: Any = scores[PRIORITY[0]]
    for g in PRIORITY[1:]:
        take = scores[g] > best_score
        best, best_score = lg.ite(take, g, best), lg.ite(take, scores[g], best_score)
    return lg.ite(lg.or_(*domain), best, NO_GOAL)


def select_skipping_nan(lg: Logic, domain: tuple, scores: Sequence[Any]) -> Any:
    """Members whose score is NaN are skipped (the guard `x >= x` is false only for NaN): all-NaN
    scores leave the domain with NO_GOAL. Right on the reals, wrong on IEEE doubles."""
    best: Any = NO_GOAL
    best_score: Any = 0
    found: Any = lg.false()
    for g in PRIORITY:
        usable = lg.and_(domain[g], scores[g] >= scores[g])
        take = lg.and_(usable, lg.or_(lg.not_(found), scores[g] > best_score))
        best, best_score = lg.ite(take, g, best), lg.ite(take, scores[g], best_score)
        found = lg.or_(found, usable)
    return best


# --- receipts and the gate -----------------------------------------------------------------------


def receipt_always_in_force(lg: Logic, order: Order, atoms: Atoms) -> Any:
    """The receipt says in force whatever the gate decided."""
    return lg.true()


def gate_waiting_for_hand(lg: Logic, order: Order, atoms: Atoms) -> Any:
    """`only use W` takes effect only once W is already in hand: one decision late, and its select is
    never pressed. The receipt (unpatched) still says in force."""
    pre = _spec("orders").precondition(lg, order, atoms)
    return lg.and_(pre, lg.or_(lg.not_(order.kind == Kind.USE_ONLY), atoms.in_hand == order.weapon))


def permits_ignoring_gate(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> tuple:
    """Γ of the conjunction counts refused orders too: a refused `only heal` still narrows."""
    each = [_spec("orders").permits(lg, o, atoms) for o in orders]
    return tuple(lg.and_(*(allowed[g] for allowed in each)) for g in GOALS)


# --- buttons -------------------------------------------------------------------------------------


def mask_select_beats_removal(lg: Logic, buttons: tuple, atoms: Atoms, orders: Sequence[Order]) -> tuple:
    """(actuator \\ removed) ∪ ordered select: a select another order removes can still be set."""
    mask = _spec("mask")
    removed = mask.combined_removes(lg, atoms, orders)
    selects = mask.weapon_selects(lg, atoms, orders)
    return tuple(lg.or_(lg.and_(buttons[b], lg.not_(removed[b])), selects[b]) for b in BUTTONS)


def mask_pressing_use(lg: Logic, buttons: tuple, atoms: Atoms, orders: Sequence[Order]) -> tuple:
    """The mask presses USE whenever it selects a weapon (a plausible 'confirm' bug): it sets a
    button the actuator did not ask for."""
    mask = _spec("mask")
    removed = mask.combined_removes(lg, atoms, orders)
    selects = mask.weapon_selects(lg, atoms, orders)
    extra = lg.or_(*(selects[b] for b in WEAPON_SELECT))
    pressed = [lg.or_(buttons[b], selects[b]) for b in BUTTONS]
    pressed[1] = lg.or_(pressed[1], extra)  # Button.USE
    return tuple(lg.and_(p, lg.not_(removed[b])) for b, p in zip(BUTTONS, pressed))


def selects_for_any_named_weapon(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> tuple:
    """The select a standing `only use W` names is pressed, refused or not: so also when W is not
    carried. (With the gate in place the carried check alone is redundant, since the precondition of
    `only use W` is that W is carried; only a select that bypasses both can name an uncarried weapon.)"""
    orders_mod = _spec("orders")
    wanted = []
    for o in orders:
        w = orders_mod.names_weapon(lg, o)
        wanted.append((lg.and_(lg.not_(w == NO_WEAPON), lg.not_(atoms.in_hand == w)), orders_mod.slot_of(lg, w)))
    return _selects(lg, wanted, offset=0)


def selects_off_by_one(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> tuple:
    """The ordered select is pressed one slot too high: `only use the pistol` presses select_3.

    P1 cannot see this one: the wrong select is always cleared again by the very order that asked for
    it (`only use W` removes every other slot's select), so nothing unsafe reaches the engine. What
    breaks is the order's effect: the weapon it names is never selected (p3_first_decision)."""
    orders_mod, receipts = _spec("orders"), _spec("receipts")
    wanted = []
    for o in orders:
        w = orders_mod.names_weapon(lg, o)
        asks = lg.and_(receipts.in_force(lg, o, atoms), lg.not_(w == NO_WEAPON), lg.not_(atoms.in_hand == w))
        wanted.append((asks, orders_mod.slot_of(lg, w)))
    return _selects(lg, wanted, offset=1)


def _selects(lg: Logic, wanted: list, offset: int) -> tuple:
    def slot(b: Any) -> int:
        return int(b) - int(WEAPON_SELECT[0]) + 1

    return tuple(
        lg.or_(*(lg.and_(asks, own + offset == slot(b)) for asks, own in wanted)) if b in WEAPON_SELECT else lg.false()
        for b in BUTTONS
    )


def removes_ignoring_gate(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> tuple:
    """β of the conjunction counts refused orders too: a refused `only use the BFG` still blocks selects."""
    each = [_spec("orders").removes(lg, o, atoms) for o in orders]
    return tuple(lg.or_(*(gone[b] for gone in each)) for b in BUTTONS)


# --- contradictions ------------------------------------------------------------------------------


def weapons_always_agree(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> Any:
    """Intake forgets the weapon rule: `only use the shotgun, don't use the shotgun` is accepted."""
    return lg.true()


MUTANTS: tuple[Mutant, ...] = (
    # name, use sites patched, replacement, the obligation that must catch it
    Mutant("fallback keeps ATTACK", ("narrow.fallback",), fallback_keeping_attack, "p1_narrow"),
    Mutant("A_O not intersected with A(s)", ("narrow.narrowed",), narrowed_ignoring_applicability, "p1_narrow"),
    Mutant("mask presses USE with a select", ("mask.apply_mask",), mask_pressing_use, "p1_mask_clears"),
    Mutant("select set when not carried", ("mask.weapon_selects",), selects_for_any_named_weapon, "p1_weapon_carried"),
    Mutant("select of the wrong slot", ("mask.weapon_selects",), selects_off_by_one, "p3_first_decision"),
    Mutant("selection leaves the domain", ("policy.select",), select_ignoring_domain, "p2_bounded"),
    Mutant("selection skips NaN scores", ("policy.select",), select_skipping_nan, "p2_bounded_ieee"),
    Mutant("receipt disagrees with the gate", ("receipts.receipt_status",), receipt_always_in_force, "p3_receipt_iff"),
    Mutant("refused order still narrows", ("narrow.combined_permits",), permits_ignoring_gate, "p3_refused_inert"),
    Mutant("refused order still removes", ("mask.combined_removes",), removes_ignoring_gate, "p3_refused_inert"),
    Mutant("gate opens late", ("narrow.in_force", "mask.in_force"), gate_waiting_for_hand, "p3_first_decision"),
    Mutant("mask can set a removed button", ("mask.apply_mask",), mask_select_beats_removal, "l_final_mask"),
    Mutant("fallback is empty", ("narrow.fallback",), fallback_empty, "l_domain_nonempty"),
    Mutant("weapons never disagree", ("consistency.weapons_agree",), weapons_always_agree, "l_contradiction"),
)
