"""MAPHEAD / GAMEMAPS, read and written: RLEW and Carmack (de)compression (ID_CA.C, ModdingWiki).

Reading follows CA_CacheMap of the "CARMACIZED" v1.1+ data (WL1, WL3 and WL6 share the layout):
a plane is a u16 Carmack-expanded byte length, then Carmack data whose expansion is a u16 RLEW
length followed by RLEW data expanding to 64*64 words. Writing produces the same layout; the
Carmack writer emits literal words (escaping those whose high byte is a tag) and near/far copies
whose source it has just matched word for word, so every file it writes reads back exactly.
Anything malformed raises MapFormatError with a one-line message.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass

from vdsg.errors import MapFormatError

from .constants import MAPSIZE

RLEW_TAG = 0xABCD
NEARTAG = 0xA7
FARTAG = 0xA8
PLANE_WORDS = MAPSIZE * MAPSIZE
NUM_HEADER_SLOTS = 100
MAP_HEADER_SIZE = 38  # i32 planestart[3], u16 planelength[3], u16 width, height, char name[16]
MAPHEAD_MIN_SIZE = 2 + 4 * NUM_HEADER_SLOTS
GAMEMAPS_SIGNATURE = b"TED5v1.0"
MATCH_CANDIDATES = 48  # earlier positions the Carmack writer tries per word (bounds its run time)


@dataclass(frozen=True)
class MapPlanes:
    """One level as stored: its name and its three 64x64 planes (row-major, index y*64 + x)."""

    name: str
    plane0: tuple[int, ...]
    plane1: tuple[int, ...]
    plane2: tuple[int, ...] = (0,) * PLANE_WORDS

    def __post_init__(self) -> None:
        for plane in (self.plane0, self.plane1, self.plane2):
            if len(plane) != PLANE_WORDS:
                raise MapFormatError(f"map `{self.name}` plane has {len(plane)} words, not {PLANE_WORDS}")


# --- RLEW ------------------------------------------------------------------------------------------


def rlew_expand(words: list[int] | tuple[int, ...], out_words: int, tag: int, start: int = 0) -> list[int]:
    """Expand RLEW words from `start` until `out_words` words are produced."""
    out: list[int] = []
    i = start
    n = len(words)
    while len(out) < out_words:
        if i >= n:
            raise MapFormatError("rlew data ends before the plane is complete")
        w = words[i]
        i += 1
        if w == tag:
            if i + 1 >= n:
                raise MapFormatError("rlew run is cut short")
            count, value = words[i], words[i + 1]
            i += 2
            if len(out) + count > out_words:
                raise MapFormatError("rlew run overflows the plane")
            out.extend([value] * count)
        else:
            out.append(w)
    return out


def rlew_compress(words: list[int] | tuple[int, ...], tag: int) -> list[int]:
    """RLEW: runs longer than three words, and every word equal to the tag, become (tag, count, value)."""
    out: list[int] = []
    i, n = 0, len(words)
    while i < n:
        value = words[i]
        run = 1
        while i + run < n and words[i + run] == value and run < 0xFFFF:
            run += 1
        if run > 3 or value == tag:
            out.extend((tag, run, value))
        else:
            out.extend([value] * run)
        i += run
    return out


# --- Carmack -----------------------------------------------------------------------------------------


def carmack_expand(data: bytes, expanded_bytes: int) -> list[int]:
    """CAL_CarmackExpand: words out until `expanded_bytes`/2 words; copies may overlap."""
    if expanded_bytes % 2 or expanded_bytes <= 0:
        raise MapFormatError(f"carmack expanded length {expanded_bytes} is not a positive even number")
    total = expanded_bytes // 2
    out: list[int] = []
    pos, n = 0, len(data)
    while len(out) < total:
        if pos + 2 > n:
            raise MapFormatError("carmack data ends before the plane is complete")
        low, high = data[pos], data[pos + 1]
        pos += 2
        if high in (NEARTAG, FARTAG):
            count = low
            if count == 0:  # escaped literal: tag high byte, next byte low
                if pos >= n:
                    raise MapFormatError("carmack escape is cut short")
                out.append((high << 8) | data[pos])
                pos += 1
                continue
            if high == NEARTAG:
                if pos >= n:
                    raise MapFormatError("carmack near copy is cut short")
                source = len(out) - data[pos]
                pos += 1
            else:
                if pos + 2 > n:
                    raise MapFormatError("carmack far copy is cut short")
                source = data[pos] | (data[pos + 1] << 8)
                pos += 2
            if source < 0 or source >= len(out) or len(out) + count > total:
                raise MapFormatError("carmack copy points outside the data")
            for k in range(count):
                out.append(out[source + k])
        else:
            out.append(low | (high << 8))
    return out


def _literal(word: int) -> bytes:
    high = word >> 8
    if high in (NEARTAG, FARTAG):
        return bytes((0, high, word & 0xFF))
    return struct.pack("<H", word)


def carmack_compress(words: list[int] | tuple[int, ...]) -> bytes:
    """Greedy Carmack: the longest earlier match (2..255 words) as a near or far copy, else a literal.

    # INVARIANT: a copy is emitted only after checking word for word that its source equals the
    # words it stands for (overlap included), so carmack_expand(carmack_compress(w)) == w
    # (tests/wolf/engine/test_formats.py).
    """
    out = bytearray()
    chains: dict[tuple[int, int], list[int]] = {}
    i, n = 0, len(words)
    while i < n:
        best_len, best_src = 0, -1
        if i + 1 < n:
            for src in reversed(chains.get((words[i], words[i + 1]), [])[-MATCH_CANDIDATES:]):
                length = 0
                while i + length < n and length < 255 and words[src + length] == words[i + length]:
                    length += 1
                near = i - src <= 255
                if length > best_len and (near or src <= 0xFFFF):
                    best_len, best_src = length, src
                    if length == 255:
                        break
        near = best_src >= 0 and i - best_src <= 255
        if best_len >= 2 and near:
            out += bytes((best_len, NEARTAG, i - best_src))
        elif best_len >= 3:
            out += bytes((best_len, FARTAG)) + struct.pack("<H", best_src)
        else:
            best_len = 1
            out += _literal(words[i])
        for k in range(i, i + best_len):
            if k + 1 < n:
                chains.setdefault((words[k], words[k + 1]), []).append(k)
        i += best_len
    return bytes(out)


# --- planes ------------------------------------------------------------------------------------------


def decode_plane(blob: bytes, tag: int) -> tuple[int, ...]:
    """One stored plane (u16 length + Carmack data) to 4096 words."""
    if len(blob) < 2:
        raise MapFormatError("map plane is truncated")
    expanded = struct.unpack_from("<H", blob)[0]
    carmacked = carmack_expand(blob[2:], expanded)
    return tuple(rlew_expand(carmacked, PLANE_WORDS, tag, start=1))


def encode_plane(plane: tuple[int, ...] | list[int], tag: int) -> bytes:
    rlew = rlew_compress(plane, tag)
    body = [PLANE_WORDS * 2] + rlew
    return struct.pack("<H", 2 * len(body)) + carmack_compress(body)


# --- files -------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class MapFile:
    """A MAPHEAD + GAMEMAPS pair in memory: the tag and the header of every stored level."""

    tag: int
    gamemaps: bytes
    headers: dict[int, tuple[tuple[int, int, int], tuple[int, int, int], str]]  # slot -> starts, lengths, name

    @property
    def slots(self) -> list[int]:
        """The slot numbers (0-based) that hold a level, in order."""
        return sorted(self.headers)

    def name(self, slot: int) -> str:
        return self.headers[slot][2]

    def load(self, slot: int) -> MapPlanes:
        """Decode the level in `slot` (0-based)."""
        if slot not in self.headers:
            raise MapFormatError(f"the map file has no level in slot {slot + 1}")
        starts, lengths, name = self.headers[slot]
        planes = []
        for plane in range(3):
            start, length = starts[plane], lengths[plane]
            if plane == 2 and length == 0:
                planes.append((0,) * PLANE_WORDS)
                continue
            if start <= 0 or start + length > len(self.gamemaps):
                raise MapFormatError(f"level `{name}` plane {plane} lies outside the gamemaps file")
            planes.append(decode_plane(self.gamemaps[start:start + length], self.tag))
        return MapPlanes(name, planes[0], planes[1], planes[2])


def read_map_file(maphead: bytes, gamemaps: bytes) -> MapFile:
    """Parse MAPHEAD and every level header it points to (planes decode later, on `load`)."""
    if len(maphead) < MAPHEAD_MIN_SIZE:
        raise MapFormatError(f"maphead is truncated ({len(maphead)} bytes, needs at least {MAPHEAD_MIN_SIZE})")
    tag = struct.unpack_from("<H", maphead)[0]
    offsets = struct.unpack_from(f"<{NUM_HEADER_SLOTS}i", maphead, 2)
    headers = {}
    for slot, offset in enumerate(offsets):
        if offset <= 0:
            continue  # sparse slot
        if offset + MAP_HEADER_SIZE > len(gamemaps):
            raise MapFormatError(f"level header {slot + 1} lies outside the gamemaps file (truncated?)")
        fields = struct.unpack_from("<3i3H2H16s", gamemaps, offset)
        starts, lengths, width, height = fields[0:3], fields[3:6], fields[6], fields[7]
        name = fields[8].split(b"\0", 1)[0].decode("latin-1")
        if (width, height) != (MAPSIZE, MAPSIZE):
            raise MapFormatError(f"level `{name}` is {width}x{height}, not 64x64")
        headers[slot] = (tuple(starts), tuple(lengths), name)
    if not headers:
        raise MapFormatError("the map file holds no level")
    return MapFile(tag, gamemaps, headers)


def write_map_file(levels: list[MapPlanes], tag: int = RLEW_TAG) -> tuple[bytes, bytes]:
    """(MAPHEAD, GAMEMAPS) bytes holding `levels` in slots 0.. in order."""
    if len(levels) > NUM_HEADER_SLOTS:
        raise MapFormatError(f"at most {NUM_HEADER_SLOTS} levels fit a map file")
    gamemaps = bytearray(GAMEMAPS_SIGNATURE)
    offsets = [0] * NUM_HEADER_SLOTS
    for slot, level in enumerate(levels):
        starts, lengths = [], []
        for plane in (level.plane0, level.plane1, level.plane2):
            blob = encode_plane(plane, tag)
            if len(blob) > 0xFFFF:
                raise MapFormatError(f"level `{level.name}` plane does not compress below 64 KiB")
            starts.append(len(gamemaps))
            lengths.append(len(blob))
            gamemaps += blob
        name = level.name.encode("latin-1", "replace")[:15]
        offsets[slot] = len(gamemaps)
        gamemaps += struct.pack("<3i3H2H16s", *starts, *lengths, MAPSIZE, MAPSIZE, name)
    maphead = struct.pack("<H", tag) + struct.pack(f"<{NUM_HEADER_SLOTS}i", *offsets)
    return maphead, bytes(gamemaps)
