"""Tiny Wolfenstein levels written in the map text form, loaded through the engine's own --data path."""

from __future__ import annotations

import io
from pathlib import Path
from typing import Sequence

from vdsg.console import Console
from vdsg.wolf.engine import WolfEngine
from vdsg.wolf.engine.formats import write_map_file
from vdsg.wolf.engine.maptext import map_from_text
from vdsg.session import RunConfig, build_run

SIZE = 64


def level_text(rows: Sequence[str], legend: str = "", name: str = "lane test") -> str:
    """A 64×64 level: `rows` from the top-left corner (row 0, column 0), everything else wall."""
    grid = [row.ljust(SIZE, "#") for row in rows] + ["#" * SIZE] * (SIZE - len(rows))
    head = f"name: {name}\n" + (f"legend:\n{legend}\n" if legend else "")
    return head + "map:\n" + "\n".join(grid) + "\n"


def write_level(folder: Path, rows: Sequence[str], legend: str = "") -> Path:
    """MAPHEAD.WL6 and GAMEMAPS.WL6 holding the one level, as a user's data folder would."""
    maphead, gamemaps = write_map_file([map_from_text(level_text(rows, legend))])
    folder.mkdir(parents=True, exist_ok=True)
    (folder / "MAPHEAD.WL6").write_bytes(maphead)
    (folder / "GAMEMAPS.WL6").write_bytes(gamemaps)
    return folder


def engine_on(folder: Path, rows: Sequence[str], legend: str = "", difficulty: int = 0) -> WolfEngine:
    return WolfEngine(1, data_dir=write_level(folder, rows, legend), difficulty=difficulty)


def run_on(folder: Path, rows: Sequence[str], legend: str = "", *, seed: int = 0, timeout_s: float = 20.0,
           record: Path | None = None, orders: Sequence[str] = ()):
    """The whole runtime (vdsg play's build) on a tiny level; returns the built Run."""
    config = RunConfig(engine="wolf", data_dir=str(write_level(folder, rows, legend)), map="1", skill=0,
                       seed=seed, timeout_s=timeout_s, orders=tuple(orders))
    return build_run(config, record_path=record, console=Console("quiet", io.StringIO()))
