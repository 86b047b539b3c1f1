"""A whole WAD checked before ViZDoom sees it: header, directory, every lump inside the file, map
lumps made of whole records.

ViZDoom's engine trusts a WAD's directory: a lump whose offset and size run past the end of the
file makes it read beyond the file and die with SIGSEGV during init (an IWAD), or stall and then
die (a PWAD), with no message. So every WAD is read here first, with nothing but the standard
library (the directory is 16-byte entries; omgifol's WadIO opens a file for writing, and creates
one when the path is missing), and a fault is one WadError naming the file, the lump and the
number that is wrong.
"""

from __future__ import annotations

import re
import struct
from pathlib import Path

from vdsg.errors import WadError

HEADER = struct.Struct("<4sii")  # "IWAD"/"PWAD", number of lumps, offset of the directory
ENTRY = struct.Struct("<ii8s")  # offset, size, name (NUL-padded)
MAP_MARKER = re.compile(rb"^(E\dM\d|MAP\d\d)$")

# Bytes per record of each binary map lump, in the DOOM format and in the Hexen format (a map with
# a BEHAVIOR lump); a lump that is not a whole number of records is corrupt.
RECORD_SIZE = {"THINGS": 10, "LINEDEFS": 14, "SIDEDEFS": 30, "VERTEXES": 4, "SEGS": 12, "SSECTORS": 4,
               "NODES": 28, "SECTORS": 26, "BLOCKMAP": 2}
HEXEN_RECORD_SIZE = {**RECORD_SIZE, "THINGS": 20, "LINEDEFS": 16}
MAP_LUMPS = frozenset(RECORD_SIZE) | {"REJECT", "BEHAVIOR", "SCRIPTS"}


def _name(raw: bytes) -> str:
    return raw.split(b"\0", 1)[0].decode("latin-1")


def validate_wad(path: str | Path) -> None:
    """Return quietly when `path` is a well-formed WAD; otherwise raise one WadError."""
    path = Path(path)
    if path.is_dir():
        raise WadError(f"`{path}` is a folder, not a WAD file")
    try:
        data = path.read_bytes()
    except FileNotFoundError:
        raise WadError(f"no WAD file at `{path}`") from None
    except OSError as exc:
        raise WadError(f"cannot read `{path}`: {exc.strerror or exc}") from None
    size = len(data)
    if size < HEADER.size:
        raise WadError(f"`{path}` is not a WAD: {size} bytes, shorter than a WAD header")
    kind, count, directory = HEADER.unpack_from(data)
    if kind not in (b"IWAD", b"PWAD"):
        raise WadError(f"`{path}` is not a WAD: it starts with {kind!r}, not IWAD or PWAD")
    if count < 0 or directory < HEADER.size or directory + count * ENTRY.size > size:
        raise WadError(f"`{path}` is corrupt: its directory ({count} lumps at byte {directory}) "
                       f"runs past the end of the file ({size} bytes)")
    entries = [ENTRY.unpack_from(data, directory + i * ENTRY.size) for i in range(count)]
    for index, (offset, length, raw) in enumerate(entries):
        if offset < 0 or length < 0 or offset + length > size:
            raise WadError(f"`{path}` is corrupt: lump {index} `{_name(raw)}` ({length} bytes at byte {offset}) "
                           f"runs past the end of the file ({size} bytes)")
    _check_maps(path, entries)


def _check_maps(path: Path, entries: list[tuple[int, int, bytes]]) -> None:
    for index, (_, _, raw) in enumerate(entries):
        marker = raw.split(b"\0", 1)[0]
        if not MAP_MARKER.match(marker):
            continue
        lumps = {}
        for offset, length, lump in entries[index + 1:]:
            name = _name(lump)
            if name not in MAP_LUMPS or name in lumps:
                break
            lumps[name] = length
        sizes = HEXEN_RECORD_SIZE if "BEHAVIOR" in lumps else RECORD_SIZE
        for name, length in lumps.items():
            record = sizes.get(name)
            if record and length % record:
                raise WadError(f"`{path}` is corrupt: map `{marker.decode()}`'s {name} is {length} bytes, "
                               f"not a whole number of {record}-byte records")
