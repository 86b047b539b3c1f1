"""What the eye sees this tic: the ray cast's spotvis, and which actors are on screen (WL_DRAW.C DrawScaleds).

The original learns visibility only by rendering. Here the cast runs when a rule needs it (a gun
or knife looks for targets, an enemy shot asks whether it is on screen, a bonus is within grabbing
reach) and once per rendered frame, and is cached for the tic. An actor is visible when its tile,
or a free neighbouring tile, was crossed by a ray and it is not too close; visible actors become
active (they think even in unconnected areas) and get FL_VISABLE.

# SPEC: the original's FL_VISABLE comes from the previous frame's render; here it comes from the
# current tic's cast (tiles and doors as of this tic, actor positions at the moment of the query).
"""

from __future__ import annotations

from .constants import FL_VISABLE, MAPSIZE
from .projection import View, project_actor
from .raycast import Cast, cast_view
from .world import World

_NEIGHBOURS = (-1, 1, -MAPSIZE - 1, -MAPSIZE, -MAPSIZE + 1, MAPSIZE - 1, MAPSIZE, MAPSIZE + 1)


def current_view(world: World) -> View:
    p = world.player
    return View(p.x, p.y, p.angle)


def update_visibility(world: World) -> Cast:
    """The cast for this tic (computed at most once per tic) with actor flags brought up to date."""
    if world.visibility_tic != world.tic or world.cast is None:
        world.cast = cast_view(world, current_view(world))
        world.visibility_tic = world.tic
        world.spotvis = world.cast.spotvis
    mark_visible_actors(world)
    return world.cast


def mark_visible_actors(world: World) -> None:
    spot = world.spotvis
    tilemap = world.tilemap
    view = current_view(world)
    for ob in world.actors:
        i = ob.tiley * MAPSIZE + ob.tilex
        seen = spot[i] or any(0 <= i + d < MAPSIZE * MAPSIZE and spot[i + d] and not tilemap[i + d]
                              for d in _NEIGHBOURS)
        if not seen:
            ob.flags &= ~FL_VISABLE
            continue
        ob.active = True
        ob.transx, ob.transy, viewx, viewheight = project_actor(view, ob.x, ob.y)
        if not viewheight:
            continue  # too close to draw: FL_VISABLE keeps its last value, as in the original
        ob.viewx, ob.viewheight = viewx, viewheight
        ob.flags |= FL_VISABLE
