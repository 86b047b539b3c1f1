"""Every WAD is validated before ViZDoom sees it: a lump past the end of the file, a directory past
it, a map lump that is not whole records — one WadError line, exit 2, and no engine started."""

from __future__ import annotations

import struct
import subprocess
import sys
from pathlib import Path

import pytest

from vdsg.doom.adapter import embedded_iwad
from vdsg.doom.wadcheck import ENTRY, HEADER, validate_wad
from vdsg.errors import WadError


def _wad(kind: bytes, lumps: list[tuple[str, bytes]], patch: dict[int, tuple[int, int]] | None = None) -> bytes:
    """A WAD of these lumps; `patch` replaces lump i's (offset, size) in the directory."""
    body, entries = b"", []
    for name, data in lumps:
        entries.append((HEADER.size + len(body), len(data), name.encode()))
        body += data
    for index, (offset, size) in (patch or {}).items():
        entries[index] = (offset, size, entries[index][2])
    directory = b"".join(ENTRY.pack(o, s, n) for o, s, n in entries)
    return HEADER.pack(kind, len(entries), HEADER.size + len(body)) + body + directory


def test_a_well_formed_wad_passes():
    validate_wad(embedded_iwad())


def test_a_pwad_lump_past_the_end_of_the_file_is_refused(tmp_path):
    path = tmp_path / "bad.wad"
    path.write_bytes(_wad(b"PWAD", [("E1M1", b""), ("THINGS", b"\0" * 10)], patch={1: (12, 10_000)}))
    with pytest.raises(WadError, match=r"lump 1 `THINGS` \(10000 bytes at byte 12\) runs past the end"):
        validate_wad(path)


def test_a_directory_past_the_end_of_the_file_is_refused(tmp_path):
    path = tmp_path / "bad.wad"
    data = bytearray(_wad(b"PWAD", [("E1M1", b"")]))
    struct.pack_into("<i", data, 4, 1000)  # 1000 lumps claimed
    path.write_bytes(bytes(data))
    with pytest.raises(WadError, match="directory .* runs past the end of the file"):
        validate_wad(path)


def test_a_map_lump_that_is_not_whole_records_is_refused(tmp_path):
    path = tmp_path / "bad.wad"
    path.write_bytes(_wad(b"PWAD", [("MAP01", b""), ("THINGS", b"\0" * 10), ("LINEDEFS", b"\0" * 15)]))
    with pytest.raises(WadError, match="map `MAP01`'s LINEDEFS is 15 bytes, not a whole number of 14-byte records"):
        validate_wad(path)


def test_not_a_wad_is_refused(tmp_path):
    path = tmp_path / "bad.wad"
    path.write_bytes(b"ZWAD" + b"\0" * 20)
    with pytest.raises(WadError, match="not a WAD"):
        validate_wad(path)


def _iwad_with_linedefs_past_eof(tmp_path: Path) -> Path:
    """freedoom1.wad with E1M1's LINEDEFS offset moved past the end of the file."""
    data = bytearray(embedded_iwad().read_bytes())
    _, count, directory = HEADER.unpack_from(data)
    names = [ENTRY.unpack_from(data, directory + i * ENTRY.size)[2].rstrip(b"\0") for i in range(count)]
    start = names.index(b"E1M1")
    index = start + names[start:].index(b"LINEDEFS")
    offset, size, name = ENTRY.unpack_from(data, directory + index * ENTRY.size)
    ENTRY.pack_into(data, directory + index * ENTRY.size, len(data) + 4096, size, name)
    path = tmp_path / "freedoom1-broken.wad"
    path.write_bytes(bytes(data))
    return path


def test_play_with_an_iwad_lump_past_eof_is_one_line_and_exit_2(tmp_path):
    iwad = _iwad_with_linedefs_past_eof(tmp_path)
    done = subprocess.run(
        [sys.executable, "-m", "vdsg.cli", "play", "--iwad", str(iwad), "--timeout", "1", "--quiet",
         "--record", str(tmp_path / "r.jsonl")],
        capture_output=True, text=True, timeout=120,
    )
    assert done.returncode == 2, (done.returncode, done.stderr)
    lines = done.stderr.strip().splitlines()
    assert len(lines) == 1 and "lump" in lines[0] and "LINEDEFS" in lines[0] and "runs past the end" in lines[0]
    assert not (tmp_path / "r.jsonl").exists()


def test_the_wad_is_validated_before_any_engine_process_starts(tmp_path, monkeypatch):
    import vdsg.doom.adapter as adapter

    def no_engine(*_a, **_k):
        raise AssertionError("an engine process was started for a corrupt WAD")

    monkeypatch.setattr(adapter, "Reaper", no_engine)
    with pytest.raises(WadError):
        adapter.VizDoomEngine(iwad=_iwad_with_linedefs_past_eof(tmp_path))
