"""Where the levels come from: the shipped map file, or a user's own game data given with --data DIR.

In DIR the files are found case-insensitively: MAPHEAD.<ext> and GAMEMAPS.<ext> for the first
extension present among WL6, WL3, WL1 (the layouts are the same), and VSWAP.<ext> for wall and
sprite graphics when it is there. Nothing is downloaded; a missing or unreadable file is a WadError.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

from vdsg.errors import WadError

from .formats import MapFile, read_map_file
from .shipped import shipped_map_file
from .vswap import Vswap, read_vswap

EXTENSIONS = ("WL6", "WL3", "WL1")


@dataclass(frozen=True)
class LevelSource:
    map_file: MapFile
    vswap: Vswap | None
    origin: str  # "shipped" or the user's directory
    extension: str | None  # WL6 / WL3 / WL1 for user data


def _find(folder: Path, name: str) -> Path | None:
    wanted = name.lower()
    for entry in folder.iterdir():
        if entry.is_file() and entry.name.lower() == wanted:
            return entry
    return None


def _read(path: Path) -> bytes:
    try:
        return path.read_bytes()
    except OSError as exc:
        raise WadError(f"cannot read `{path}`: {exc.strerror}") from None


def load_source(data_dir: Path | None) -> LevelSource:
    """The shipped maps (data_dir None), or the map and graphics files found in data_dir."""
    if data_dir is None:
        return LevelSource(shipped_map_file(), None, "shipped", None)
    folder = Path(data_dir)
    if not folder.is_dir():
        raise WadError(f"data directory `{folder}` does not exist")
    for ext in EXTENSIONS:
        maphead, gamemaps = _find(folder, f"MAPHEAD.{ext}"), _find(folder, f"GAMEMAPS.{ext}")
        if maphead and gamemaps:
            vswap_path = _find(folder, f"VSWAP.{ext}")
            vswap = read_vswap(_read(vswap_path)) if vswap_path else None
            return LevelSource(read_map_file(_read(maphead), _read(gamemaps)), vswap, str(folder), ext)
    raise WadError(f"no MAPHEAD and GAMEMAPS (.WL6, .WL3 or .WL1) in `{folder}`")
