"""MAPHEAD/GAMEMAPS: RLEW and Carmack round trips, their escapes, and one-line errors for bad files."""

from __future__ import annotations

import struct

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from vdsg.wolf.engine import formats
from vdsg.wolf.engine.formats import (
    FARTAG, NEARTAG, PLANE_WORDS, RLEW_TAG, MapPlanes, carmack_compress, carmack_expand, read_map_file,
    rlew_compress, rlew_expand, write_map_file,
)
from vdsg.wolf.engine.shipped import shipped_levels
from vdsg.errors import MapFormatError

TRICKY = st.sampled_from([0, 1, 2, 0xA700, 0xA701, 0xA7FF, 0xA800, 0xA8FF, 0xA712, RLEW_TAG, 0xFFFF, 107, 108])
WORDS = st.lists(st.one_of(TRICKY, st.integers(0, 0xFFFF)), min_size=1, max_size=600)


def _repetitive(words: list[int], stretch: int) -> list[int]:
    return [words[i // stretch] for i in range(len(words) * stretch)]


@settings(max_examples=150, deadline=None)
@given(WORDS, st.integers(1, 6))
def test_carmack_round_trip(words: list[int], stretch: int) -> None:
    data = _repetitive(words, stretch)
    assert carmack_expand(carmack_compress(data), 2 * len(data)) == data


@settings(max_examples=150, deadline=None)
@given(WORDS, st.integers(1, 6))
def test_rlew_round_trip(words: list[int], stretch: int) -> None:
    data = _repetitive(words, stretch)
    assert rlew_expand(rlew_compress(data, RLEW_TAG), len(data), RLEW_TAG) == data


def test_carmack_escapes_words_whose_high_byte_is_a_tag() -> None:
    # a literal 0xA7xx / 0xA8xx is written as (count 0, tag, low byte): three bytes
    assert carmack_compress([0xA712]) == bytes((0x00, NEARTAG, 0x12))
    assert carmack_compress([0xA8FF]) == bytes((0x00, FARTAG, 0xFF))
    assert carmack_expand(bytes((0x00, NEARTAG, 0x34)), 2) == [0xA734]
    assert carmack_expand(bytes((0x00, FARTAG, 0x00)), 2) == [0xA800]


def test_carmack_near_far_and_overlapping_copies_decode_as_the_original() -> None:
    # literal 5, literal 6, near copy of 4 words from 2 back (overlapping: 5 6 5 6), far copy of
    # 3 words from absolute word 1
    stream = struct.pack("<HH", 5, 6) + bytes((4, NEARTAG, 2)) + bytes((3, FARTAG)) + struct.pack("<H", 1)
    assert carmack_expand(stream, 2 * 9) == [5, 6, 5, 6, 5, 6, 6, 5, 6]


def test_carmack_writer_uses_copies_for_repeated_data() -> None:
    data = [1, 2, 3, 4] * 100
    packed = carmack_compress(data)
    assert len(packed) < len(data)  # far smaller than 2 bytes a word
    assert carmack_expand(packed, 2 * len(data)) == data


def test_rlew_encodes_the_tag_itself_as_a_run() -> None:
    assert rlew_compress([RLEW_TAG], RLEW_TAG) == [RLEW_TAG, 1, RLEW_TAG]
    assert rlew_compress([7, 7, 7, 7, 7], RLEW_TAG) == [RLEW_TAG, 5, 7]
    assert rlew_compress([7, 7, 7], RLEW_TAG) == [7, 7, 7]


@pytest.mark.parametrize("stream, message", [
    (bytes((5, NEARTAG, 9)), "outside"),  # near copy from before the start
    (bytes((5, FARTAG)) + struct.pack("<H", 3), "outside"),  # far copy from beyond the output
    (bytes((0x00, NEARTAG)), "cut short"),
    (struct.pack("<H", 1), "ends before"),
])
def test_corrupt_carmack_streams_raise(stream: bytes, message: str) -> None:
    with pytest.raises(MapFormatError, match=message):
        carmack_expand(stream, 20)


def test_write_then_read_is_bit_exact() -> None:
    levels = shipped_levels()
    maphead, gamemaps = write_map_file(levels)
    back = read_map_file(maphead, gamemaps)
    assert back.slots == [0, 1, 2]
    for slot, level in enumerate(levels):
        assert back.load(slot) == level
        assert back.name(slot) == level.name
    assert write_map_file([back.load(s) for s in back.slots]) == (maphead, gamemaps)


def test_map_with_every_word_value_round_trips() -> None:
    plane = tuple(i * 16 % 65536 for i in range(PLANE_WORDS))
    other = tuple((0xA700 + i) % 65536 for i in range(PLANE_WORDS))
    level = MapPlanes("all words", plane, other, tuple(reversed(plane)))
    maphead, gamemaps = write_map_file([level])
    assert read_map_file(maphead, gamemaps).load(0) == level


def _files() -> tuple[bytes, bytes]:
    return write_map_file(shipped_levels()[:1])


def test_truncated_maphead_raises() -> None:
    maphead, gamemaps = _files()
    with pytest.raises(MapFormatError, match="maphead is truncated"):
        read_map_file(maphead[:100], gamemaps)


def test_truncated_gamemaps_raises() -> None:
    maphead, gamemaps = _files()
    with pytest.raises(MapFormatError, match="outside the gamemaps file"):
        read_map_file(maphead, gamemaps[: len(gamemaps) - 10])
    # the header survives but a plane is cut
    header = struct.unpack_from("<i", maphead, 2)[0]
    cut = gamemaps[:20] + bytes(header - 20) + gamemaps[header:]
    with pytest.raises(MapFormatError):
        read_map_file(maphead, cut).load(0)


def test_corrupt_plane_data_raises() -> None:
    maphead, gamemaps = _files()
    data = bytearray(gamemaps)
    start = len(formats.GAMEMAPS_SIGNATURE)
    data[start + 2:start + 40] = bytes((0xFF, FARTAG)) * 19  # far copies pointing past the output
    with pytest.raises(MapFormatError):
        read_map_file(maphead, bytes(data)).load(0)


def test_a_level_not_64_by_64_is_refused() -> None:
    maphead, gamemaps = _files()
    offset = struct.unpack_from("<i", maphead, 2)[0]
    data = bytearray(gamemaps)
    struct.pack_into("<H", data, offset + 18, 32)
    with pytest.raises(MapFormatError, match="not 64x64"):
        read_map_file(maphead, bytes(data))


def test_error_messages_are_one_line() -> None:
    with pytest.raises(MapFormatError) as info:
        read_map_file(b"\x00" * 10, b"")
    assert "\n" not in str(info.value)
