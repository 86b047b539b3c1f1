"""The footwork against projectiles and melee-only enemies, on hand-made facts (unit, no engine).

Fireballs: the dodge and the retreat step across an incoming projectile's line, never along it,
and keep firing; the step is aimed from the heading half-way through the decision's turn. Demons:
kept beyond their reach plus half a second of their walk, backed away from on the open side, and
side-stepped (never walked into) when the ground behind is closed. Hitscanners: shot at by two at
once (or by one while hurt), the pilot goes back to where they could not see it, firing. DOOM's facts about its monster
kinds (pace, reach, attack) come from vdsg/doom/bestiary.py through the situation report.
"""

from __future__ import annotations

import math
from dataclasses import replace

from tests.runtime.test_actuator import DOOM_LIKE, M, admission_for, facts, open_all
from vdsg.actors.rules import RuleActor
from vdsg.actuator import ALONG_LINE_DEG, BACKPEDAL_WITHIN_M, MELEE_LEAD_S, Actuator, Motion
from vdsg.cover import CoverMemory
from vdsg.doom.adapter import UNITS, ObjectInfo
from vdsg.doom.bestiary import MELEE_RANGE, monster
from vdsg.doom.situation import _enemy, _threat
from vdsg.engines.base import Pose
from vdsg.facts import CLEARANCE_BEARINGS, Enemy, Threat
from vdsg.spec import Goal

ALONG = math.cos(math.radians(ALONG_LINE_DEG))
DEMON_PACE = monster("Demon").pace(DOOM_LIKE.tics_per_second, fast=False)
DEMON_REACH = MELEE_RANGE + DOOM_LIKE.player_radius


def foe(kind: str, distance_m: float, bearing_deg: float = 0.0, **kinds) -> Enemy:
    d = distance_m * M
    a = math.radians(bearing_deg)
    return Enemy(1, kind, d * math.cos(a), d * math.sin(a), d, bearing_deg, in_view=True, faces_pilot=True,
                 radius=20.0, **kinds)


def demon(distance_m: float, bearing_deg: float = 0.0) -> Enemy:
    return foe("Demon", distance_m, bearing_deg, speed=DEMON_PACE, reach=DEMON_REACH, melee_only=True)


def fireball_from_ahead(distance_m: float = 6.0, miss_side: float = 90.0) -> Threat:
    """A fireball flying straight down the pilot's heading toward it: its line runs 0°/180°."""
    return Threat(9, "DoomImpBall", distance_m * M, 0.0, eta_tics=10.0, miss_distance=0.0,
                  away_bearing_deg=miss_side, speed=10.0, radius=6.0)


def heading_of(m: Motion) -> float:
    return math.degrees(math.atan2(m.strafe, m.forward))


def walled(*bearings: float) -> tuple[float, ...]:
    room = list(open_all())
    for b in bearings:
        room[CLEARANCE_BEARINGS.index(b)] = 0.0
    return tuple(room)


# --- fireballs -------------------------------------------------------------------------------------


def test_the_dodge_steps_straight_across_the_projectiles_line() -> None:
    t = fireball_from_ahead()
    out = Actuator(DOOM_LIKE).act(Goal.DODGE, facts(threats=[t], clearance=open_all()), admission_for(Goal.DODGE))
    assert (out.motion.forward, out.motion.strafe) == (0.0, 1.0)
    assert t.along_line(heading_of(out.motion)) < 1e-9


def test_with_the_across_side_walled_the_dodge_still_never_steps_along_the_line() -> None:
    """The left (its away side) is walled; straight ahead and back would score best of the rest but
    run along the fireball's line (toward it, or away from it with it gaining): a step to the right
    side crosses the line instead."""
    t = fireball_from_ahead()
    out = Actuator(DOOM_LIKE).act(Goal.DODGE, facts(threats=[t], clearance=walled(45.0, 90.0, 135.0)),
                                  admission_for(Goal.DODGE))
    assert out.motion.strafe < 0.0
    assert t.along_line(heading_of(out.motion)) < ALONG


def test_the_retreat_backs_away_across_an_incoming_fireballs_line_not_down_it() -> None:
    """An imp ahead has fired: its fireball comes down the line the pilot would back along."""
    imp = foe("DoomImp", 5.0, 0.0, speed=93.0, reach=DEMON_REACH)
    t = fireball_from_ahead(4.0)
    out = Actuator(DOOM_LIKE).act(Goal.RETREAT, facts(enemies=[imp], threats=[t], clearance=open_all()),
                                  admission_for(Goal.RETREAT))
    assert out.motion.forward < 0.0 and out.motion.strafe != 0.0, "back and to one side"
    assert t.along_line(heading_of(out.motion)) < ALONG
    calm = Actuator(DOOM_LIKE).act(Goal.RETREAT, facts(enemies=[imp], clearance=open_all()), admission_for(Goal.RETREAT))
    assert (calm.motion.forward, calm.motion.strafe) == (-1.0, 0.0), "with nothing in flight, straight back"


