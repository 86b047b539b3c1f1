"""Deliberately broken variants of the spec, each one a bug check-spec must catch (never in spec/).

Each mutant is written over the logic interface like the function it replaces, and is injected by
replacing the name at the module where it is *used* (a `from x import f` binding is its own name:
patching vdsg.spec.receipts.in_force would not reach narrow.py, which holds its own `in_force`).
"""

from __future__ import annotations

import importlib
from contextlib import contextmanager
from dataclasses import dataclass, replace
from typing import Any, Callable, Iterator, Sequence

from vdsg.spec import BUTTONS, GOALS, NO_GOAL, PRIORITY, TRANSLATION, TURN, WEAPON_SELECT, Atoms, Button, Goal, Kind, Logic, Order, Weapon
from vdsg.spec.applicable import RULES, Rule
from vdsg.spec.policy import PRIORITY_SCORES
from vdsg.spec.weapons import SLOT_OF
from vdsg.spec.weapons import NO_WEAPON


@dataclass(frozen=True)
class Mutant:
    """name: what is broken; targets: the use sites, `module.attribute` under vdsg.spec; replacement: the
    new value of every target (a function, or a table); more: further (target, value) pairs when one
    mistake shows in two names; caught_by: the obligation that must answer COUNTEREXAMPLE, or None for
    an equivalent mutant, with `equivalent` saying why no obligation can tell it from the spec."""

    name: str
    targets: tuple[str, ...]
    replacement: Any
    caught_by: str | None
    more: tuple[tuple[str, Any], ...] = ()
    equivalent: str | None = None

    def patches(self) -> list[tuple[Any, str, Any]]:
        """(module, attribute, value) for every use site (through sys.modules: `vdsg.spec.narrow` the
        attribute is a function)."""
        pairs = [(target, self.replacement) for target in self.targets] + list(self.more)
        out = []
        for target, value in pairs:
            module, attribute = target.split(".")
            out.append((importlib.import_module(f"vdsg.spec.{module}"), attribute, value))
        return out

    def inject(self, monkeypatch: Any) -> None:
        for module, attribute, value in self.patches():
            monkeypatch.setattr(module, attribute, value)

    @contextmanager
    def applied(self) -> Iterator[None]:
        """The mutant in place for the duration of a with-block (outside pytest: the kill table)."""
        saved = [(m, a, getattr(m, a)) for m, a, _ in self.patches()]
        try:
            for module, attribute, value in self.patches():
                setattr(module, attribute, value)
            yield
        finally:
            for module, attribute, value in reversed(saved):
                setattr(module, attribute, value)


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


# --- what each order means: edits of one order kind's Γ, β or precondition ------------------------
# The real functions, kept before any patch (a mutant wraps them; patching replaces the names).

_REAL_REMOVES = _spec("orders").removes
_REAL_PERMITS = _spec("orders").permits
_REAL_PRECONDITION = _spec("orders").precondition


def _edit(real: Callable[..., tuple], members: Sequence[Any], kind: Kind, add: bool,
          when: Callable[[Logic, Order, Atoms], Any] | None = None) -> Callable[..., tuple]:
    """`real` with `members` (buttons or goals) added to / taken from what orders of `kind` give."""

    def mutated(lg: Logic, order: Order, atoms: Atoms) -> tuple:
        base = real(lg, order, atoms)
        hit = lg.and_(order.kind == kind, lg.true() if when is None else when(lg, order, atoms))
        return tuple(
            (lg.or_(x, hit) if add else lg.and_(x, lg.not_(hit))) if i in members else x for i, x in enumerate(base)
        )

    mutated.__doc__ = f"{real.__name__} with {[getattr(m, 'name', m) for m in members]} {'added to' if add else 'taken from'} {kind.name}"
    return mutated


def _in_hand(lg: Logic, order: Order, atoms: Atoms) -> Any:
    return atoms.in_hand == order.weapon


def _not_in_hand(lg: Logic, order: Order, atoms: Atoms) -> Any:
    return lg.not_(atoms.in_hand == order.weapon)


def _attack_is_named(lg: Logic, order: Order, atoms: Atoms) -> Any:
    return order.goal == Goal.ATTACK


def _named_goal(goal: Goal) -> Callable[[Logic, Order, Atoms], Any]:
    return lambda lg, order, atoms: order.goal == goal


def removes_never_attack_by_retreat(lg: Logic, order: Order, atoms: Atoms) -> tuple:
    """`never G` removes the trigger when G is RETREAT instead of ATTACK (the rule tied to the wrong goal)."""
    base = _REAL_REMOVES(lg, order, atoms)
    wrong = lg.and_(order.kind == Kind.FORBID_GOAL, order.goal == Goal.RETREAT)
    right = lg.and_(order.kind == Kind.FORBID_GOAL, order.goal == Goal.ATTACK)
    trigger = lg.or_(lg.and_(base[Button.TRIGGER], lg.not_(right)), wrong)
    return (trigger, *base[1:])


