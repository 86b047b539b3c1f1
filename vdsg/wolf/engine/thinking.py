"""DoActor: one tic of one actor's state machine and its mark in actorat (WL_PLAY.C).

An inactive actor in an unconnected area does nothing. Otherwise its actorat mark is lifted, a
timed state counts down (expired states run their end action and advance; a zero-length next
state thinks at once), the current state's think runs, and the actor marks its (destination)
tile again; a corpse (FL_NONMARK) marks only a free tile.
"""

from __future__ import annotations

from .actors import THINKS
from .combat import death_scream, t_bite, t_shoot
from .constants import FL_NEVERMARK, FL_NONMARK
from .doors import is_area_connected
from .world import WorldActor, World

ACTIONS = {"T_Shoot": t_shoot, "T_Bite": t_bite, "A_DeathScream": death_scream}


def _think(world: World, ob: WorldActor) -> None:
    name = ob.state.think
    if name:
        THINKS[name](world, ob)


def _mark(world: World, ob: WorldActor) -> None:
    if ob.flags & FL_NEVERMARK:
        return
    i = ob.tiley * 64 + ob.tilex
    if ob.flags & FL_NONMARK and world.actorat[i]:
        return
    world.actorat[i] = ob


def do_actor(world: World, ob: WorldActor) -> None:
    if not ob.active and not is_area_connected(world, ob.areanumber):
        return
    if not ob.flags & (FL_NONMARK | FL_NEVERMARK):
        world.actorat[ob.tiley * 64 + ob.tilex] = 0
    if ob.ticcount:
        ob.ticcount -= 1
        while ob.ticcount <= 0:
            action = ob.state.action
            if action:
                ACTIONS[action](world, ob)
            ob.state = ob.states[ob.state.next]
            if not ob.state.tics:
                ob.ticcount = 0
                break
            ob.ticcount += ob.state.tics
    _think(world, ob)
    _mark(world, ob)
