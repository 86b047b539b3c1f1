"""Regenerate the shipped GAMEMAPS.VDS / MAPHEAD.VDS from the text maps: `python -m vdsg.wolf.engine.build_maps [DIR]`."""

from __future__ import annotations

import sys
from pathlib import Path

from .shipped import GAMEMAPS_NAME, MAPHEAD_NAME, write_shipped


def main(argv: list[str]) -> None:
    target = Path(argv[0]) if argv else Path(__file__).parent / "maps"
    write_shipped(target)
    print(f"wrote {target / MAPHEAD_NAME} and {target / GAMEMAPS_NAME}")


if __name__ == "__main__":
    main(sys.argv[1:])
