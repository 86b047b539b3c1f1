"""One tic of the world in PlayLoop's order (WL_PLAY.C): input, doors, pushwalls, player, actors, pickups.

The renderer's part of a frame that changes the world (grabbing bonus items) runs here every
tic; drawing the picture is render.py's and happens once per engine step.
"""

from __future__ import annotations

from dataclasses import dataclass

from .constants import CONTROL_LIMIT
from .doors import move_doors
from .pickups import bonus_candidates, get_bonus, grab_reach
from .player import t_player
from .pushwalls import move_pwalls
from .thinking import do_actor
from .visibility import current_view, update_visibility
from .world import World


@dataclass(frozen=True)
class TicInput:
    """One tic of input as PollControls would leave it (keyboard style, already scaled by tics=1)."""

    controlx: int = 0  # turn: negative = left (counter-clockwise)
    controly: int = 0  # negative = forward
    strafe: int = 0  # -1 left, +1 right
    run: bool = False
    buttons: frozenset[str] = frozenset()  # attack, use, weapon1..weapon4
    turn_exact: int | None = None  # whole degrees to turn this tic (counter-clockwise), replacing controlx


def poll_controls(world: World, tic_input: TicInput) -> None:
    c = world.controls
    c.held = dict(c.buttons)  # buttonheld = last tic's buttonstate (as modified during that tic)
    c.buttons = {name: True for name in tic_input.buttons}
    c.controlx = max(-CONTROL_LIMIT, min(CONTROL_LIMIT, tic_input.controlx))
    c.controly = max(-CONTROL_LIMIT, min(CONTROL_LIMIT, tic_input.controly))
    c.strafe = tic_input.strafe
    c.run = tic_input.run
    c.turn_exact = tic_input.turn_exact


def grab_bonuses(world: World) -> None:
    """DrawScaleds' pickup pass: bonuses in reach whose tile a ray crossed this tic."""
    candidates = bonus_candidates(world)
    if not candidates:
        return
    view = current_view(world)
    in_reach = [s for s in candidates if grab_reach(world, (view.x, view.y, view.cos, view.sin), s)]
    if not in_reach:
        return
    spotvis = update_visibility(world).spotvis
    for static in in_reach:
        if spotvis[static.tiley * 64 + static.tilex]:
            get_bonus(world, static)


def run_tic(world: World, tic_input: TicInput) -> str | None:
    """Advance the world one tic; returns what USE did (None if USE was not down)."""
    world.tic += 1
    poll_controls(world, tic_input)
    world.madenoise = False
    move_doors(world)
    move_pwalls(world)
    used = t_player(world)
    for ob in world.actors:
        do_actor(world, ob)
    if world.game.playstate is None:
        grab_bonuses(world)
    return used
