"""The 320x200 view window, drawn from one ray cast: walls, doors, sprites, and the per-column teacher.

Walls and doors are one tile high, centred on the horizon (row 100), 2 * ((heightnumerator /
(distance >> 8)) >> 3) pixels tall for a perpendicular distance (projection.py), textured with
one 64-texel column each. Sprites (visible actors, statics in rays' tiles) are drawn far to near,
each column hidden where the wall there is as near or nearer (wallheight >= sprite height), as
WL_DRAW.C does. The teacher records, per column, what the ray hit and its distance, and which
sprite shows in that column when one covers it in front of the wall.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .constants import ACTORSIZE, DIR_ANGLE, FL_SHOOTABLE, MAPSIZE, MINDIST, STATICSIZE
from .fixed import c_div
from .projection import (
    CENTERX, HEIGHTNUMERATOR, HORIZON, MAXSCALE, VIEW_HEIGHT, VIEW_WIDTH, View, project_actor,
)
from .raycast import KIND_DOOR, KIND_NAMES, Cast
from .statinfo import PICKUP_CLASS, STATIC_TYPES
from .textures import CEILING_TEXEL, COLUMN_ENTRIES, FLOOR_TEXEL, Textures, unpack_rgb
from .visibility import current_view, update_visibility
from .world import WorldActor, Static, World

ROWS = np.arange(VIEW_HEIGHT, dtype=np.int64)[:, None]


@dataclass(frozen=True, eq=False)  # holds numpy arrays: compare fields, not objects
class ColumnTeacher:
    """Per column of the frame (index 0 = left edge), from the renderer itself.

    hit_kind: "wall" | "door" | "elevator" | "pushwall" (what the ray hit first); hit_distance:
    perpendicular distance from the eye in tiles (float32); hit_tile_x/hit_tile_y: that tile in
    map-grid indices (column, row; row grows south); sprite_id: uid of the actor or static drawn
    in front of the wall in that column (-1 none); sprite_kind: its kind (enemy kind, "corpse",
    pickup class, "decoration" or "obstacle"; None where no sprite); sprite_distance: its forward
    distance from the eye in tiles (nan where none).
    """

    hit_kind: tuple[str, ...]
    hit_distance: np.ndarray
    hit_tile_x: np.ndarray
    hit_tile_y: np.ndarray
    sprite_id: np.ndarray
    sprite_kind: tuple[str | None, ...]
    sprite_distance: np.ndarray


@dataclass(frozen=True, eq=False)  # holds numpy arrays: compare fields, not objects
class Frame:
    image: np.ndarray  # (200, 320, 3) uint8
    teacher: ColumnTeacher
    drawn: frozenset[int]  # uids of actors and statics drawn this frame


def wall_heights(cast: Cast) -> np.ndarray:
    """wallheight[] per column (raw: 8 units per pixel of half-height), from the perpendicular distance."""
    nx = np.maximum((np.minimum(cast.distance, 1e6) * 65536).astype(np.int64), MINDIST)
    return HEIGHTNUMERATOR // (nx >> 8)


def _pages(world: World, cast: Cast, textures: Textures) -> np.ndarray:
    doors = cast.kind == KIND_DOOR
    number = np.where(doors, cast.code, 0)
    locks = np.array([d.lock for d in world.doors] + [0])[np.minimum(number, len(world.doors))]
    vertical = np.array([d.vertical for d in world.doors] + [False])[np.minimum(number, len(world.doors))]
    page = np.where(cast.door_frame, textures.frame_page(cast.x_face), textures.wall_page(cast.code, cast.x_face))
    return np.where(doors, textures.door_page(locks, vertical), page)


def _scaler_table() -> np.ndarray:
    """SCALER[h][p]: the texel (0..63) a compiled scaler of half-height h draws at pixel p of its
    2h pixels (texel s covers pixels floor(s*2h/64) .. floor((s+1)*2h/64) - 1, as BuildCompScale)."""
    table = np.zeros((MAXSCALE + 1, 2 * MAXSCALE + 2), np.int64)
    for half in range(1, MAXSCALE + 1):
        size = 2 * half
        for s in range(64):
            table[half, (s * size) // 64:((s + 1) * size) // 64] = s
    return table


SCALER = _scaler_table()


def _wall_texel_table() -> np.ndarray:
    """WALL_TEXEL[h][row]: texel of a wall of half-height h at screen row, or ceiling/floor."""
    table = np.where(ROWS[:, 0] < HORIZON, CEILING_TEXEL, FLOOR_TEXEL)[None, :].repeat(MAXSCALE + 1, 0)
    for half in range(1, MAXSCALE + 1):
        top = HORIZON - half
        r0, r1 = max(top, 0), min(HORIZON + half, VIEW_HEIGHT)
        table[half, r0:r1] = SCALER[half, r0 - top:r1 - top]
    return table.astype(np.int32)


WALL_TEXEL_T = np.ascontiguousarray(_wall_texel_table().T)  # [row, half-height]


def _draw_walls(world: World, cast: Cast, textures: Textures, heights: np.ndarray, atlas: np.ndarray) -> np.ndarray:
    """The frame with walls, ceiling and floor, gathered from the atlas (only the rows walls reach)."""
    half = np.minimum(heights >> 3, MAXSCALE)
    base = ((_pages(world, cast, textures) * 64 + cast.texture_column) * COLUMN_ENTRIES).astype(np.int32)
    reach = int(half.max())
    r0, r1 = max(HORIZON - reach, 0), min(HORIZON + reach, VIEW_HEIGHT)
    canvas = np.empty((VIEW_HEIGHT, VIEW_WIDTH), atlas.dtype)
    canvas[:r0] = atlas[CEILING_TEXEL]  # texel 64 of page 0, column 0 is the ceiling colour
    canvas[r1:] = atlas[FLOOR_TEXEL]
    canvas[r0:r1] = atlas.take(base[None, :] + WALL_TEXEL_T[r0:r1, half])
    return canvas


def _rotation(actor: WorldActor, view: View, viewx: int) -> int:
    """CalcRotate: which of the eight views faces the eye (two-view pain frames: 0 or 4)."""
    if not actor.state.rotate:
        return 0
    viewangle = view.angle + c_div(CENTERX - viewx, 8)
    angle = (viewangle - 180 - DIR_ANGLE[actor.dir] + 22) % 360
    return 4 * (angle // 180) if actor.state.rotate == 2 else angle // 45


def _sprite_kind(item: WorldActor | Static) -> str:
    if isinstance(item, WorldActor):
        return item.kind if item.flags & FL_SHOOTABLE or item.state.phase not in ("dying", "dead") else "corpse"
    kind = STATIC_TYPES[item.type]
    return PICKUP_CLASS[kind.item] if kind.item else kind.category


def _collect_sprites(world: World, view: View, spotvis: np.ndarray, textures: Textures) -> list[tuple]:
    """(height, viewx, uid, kind, distance, image, mask) for every sprite to draw."""
    sprites = []
    for static in world.statics:
        if static.taken or not spotvis[static.tiley * MAPSIZE + static.tilex]:
            continue
        nx, _, viewx, height = project_actor(view, (static.tilex << 16) + 0x8000, (static.tiley << 16) + 0x8000,
                                             STATICSIZE)
        if height:
            image, mask = textures.static_image(static)
            sprites.append((height, viewx, static.uid, _sprite_kind(static), (nx + STATICSIZE) / 65536, image, mask))
    for actor in world.actors:
        if not actor.active or not actor.viewheight or not _seen(actor, spotvis, world):
            continue
        image, mask = textures.actor_image(actor, _rotation(actor, view, actor.viewx))
        sprites.append((actor.viewheight, actor.viewx, actor.uid, _sprite_kind(actor),
                        (actor.transx + ACTORSIZE) / 65536, image, mask))
    sprites.sort(key=lambda s: s[0])  # far (small) first: painter's order
    return sprites


def _seen(actor: WorldActor, spotvis: np.ndarray, world: World) -> bool:
    i = actor.tiley * MAPSIZE + actor.tilex
    if spotvis[i]:
        return True
    for d in (-1, 1, -MAPSIZE - 1, -MAPSIZE, -MAPSIZE + 1, MAPSIZE - 1, MAPSIZE, MAPSIZE + 1):
        if 0 <= i + d < MAPSIZE * MAPSIZE and spotvis[i + d] and not world.tilemap[i + d]:
            return True
    return False


def _draw_sprite(canvas: np.ndarray, sprite: tuple, heights: np.ndarray, teacher: dict) -> bool:
    height, viewx, uid, kind, distance, image, mask = sprite
    scale = min(height >> 3, MAXSCALE)
    if scale <= 0:
        return False
    x0, top = viewx - scale, HORIZON - scale
    c0, c1 = max(x0, 0), min(x0 + 2 * scale, VIEW_WIDTH)
    r0, r1 = max(top, 0), min(HORIZON + scale, VIEW_HEIGHT)
    if c0 >= c1:
        return False
    shown = heights[c0:c1] < height
    if not shown.any():
        return False
    u = SCALER[scale, c0 - x0:c1 - x0]
    v = SCALER[scale, r0 - top:r1 - top]
    opaque = mask[u[:, None], v[None, :]].T & shown[None, :]
    np.copyto(canvas[r0:r1, c0:c1], image[u[:, None], v[None, :]].T, where=opaque)
    covered = np.nonzero(opaque.any(axis=0))[0] + c0
    teacher["id"][covered] = uid
    teacher["distance"][covered] = distance
    for c in covered.tolist():
        teacher["kind"][c] = kind
    return len(covered) > 0


def render(world: World, textures: Textures, atlas: np.ndarray) -> Frame:
    """Draw the view window for the world as it is now (refreshing visibility first); `atlas` is
    textures.atlas(ceiling, floor)."""
    cast = update_visibility(world)
    view = current_view(world)
    heights = wall_heights(cast)
    canvas = _draw_walls(world, cast, textures, heights, atlas)
    teacher = {"id": np.full(VIEW_WIDTH, -1, np.int64), "distance": np.full(VIEW_WIDTH, np.nan, np.float32),
               "kind": [None] * VIEW_WIDTH}
    drawn = set()
    for sprite in _collect_sprites(world, view, cast.spotvis, textures):
        if _draw_sprite(canvas, sprite, heights, teacher):
            drawn.add(sprite[2])
    image = unpack_rgb(canvas)
    tiles = np.maximum(cast.tile, 0)
    column_teacher = ColumnTeacher(
        hit_kind=tuple(KIND_NAMES[k] for k in cast.kind.tolist()),
        hit_distance=cast.distance.astype(np.float32),
        hit_tile_x=(tiles % MAPSIZE).astype(np.int16),
        hit_tile_y=(tiles // MAPSIZE).astype(np.int16),
        sprite_id=teacher["id"],
        sprite_kind=tuple(teacher["kind"]),
        sprite_distance=teacher["distance"],
    )
    return Frame(image, column_teacher, frozenset(drawn))


__all__ = ["ColumnTeacher", "Frame", "render", "wall_heights"]
