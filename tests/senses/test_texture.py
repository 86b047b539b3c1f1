"""The texture model: codes from change levels, learned per class, and what they add to the labelling."""

import numpy as np

from vdsg.senses.eye.classes import ClassModels, ModelSettings, Seen
from vdsg.senses.eye.labelling import label_columns
from vdsg.senses.eye.lesson import NOT_TAUGHT
from vdsg.senses.eye.quantiser import Quantiser
from vdsg.senses.eye.texture import CODES, TextureModel, texture_codes

Q = Quantiser()


def image(rows: int = 40, columns: int = 64, colour=(128, 128, 128)) -> np.ndarray:
    return np.tile(np.array(colour, np.uint8), (rows, columns, 1))


def test_a_flat_image_has_code_zero_everywhere():
    assert np.all(texture_codes(Q.bins(image())) == 0)


def test_stripes_give_their_direction():
    across = image()
    across[::2] = 0  # horizontal stripes: every pixel differs from the one above and below
    codes = texture_codes(Q.bins(across))
    assert np.all(codes == 4 * 3 + 0)
    down = image()
    down[:, ::2] = 0  # vertical stripes: every pixel differs from its left and right neighbours
    assert np.all(texture_codes(Q.bins(down)) == 0 * 4 + 3)


def test_a_pixel_takes_the_larger_change_of_its_two_neighbours():
    rgb = image(rows=3, columns=3, colour=(0, 0, 0))
    rgb[1, 1] = (255, 255, 255)  # a lone bright pixel
    codes = texture_codes(Q.bins(rgb))
    assert codes[1, 1] == 4 * 3 + 3
    assert codes[0, 1] == 4 * 3 and codes[2, 1] == 4 * 3, "above and below it see the vertical change"
    assert codes[1, 0] == 3 and codes[1, 2] == 3, "left and right of it see the horizontal change"
    assert codes[0, 0] == 0


def test_codes_reuse_the_vertical_levels_they_are_given():
    from vdsg.senses.eye.edges import change_levels

    rgb = np.random.default_rng(3).integers(0, 256, size=(40, 64, 3)).astype(np.uint8)
    bins = Q.bins(rgb)
    assert np.array_equal(texture_codes(bins), texture_codes(bins, change_levels(bins)))


def test_evidence_is_uniform_until_a_class_has_enough_samples_then_favours_its_codes():
    model = TextureModel(ModelSettings(min_samples=50))
    assert np.allclose(model.table(), -np.log(CODES) / ModelSettings().evidence_temper)
    codes = np.full((10, 10), 12)
    taught = np.full((10, 10), NOT_TAUGHT, np.int8)
    taught[:, :5] = Seen.WALL
    model.add(codes, taught)
    table = model.table()
    assert table[Seen.WALL, 12] > table[Seen.WALL, 3], "the wall learned its code"
    assert np.allclose(table[Seen.DOOR], table[Seen.DOOR][0]), "an untaught class stays uniform"


def test_a_histogram_is_halved_past_the_cap():
    model = TextureModel(ModelSettings(cap=100.0))
    taught = np.full((20, 20), int(Seen.WALL), np.int8)
    model.add(np.zeros((20, 20), np.int64), taught)
    assert model.counts[Seen.WALL].sum() <= 100.0
    assert model.counts[Seen.DOOR].sum() == 0


def test_texture_tells_apart_two_classes_of_the_same_colours():
    """Wall and door painted from the same two colours, the wall in horizontal courses, the door in
    vertical panels: colour alone cannot tell them apart; with the texture evidence the labels are right."""
    settings = ModelSettings(min_samples=20)
    dark, light = (60, 60, 60), (160, 160, 160)
    rgb = image(colour=(40, 40, 160))  # ceiling
    rgb[20:] = (120, 70, 20)  # floor
    rgb[8:32, :32] = dark
    rgb[8:32:2, :32] = light  # wall: courses
    rgb[8:32, 32:] = dark
    rgb[8:32, 32::2] = light  # door: panels
    truth = np.full((40, 64), int(Seen.CEILING), np.int8)
    truth[20:] = Seen.FLOOR
    truth[8:32, :32] = Seen.WALL
    truth[8:32, 32:] = Seen.DOOR
    bins = Q.bins(rgb)
    colours, texture = ClassModels(settings), TextureModel(settings)
    for cls in Seen:
        colours.add(cls, bins[truth == cls])
    colours.add(Seen.ENEMY, Q.bins(image(colour=(210, 20, 20)))[:10].ravel())
    colours.add(Seen.PICKUP, Q.bins(image(colour=(230, 230, 40)))[:10].ravel())
    colours.add_columns(np.array([int(Seen.WALL), int(Seen.DOOR)] * 32))
    codes = texture_codes(bins)
    texture.add(codes, truth)
    want = np.array([int(Seen.WALL)] * 32 + [int(Seen.DOOR)] * 32)
    blind = label_columns(bins, colours.evidence(), colours.votes(), colours.column_prior())
    seen = label_columns(bins, colours.evidence(), colours.votes(), colours.column_prior(),
                         texture=texture.evidence(codes))
    assert not np.array_equal(blind.label, want), "colour alone cannot separate them"
    assert np.array_equal(seen.label, want)
