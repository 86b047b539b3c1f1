"""The eye: a second witness that sees from the rendered frame alone, taught by the first.

One look: crop the status bar, shrink to 64×40 by nearest sample, lift a screen-wide flash on an
engine that draws one (veil.py), quantise into 512 bins, label every column with the thing class
that best explains its rows by colour and texture (labelling.py, texture.py), group equal
columns into cards, range each labelled thing from its apparent height (ranging.py), and give a
per-column range profile for the stuck escape. Learning: a teacher's Lesson adds pixels to the
class histograms (colour and texture), column labels to the prior, and (h, d⊥) pairs to k̂.
Scoring: every look can be compared with the lesson of the same frame *before* learning from it,
so the agreement it reports is a prediction, never a recall.

Engine-neutral: the field of view and the length unit come from Units; a teacher (vdsg/doom/teacher.py
on DOOM) is the only part that knows an engine.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np

from vdsg.engines.base import Units
from vdsg.senses.base import Reading
from vdsg.senses.eye.cards import Card, make_cards, with_teacher
from vdsg.senses.eye.classes import CLASSES, ClassModels, ModelSettings, Seen
from vdsg.senses.eye.edges import EdgeModel, change_levels
from vdsg.senses.eye.labelling import ColumnLabels, label_columns, thing_heights
from vdsg.senses.eye.lesson import Lesson
from vdsg.senses.odometer import Odometer
from vdsg.senses.eye.quantiser import WORKING_COLUMNS, WORKING_ROWS, Quantiser, shrink
from vdsg.senses.eye.ranging import Ranger, RangeProfile, RangingSettings, column_bearings_deg
from vdsg.senses.eye.scoring import Comparison, EyeScore, compare
from vdsg.senses.eye.texture import TextureModel, texture_codes
from vdsg.senses.eye.veil import Veil


@dataclass(frozen=True)
class Look:
    """What one look saw. Distances are in the engine's length unit; NaN where the eye cannot range."""

    bins: np.ndarray  # (R, C) colour bins of the working image
    codes: np.ndarray | None  # (R, C) texture codes of the working image (None without a texture model)
    labels: ColumnLabels
    distance_perp: np.ndarray  # (C,) d̂⊥
    distance: np.ndarray  # (C,) d̂ along each column's ray
    cards: tuple[Card, ...]
    profile: RangeProfile


@dataclass(frozen=True)
class EyeSettings:
    models: ModelSettings = ModelSettings()
    ranging: RangingSettings = RangingSettings()
    quantiser: Quantiser = Quantiser()
    veil: Veil | None = Veil()  # on an engine that flashes, lift a flash before quantising (None: never)
    texture: bool = True  # add the texture model's evidence to the colour's
    self_rate: float = 0.05  # how fast the learned mask of the pilot's own weapon follows the teacher
    recent_s: float = 10.0  # "lately" for the console's agreement, in game seconds


