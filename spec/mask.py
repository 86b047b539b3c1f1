"""The button mask β_O applied just before the engine; the one button it may set (Proposition 1).

apply_mask clears every button an order in force removes and may set exactly one kind of button:
the select of the weapon an order in force names, and only when that weapon is carried, not yet
in hand, and its select is not removed by another order. `mask_command` is the single choke point
for the runtime: engines accept only the MaskedCommand it returns.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Sequence

from .atoms import Atoms
from .buttons import BUTTONS, WEAPON_SELECT, Button, ButtonMask
from .logic import BOOL, Logic, pick
from .orders import Order, names_weapon, removes, slot_of
from .receipts import in_force
from .weapons import NO_WEAPON


def combined_removes(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> ButtonMask:
    """β of the conjunction: every button some order in force removes (refused orders remove none)."""
    each = [(in_force(lg, o, atoms), removes(lg, o, atoms)) for o in orders]  # once per order, not per button
    return tuple(lg.or_(*(lg.and_(on, gone[b]) for on, gone in each)) for b in BUTTONS)


def weapon_selects(lg: Logic, atoms: Atoms, orders: Sequence[Order]) -> ButtonMask:
    """The selects an order in force asks for: its weapon carried and not already in hand."""

    wanted = []  # per order, once: (it asks for its weapon's select, that weapon's slot)
    for o in orders:
        w = names_weapon(lg, o)
        asks = lg.and_(
            in_force(lg, o, atoms),
            lg.not_(w == NO_WEAPON),
            pick(lg, atoms.carried, w),
            lg.not_(atoms.in_hand == w),
        )
        wanted.append((asks, slot_of(lg, w)))

    def asked(b: Button) -> Any:
        if b not in WEAPON_SELECT:
            return lg.false()
        slot = int(b) - int(Button.SELECT_1) + 1
        return lg.or_(*(lg.and_(asks, own == slot) for asks, own in wanted))

    return tuple(asked(b) for b in BUTTONS)


def apply_mask(lg: Logic, buttons: ButtonMask, atoms: Atoms, orders: Sequence[Order]) -> ButtonMask:
    """The buttons that reach the engine: (actuator ∪ ordered select) \\ removed."""
    removed = combined_removes(lg, atoms, orders)
    selects = weapon_selects(lg, atoms, orders)
    return tuple(lg.and_(lg.or_(buttons[b], selects[b]), lg.not_(removed[b])) for b in BUTTONS)


# --- the concrete choke point --------------------------------------------------------------------


@dataclass(frozen=True)
class ButtonVector:
    """What an actuator asks for: buttons, and optionally an exact turn for this decision.

    turn_deg is the whole turn over the decision in degrees, positive = counter-clockwise (left);
    None means the engine's own binary turning rate for the TURN button that is pressed.
    """

    pressed: tuple[bool, ...]
    turn_deg: float | None = None

    def __post_init__(self) -> None:
        if len(self.pressed) != len(BUTTONS) or not all(isinstance(p, bool) for p in self.pressed):
            raise ValueError(f"a button vector holds {len(BUTTONS)} booleans")
        if self.turn_deg is not None:
            direction = Button.TURN_LEFT if self.turn_deg > 0 else Button.TURN_RIGHT
            if self.turn_deg == 0 or not self.pressed[direction]:
                raise ValueError("an exact turn needs the TURN button of its direction pressed")


@dataclass(frozen=True)
class MaskedCommand:
    """A ButtonVector after the mask. Construct it only through mask_command."""

    pressed: tuple[bool, ...]
    turn_deg: float | None

    def is_pressed(self, button: Button) -> bool:
        return self.pressed[button]


def mask_command(command: ButtonVector, atoms: Atoms, orders: Sequence[Order]) -> MaskedCommand:
    """Mask a concrete actuator command. An exact turn survives only with its TURN button."""
    pressed = tuple(bool(x) for x in apply_mask(BOOL, command.pressed, atoms, orders))
    turn = command.turn_deg
    if turn is not None and not pressed[Button.TURN_LEFT if turn > 0 else Button.TURN_RIGHT]:
        turn = None  # its button was cleared: no exact turn reaches the engine
    return MaskedCommand(pressed, turn)
