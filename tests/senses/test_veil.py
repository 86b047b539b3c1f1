"""The veil: a screen-wide flash blended over a scene is lifted, and an unflashed scene is left alone."""

import numpy as np

from vdsg.senses.eye.veil import Veil


def scene(seed: int = 0) -> np.ndarray:
    """A 40×64 scene of varied colours with some black in it, as DOOM views have in their shadows."""
    rng = np.random.default_rng(seed)
    rgb = rng.integers(0, 256, size=(40, 64, 3)).astype(np.uint8)
    rgb[:4] = 0  # a dark band
    return rgb


def flashed(rgb: np.ndarray, colour: tuple[int, int, int], a: float) -> np.ndarray:
    """What a blend toward `colour` by fraction `a` shows: (1 − a)·c + a·B, rounded to bytes."""
    return np.round((1 - a) * rgb.astype(float) + a * np.array(colour, float)).astype(np.uint8)


def test_a_red_flash_is_lifted_back_to_the_scene():
    original = scene()
    shown = flashed(original, (255, 0, 0), 0.3)
    lifted = Veil().lift(shown)
    assert np.abs(lifted.astype(int) - original.astype(int)).max() <= 2
    assert np.abs(shown.astype(int) - original.astype(int)).max() > 60, "the flash itself was large"


def test_the_cast_is_the_flash_colour_times_its_strength():
    cast = Veil().cast(flashed(scene(), (255, 0, 0), 0.3))
    assert np.allclose(cast, [0.3 * 255, 0, 0], atol=1.5)


def test_a_gold_flash_is_lifted_part_of_the_way():
    original = scene(1)
    shown = flashed(original, (215, 186, 69), 0.25)
    lifted = Veil().lift(shown)
    before = np.abs(shown.astype(int) - original.astype(int)).mean()
    after = np.abs(lifted.astype(int) - original.astype(int)).mean()
    assert after < 0.5 * before


def test_an_unflashed_scene_is_returned_as_it_is():
    original = scene()
    assert Veil().lift(original) is original


def test_a_weak_colour_cast_below_the_least_is_left_alone():
    original = scene()
    shown = flashed(original, (255, 0, 0), 0.04)  # a cast of 10 of 255, under the default 16
    assert Veil().lift(shown) is shown


def test_a_frame_that_is_all_one_colour_is_not_lifted():
    red = np.zeros((40, 64, 3), np.uint8)
    red[..., 0] = 255
    assert Veil().lift(red) is red
    grey = np.full((40, 64, 3), 90, np.uint8)
    assert Veil().lift(grey) is grey


def test_the_eye_lifts_a_flash_only_on_an_engine_that_flashes():
    """A view blended 30% toward red: an eye taught the unflashed scene reads it as before on an
    engine that declares flashes, and is fooled by it where the engine declares none."""
    from dataclasses import replace

    from tests.senses import synthetic as syn
    from tests.senses.test_labelling import UNITS, trained_models
    from vdsg.senses.eye.classes import Seen
    from vdsg.senses.eye.model import Eye, EyeSettings

    scene = ([syn.column(Seen.WALL, 12, 28)] * 40 + [syn.column(Seen.DOOR, 9, 31)] * 24)
    plain = syn.render(scene)
    plain[:, :8] = 0  # a shadow: the darkest pixels a DOOM view has somewhere
    shown = flashed(plain, (255, 0, 0), 0.3)
    settings = EyeSettings(texture=False)  # the colour models alone, as taught below
    eyes = {flag: Eye(replace(UNITS, flashes=flag), settings=settings) for flag in (True, False)}
    for eye in eyes.values():
        eye.models = trained_models()
    expected = eyes[True].look(plain).labels.label
    assert np.array_equal(eyes[True].look(shown).labels.label, expected)
    assert not np.array_equal(eyes[False].look(shown).labels.label, expected)
