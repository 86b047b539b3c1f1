"""The Wolfenstein situation report on tiny levels: enemies, pickups, arms, keys, damage, the range
profile and the ground behind — all in tiles and tics, from the engine's own detail."""

from __future__ import annotations

import dataclasses
import math

import pytest

from vdsg.atoms_from_facts import atoms_from_facts
from vdsg.wolf.engine import UNITS, ActorInfo
from vdsg.engines.base import Pose
from vdsg.facts import PickupKind
from vdsg.wolf.situation import GUNS, KNIFE_RANGE, WolfSituation, faces_pilot
from vdsg.spec import Weapon

from .levels import engine_on

# The pilot at (2, 2) facing east; a guard ahead facing it (3: stand west), a guard south-east
# facing away (1: stand east), a guard behind the wall (4); first aid, ammo, a machine gun, the gold
# key, a cross and gibs.
ROOM = (
    "################",
    "#h.......#.....S",
    "#.>...3..#..4..#",
    "#a.....m.#.....#",
    "#k.t.1.g.#.....#",
    "################",
)
LEGEND = "  g: static gibs"


@pytest.fixture(scope="module")
def first(tmp_path_factory):
    with engine_on(tmp_path_factory.mktemp("room"), ROOM, LEGEND) as engine:
        yield engine.reset(0)


def report(obs, **changes):
    return WolfSituation(UNITS).report(dataclasses.replace(obs, **changes) if changes else obs)


def with_player(obs, **fields):
    detail = obs.detail
    return dataclasses.replace(obs, detail=dataclasses.replace(detail, player=dataclasses.replace(detail.player, **fields)))


def test_the_pose_and_lengths_are_tiles(first):
    f = report(first)
    assert f.pose == Pose(2.5, -2.5, 0.0)
    assert UNITS.length_unit == "tile" and UNITS.tics_per_second == 70 and UNITS.tics_per_decision == 8
    ahead = next(e for e in f.enemies if e.x == 6.5)
    assert ahead.distance == pytest.approx(4.0) and ahead.bearing_deg == pytest.approx(0.0)


def test_enemies_in_view_are_the_ones_the_renderer_drew(first):
    f = report(first)
    drawn = {a.id for a in first.detail.actors if a.visible}
    by_place = {(e.x, e.y): e for e in f.enemies}
    ahead, away, walled = by_place[(6.5, -2.5)], by_place[(5.5, -4.5)], by_place[(12.5, -2.5)]
    assert [e.kind for e in f.enemies] == ["guard"] * 3
    assert [e.distance for e in f.enemies] == sorted(e.distance for e in f.enemies)
    assert ahead.in_view and not walled.in_view
    assert {e.id for e in f.enemies if e.in_view} == drawn
    assert ahead.columns is not None and ahead.columns[0] <= 160 <= ahead.columns[1]
    assert walled.columns is None
    assert ahead.faces_pilot and not away.faces_pilot  # standing guards: by CheckSight's facing test
    assert away.bearing_deg < 0  # south-east of a pilot facing east: to the right
    assert ahead.radius == 0.5  # a sprite is one tile wide


def test_faces_pilot_is_attack_mode_or_the_half_plane_in_front():
    def actor(facing, attack=False, x=5.5, y=-5.5):
        return ActorInfo(1, "guard", x, y, (5, 5), facing, "standing", 25, True, attack, False, False, 1.0)

    pilot_east = Pose(8.5, -5.5, 180.0)
    assert faces_pilot(actor(0.0), pilot_east) and not faces_pilot(actor(180.0), pilot_east)
    assert faces_pilot(actor(90.0), Pose(5.5, -2.5, 0.0)) and not faces_pilot(actor(270.0), Pose(5.5, -2.5, 0.0))
    assert faces_pilot(actor(225.0), pilot_east)  # the original tests cardinal facings only
    assert faces_pilot(actor(180.0, attack=True), pilot_east)  # it has noticed the pilot
    assert not faces_pilot(actor(None), pilot_east)


def test_pickups_by_kind_with_what_they_give(first):
    f = report(first)
    by_name = {p.name: p for p in f.pickups}
    assert set(by_name) == {"first aid", "ammo clip", "machine gun", "gold key", "cross"}  # no gibs at 100
    assert by_name["first aid"].kind is PickupKind.HEALTH and by_name["first aid"].amount == 25
    assert by_name["ammo clip"].kind is PickupKind.AMMO and by_name["ammo clip"].feeds == GUNS
    assert by_name["machine gun"].weapon is Weapon.MACHINE_GUN
    assert by_name["gold key"].kind is PickupKind.KEY and by_name["gold key"].key == "gold"
    assert by_name["cross"].kind is PickupKind.TREASURE
    shown = set(first.detail.teacher.sprite_id.tolist())
    assert all(p.in_view == (p.id in shown) for p in f.pickups)
    assert not by_name["first aid"].in_view  # behind the pilot
    assert [p.distance for p in f.pickups] == sorted(p.distance for p in f.pickups)