def test_the_dodge_keeps_firing_at_the_enemy_it_faces() -> None:
    imp = foe("DoomImp", 8.0, 0.0)
    out = Actuator(DOOM_LIKE).act(Goal.DODGE, facts(enemies=[imp], threats=[fireball_from_ahead()], clearance=open_all()),
                                  admission_for(Goal.DODGE))
    assert out.motion.trigger and out.motion.strafe != 0.0
    aside = foe("DoomImp", 8.0, 40.0)
    out = Actuator(DOOM_LIKE).act(Goal.DODGE, facts(enemies=[aside], threats=[fireball_from_ahead()], clearance=open_all()),
                                  admission_for(Goal.DODGE))
    assert not out.motion.trigger, "not aimed yet: it turns first"


def test_the_step_is_aimed_from_the_heading_half_way_through_the_turn() -> None:
    """Turning 90° left toward an imp while stepping to the world's left (90°): the step is held while
    the heading turns, so it is pressed as 45° left of the heading now, i.e. forward and left."""
    imp = foe("DoomImp", 8.0, 90.0)
    t = fireball_from_ahead()
    out = Actuator(DOOM_LIKE).act(Goal.DODGE, facts(enemies=[imp], threats=[t], clearance=open_all()),
                                  admission_for(Goal.DODGE))
    assert out.motion.turn_deg > 80.0
    assert (out.motion.forward, out.motion.strafe) == (1.0, 1.0)


def test_the_doom_report_gives_a_threat_its_speed_and_radius() -> None:
    ball = ObjectInfo(5, "DoomImpBall", "Explosive", 200.0, 0.0, 32.0, 180.0, -10.0, 0.0, 0)
    t = _threat(ball, Pose(0.0, 0.0, 0.0), UNITS.player_radius)
    assert t is not None and t.speed == 10.0 and t.radius == 6.0
    assert t.along_line(0.0) > 0.99 and t.along_line(90.0) < 1e-6


# --- melee-only enemies ----------------------------------------------------------------------------


def test_a_demon_is_kept_beyond_its_reach_plus_half_a_second_of_its_walk() -> None:
    keep_m = (DEMON_REACH + DEMON_PACE * MELEE_LEAD_S) / M
    assert keep_m > BACKPEDAL_WITHIN_M
    near = (keep_m + BACKPEDAL_WITHIN_M) / 2  # inside the keep-away, outside the back-pedal
    out = Actuator(DOOM_LIKE).act(Goal.ATTACK, facts(enemies=[demon(near)], clearance=open_all()),
                                  admission_for(Goal.ATTACK))
    assert out.motion.forward < 0.0 and out.motion.trigger
    assert "out of the Demon's reach" in out.detail
    imp = foe("DoomImp", near, 0.0, speed=93.0, reach=DEMON_REACH)
    stand = Actuator(DOOM_LIKE).act(Goal.ATTACK, facts(enemies=[imp], clearance=open_all()), admission_for(Goal.ATTACK))
    assert not stand.motion.moving, "an imp as far is fought standing, as before"
    far = Actuator(DOOM_LIKE).act(Goal.ATTACK, facts(enemies=[demon(keep_m + 1.0)], clearance=open_all()),
                                  admission_for(Goal.ATTACK))
    assert not far.motion.moving


def test_a_demon_with_a_wall_behind_the_pilot_is_side_stepped_not_walked_into() -> None:
    out = Actuator(DOOM_LIKE).act(Goal.ATTACK, facts(enemies=[demon(2.0)], clearance=walled(135.0, 180.0, -135.0)),
                                  admission_for(Goal.ATTACK))
    assert out.motion.forward <= 0.0 and out.motion.strafe != 0.0
    assert "out of the Demon's reach" in out.detail


def test_doom_kinds_carry_their_pace_reach_and_attack() -> None:
    def of(name: str, fast: bool = False) -> Enemy:
        o = ObjectInfo(3, name, "Monster", 100.0, 0.0, 0.0, 180.0, 0.0, 0.0, 0)
        return _enemy(o, Pose(0.0, 0.0, 0.0), 100.0, True, None, UNITS, fast)

    d, fast_d = of("Demon"), of("Demon", fast=True)
    assert d.melee_only and not d.hitscan and d.reach == MELEE_RANGE + UNITS.player_radius and d.radius == 30.0
    assert d.speed == 10 * UNITS.tics_per_second / 2 and fast_d.speed == 2 * d.speed
    z = of("Zombieman")
    assert z.hitscan and not z.melee_only and z.reach == 0.0 and of("Zombieman", fast=True).speed == z.speed
    imp = of("DoomImp")
    assert not imp.hitscan and not imp.melee_only and imp.reach > 0.0
    assert replace(imp, speed=0.0).speed == 0.0


# --- hitscanners: cover ----------------------------------------------------------------------------


def zombie(distance_m: float, bearing_deg: float = 0.0, ident: int = 1, in_view: bool = True) -> Enemy:
    return replace(foe("Zombieman", distance_m, bearing_deg, speed=70.0, hitscan=True), id=ident, in_view=in_view)


