"""The texture set a renderer draws from: VSWAP pages through the VGA palette, or the generated art.

Wall pages follow SetupWalls: code c uses page 2(c-1) on faces along x (north/south, "light") and
2(c-1)+1 on faces along y (east/west, "dark"). Door pages start at DOORWALL = first sprite page - 8:
+0/+1 normal door, +2/+3 door frame, +4/+5 elevator door, +6/+7 locked door. Pages are RGB, column-major like
VSWAP (texel column*64 + row); `atlas` appends the ceiling and floor colour to every texture
column (66 entries a column) so the renderer draws a whole frame with one gather. Images are
packed RGB uint32 arrays (R | G<<8 | B<<16), sprites (64, 64) indexed [column, row] with opaque masks.
"""

from __future__ import annotations

from functools import lru_cache

import numpy as np

from .artwork import actor_sprite, door_image, static_sprite, wall_image
from .constants import LOCK_ELEVATOR, LOCK_NONE, MAX_WALL_CODE
from .palette import vga_palette
from .statinfo import PICKUP_CLASS, STATIC_TYPES
from .vswap import Vswap
from .world import WorldActor, Static

GENERATED_DOORWALL = 2 * MAX_WALL_CODE  # 126: door pages follow the 63 wall codes' pairs
SPRITE_STAT_0 = 2


COLUMN_ENTRIES = 66  # 64 texels, then the ceiling colour (64) and the floor colour (65)
CEILING_TEXEL, FLOOR_TEXEL = 64, 65


def pack_rgb(rgb: np.ndarray) -> np.ndarray:
    """(..., 3) uint8 -> (...) uint32 packed R | G << 8 | B << 16 (gathers of 4-byte items are fast)."""
    rgb = np.asarray(rgb, dtype=np.uint32)
    return rgb[..., 0] | (rgb[..., 1] << 8) | (rgb[..., 2] << 16)


def unpack_rgb(packed: np.ndarray) -> np.ndarray:
    """(H, W) packed uint32 -> (H, W, 3) uint8, contiguous."""
    out = np.empty(packed.shape + (3,), np.uint8)
    channels = packed.view(np.uint8).reshape(packed.shape + (4,))
    for k in range(3):  # one plane at a time: long inner loops, far faster than a 3-byte strided copy
        out[..., k] = channels[..., k]
    return out


class Textures:
    """Wall/door pages and sprite images, from VSWAP data or generated."""

    def __init__(self, vswap: Vswap | None = None) -> None:
        self.vswap = vswap
        if vswap is None:
            self.doorwall = GENERATED_DOORWALL
            pages = [wall_image(code, dark) for code in range(1, MAX_WALL_CODE + 1) for dark in (False, True)]
            for kind in ("door", "door_frame", "elevator_door", "locked_door"):
                pages += [door_image(kind, False), door_image(kind, True)]
            self.pages = np.stack([p.reshape(64, 64, 3) for p in pages])
        else:
            palette = vga_palette()
            self.doorwall = vswap.sprite_start - 8
            blank = np.zeros((64, 64), np.uint8)
            self.pages = np.stack([palette[page if page is not None else blank] for page in vswap.walls])
            self._palette = pack_rgb(palette)
        self._sprites: dict[int, tuple[np.ndarray, np.ndarray]] = {}

    def atlas(self, ceiling: tuple[int, int, int], floor: tuple[int, int, int]) -> np.ndarray:
        """Flat RGB atlas: page p, column c, entry e at (p*64 + c)*66 + e (e 64 ceiling, 65 floor)."""
        n = len(self.pages)
        columns = np.empty((n, 64, COLUMN_ENTRIES, 3), np.uint8)
        columns[:, :, :64] = self.pages
        columns[:, :, CEILING_TEXEL] = ceiling
        columns[:, :, FLOOR_TEXEL] = floor
        return pack_rgb(columns).reshape(-1)

    # --- walls and doors ---------------------------------------------------------------------------

    def wall_page(self, code: np.ndarray, x_face: np.ndarray) -> np.ndarray:
        """Page per column for wall codes; x-crossing faces (east/west walls) use the dark page."""
        page = 2 * (np.maximum(code, 1) - 1) + x_face
        return np.minimum(page, len(self.pages) - 1)

    def door_page(self, lock: np.ndarray, vertical: np.ndarray) -> np.ndarray:
        offset = np.where(lock == LOCK_NONE, 0, np.where(lock == LOCK_ELEVATOR, 4, 6))
        return np.minimum(self.doorwall + offset + vertical, len(self.pages) - 1)

    def frame_page(self, x_face: np.ndarray) -> np.ndarray:
        return np.minimum(self.doorwall + 2 + x_face, len(self.pages) - 1)

    # --- sprites ------------------------------------------------------------------------------------

    def actor_image(self, actor: WorldActor, rotation: int) -> tuple[np.ndarray, np.ndarray]:
        if self.vswap is not None:
            found = self._vswap_sprite(actor.state.shape + rotation)
            if found is not None:
                return found
        return _generated_actor(actor.kind, actor.state.phase)

    def static_image(self, static: Static) -> tuple[np.ndarray, np.ndarray]:
        if self.vswap is not None:
            shape = SPRITE_STAT_0 + (26 if STATIC_TYPES[static.type].item == "small_ammo" else static.type)
            found = self._vswap_sprite(shape)
            if found is not None:
                return found
        return _generated_static(static.type)

    def _vswap_sprite(self, shape: int) -> tuple[np.ndarray, np.ndarray] | None:
        if self.vswap is None or not 0 <= shape < len(self.vswap.sprites) or self.vswap.sprites[shape] is None:
            return None
        if shape not in self._sprites:
            indices, opaque = self.vswap.sprites[shape]
            self._sprites[shape] = (self._palette[indices], opaque)
        return self._sprites[shape]


@lru_cache(maxsize=None)
def _generated_actor(kind: str, phase: str) -> tuple[np.ndarray, np.ndarray]:
    rgb, mask = actor_sprite(kind, phase)
    return pack_rgb(rgb), mask


@lru_cache(maxsize=None)
def _generated_static(type_index: int) -> tuple[np.ndarray, np.ndarray]:
    kind = STATIC_TYPES[type_index]
    rgb, mask = static_sprite(kind.category, PICKUP_CLASS.get(kind.item) if kind.item else None)
    return pack_rgb(rgb), mask
