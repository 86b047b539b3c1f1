"""The player's think for one tic: weapon keys, USE, starting an attack, movement (WL_AGENT.C T_Player, T_Attack).

Normal state: weapon change, USE (every tic it is down), a fresh fire press starts the attack,
then movement. Attacking: USE and fresh fire presses are ignored (and forgotten), the player
still moves and turns, then the weapon frames advance.
"""

from __future__ import annotations

from .combat import cmd_fire, t_attack_frames
from .movement import control_movement
from .use import cmd_use
from .world import World

WEAPON_BUTTONS = ("weapon1", "weapon2", "weapon3", "weapon4")


def update_face(world: World) -> None:
    """UpdateFace: only its RndT draws matter here (they keep the random stream exact)."""
    world.facecount += 1
    if world.facecount > world.rnd():
        world.rnd()  # the face frame
        world.facecount = 0


def check_weapon_change(world: World) -> None:
    """Keys 1-4 choose any weapon up to the best one carried; with no ammo only the knife."""
    g = world.game
    if not g.ammo:
        return
    for weapon in range(0, g.bestweapon + 1):
        if world.controls.pressed(WEAPON_BUTTONS[weapon]):
            g.weapon = g.chosenweapon = weapon
            return


def t_player(world: World) -> str | None:
    """One tic of the player; returns what USE did this tic (None when USE was not down)."""
    c = world.controls
    update_face(world)
    used = None
    if not world.player.attacking:
        check_weapon_change(world)
        if c.pressed("use"):
            used = cmd_use(world)
        if c.pressed("attack") and not c.was_held("attack"):
            cmd_fire(world)  # the frames start advancing next tic
        control_movement(world)
        return used
    # T_Attack: a press that began during the attack does not count (it is forgotten)
    for button in ("use", "attack"):
        if c.pressed(button) and not c.was_held(button):
            c.buttons[button] = False
    control_movement(world)
    t_attack_frames(world)
    return used
