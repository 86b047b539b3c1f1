"""OBLIGATIONS: every proof obligation check-spec discharges, in the order its table lists them.

P1–P3 and the lemmas (L) prove the algebra; the order obligations (O) prove what each order kind
means to the operator, over the executed goal and the final mask.
"""

from __future__ import annotations

from . import (
    l_contradiction,
    l_domain_nonempty,
    l_final_mask,
    l_mask_exact,
    o_applicable,
    o_forbid_goal,
    o_forbid_weapon,
    o_hold_fire,
    o_hold_position,
    o_no_order,
    o_only_goal,
    o_use_only,
    p1_mask_clears,
    p1_narrow,
    p1_weapon_carried,
    p2_bounded,
    p2_bounded_ieee,
    p2_select,
    p3_first_decision,
    p3_receipt_iff,
    p3_refused_inert,
)
from .obligation import Obligation

OBLIGATIONS: tuple[Obligation, ...] = tuple(
    module.OBLIGATION
    for module in (
        p1_narrow,
        p1_mask_clears,
        p1_weapon_carried,
        p2_bounded,
        p2_bounded_ieee,
        p2_select,
        p3_receipt_iff,
        p3_refused_inert,
        p3_first_decision,
        o_applicable,
        o_no_order,
        o_hold_fire,
        o_hold_position,
        o_use_only,
        o_forbid_weapon,
        o_only_goal,
        o_forbid_goal,
        l_final_mask,
        l_mask_exact,
        l_domain_nonempty,
        l_contradiction,
    )
)

BY_ID: dict[str, Obligation] = {ob.id: ob for ob in OBLIGATIONS}
