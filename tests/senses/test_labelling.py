"""Column labels on synthetic frames with known answers, their confidence, and the cards they form."""

import numpy as np

from tests.senses import synthetic as syn
from vdsg.engines.base import Units
from vdsg.senses.eye.classes import ClassModels, ModelSettings, Seen
from vdsg.senses.eye.model import Eye
from vdsg.senses.eye.labelling import NONE, label_columns, thing_heights
from vdsg.senses.eye.quantiser import Quantiser, shrink

UNITS = Units("map unit", 32.0, 35.0, 4, 16.0, 90.0)


def trained_models(settings: ModelSettings = ModelSettings(min_samples=20)) -> ClassModels:
    """Models taught one varied synthetic scene of every class."""
    rng = np.random.default_rng(0)
    models = ClassModels(settings)
    scene = ([syn.column(Seen.WALL, 10, 30)] * 16 + [syn.column(Seen.DOOR, 8, 32)] * 16
             + [syn.column(Seen.ENEMY, 15, 34, behind=(6, 26))] * 16 + [syn.column(Seen.PICKUP, 30, 34, behind=(12, 26))] * 16)
    for _ in range(5):
        bins = Quantiser().bins(shrink(syn.render(scene, rng)))
        classes = syn.working_classes(scene)
        for cls in Seen:
            models.add(cls, bins[classes == cls])
    models.add_columns(np.array([int(Seen.WALL)] * 40 + [int(Seen.DOOR), int(Seen.ENEMY), int(Seen.PICKUP)] * 8))
    return models


def labels_of(scene, models):
    bins = Quantiser().bins(shrink(syn.render(scene)))
    return label_columns(bins, models.evidence(), models.votes(), models.column_prior())


def test_wall_between_ceiling_and_floor_is_found_with_its_rows():
    labels = labels_of(syn.wall_scene(14), trained_models())
    assert np.all(labels.label == Seen.WALL)
    assert np.all(labels.top == 13) and np.all(labels.bottom == 27)


def test_each_thing_class_is_named_in_its_columns():
    scene = ([syn.column(Seen.WALL, 12, 28)] * 10 + [syn.column(Seen.DOOR, 9, 31)] * 10
             + [syn.column(Seen.ENEMY, 16, 35, behind=(8, 25))] * 4 + [syn.column(Seen.WALL, 12, 28)] * 20
             + [syn.column(Seen.PICKUP, 31, 35, behind=(11, 27))] * 3 + [syn.column(Seen.WALL, 12, 28)] * 17)
    labels = labels_of(scene, trained_models())
    truth = syn.lesson(scene, np.full(64, 100.0))
    assert np.array_equal(labels.label, truth.column_label)
    enemy = labels.label == Seen.ENEMY
    assert np.all(labels.top[enemy] == 16) and np.all(labels.bottom[enemy] == 35), "the sprite's own rows"
    pickup = labels.label == Seen.PICKUP
    assert np.all(labels.top[pickup] == 31) and np.all(labels.bottom[pickup] == 35), "floor shows above and below"


def test_wall_reaching_top_and_bottom_rows_is_still_a_wall():
    labels = labels_of([[(Seen.WALL, 0, 40)]] * 64, trained_models())
    assert np.all(labels.label == Seen.WALL) and np.all(labels.top == 0) and np.all(labels.bottom == 40)


def test_confidence_comes_from_the_margin_and_is_lower_for_an_ambiguous_column():
    models = trained_models()
    labels = labels_of(syn.wall_scene(20), models)
    assert np.all(labels.confidence > 0.5)
    assert np.allclose(labels.confidence, 1 / (1 + np.exp(-labels.margin)))
    mixed = [[(Seen.CEILING, 0, 10), (Seen.WALL, 10, 21), (Seen.DOOR, 21, 30), (Seen.FLOOR, 30, 40)]] * 64
    unsure = labels_of(mixed, models)
    assert np.all(unsure.margin < labels.margin), "half wall, half door is weaker evidence than all wall"


def test_classes_that_do_not_vote_never_label_and_no_voter_means_no_label():
    models = trained_models(ModelSettings(min_samples=10**9))
    labels = labels_of(syn.wall_scene(14), models)
    assert np.all(labels.label == NONE)
    partial = trained_models(ModelSettings(min_samples=20))
    partial.counts[Seen.ENEMY] = 0
    scene = [syn.column(Seen.ENEMY, 16, 35, behind=(8, 25))] * 64
    assert not np.any(labels_of(scene, partial).label == Seen.ENEMY)


def test_ignored_pixels_carry_no_evidence():
    models = trained_models()
    scene = syn.wall_scene(14)
    bins = Quantiser().bins(shrink(syn.render(scene)))
    bins[30:, 28:36] = Quantiser().bins(np.array([[syn.COLOURS[Seen.ENEMY][0]]], np.uint8))[0, 0]  # a red "weapon"
    fooled = label_columns(bins, models.evidence(), models.votes(), models.column_prior())
    ignore = np.zeros(bins.shape, bool)
    ignore[30:, 28:36] = True
    seen = label_columns(bins, models.evidence(), models.votes(), models.column_prior(), ignore)
    assert np.any(fooled.label[28:36] == Seen.ENEMY)
    assert np.all(seen.label == Seen.WALL)


def test_a_sprite_run_shares_its_tallest_column():
    models = trained_models()
    scene = ([syn.column(Seen.WALL, 12, 28)] * 30 + [syn.column(Seen.ENEMY, 18, 34, behind=(8, 25)),
             syn.column(Seen.ENEMY, 14, 34, behind=(8, 25)), syn.column(Seen.ENEMY, 20, 34, behind=(8, 25))]
             + [syn.column(Seen.WALL, 12, 28)] * 31)
    labels = labels_of(scene, models)
    heights = thing_heights(labels)
    assert np.all(heights[30:33] == 20)
    assert np.all(heights[:30] == 16)


def test_cards_group_equal_columns_with_kind_colour_and_bearing():
    eye = Eye(UNITS)
    eye.models = trained_models()
    scene = ([syn.column(Seen.WALL, 12, 28)] * 40 + [syn.column(Seen.ENEMY, 16, 35, behind=(8, 25))] * 6
             + [syn.column(Seen.WALL, 12, 28)] * 18)
    look = eye.look(syn.render(scene))
    kinds = [c.kind for c in look.cards]
    assert kinds == [Seen.WALL, Seen.ENEMY, Seen.WALL]
    enemy = look.cards[1]
    assert (enemy.first_column, enemy.end_column) == (40, 46)
    assert enemy.colour == "red"
    assert enemy.bearing_deg < 0, "right of centre is a negative (clockwise) bearing"
    assert 0 < enemy.width_deg < 90 and 0.5 < enemy.confidence <= 1
    assert enemy.distance is None, "it cannot range before the teacher gave it pairs"
    assert "enemy (red)" in enemy.sentence(UNITS) and "right" in enemy.sentence(UNITS)
