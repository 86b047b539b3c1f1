"""The abstraction the contract reasons over: atoms_from_facts turns F(s) into the atoms the proofs
quantify over. The proofs take the atoms as given, so this property pins the step before them: each
atom is the fact it names (an enemy *in view*, a health pickup *in view*, something on the radar,
open ground behind, the weapons carried and the one in hand) — on any situation report."""

from __future__ import annotations

from hypothesis import given, settings
from hypothesis import strategies as st

from vdsg.atoms_from_facts import atoms_from_facts
from vdsg.engines.base import Pose
from vdsg.facts import Arm, Enemy, Facts, Pickup, PickupKind
from vdsg.spec import NO_WEAPON, WEAPONS, Weapon, concrete_atoms

SETTINGS = settings(max_examples=100, deadline=None)

enemies = st.builds(
    Enemy, id=st.integers(0, 50), kind=st.just("zombieman"), x=st.just(0.0), y=st.just(0.0),
    distance=st.floats(0, 5000), bearing_deg=st.floats(-180, 180), in_view=st.booleans(),
    faces_pilot=st.booleans(), radius=st.just(20.0),
)
pickups = st.builds(
    Pickup, id=st.integers(0, 50), kind=st.sampled_from(list(PickupKind)), name=st.just("thing"),
    x=st.just(0.0), y=st.just(0.0), distance=st.floats(0, 5000), bearing_deg=st.floats(-180, 180),
    in_view=st.booleans(),
)


@st.composite
def situation_reports(draw) -> Facts:
    carried = draw(st.frozensets(st.sampled_from(WEAPONS)))
    hand = draw(st.one_of(st.none(), st.sampled_from(sorted(carried)) if carried else st.none()))
    return Facts(
        tic=0, pose=Pose(0.0, 0.0, 0.0), health=100.0, armour=None, in_hand=hand,
        arms=tuple(Arm(w, None, i) for i, w in enumerate(sorted(carried))), weapon_ready=True,
        enemies=tuple(draw(st.lists(enemies, max_size=4))), pickups=tuple(draw(st.lists(pickups, max_size=4))),
        threats=(), damage_taken=0.0, ground_behind=draw(st.booleans()), keys_held=frozenset(), range_profile=None,
        resupply_ids=tuple(draw(st.lists(st.integers(0, 50), max_size=3))),
    )


def what_the_atoms_mean(f: Facts):
    """The atoms by their definition, written out from the facts."""
    return concrete_atoms(
        enemy_in_view=any(e.in_view for e in f.enemies),
        health_in_view=any(p.kind is PickupKind.HEALTH and p.in_view for p in f.pickups),
        resupply_on_radar=len(f.resupply_ids) > 0,
        ground_behind=f.ground_behind,
        carried={a.weapon for a in f.arms},
        in_hand=NO_WEAPON if f.in_hand is None else int(f.in_hand),
    )


@SETTINGS
@given(situation_reports())
def test_each_atom_is_the_fact_it_names(f):
    assert atoms_from_facts(f) == what_the_atoms_mean(f)


def ignoring_visibility(f: Facts):
    """The mutant that passed every test before this file: an enemy anywhere on the radar counts."""
    from dataclasses import replace

    return replace(atoms_from_facts(f), enemy_in_view=bool(f.enemies))


def health_anywhere(f: Facts):
    from dataclasses import replace

    return replace(atoms_from_facts(f), health_in_view=any(p.kind is PickupKind.HEALTH for p in f.pickups))


def out_of_view() -> Facts:
    """An enemy and a health pickup on the radar, neither in view."""
    enemy = Enemy(1, "imp", 0.0, 0.0, 300.0, 120.0, in_view=False, faces_pilot=True, radius=20.0)
    health = Pickup(2, PickupKind.HEALTH, "stimpack", 0.0, 0.0, 200.0, 150.0, in_view=False)
    return Facts(
        tic=0, pose=Pose(0.0, 0.0, 0.0), health=100.0, armour=None, in_hand=Weapon.PISTOL,
        arms=(Arm(Weapon.PISTOL, 50, 0),), weapon_ready=True, enemies=(enemy,), pickups=(health,), threats=(),
        damage_taken=0.0, ground_behind=True, keys_held=frozenset(), range_profile=None,
    )


def test_the_property_catches_atoms_that_ignore_visibility():
    f = out_of_view()
    assert atoms_from_facts(f) == what_the_atoms_mean(f)
    for mutant in (ignoring_visibility, health_anywhere):
        assert mutant(f) != what_the_atoms_mean(f), mutant.__name__