def test_cover_is_the_last_place_the_shooters_were_hidden_from() -> None:
    memory = CoverMemory(DOOM_LIKE)
    memory.observe(10, Pose(0.0, 0.0, 0.0), [zombie(10.0, 0.0, in_view=False)])  # ahead, in the view, not seen
    memory.observe(14, Pose(0.0, 100.0, 0.0), [zombie(10.0, -170.0, in_view=False)])  # behind: off-screen, not hidden
    memory.observe(18, Pose(0.0, 200.0, 0.0), [zombie(10.0, 0.0)])
    assert memory.cover_from(Pose(0.0, 200.0, 0.0), [zombie(10.0)]) == (0.0, 0.0)
    assert memory.cover_from(Pose(0.0, 200.0, 0.0), [zombie(10.0), zombie(9.0, 5.0, ident=2)]) is None, \
        "the second shooter was never seen hidden"
    memory.observe(18 + int(5 * DOOM_LIKE.tics_per_second), Pose(0.0, 200.0, 0.0), [zombie(10.0)])
    assert memory.cover_from(Pose(0.0, 200.0, 0.0), [zombie(10.0)]) is None, "older than it remembers"


def test_two_hitscanners_facing_the_pilot_send_it_to_cover_with_its_gun_firing() -> None:
    pair = [zombie(8.0, 0.0), zombie(9.0, 4.0, ident=2)]
    f = replace(facts(enemies=pair, clearance=open_all()), cover=(-3.0 * M, 0.0))
    actor = RuleActor(DOOM_LIKE)
    assert Goal.RETREAT in actor.wanted(f) and "to cover" in actor.wanted(f)[Goal.RETREAT]
    assert Goal.RETREAT not in actor.wanted(replace(f, cover=None)), "no cover known: it fights"
    assert Goal.RETREAT not in actor.wanted(replace(f, enemies=(pair[0],))), "one, and unhurt: it fights"
    out = Actuator(DOOM_LIKE).act(Goal.RETREAT, f, admission_for(Goal.RETREAT))
    assert (out.motion.forward, out.motion.strafe) == (-1.0, 0.0) and out.motion.trigger
    assert "to cover" in out.detail
    imps = [replace(e, kind="DoomImp", hitscan=False) for e in pair]
    assert Goal.RETREAT not in actor.wanted(replace(f, enemies=tuple(imps))), "projectiles are stepped across instead"


def test_the_dodge_never_steps_toward_a_demon_at_hand() -> None:
    """A fireball from the right (its away side is straight ahead) with a Demon 2 m ahead: the step
    that leaves the line fastest would walk into the Demon; the dodge goes back and aside instead."""
    t = Threat(9, "DoomImpBall", 6.0 * M, -90.0, eta_tics=10.0, miss_distance=0.0, away_bearing_deg=0.0,
               speed=10.0, radius=6.0)
    out = Actuator(DOOM_LIKE).act(Goal.DODGE, facts(enemies=[demon(2.0)], threats=[t], clearance=open_all()),
                                  admission_for(Goal.DODGE))
    assert out.motion.forward <= 0.0
    alone = Actuator(DOOM_LIKE).act(Goal.DODGE, facts(threats=[t], clearance=open_all()), admission_for(Goal.DODGE))
    assert alone.motion.forward > 0.0, "with nothing at hand, ahead leaves the line fastest"


def test_a_demon_at_hand_is_never_left_alone_as_futile() -> None:
    actor = RuleActor(DOOM_LIKE)
    near, far = demon(2.0), replace(demon(12.0), id=2)
    actor._futile[near.id] = actor._futile[far.id] = 10_000
    assert Goal.ATTACK in actor.wanted(facts(enemies=[near]))
    assert Goal.ATTACK not in actor.wanted(facts(enemies=[far])), "far off, the futile rule still holds"


def test_with_the_fist_up_and_the_pistol_coming_the_demon_is_backed_from_not_walked_into() -> None:
    from vdsg.facts import Arm
    from vdsg.spec import Weapon

    fist = Arm(Weapon.FIST, None, rank=8, melee_range=64.0)
    pistol = Arm(Weapon.PISTOL, 50, rank=6, capacity=200)
    f = replace(facts(enemies=[demon(2.0)], clearance=open_all(), arms=(fist, pistol)), arms=(pistol, fist))
    out = Actuator(DOOM_LIKE).act(Goal.ATTACK, f, admission_for(Goal.ATTACK))
    assert out.motion.select_slot == 2 and out.motion.forward < 0.0


def test_a_demon_closing_in_is_kept_off_while_another_enemy_is_aimed_at() -> None:
    zed = zombie(2.0, 30.0, ident=2)  # nearer: the one aimed at
    out = Actuator(DOOM_LIKE).act(Goal.ATTACK, facts(enemies=[zed, demon(3.5, -10.0)], clearance=open_all()),
                                  admission_for(Goal.ATTACK))
    assert "Demon's reach" in out.detail and out.motion.forward < 0.0