class Eye:
    """look(frame) → Look; learn(look, lesson); compare(look, lesson) → Comparison; reading()."""

    name = "eye"

    def __init__(
        self,
        units: Units,
        *,
        status_bar_rows: int = 0,
        odometer: Odometer | None = None,
        settings: EyeSettings = EyeSettings(),
    ) -> None:
        self.units = units
        self.status_bar_rows = status_bar_rows
        self.odometer = odometer
        self.settings = settings
        self.quantiser = settings.quantiser
        self.models = ClassModels(settings.models)
        self.ranger = Ranger(settings.ranging)
        self.edges = EdgeModel()
        self.texture = TextureModel(settings.models) if settings.texture else None
        self.score = EyeScore(recent_frames=max(1, math.ceil(settings.recent_s / units.seconds_per_decision)))
        self.bearings_deg = column_bearings_deg(WORKING_COLUMNS, units.fov_deg)
        self._cos = np.cos(np.radians(self.bearings_deg))
        self._self_frequency = np.zeros((WORKING_ROWS, WORKING_COLUMNS))
        self.last: Look | None = None

    # --- seeing ------------------------------------------------------------------------------

    @property
    def self_mask(self) -> np.ndarray:
        """Working pixels that usually show the pilot's own weapon; the eye reads nothing there."""
        return self._self_frequency > 0.5

    def look(self, frame: np.ndarray) -> Look:
        """Label, range and card one rendered frame (H, W, 3) uint8 RGB."""
        working = shrink(frame, self.status_bar_rows)
        if self.settings.veil is not None and self.units.flashes:
            working = self.settings.veil.lift(working)
        bins = self.quantiser.bins(working)
        mask = self.self_mask
        vertical = change_levels(bins)
        codes = self.codes(bins, vertical) if self.texture is not None else None
        labels = label_columns(
            bins,
            self.models.evidence(),
            self.models.votes(),
            self.models.column_prior(),
            mask if mask.any() else None,
            self.edges.boundary_evidence(bins, vertical),
            self.texture.evidence(codes) if codes is not None else None,
        )
        perp = self.ranger.perpendicular(labels.label, thing_heights(labels) / WORKING_ROWS)
        distance = perp / self._cos
        eta = self.odometer.eta_s if self.odometer is not None else None
        cards = make_cards(labels, bins, perp, self.units.fov_deg, self.quantiser, eta)
        look = Look(bins, codes, labels, perp, distance, cards, RangeProfile(self.bearings_deg, distance))
        self.last = look
        return look

    def codes(self, bins: np.ndarray, vertical: np.ndarray) -> np.ndarray:
        """The texture code of every working pixel (texture.py), given the vertical change levels."""
        return texture_codes(bins, vertical)

    # --- learning and scoring ----------------------------------------------------------------

    def learn(self, look: Look, lesson: Lesson) -> None:
        """Learn the lesson of the frame `look` saw."""
        for cls in CLASSES:
            self.models.add(cls, look.bins[lesson.pixel_class == cls])
        self.models.add_columns(lesson.column_label)
        self.edges.add(look.bins, lesson.pixel_class)
        if look.codes is not None:  # codes exist exactly when the eye has a texture model
            self.texture.add(look.codes, lesson.pixel_class)
        heights = lesson.heights
        for cls in CLASSES:
            cols = lesson.rangeable & (lesson.column_label == cls)
            if cols.any():
                self.ranger.add(cls, heights[cols], lesson.distance_perp[cols])
        rate = self.settings.self_rate
        self._self_frequency += (lesson.self_mask - self._self_frequency) * rate

    def compare(self, look: Look, lesson: Lesson) -> Comparison:
        """Score `look` against the lesson of the same frame, and add it to the running score."""
        comparison = compare(look.labels.label, look.distance_perp, lesson, self.ranger.k_table())
        self.score.add(comparison)
        self.models.calibrate(lesson.column_label, look.labels.scores)
        return comparison

    def look_and_learn(self, frame: np.ndarray, lesson: Lesson | None) -> Look:
        """The per-decision call: look, then (with a teacher) score the look and learn from it."""
        look = self.look(frame)
        if lesson is not None:
            self.compare(look, lesson)
            self.learn(look, lesson)
            look = replace(look, cards=with_teacher(look.cards, lesson))
            self.last = look
        return look

    # --- reporting ---------------------------------------------------------------------------

    def reading(self) -> Reading:
        """value: the last look's cards; error: ε pooled over classes; agreement: recent frames."""
        cards = self.last.cards if self.last is not None else None
        return Reading(cards, self.score.epsilon(), self.score.recent_agreement, self.score.frames)

    def describe(self) -> str:
        """For the console: agreement (recent and overall) and ε per class that has been ranged."""
        s = self.score
        if s.agreement is None:
            return "eye: not compared with a teacher yet"
        parts = [f"eye: agrees with the teacher on {100 * s.recent_agreement:.0f}% of columns lately "
                 f"({100 * s.agreement:.0f}% over {s.frames} looks)"]
        errs = [f"{c.word} {100 * s.epsilon(c):.0f}%" for c in CLASSES if s.epsilon(c) is not None]
        if errs:
            parts.append("ranging error ε " + ", ".join(errs))
        return "; ".join(parts)

    def can_range(self, cls: Seen) -> bool:
        return self.ranger.k(cls) is not None
