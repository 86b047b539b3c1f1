"""Shared fixtures: the embedded Freedoom IWAD and its E1M1 navigator (built once per session)."""

from __future__ import annotations

import os

import pytest


@pytest.fixture(scope="session")
def iwad() -> str:
    import vizdoom

    return os.path.join(os.path.dirname(vizdoom.__file__), "freedoom1.wad")


@pytest.fixture(scope="session")
def e1m1(iwad):
    from vdsg.doom.wad import load_map

    return load_map(iwad, "E1M1")


@pytest.fixture()
def e1m1_nav(iwad):
    from vdsg.doom.mapsource import navigator_from_wad

    return navigator_from_wad(iwad, "E1M1", skill=3)
