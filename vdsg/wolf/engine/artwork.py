"""Generated art for play without game data: wall, door and sprite images in distinct colours.

Every class the situation report distinguishes gets its own colour, exported in CLASS_COLOURS so a
test (or a person) can tell them apart on the frame: walls by wall code, normal doors, locked
doors, elevator doors and the elevator switch, each enemy kind, each pickup class. Images are
(64, 64) RGB arrays indexed [column, row] like VSWAP pages, with an opaque mask for sprites.
"""

from __future__ import annotations

import numpy as np

from .constants import DOG, ELEVATORTILE, GRETEL, GUARD, HANS, MUTANT, OFFICER, SS

SIDE = 64

# base colours (RGB) of the things a frame shows
CLASS_COLOURS: dict[str, tuple[int, int, int]] = {
    "door": (40, 150, 150),
    "locked_door": (210, 170, 30),
    "elevator_door": (150, 150, 190),
    "elevator": (200, 60, 200),
    "door_frame": (90, 110, 110),
    GUARD: (150, 110, 60),
    OFFICER: (235, 235, 235),
    SS: (40, 60, 200),
    DOG: (200, 100, 20),
    MUTANT: (60, 180, 60),
    HANS: (120, 20, 20),
    GRETEL: (200, 20, 120),
    "dead guard": (90, 30, 30),
    "ammo": (255, 230, 0),
    "health": (255, 60, 60),
    "key": (0, 255, 255),
    "weapon": (255, 140, 255),
    "treasure": (255, 200, 80),
    "extra_life": (120, 255, 120),
    "decoration": (140, 140, 140),
    "obstacle": (110, 90, 70),
}
WALL_PALETTE = (  # cycled by wall code; grey stone first, as in WL6
    (128, 128, 152), (90, 90, 150), (130, 80, 50), (150, 60, 60), (80, 120, 80),
    (150, 130, 90), (100, 100, 100), (70, 90, 120), (140, 110, 140), (110, 140, 140),
)


def _shade(colour: tuple[int, int, int], factor: float) -> np.ndarray:
    return np.clip(np.array(colour, np.float64) * factor, 0, 255).astype(np.uint8)


def wall_image(code: int, dark: bool) -> np.ndarray:
    """A brick pattern in the wall code's colour; the x-facing (dark) side a little darker."""
    if code in (ELEVATORTILE, ELEVATORTILE + 1):
        base = CLASS_COLOURS["elevator"]
    else:
        base = WALL_PALETTE[(code - 1) % len(WALL_PALETTE)]
    factor = 0.72 if dark else 1.0
    image = np.empty((SIDE, SIDE, 3), np.uint8)
    image[:] = _shade(base, factor)
    rows = np.arange(SIDE)
    mortar = _shade(base, factor * 0.55)
    image[:, rows % 16 == 0] = mortar  # horizontal mortar lines
    for band in range(4):  # staggered vertical joints
        offset = 0 if band % 2 == 0 else 16
        image[(np.arange(SIDE) + offset) % 32 == 0, band * 16:(band + 1) * 16] = mortar
    if code == ELEVATORTILE + 1:  # a thrown switch: a bright bar
        image[24:40, 28:36] = (255, 255, 255)
    elif code == ELEVATORTILE:
        image[24:40, 36:44] = (40, 0, 40)
    return image


def door_image(kind: str, dark: bool) -> np.ndarray:
    """A plain door slab with a handle; kind: door, locked_door, elevator_door, door_frame."""
    factor = 0.72 if dark else 1.0
    image = np.empty((SIDE, SIDE, 3), np.uint8)
    image[:] = _shade(CLASS_COLOURS[kind], factor)
    edge = _shade(CLASS_COLOURS[kind], factor * 0.5)
    image[[0, 1, 62, 63], :] = edge
    image[:, [0, 1, 62, 63]] = edge
    if kind != "door_frame":
        image[44:50, 30:36] = _shade(CLASS_COLOURS[kind], factor * 0.35)
    return image


def _figure(colour: tuple[int, int, int], legs: bool = True, low: bool = False) -> tuple[np.ndarray, np.ndarray]:
    """A standing figure (head, body, legs) or, with low=True, a four-legged animal."""
    image = np.zeros((SIDE, SIDE, 3), np.uint8)
    mask = np.zeros((SIDE, SIDE), bool)
    body = _shade(colour, 1.0)
    if low:
        mask[14:50, 34:50] = True  # body
        mask[44:58, 26:40] = True  # head
        for x in (16, 22, 40, 46):
            mask[x:x + 4, 50:64] = True  # legs
    else:
        mask[26:38, 4:16] = True  # head
        mask[20:44, 16:44] = True  # body
        if legs:
            mask[22:30, 44:64] = True
            mask[34:42, 44:64] = True
    image[mask] = body
    image[26:38, 4:16][mask[26:38, 4:16]] = _shade(colour, 1.25)
    return image, mask


def _item(colour: tuple[int, int, int], shape: str) -> tuple[np.ndarray, np.ndarray]:
    """A pickup drawn on the floor (the bottom of the 64x64 box) in its class colour."""
    image = np.zeros((SIDE, SIDE, 3), np.uint8)
    mask = np.zeros((SIDE, SIDE), bool)
    if shape == "box":
        mask[20:44, 44:64] = True
    elif shape == "tall":
        mask[26:38, 20:64] = True
    elif shape == "flat":
        mask[12:52, 56:64] = True
    else:  # small
        mask[26:38, 50:64] = True
    image[mask] = _shade(colour, 1.0)
    return image, mask


def actor_sprite(kind: str, phase: str) -> tuple[np.ndarray, np.ndarray]:
    """Generated sprite of an enemy: the kind's colour; dying and dead actors lie flat and dark."""
    colour = CLASS_COLOURS.get(kind, CLASS_COLOURS[GUARD])
    if phase in ("dying", "dead") or kind == "dead guard":
        return _item(tuple(int(c * 0.6) for c in colour), "flat")
    if phase == "shooting":
        image, mask = _figure(colour, low=kind == DOG)
        image[40:56, 24:28] = (255, 255, 160)  # muzzle flash
        mask[40:56, 24:28] = True
        return image, mask
    return _figure(colour, low=kind == DOG)


def static_sprite(category: str, pickup_class: str | None) -> tuple[np.ndarray, np.ndarray]:
    if pickup_class is not None:
        shape = {"ammo": "box", "health": "box", "key": "small", "weapon": "flat", "treasure": "small",
                 "extra_life": "box"}[pickup_class]
        return _item(CLASS_COLOURS[pickup_class], shape)
    if category == "obstacle":
        return _item(CLASS_COLOURS["obstacle"], "tall")
    return _item(CLASS_COLOURS["decoration"], "flat")

