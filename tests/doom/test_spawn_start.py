"""The navigator's spawn: player 1's start, else the first deathmatch start, else a one-line error."""

from __future__ import annotations

import pytest

from vdsg.doom.wad import DEATHMATCH_START, DoomMap, Thing
from vdsg.errors import WadError


def a_map(*types: int) -> DoomMap:
    things = tuple(Thing(i, t, 10.0 * i, 0.0, 0.0, 7) for i, t in enumerate(types))
    return DoomMap("MAP01", "test.wad", (), (), (), things)


def test_player_one_start_wins():
    assert a_map(DEATHMATCH_START, 2, 1).spawn_start().type == 1


def test_a_map_with_only_deathmatch_starts_spawns_at_the_first():
    start = a_map(3001, DEATHMATCH_START, DEATHMATCH_START).spawn_start()
    assert start.type == DEATHMATCH_START and start.index == 1


def test_a_map_with_no_start_is_refused():
    with pytest.raises(WadError, match="no start for player 1 and no deathmatch start"):
        a_map(3001).spawn_start()
