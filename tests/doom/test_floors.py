"""Floors that hurt (unit, no engine): DOOM's damaging sector types, the 32-tic beat, the situation
report's two facts, the ledger's attribution and the rule that a floor's hit sends no SEARCH.

The pilot used to die standing in nukage: hit on the floor's beat with no enemy in view, it wanted
SEARCH, stood still to turn toward the nearest unseen monster facing it, and was hit again each
32 tics (E1M3: every death of seeds 1-10). These build the facts by hand; the report is fed a
hand-made observation.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from tests.runtime.test_actuator import DOOM_LIKE, M, facts
from vdsg.actors.rules import RuleActor
from vdsg.bench.table import death_from_summary
from vdsg.damage import FLOOR, DamageLedger
from vdsg.doom.adapter import DoomDetail, ObjectInfo
from vdsg.doom.floors import floor_beat_between, floor_damage, hurting_sectors
from vdsg.doom.situation import DoomSituation
from vdsg.doom.wad import DoomMap, Sector
from vdsg.engines.base import Observation, Pose
from vdsg.facts import Enemy
from vdsg.spec import Goal

NUKAGE, SLIME, HELLSLIME, LIGHT_FLICKER = 7, 5, 16, 1


def test_doom_sector_types_that_hurt_and_how_much() -> None:
    assert floor_damage(NUKAGE) == 5
    assert floor_damage(SLIME) == 10
    assert floor_damage(HELLSLIME) == 20
    assert floor_damage(4) == 20 and floor_damage(11) == 20
    assert floor_damage(0) == 0 and floor_damage(LIGHT_FLICKER) == 0 and floor_damage(9) == 0  # 9: a secret


def test_boom_generalised_types_carry_the_amount_in_bits_five_and_six() -> None:
    assert floor_damage(1 << 5) == 5
    assert floor_damage(2 << 5) == 10
    assert floor_damage(3 << 5) == 20
    assert floor_damage((3 << 5) | LIGHT_FLICKER) == 20  # a light in bits 0-4 beside it changes nothing
    assert floor_damage(1 << 7) == 0  # Boom's secret bit alone: no damage
    assert floor_damage((2 << 5) | (1 << 7)) == 10


def test_hurting_sectors_of_a_built_map() -> None:
    sectors = tuple(Sector(i, 0.0, 128.0, special, 0) for i, special in enumerate((0, SLIME, LIGHT_FLICKER, NUKAGE)))
    m = DoomMap("MAP01", "built", (), (), sectors, ())
    assert hurting_sectors(m) == frozenset({1, 3})


def test_the_beat_falls_on_multiples_of_32_tics() -> None:
    assert floor_beat_between(28, 32)
    assert floor_beat_between(31, 35)
    assert not floor_beat_between(32, 36)  # the beat at 32 belongs to the decision before
    assert not floor_beat_between(36, 40)
    assert floor_beat_between(60, 64)
    assert not floor_beat_between(40, 40)


# --- the situation report ------------------------------------------------------------------------

VARIABLES = {"WEAPON1": 1, "WEAPON2": 1, "WEAPON3": 0, "WEAPON4": 0, "WEAPON5": 0, "WEAPON6": 0, "WEAPON7": 0,
             "AMMO2": 50, "AMMO3": 0, "AMMO5": 0, "AMMO6": 0, "SELECTED_WEAPON": 2, "ATTACK_READY": 1}
SLIME_SECTOR, DRY_SECTOR = 4, 2


def observation(tic: int, damage_total: float, sector: int = SLIME_SECTOR, z: float = -104.0) -> Observation:
    me = ObjectInfo(1, "DoomPlayer", "Self", 0.0, 0.0, z, 0.0, 0.0, 0.0, sector)
    detail = DoomDetail(depth=np.full((240, 320), 100, np.uint8), labels_buffer=np.zeros((240, 320), np.uint8),
                        labels=(), objects=(me,), sector_heights=((DRY_SECTOR, 0.0, 128.0), (SLIME_SECTOR, -104.0, 128.0)),
                        variables={**VARIABLES, "DAMAGE_TAKEN": damage_total}, notifications="")
    return Observation(tic=tic, pose=Pose(0.0, 0.0, 0.0, z), health=100.0 - damage_total, armour=0.0, frame=None,
                       detail=detail)


def report_at(*steps: tuple[int, float], **kw):
    report = DoomSituation(DOOM_LIKE, hurting_sectors=frozenset({SLIME_SECTOR}))
    out = None
    for tic, total in steps:
        out = report.report(observation(tic, total, **kw))
    return out


def test_a_hit_on_the_beat_while_standing_in_slime_is_the_floors() -> None:
    f = report_at((28, 0.0), (32, 10.0))
    assert f.hurting_floor and f.hurt_by_floor
    assert f.to_json()["hurting_floor"] is True and f.to_json()["hurt_by_floor"] is True


def test_a_hit_off_the_beat_in_slime_is_not_the_floors() -> None:
    f = report_at((32, 0.0), (36, 10.0))
    assert f.hurting_floor and not f.hurt_by_floor


def test_no_hit_on_the_beat_is_no_floor_hit() -> None:
    f = report_at((28, 0.0), (32, 0.0))
    assert f.hurting_floor and not f.hurt_by_floor


def test_a_dry_floor_or_one_not_underfoot_does_not_hurt() -> None:
    dry = report_at((28, 0.0), (32, 10.0), sector=DRY_SECTOR, z=0.0)
    assert not dry.hurting_floor and not dry.hurt_by_floor and "hurting_floor" not in dry.to_json()
    airborne = report_at((28, 0.0), (32, 10.0), z=-104.0 + 24.0)  # falling into the pit, not in it yet
    assert not airborne.hurting_floor and not airborne.hurt_by_floor


def test_a_report_that_knows_no_hurting_floor_says_none() -> None:
    report = DoomSituation(DOOM_LIKE)
    report.report(observation(28, 0.0))
    f = report.report(observation(32, 10.0))
    assert not f.hurting_floor and not f.hurt_by_floor


# --- the ledger and the rule ------------------------------------------------------------------------

def unseen_shotgunner(distance_m: float = 14.0) -> Enemy:
    return Enemy(7, "ShotgunGuy", distance_m * M, 0.0, distance_m * M, 0.0, in_view=False, faces_pilot=True,
                 radius=20.0, hitscan=True)


def floor_facts(*, by_floor: bool, tic: int = 100):
    return replace(facts(enemies=[unseen_shotgunner()], damage=10.0, tic=tic), hurting_floor=True, hurt_by_floor=by_floor)


def test_the_ledger_attributes_a_floor_hit_to_the_floor_not_the_nearest_facing_monster() -> None:
    ledger = DamageLedger(DOOM_LIKE)
    hit = ledger.observe(floor_facts(by_floor=True), "EXPLORE")
    assert hit.source == FLOOR and hit.shooter_id is None and hit.distance_m is None
    assert "damaging floor the pilot stood on" in hit.sentence()
    other = DamageLedger(DOOM_LIKE).observe(floor_facts(by_floor=False), "EXPLORE")
    assert other.source == "ShotgunGuy" and other.shooter_id == 7


def test_the_bench_names_a_floor_death_without_a_distance_or_a_view() -> None:
    ledger = DamageLedger(DOOM_LIKE)
    ledger.observe(floor_facts(by_floor=True), "SEARCH")
    death = death_from_summary({"outcome": "died", "death": ledger.death("SEARCH")})
    assert death.cause() == "damaging floor, during SEARCH"


def test_a_floor_hit_sends_no_search_but_a_shot_does() -> None:
    quiet = replace(floor_facts(by_floor=False, tic=104), damage_taken=0.0)  # the next decision, no new hit
    rules = RuleActor(DOOM_LIKE)
    assert Goal.SEARCH not in rules.propose(floor_facts(by_floor=True), frozenset(Goal)).reasons
    assert Goal.SEARCH not in rules.propose(quiet, frozenset(Goal)).reasons, "the floor's hit is no shooter to look for"
    shot = RuleActor(DOOM_LIKE)
    shot.propose(floor_facts(by_floor=False), frozenset(Goal))
    assert Goal.SEARCH in shot.propose(quiet, frozenset(Goal)).reasons