def precondition_use_only_always(lg: Logic, order: Order, atoms: Atoms) -> Any:
    """`only use W` is in force (and reported so) even when W is not carried: receipt and gate agree, both wrong."""
    return lg.or_(order.kind == Kind.USE_ONLY, _REAL_PRECONDITION(lg, order, atoms))


def precondition_only_goal_always(lg: Logic, order: Order, atoms: Atoms) -> Any:
    """`only G` is in force even when G is not admissible."""
    return lg.or_(order.kind == Kind.ONLY_GOAL, _REAL_PRECONDITION(lg, order, atoms))


def select_ties_to_later(lg: Logic, domain: tuple, scores: Sequence[Any]) -> Any:
    """select with `>=`: a tie goes to the later goal in PRIORITY."""
    best: Any = NO_GOAL
    best_score: Any = 0
    found: Any = lg.false()
    for g in PRIORITY:
        take = lg.and_(domain[g], lg.or_(lg.not_(found), scores[g] >= best_score))
        best = lg.ite(take, g, best)
        best_score = lg.ite(take, scores[g], best_score)
        found = lg.or_(found, domain[g])
    return best


def _weapon_selects_without(carried: bool = True, in_hand: bool = True, gate: bool = True) -> Callable[..., tuple]:
    """mask.weapon_selects with one of its conditions dropped."""

    def mutated(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> tuple:
        orders_mod, receipts, logic = _spec("orders"), _spec("receipts"), _spec("logic")
        wanted = []
        for o in orders:
            w = orders_mod.names_weapon(lg, o)
            asks = lg.and_(
                receipts.in_force(lg, o, atoms) if gate else lg.true(),
                lg.not_(w == NO_WEAPON),
                logic.pick(lg, atoms.carried, w) if carried else lg.true(),
                lg.not_(atoms.in_hand == w) if in_hand else lg.true(),
            )
            wanted.append((asks, orders_mod.slot_of(lg, w)))
        return _selects(lg, wanted, offset=0)

    return mutated


_PRIORITY_SWAPPED = tuple(
    {Goal.HEAL: Goal.ATTACK, Goal.ATTACK: Goal.HEAL}.get(g, g) for g in PRIORITY
)
_PRIORITY_SCORES_SWAPPED = tuple(float(len(GOALS) - _PRIORITY_SWAPPED.index(g)) for g in GOALS)
_RULES_ATTACK_ALWAYS = {**RULES, Goal.ATTACK: Rule(None, "nothing")}
_SLOT_SHOTGUN_IN_4 = {**SLOT_OF, Weapon.SHOTGUN: 4}
_SLOT_CHAINGUN_IN_3 = {**SLOT_OF, Weapon.CHAINGUN: 3}

REMOVES = ("orders.removes", "mask.removes")
PERMITS = ("orders.permits", "narrow.permits")
PRECONDITION = ("orders.precondition", "receipts.precondition")
STRAFE = (Button.STRAFE_LEFT, Button.STRAFE_RIGHT)
ALL_BUT_ATTACK = tuple(g for g in GOALS if g != Goal.ATTACK)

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
    # --- issue 12: what each order means (each passed check-spec before the o_* obligations) ---
    Mutant("`hold fire` keeps the trigger", REMOVES, _edit(_REAL_REMOVES, (Button.TRIGGER,), Kind.HOLD_FIRE, add=False), "o_hold_fire"),
    Mutant("`hold fire` permits ATTACK", PERMITS, _edit(_REAL_PERMITS, (Goal.ATTACK,), Kind.HOLD_FIRE, add=True), "o_hold_fire"),
    Mutant("`hold position` lets strafing through", REMOVES, _edit(_REAL_REMOVES, STRAFE, Kind.HOLD_POSITION, add=False), "o_hold_position"),
    Mutant("`hold position` lets walking forward through", REMOVES, _edit(_REAL_REMOVES, (Button.FORWARD,), Kind.HOLD_POSITION, add=False), "o_hold_position"),
    Mutant("`hold position` also clears turning", REMOVES, _edit(_REAL_REMOVES, TURN, Kind.HOLD_POSITION, add=True), "o_hold_position"),
    Mutant("`hold position` permits EXPLORE", PERMITS, _edit(_REAL_PERMITS, (Goal.EXPLORE,), Kind.HOLD_POSITION, add=True), "o_hold_position"),
    Mutant("`only use W` permits ATTACK with any weapon", PERMITS, _edit(_REAL_PERMITS, (Goal.ATTACK,), Kind.USE_ONLY, add=True), "o_use_only"),
    Mutant("`only use W` removes the trigger with W in hand", REMOVES, _edit(_REAL_REMOVES, (Button.TRIGGER,), Kind.USE_ONLY, add=True, when=_in_hand), "o_use_only"),
    Mutant("`only use W` keeps the trigger without W in hand", REMOVES, _edit(_REAL_REMOVES, (Button.TRIGGER,), Kind.USE_ONLY, add=False, when=_not_in_hand), "o_use_only"),
    Mutant("`only use W` keeps the other selects", REMOVES, _edit(_REAL_REMOVES, WEAPON_SELECT, Kind.USE_ONLY, add=False), "o_use_only"),
    Mutant("`don't use W` keeps the trigger with W in hand", REMOVES, _edit(_REAL_REMOVES, (Button.TRIGGER,), Kind.FORBID_WEAPON, add=False), "o_forbid_weapon"),
    Mutant("`don't use W` removes the trigger with any weapon", REMOVES, _edit(_REAL_REMOVES, (Button.TRIGGER,), Kind.FORBID_WEAPON, add=True), "o_forbid_weapon"),
    Mutant("`don't use W` keeps its select", REMOVES, _edit(_REAL_REMOVES, WEAPON_SELECT, Kind.FORBID_WEAPON, add=False), "o_forbid_weapon"),
    Mutant("`don't use W` permits ATTACK with W in hand", PERMITS, _edit(_REAL_PERMITS, (Goal.ATTACK,), Kind.FORBID_WEAPON, add=True), "o_forbid_weapon"),
    Mutant("`only G` permits every goal", PERMITS, _edit(_REAL_PERMITS, tuple(GOALS), Kind.ONLY_GOAL, add=True), "o_only_goal"),
    Mutant("`only G` forbids G", PERMITS, _edit(_REAL_PERMITS, tuple(GOALS), Kind.ONLY_GOAL, add=False, when=lambda lg, o, a: lg.true()), "o_only_goal"),
    Mutant("`never G` permits G", PERMITS, _edit(_REAL_PERMITS, tuple(GOALS), Kind.FORBID_GOAL, add=True), "o_forbid_goal"),
    Mutant("`never attack` ties its trigger to RETREAT", REMOVES, removes_never_attack_by_retreat, "o_forbid_goal"),
    Mutant("`never attack` keeps the trigger", REMOVES, _edit(_REAL_REMOVES, (Button.TRIGGER,), Kind.FORBID_GOAL, add=False, when=_attack_is_named), "o_forbid_goal"),
    Mutant("the identity order removes the trigger", REMOVES, _edit(_REAL_REMOVES, (Button.TRIGGER,), Kind.NONE, add=True), "o_no_order"),
    Mutant("the identity order forbids EXPLORE", PERMITS, _edit(_REAL_PERMITS, (Goal.EXPLORE,), Kind.NONE, add=False), "o_no_order"),
    Mutant("ATTACK always admissible", ("applicable.RULES",), _RULES_ATTACK_ALWAYS, "o_applicable"),
    Mutant("HEAL needs an enemy in view", ("applicable.RULES",), {**RULES, Goal.HEAL: Rule("enemy_in_view", "an enemy")}, "o_applicable"),
    Mutant("π_R's priority: ATTACK and HEAL swapped", ("policy.PRIORITY",), _PRIORITY_SWAPPED, "p2_select",
           more=(("policy.PRIORITY_SCORES", _PRIORITY_SCORES_SWAPPED),)),
    Mutant("select's ties go to the later goal", ("policy.select",), select_ties_to_later, "p2_select"),
    Mutant("slot table: the shotgun in slot 4", ("orders.SLOT_OF",), _SLOT_SHOTGUN_IN_4, "o_use_only"),
    Mutant("slot table: the chaingun in slot 3", ("orders.SLOT_OF",), _SLOT_CHAINGUN_IN_3, "o_forbid_weapon"),
    Mutant("select pressed with the weapon already in hand", ("mask.weapon_selects",), _weapon_selects_without(in_hand=False), "l_mask_exact"),
    Mutant("select ignores whether the weapon is carried", ("mask.weapon_selects",), _weapon_selects_without(carried=False), None,
           equivalent="the gate already asks it: `only use W` is in force only when W is carried"),
    Mutant("select ignores whether its order is in force", ("mask.weapon_selects",), _weapon_selects_without(gate=False), None,
           equivalent="an order naming a weapon is `only use W`, whose gate is exactly `W carried`, still asked"),
    Mutant("`only use W` in force without W carried", PRECONDITION, precondition_use_only_always, "p3_receipt_iff"),
    Mutant("`only G` in force without G admissible", PRECONDITION, precondition_only_goal_always, "p3_receipt_iff"),
)
