"""The Wolf3D projection for a 320x200 view window: focal constants, the eye, the view transform (WL_MAIN.C CalcProjection, WL_DRAW.C).

The eye sits FOCALLENGTH (0x5700) behind the player's centre. With facedist = 0x5700 + 0x5800 =
44800 and a 320-column view, `scale` = 160 * 44800 / 32768 = 218 (integer): a wall at perpendicular
distance d tiles is 2 * ((heightnumerator / (d * 256)) >> 3) ~ 218 / d pixels tall, centred on the
horizon (row 100). Column rays leave at atan((159.5 - c) / 218.75) from the view direction (218.75 =
320 * 44800 / 65536, the pixel pitch of CalcProjection's pixelangle), so the horizontal field of
view is 2 * atan(160 / 218.75) = 72.377 degrees.
"""

from __future__ import annotations

import math

from .constants import ACTORSIZE, FOCALLENGTH, MINDIST, TILEGLOBAL
from .fixed import c_div, cos_frac, fixed_by_frac, sin_frac

VIEW_WIDTH = 320
VIEW_HEIGHT = 200
CENTERX = VIEW_WIDTH // 2 - 1  # 159, the original's centerx
HORIZON = VIEW_HEIGHT // 2
FACEDIST = FOCALLENGTH + MINDIST  # 44800
SCALE = (VIEW_WIDTH // 2) * FACEDIST // (TILEGLOBAL // 2)  # 218
HEIGHTNUMERATOR = (TILEGLOBAL * SCALE) >> 6
MAXSCALE = VIEW_WIDTH * 3 // 4 - 1  # largest half-height the scalers draw
PIXEL_FOCAL = VIEW_WIDTH * FACEDIST / TILEGLOBAL  # 218.75 px: the ray pitch
FOV_DEG = math.degrees(2 * math.atan((VIEW_WIDTH / 2) / PIXEL_FOCAL))
SHOOTDELTA = VIEW_WIDTH // 10


class View:
    """The eye for one tic: position (global units) and the sine/cosine of the view angle."""

    __slots__ = ("x", "y", "angle", "cos", "sin")

    def __init__(self, px: int, py: int, angle: int) -> None:
        self.angle = angle
        self.cos = cos_frac(angle)
        self.sin = sin_frac(angle)
        self.x = px - fixed_by_frac(FOCALLENGTH, self.cos)
        self.y = py + fixed_by_frac(FOCALLENGTH, self.sin)


def transform(view: View, x: int, y: int, fudge: int) -> tuple[int, int]:
    """(nx, ny): forward distance minus the sprite fudge, and sideways offset (positive = right)."""
    gx, gy = x - view.x, y - view.y
    nx = fixed_by_frac(gx, view.cos) - fixed_by_frac(gy, view.sin) - fudge
    ny = fixed_by_frac(gy, view.cos) + fixed_by_frac(gx, view.sin)
    return nx, ny


def project_actor(view: View, x: int, y: int, fudge: int = ACTORSIZE) -> tuple[int, int, int, int]:
    """(transx, transy, viewx, viewheight) as TransformActor sets them; viewheight 0 when too close."""
    nx, ny = transform(view, x, y, fudge)
    if nx < MINDIST:
        return nx, ny, 0, 0
    return nx, ny, CENTERX + c_div(ny * SCALE, nx), HEIGHTNUMERATOR // (nx >> 8)
