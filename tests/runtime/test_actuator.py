"""The actuator's footwork and the rule policy's wants, on hand-made facts (unit).

Each behaviour here was kept because it measured better on E1M1 seeds (docs/measurements.md): the
back-pedal, aiming where the enemy will be seen after the pilot's drift, the dodge toward open
ground, and braking only in an engine whose player coasts.
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from vdsg.actors.rules import RuleActor
from vdsg.actuator import BACKPEDAL_WITHIN_M, Actuator, Motion
from vdsg.decision import admit
from vdsg.engines.base import Pose, Units
from vdsg.facts import CLEARANCE_BEARINGS, Arm, Enemy, Facts, Threat
from vdsg.spec import Goal, Weapon
from vdsg.spec.atoms import concrete_atoms

DOOM_LIKE = Units("map unit", 32.0, 35.0, 4, 16.0, 90.0, coasts=True)
STILL_LIKE = replace(DOOM_LIKE, coasts=False)
M = DOOM_LIKE.units_per_metre
PISTOL = Arm(Weapon.PISTOL, 50, rank=1, capacity=200)
KNIFE = Arm(Weapon.KNIFE, None, rank=5, melee_range=1.0 * M)


def facts(*, pose=Pose(0.0, 0.0, 0.0), enemies=(), threats=(), arms=(PISTOL,), clearance=None, tic=100,
          damage=0.0) -> Facts:
    return Facts(tic=tic, pose=pose, health=100.0, armour=0.0, in_hand=arms[0].weapon if arms else None,
                 arms=tuple(arms), weapon_ready=True, enemies=tuple(enemies), pickups=(), threats=tuple(threats),
                 damage_taken=damage, ground_behind=True, keys_held=frozenset(), range_profile=None,
                 clearance=clearance)


def enemy(distance_m: float, bearing_deg: float = 0.0, x: float | None = None, y: float | None = None) -> Enemy:
    import math

    d = distance_m * M
    a = math.radians(bearing_deg)
    return Enemy(1, "DoomImp", d * math.cos(a) if x is None else x, d * math.sin(a) if y is None else y, d,
                 bearing_deg, in_view=True, faces_pilot=True, radius=20.0)


def open_all(room: float = 3.0 * M) -> tuple[float, ...]:
    return tuple(room for _ in CLEARANCE_BEARINGS)


def admission_for(goal: Goal):
    return admit(concrete_atoms(), ())


def test_an_enemy_at_arms_length_is_backed_away_from_while_firing() -> None:
    act = Actuator(DOOM_LIKE)
    f = facts(enemies=[enemy(BACKPEDAL_WITHIN_M - 1.0)], clearance=open_all())
    out = act.act(Goal.ATTACK, f, admission_for(Goal.ATTACK))
    assert out.motion.forward < 0 and out.motion.trigger
    assert "backing off" in out.detail


def test_with_a_wall_behind_it_backs_off_on_the_open_side() -> None:
    walled = list(open_all())
    for bearing in (180.0, -135.0):  # straight back and back-right walled; back-left open
        walled[CLEARANCE_BEARINGS.index(bearing)] = 0.0
    out = Actuator(DOOM_LIKE).act(Goal.ATTACK, facts(enemies=[enemy(1.5)], clearance=tuple(walled)),
                                  admission_for(Goal.ATTACK))
    assert (out.motion.forward, out.motion.strafe) == (-1.0, 1.0), "back and to the left"
    assert "backing off" in out.detail


def test_cornered_with_no_open_ground_away_it_stands_and_fights() -> None:
    cornered = list(open_all())
    for bearing in (90.0, 135.0, 180.0, -135.0, -90.0):
        cornered[CLEARANCE_BEARINGS.index(bearing)] = 0.0
    out = Actuator(DOOM_LIKE).act(Goal.ATTACK, facts(enemies=[enemy(1.5)], clearance=tuple(cornered)),
                                  admission_for(Goal.ATTACK))
    assert out.motion.forward == 0.0 and out.motion.strafe == 0.0
    assert "backing off" not in out.detail


def test_a_far_enemy_is_fought_standing() -> None:
    out = Actuator(DOOM_LIKE).act(Goal.ATTACK, facts(enemies=[enemy(8.0)], clearance=open_all()),
                                  admission_for(Goal.ATTACK))
    assert out.motion.forward == 0.0 and out.motion.strafe == 0.0


def test_the_aim_leads_by_the_pilots_own_drift() -> None:
    act = Actuator(DOOM_LIKE)
    e = enemy(5.0, 0.0, x=5.0 * M, y=0.0)
    act.act(Goal.ATTACK, facts(pose=Pose(0.0, -20.0, 0.0), enemies=[e]), admission_for(Goal.ATTACK))
    # the pilot drifted 20 units north; next decision it will be 20 further, so the enemy (dead
    # ahead now) will be seen to the right: the turn says so
    moving = replace(e, bearing_deg=0.0)
    out = act.act(Goal.ATTACK, facts(pose=Pose(0.0, 0.0, 0.0), enemies=[moving]), admission_for(Goal.ATTACK))
    assert out.motion.turn_deg < 0.0


def test_a_dodge_steps_toward_open_ground_off_the_line() -> None:
    threat = Threat(9, "DoomImpBall", 200.0, 0.0, 10.0, 0.0, away_bearing_deg=90.0)
    cleared = list(open_all())
    cleared[CLEARANCE_BEARINGS.index(90.0)] = 0.0  # a wall on the left
    out = Actuator(DOOM_LIKE).act(Goal.DODGE, facts(threats=[threat], clearance=tuple(cleared)),
                                  admission_for(Goal.DODGE))
    assert out.motion.strafe != 0.0 and "left" not in out.detail.split("stepping")[1].split()[0]
    free = Actuator(DOOM_LIKE).act(Goal.DODGE, facts(threats=[threat], clearance=open_all()),
                                   admission_for(Goal.DODGE))
    assert free.motion.strafe > 0.0  # left, the way the threat's line is left fastest


@pytest.mark.parametrize("units, pushes", [(DOOM_LIKE, True), (STILL_LIKE, False)])
def test_the_brake_pushes_against_drift_only_where_the_player_coasts(units: Units, pushes: bool) -> None:
    act = Actuator(units)
    act._last_pose = Pose(0.0, 0.0, 0.0)
    motion = act._brake(facts(pose=Pose(40.0, 0.0, 0.0)))
    assert (motion.forward < 0.0) is pushes
    assert motion == Motion() or pushes


def test_search_is_wanted_after_a_hit_only_with_a_gun_to_answer() -> None:
    everything = frozenset(Goal)
    gun = RuleActor(DOOM_LIKE)
    gun.propose(facts(tic=100, damage=10.0), everything)
    assert Goal.SEARCH in gun.wanted(facts(tic=104))
    blade = RuleActor(DOOM_LIKE)
    blade.propose(facts(tic=100, damage=10.0, arms=(KNIFE,)), everything)
    assert Goal.SEARCH not in blade.wanted(facts(tic=104, arms=(KNIFE,)))


def test_no_search_toward_a_suspect_the_pilot_has_given_up_on() -> None:
    """Turning to a futile enemy would see it, leave it alone, turn back and be hit again: a loop."""
    everything = frozenset(Goal)
    hidden = replace(enemy(5.0, 120.0), in_view=False)
    actor = RuleActor(DOOM_LIKE)
    actor.propose(facts(tic=100, damage=10.0, enemies=[hidden]), everything)
    assert Goal.SEARCH in actor.wanted(facts(tic=104, enemies=[hidden]))
    actor._futile[hidden.id] = 10_000  # engaged long enough with no shot on target
    assert Goal.SEARCH not in actor.wanted(facts(tic=104, enemies=[hidden]))
