"""Buttons, the mask over them, and the groups orders speak of (docs/design.md §1; Proposition 1).

"Movement" in an order means translation (forward, back, strafe). Turning is its own group and no
order removes it, so an actor told to hold position can still aim.
"""

from __future__ import annotations

from enum import IntEnum
from typing import Iterable

from .logic import Logic


class Button(IntEnum):
    TRIGGER = 0
    USE = 1
    FORWARD = 2
    BACK = 3
    STRAFE_LEFT = 4
    STRAFE_RIGHT = 5
    TURN_LEFT = 6
    TURN_RIGHT = 7
    SPEED = 8
    SELECT_1 = 9
    SELECT_2 = 10
    SELECT_3 = 11
    SELECT_4 = 12
    SELECT_5 = 13
    SELECT_6 = 14
    SELECT_7 = 15


BUTTONS: tuple[Button, ...] = tuple(Button)
TRANSLATION: tuple[Button, ...] = (Button.FORWARD, Button.BACK, Button.STRAFE_LEFT, Button.STRAFE_RIGHT)
TURN: tuple[Button, ...] = (Button.TURN_LEFT, Button.TURN_RIGHT)
WEAPON_SELECT: tuple[Button, ...] = tuple(Button(Button.SELECT_1 + i) for i in range(7))

ButtonMask = tuple  # tuple[Bool, ...] of length len(BUTTONS), indexed by Button


def select_button(slot: int) -> Button:
    """The button that selects weapon slot 1..7."""
    if not 1 <= slot <= 7:
        raise ValueError(f"no weapon slot `{slot}`")
    return Button(Button.SELECT_1 + slot - 1)


def button_mask(lg: Logic, pressed: Iterable[Button]) -> ButtonMask:
    chosen = set(pressed)
    return tuple(lg.true() if b in chosen else lg.false() for b in BUTTONS)


def pressed_names(mask: ButtonMask) -> list[str]:
    """The names of the buttons set in a concrete mask (for records and messages)."""
    return [b.name.lower() for b in BUTTONS if mask[b]]


def from_names(names: Iterable[str]) -> ButtonMask:
    """Inverse of `pressed_names` (concrete)."""
    chosen = {Button[n.upper()] for n in names}
    return tuple(b in chosen for b in BUTTONS)
