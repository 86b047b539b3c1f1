"""Shared helpers for the Wolfenstein engine tests: commands, tiny test maps."""

from __future__ import annotations

from vdsg.wolf.engine.formats import MapPlanes
from vdsg.wolf.engine.maptext import map_from_text
from vdsg.spec import Button, ButtonVector, MaskedCommand, concrete_atoms, mask_command

NO_ORDERS: list = []


def command(*buttons: Button, turn_deg: float | None = None) -> MaskedCommand:
    """A masked command with no order in force, exactly as the runtime would hand it over."""
    pressed = tuple(b in buttons for b in Button)
    return mask_command(ButtonVector(pressed, turn_deg), concrete_atoms(), NO_ORDERS)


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
