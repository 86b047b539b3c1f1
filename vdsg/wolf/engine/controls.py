"""The adapter's input mapping: a masked spec command held for k tics -> one TicInput per tic.

TRIGGER = attack, USE = use, FORWARD/BACK = controly -+ move, TURN_LEFT/RIGHT = controlx -+ move
(move = 35 walking, 70 with SPEED: 1.75 or 3.5 degrees a tic), STRAFE_LEFT/RIGHT = a Thrust at
angle +-90 of the walk/run speed, SELECT_1..4 = knife, pistol, machine gun, chaingun (5..7 have
no Wolf weapon and are ignored). Opposite buttons cancel. An exact `turn_deg` is rounded to whole
degrees (the player's angle is an integer) and spread over the tics as evenly as integers allow.
"""

from __future__ import annotations

import math

from vdsg.spec import Button, MaskedCommand

from .constants import BASEMOVE, RUNMOVE
from .tic import TicInput

SELECTS = {Button.SELECT_1: "weapon1", Button.SELECT_2: "weapon2", Button.SELECT_3: "weapon3",
           Button.SELECT_4: "weapon4"}


def _axis(command: MaskedCommand, negative: Button, positive: Button) -> int:
    return int(command.is_pressed(positive)) - int(command.is_pressed(negative))


def exact_turn_schedule(turn_deg: float, tics: int) -> list[int]:
    """Whole degrees per tic summing to turn_deg rounded half away from zero."""
    sign = 1 if turn_deg >= 0 else -1
    total = int(math.floor(abs(turn_deg) + 0.5))
    return [sign * ((total * (i + 1)) // tics - (total * i) // tics) for i in range(tics)]


def tic_inputs(command: MaskedCommand, tics: int) -> list[TicInput]:
    run = command.is_pressed(Button.SPEED)
    move = RUNMOVE if run else BASEMOVE
    controly = move * _axis(command, Button.FORWARD, Button.BACK)
    strafe = _axis(command, Button.STRAFE_LEFT, Button.STRAFE_RIGHT)
    buttons = {name for button, name in SELECTS.items() if command.is_pressed(button)}
    if command.is_pressed(Button.TRIGGER):
        buttons.add("attack")
    if command.is_pressed(Button.USE):
        buttons.add("use")
    frozen = frozenset(buttons)
    if command.turn_deg is not None:
        return [TicInput(0, controly, strafe, run, frozen, turn) for turn in exact_turn_schedule(command.turn_deg, tics)]
    controlx = move * _axis(command, Button.TURN_LEFT, Button.TURN_RIGHT)
    return [TicInput(controlx, controly, strafe, run, frozen)] * tics
