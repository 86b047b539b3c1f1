"""The free maps shipped with the package: text sources and the GAMEMAPS/MAPHEAD files built from them.

The text files maps/map1.txt.. are the sources a person edits; maps/GAMEMAPS.VDS and
maps/MAPHEAD.VDS are generated from them (`python -m vdsg.wolf.engine.build_maps` rewrites them)
and shipped as package data, so the engine reads its own levels through the same loader as a
user's WL6 files. A test checks that regenerating gives identical bytes.
"""

from __future__ import annotations

from importlib import resources
from pathlib import Path

from .formats import MapFile, MapPlanes, read_map_file, write_map_file
from .maptext import map_from_text

MAP_TEXTS = ("map1.txt", "map2.txt", "map3.txt")
GAMEMAPS_NAME = "GAMEMAPS.VDS"
MAPHEAD_NAME = "MAPHEAD.VDS"


def _maps_dir():
    return resources.files("vdsg.wolf.engine") / "maps"


def shipped_levels() -> list[MapPlanes]:
    """Compile every shipped text map, in order (map 1 first)."""
    folder = _maps_dir()
    return [map_from_text((folder / name).read_text(encoding="utf-8"), source=name) for name in MAP_TEXTS]


def build_shipped() -> tuple[bytes, bytes]:
    """(MAPHEAD, GAMEMAPS) bytes as generated from the text maps."""
    return write_map_file(shipped_levels())


def shipped_map_file() -> MapFile:
    """The shipped binary map file, read as any GAMEMAPS would be."""
    folder = _maps_dir()
    return read_map_file((folder / MAPHEAD_NAME).read_bytes(), (folder / GAMEMAPS_NAME).read_bytes())


def write_shipped(folder: Path) -> None:
    maphead, gamemaps = build_shipped()
    (folder / MAPHEAD_NAME).write_bytes(maphead)
    (folder / GAMEMAPS_NAME).write_bytes(gamemaps)
