"""The contract of vdsg (docs/design.md §1), written once over a logic interface; imports nothing from vdsg.

Read in this order: logic, goals, weapons, buttons, atoms, applicable, orders, receipts, narrow,
policy, mask, consistency.
"""

from .applicable import RULES, applicable
from .atoms import Atoms, concrete_atoms
from .buttons import BUTTONS, TRANSLATION, TURN, WEAPON_SELECT, Button, select_button
from .consistency import can_be_met, weapons_agree
from .goals import GOALS, NO_GOAL, PRIORITY, Goal, goal_mask, members
from .logic import BOOL, Logic, z3_logic
from .mask import ButtonVector, MaskedCommand, apply_mask, combined_removes, mask_command
from .narrow import fallback, narrow, narrowed, orders_met
from .orders import (
    KINDS,
    NO_ORDER,
    Kind,
    Order,
    describe,
    forbid_goal,
    forbid_weapon,
    hold_fire,
    hold_position,
    names_weapon,
    only_goal,
    permits,
    precondition,
    removes,
    use_only,
    well_formed,
)
from .policy import PRIORITY_SCORES, rule_choice, select
from .receipts import Receipt, Status, cancelled, in_force, receipt, receipt_status
from .weapons import NO_WEAPON, SLOT_OF, WEAPONS, Weapon, weapon_name

__all__ = [name for name in dir() if not name.startswith("_")]
