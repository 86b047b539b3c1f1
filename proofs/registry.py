"""OBLIGATIONS: every proof obligation check-spec discharges, in the order its table lists them."""

from __future__ import annotations

from . import (
    l_contradiction,
    l_domain_nonempty,
    l_final_mask,
    p1_mask_clears,
    p1_narrow,
    p1_weapon_carried,
    p2_bounded,
    p2_bounded_ieee,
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
        p3_receipt_iff,
        p3_refused_inert,
        p3_first_decision,
        l_final_mask,
        l_domain_nonempty,
        l_contradiction,
    )
)

BY_ID: dict[str, Obligation] = {ob.id: ob for ob in OBLIGATIONS}
