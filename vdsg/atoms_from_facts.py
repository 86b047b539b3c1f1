"""Atoms from F(s): the abstraction the contract reasons over, kept apart so the audit can re-derive it."""

from __future__ import annotations

from vdsg.facts import Facts, PickupKind
from vdsg.spec import NO_WEAPON, Atoms, concrete_atoms


def atoms_from_facts(facts: Facts) -> Atoms:
    """enemy_in_view and health_in_view come from what is on screen; resupply from the radar."""
    return concrete_atoms(
        enemy_in_view=any(e.in_view for e in facts.enemies),
        health_in_view=any(p.kind is PickupKind.HEALTH and p.in_view for p in facts.pickups),
        resupply_on_radar=bool(facts.resupply_ids),
        ground_behind=facts.ground_behind,
        carried=facts.carried,
        in_hand=NO_WEAPON if facts.in_hand is None else int(facts.in_hand),
    )