def test_gibs_count_as_health_only_at_ten_or_less(first):
    low = report(with_player(first, health=10), health=10.0)
    assert any(p.name == "gibs" and p.kind is PickupKind.HEALTH for p in low.pickups)


def test_arms_share_one_pool_and_the_knife_needs_none(first):
    f = report(first)
    assert f.in_hand is Weapon.PISTOL and f.carried == {Weapon.KNIFE, Weapon.PISTOL}
    pistol, knife = f.arms
    assert (pistol.weapon, pistol.ammo, pistol.capacity, pistol.melee_range) == (Weapon.PISTOL, 8, 99, None)
    assert (knife.weapon, knife.ammo, knife.melee_range) == (Weapon.KNIFE, None, KNIFE_RANGE)
    assert KNIFE_RANGE + 0.5 == pytest.approx((0x18000 + 0x4000 - 0x5700) / 65536)
    assert f.weapon_ready and f.armour is None and f.threats == ()
    full = report(with_player(first, weapons=(Weapon.KNIFE, Weapon.PISTOL, Weapon.MACHINE_GUN, Weapon.CHAINGUN),
                              weapon=Weapon.CHAINGUN, ammo=50))
    assert [a.weapon for a in full.arms] == [Weapon.CHAINGUN, Weapon.MACHINE_GUN, Weapon.PISTOL, Weapon.KNIFE]
    assert all(a.ammo == 50 for a in full.arms if a.weapon in GUNS)
    assert not report(with_player(first, attacking=True)).weapon_ready


def test_wanted_guns_and_resupply(first):
    f = report(first)
    gun = next(p.id for p in f.pickups if p.name == "machine gun")
    clip = next(p.id for p in f.pickups if p.name == "ammo clip")
    assert f.wanted_weapons == (gun,) and f.resupply_ids == (gun, clip)
    assert atoms_from_facts(f).resupply_on_radar
    stocked = report(with_player(first, ammo=99, weapons=(Weapon.KNIFE, Weapon.PISTOL, Weapon.MACHINE_GUN)))
    assert stocked.wanted_weapons == () and stocked.resupply_ids == ()
    situation = WolfSituation(UNITS)
    situation.set_reachability(lambda pickup_id: pickup_id != gun)
    assert situation.report(first).resupply_ids == (clip,)


def test_keys_are_known_from_the_game_state(first):
    assert report(first).keys_held == frozenset()
    assert report(with_player(first, keys=("gold",))).keys_held == {"gold"}


def test_damage_taken_is_the_counter_since_the_previous_decision(first):
    situation = WolfSituation(UNITS)
    assert situation.report(first).damage_taken == 0
    hit = dataclasses.replace(first, tic=8, counters={**first.counters, "damage_taken": 12.0})
    f = situation.report(hit)
    assert f.damage_taken == 12 and f.hit_recently
    assert situation.report(dataclasses.replace(hit, tic=16)).damage_taken == 0
    assert f.counters["kills_map"] == first.counters["kills"]
    assert f.counters["shots_on_target"] == first.counters["shots_hit"]


def test_the_range_profile_is_tiles_from_the_pilots_centre_per_view_sector(tmp_path):
    rows = ("############", "#..........#", "#..>.......#", "#..........#", "#########S##")
    with engine_on(tmp_path, rows) as engine:
        obs = engine.reset(0)
    f = report(obs)
    assert len(f.range_profile) == 64
    middle = f.range_profile[31:33]
    assert middle == pytest.approx((11 - 3.5,) * 2, abs=0.02)  # the east wall's face is x = 11
    # The leftmost column's ray (36° left of the eye, which sits 0x5700 behind the centre) meets
    # the north wall's face (y = -1) 1.5 tiles north of the pilot.
    leftmost = math.atan((160 - 0.5) / obs.detail.focal_px)
    ahead_of_centre = 1.5 / math.tan(leftmost) - 0x5700 / 65536
    assert f.range_profile[0] == pytest.approx(math.hypot(ahead_of_centre, 1.5), abs=0.03)
    assert f.range_profile[0] < f.range_profile[16] < f.range_profile[31]
    assert f.ground_behind


def test_no_ground_behind_against_a_wall(tmp_path):
    rows = ("########", "#>.....#", "#......S", "########")
    with engine_on(tmp_path, rows) as engine:
        f = report(engine.reset(0))
    assert not f.ground_behind and not atoms_from_facts(f).ground_behind
