"""VSWAP.WLx: wall pages and sprite shapes of a user's own game data (ID_PM.C, WL_SCALE.C posts).

Header: u16 chunks, u16 first sprite page, u16 first sound page; u32 offsets; u16 lengths. Wall
pages are 64x64 palette indices stored column by column. A sprite page is u16 leftpix, rightpix,
then one u16 offset per column; each column is a list of posts (end*2, base, start*2) ending with
a 0 word, and rows start..end-1 take the byte at base + row. Values are read from the header,
never assumed.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

import numpy as np

from vdsg.errors import WadError

PAGE_SIDE = 64


@dataclass(frozen=True)
class Vswap:
    sprite_start: int
    sound_start: int
    walls: tuple[np.ndarray | None, ...]  # (64, 64) uint8 indexed [column, row], or None for an empty page
    sprites: tuple[tuple[np.ndarray, np.ndarray] | None, ...]  # (indices, opaque) each [column, row]


def _page(data: bytes, offsets: tuple[int, ...], lengths: tuple[int, ...], i: int) -> bytes | None:
    start, length = offsets[i], lengths[i]
    if start == 0 or length == 0:
        return None
    if start + length > len(data):
        raise WadError(f"vswap page {i} lies outside the file (truncated?)")
    return data[start:start + length]


def decode_sprite(page: bytes) -> tuple[np.ndarray, np.ndarray]:
    """A sprite page to (palette indices, opaque mask), both (64, 64) indexed [column, row]."""
    indices = np.zeros((PAGE_SIDE, PAGE_SIDE), dtype=np.uint8)
    opaque = np.zeros((PAGE_SIDE, PAGE_SIDE), dtype=bool)
    try:
        left, right = struct.unpack_from("<HH", page)
        if not 0 <= left <= right < PAGE_SIDE:
            raise WadError("vswap sprite has a bad column range")
        column_offsets = struct.unpack_from(f"<{right - left + 1}H", page, 4)
        for column, post in zip(range(left, right + 1), column_offsets):
            while True:
                end2 = struct.unpack_from("<H", page, post)[0]
                if end2 == 0:
                    break
                base, start2 = struct.unpack_from("<HH", page, post + 2)
                for row in range(start2 // 2, min(end2 // 2, PAGE_SIDE)):
                    indices[column, row] = page[base + row]
                    opaque[column, row] = True
                post += 6
    except (struct.error, IndexError) as exc:
        raise WadError(f"vswap sprite is corrupt ({exc})") from None
    return indices, opaque


def read_vswap(data: bytes) -> Vswap:
    if len(data) < 6:
        raise WadError("vswap is truncated")
    chunks, sprite_start, sound_start = struct.unpack_from("<3H", data)
    if not 0 < sprite_start <= sound_start <= chunks or len(data) < 6 + 6 * chunks:
        raise WadError("vswap header is inconsistent or truncated")
    offsets = struct.unpack_from(f"<{chunks}I", data, 6)
    lengths = struct.unpack_from(f"<{chunks}H", data, 6 + 4 * chunks)
    walls = []
    for i in range(sprite_start):
        page = _page(data, offsets, lengths, i)
        if page is None or len(page) < PAGE_SIDE * PAGE_SIDE:
            walls.append(None)
        else:
            walls.append(np.frombuffer(page[:4096], dtype=np.uint8).reshape(PAGE_SIDE, PAGE_SIDE).copy())
    sprites = []
    for i in range(sprite_start, sound_start):
        page = _page(data, offsets, lengths, i)
        sprites.append(None if page is None else decode_sprite(page))
    return Vswap(sprite_start, sound_start, tuple(walls), tuple(sprites))
