"""VSWAP walls and sprites through the VGA palette, and --data DIR with a user's own files."""

from __future__ import annotations

import struct
from pathlib import Path

import numpy as np
import pytest

from vdsg.wolf.engine import WolfEngine
from vdsg.wolf.engine.palette import vga_palette
from vdsg.wolf.engine.shipped import GAMEMAPS_NAME, MAPHEAD_NAME
from vdsg.wolf.engine.vswap import decode_sprite, read_vswap
from vdsg.errors import WadError

from .helpers import IDLE

SPRITE_START, SOUND_START, CHUNKS = 106, 106 + 300, 420
WALL_INDEX = 0x25  # a palette index for every texel of wall code 1
DOOR_INDEX = 0x50  # and for the eight door pages
DOORWALL = SPRITE_START - 8


def encode_sprite(left: int, right: int, top: int, bottom: int, colour: int) -> bytes:
    """A sprite page: columns left..right opaque from row top to bottom-1 (one post each)."""
    count = right - left + 1
    header = 4 + 2 * count
    posts_at = header
    pool_at = posts_at + count * 8
    offsets, posts, pool = [], b"", b""
    for k in range(count):
        offsets.append(posts_at + k * 8)
        start = pool_at + len(pool)
        posts += struct.pack("<HhHH", bottom * 2, start - top, top * 2, 0)
        pool += bytes([colour]) * (bottom - top)
    return struct.pack("<HH", left, right) + struct.pack(f"<{count}H", *offsets) + posts + pool


def build_vswap() -> bytes:
    pages: dict[int, bytes] = {0: bytes([WALL_INDEX]) * 4096, 1: bytes([WALL_INDEX + 1]) * 4096}
    for k in range(8):  # door, door frame, elevator door, locked door (light and dark)
        pages[DOORWALL + k] = bytes([DOOR_INDEX + k]) * 4096
    pages[SPRITE_START + 50] = encode_sprite(20, 43, 8, 64, 0x40)  # the standing guard, view 1
    body = b""
    offsets, lengths = [0] * CHUNKS, [0] * CHUNKS
    base = 6 + 6 * CHUNKS
    for index, data in sorted(pages.items()):
        offsets[index] = base + len(body)
        lengths[index] = len(data)
        body += data
    head = struct.pack("<3H", CHUNKS, SPRITE_START, SOUND_START)
    return head + struct.pack(f"<{CHUNKS}I", *offsets) + struct.pack(f"<{CHUNKS}H", *lengths) + body


def test_vswap_pages_decode() -> None:
    vswap = read_vswap(build_vswap())
    assert (vswap.sprite_start, vswap.sound_start) == (SPRITE_START, SOUND_START)
    assert vswap.walls[0].shape == (64, 64) and np.all(vswap.walls[0] == WALL_INDEX)
    assert vswap.walls[2] is None  # an empty page
    indices, opaque = vswap.sprites[50]
    assert opaque[20:44, 8:64].all() and not opaque[:20].any() and not opaque[:, :8].any()
    assert np.all(indices[opaque] == 0x40)


def test_a_corrupt_sprite_is_a_wad_error() -> None:
    with pytest.raises(WadError):
        decode_sprite(struct.pack("<HH", 50, 10))
    with pytest.raises(WadError):
        read_vswap(build_vswap()[:100])


def user_dir(tmp_path: Path) -> Path:
    maps = Path(__file__).resolve().parents[3] / "vdsg" / "wolf" / "engine" / "maps"
    (tmp_path / "maphead.wl6").write_bytes((maps / MAPHEAD_NAME).read_bytes())
    (tmp_path / "GAMEMAPS.WL6").write_bytes((maps / GAMEMAPS_NAME).read_bytes())
    (tmp_path / "VSWAP.WL6").write_bytes(build_vswap())
    return tmp_path


def test_data_dir_plays_with_the_users_graphics(tmp_path: Path) -> None:
    with WolfEngine(data_dir=user_dir(tmp_path)) as engine:
        info = engine.describe()
        assert info["data_source"] == str(tmp_path) and info["graphics"] == "vswap"
        assert info["data_files"] == "WL6"
        obs = engine.reset(0)
        obs = engine.step(IDLE, 8)
    palette = vga_palette()
    walls = [c for c in range(320) if obs.detail.teacher.hit_kind[c] == "wall"]
    colours = {tuple(obs.frame[100, c]) for c in walls}
    frames = {tuple(palette[DOOR_INDEX + 2]), tuple(palette[DOOR_INDEX + 3])}  # the recess sides
    assert tuple(palette[WALL_INDEX + 1]) in colours  # east-west faces use the dark page
    assert colours <= {tuple(palette[WALL_INDEX]), tuple(palette[WALL_INDEX + 1])} | frames
    doors = [c for c in range(320) if obs.detail.teacher.hit_kind[c] == "door"]
    assert doors and {tuple(obs.frame[100, c]) for c in doors} == {tuple(palette[DOOR_INDEX + 1])}
    assert tuple(obs.frame[0, 0]) == tuple(palette[0x1D])  # E1M1's ceiling colour
