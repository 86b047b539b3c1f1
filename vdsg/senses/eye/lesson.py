"""A Lesson: what a teacher says about one working image, in terms any engine's teacher can fill.

The eye learns from lessons and is scored against them; it never reads an engine's buffers itself.
The DOOM teacher (vdsg/doom/teacher.py) builds lessons from ViZDoom's labels and depth buffers; another
engine's teacher builds the same record from whatever that engine knows.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from vdsg.senses.eye.labelling import NONE
from vdsg.senses.eye.ranging import RangeProfile

NOT_TAUGHT = -1  # a pixel the teacher keeps out of the teaching


@dataclass(frozen=True)
class Lesson:
    """The teacher's account of one working image (R rows × C columns).

    column_label: (C,) the class of the thing in each column, or NONE where the teacher cannot
        name it in the eye's vocabulary (a decoration, a corpse, nothing but ceiling and floor).
    pixel_class: (R, C) the class each pixel teaches, or NOT_TAUGHT.
    top, bottom: (C,) the labelled thing's true rows [top, bottom) in that column; 0, 0 where none.
    extent: (C,) the apparent height in rows of the whole thing the column shows (a sprite's
        tallest column, shared by all its columns; a wall's own column), 0 where none.
    distance_perp: (C,) the labelled thing's perpendicular distance, NaN when unknown.
    rangeable: (C,) the thing's whole extent is in view and its distance is known: a pair for k̂.
    self_mask: (R, C) the pilot's own weapon (or anything else of the pilot's) on screen.
    profile: the teacher's distance to the first obstacle along each column's ray.
    """

    column_label: np.ndarray
    pixel_class: np.ndarray
    top: np.ndarray
    bottom: np.ndarray
    extent: np.ndarray
    distance_perp: np.ndarray
    rangeable: np.ndarray
    self_mask: np.ndarray
    profile: RangeProfile

    @property
    def labelled(self) -> np.ndarray:
        """Columns the teacher names (where agreement is measured)."""
        return self.column_label != NONE

    @property
    def heights(self) -> np.ndarray:
        """The labelled thing's apparent height per column, as a fraction of the view height."""
        return self.extent / self.pixel_class.shape[0]
