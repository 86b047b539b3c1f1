"""The working image: nearest-sample shrink, status-bar crop, and the 512-bin dark-weighted quantiser."""

import numpy as np
import pytest

from vdsg.senses.eye.quantiser import BINS, LEVELS, FrameError, Quantiser, colour_name, shrink


def test_512_bins_eight_levels_per_channel():
    q = Quantiser()
    every = np.stack(np.meshgrid(np.arange(256), np.arange(0, 256, 5), np.arange(0, 256, 7), indexing="ij"), -1)
    bins = q.bins(every.astype(np.uint8))
    assert BINS == 512 and LEVELS == 8
    assert bins.min() == 0 and bins.max() == 511
    assert len(np.unique(q.table)) == 8


def test_bin_is_the_three_levels_in_order():
    q = Quantiser()
    t = q.table
    px = np.array([[[200, 30, 3]]], dtype=np.uint8)
    assert q.bins(px)[0, 0] == t[200] * 64 + t[30] * 8 + t[3]


def test_levels_are_placed_toward_the_dark_end():
    widths = np.diff(Quantiser().edges)
    assert widths[0] == widths.min() and widths[-1] == widths.max()
    assert np.all(np.diff(widths) > 0), "each level is wider than the darker one below it"
    assert Quantiser().edges[4] < 128, "half the levels lie in the darker half of the range"
    uniform = Quantiser(exponent=1.0).edges
    assert np.all(np.diff(np.diff(uniform)) == 0)


def test_representative_colour_lies_inside_its_bin():
    q = Quantiser()
    for b in (0, 7, 63, 200, 511):
        rgb = np.array([[q.colour(b)]], dtype=np.uint8)
        assert q.bins(rgb)[0, 0] == b


def test_colour_names():
    assert colour_name((0, 0, 0)) == "black"
    assert colour_name((128, 128, 128)) == "grey"
    assert colour_name((250, 250, 250)) == "white"
    assert colour_name((220, 20, 20)) == "red"
    assert colour_name((110, 70, 30)) == "brown"
    assert colour_name((30, 200, 40)) == "green"
    assert colour_name((30, 40, 220)) == "blue"


def test_shrink_takes_the_pixel_under_each_working_centre():
    frame = np.arange(240 * 320).reshape(240, 320)
    small = shrink(frame)
    assert small.shape == (40, 64)
    assert small[0, 0] == frame[3, 2] and small[39, 63] == frame[237, 317]


def test_status_bar_is_cut_before_shrinking():
    frame = np.zeros((240, 320, 3), dtype=np.uint8)
    frame[200:] = 255  # a bright status bar 40 rows high
    assert shrink(frame, status_bar_rows=40).max() == 0
    assert shrink(frame).max() == 255


def test_bad_frames_are_refused_with_a_one_line_error():
    with pytest.raises(FrameError, match="shape"):
        shrink(np.zeros((10, 10, 3)))
    with pytest.raises(FrameError, match="status bar"):
        shrink(np.zeros((240, 320, 3)), status_bar_rows=240)
    with pytest.raises(FrameError, match="channels"):
        Quantiser().bins(np.zeros((4, 4, 4), dtype=np.uint8))
