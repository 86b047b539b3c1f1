"""Shared helpers for the Wolfenstein engine tests: commands, tiny test maps."""

from __future__ import annotations

from vdsg.wolf.engine.formats import MapPlanes
from vdsg.wolf.engine.maptext import map_from_text
from vdsg.wolf.pilot import command  # the scripted pilot's masked command, shared


def box_map(cells: dict[tuple[int, int], str], name: str = "test", legend: str = "",
            room: tuple[int, int, int, int] = (1, 1, 30, 30)) -> MapPlanes:
    """A map that is solid except one open room (x0, y0, x1, y1 inclusive) and the given cells."""
    rows = [["#"] * 64 for _ in range(64)]
    x0, y0, x1, y1 = room
    for y in range(y0, y1 + 1):
        for x in range(x0, x1 + 1):
            rows[y][x] = "."
    for (x, y), char in cells.items():
        rows[y][x] = char
    text = f"name: {name}\n" + (f"legend:\n{legend}\n" if legend else "") + "map:\n"
    text += "\n".join("".join(r) for r in rows) + "\n"
    return map_from_text(text, source=name)


IDLE = command()  # no button: the player stands still
