"""The summary's kill count says whose kills it counts: the map's (DOOM, monsters kill each other) or
the pilot's (an engine that reports kills_by_pilot); unknown where the engine never said."""

from vdsg.console import format_summary

BASE = {"outcome": "exit reached", "decisions": 10, "game_time_s": 1.0, "damage_dealt": 5.0,
        "shots_on_target": 1.0, "damage_taken": 0.0, "health_end": 100.0}


def test_doom_kills_are_the_maps() -> None:
    text = format_summary({**BASE, "kills_map": 7.0, "kills_by_pilot": None})
    assert "kills on the map 7 (the engine's count: it includes monsters killing each other)" in text


def test_an_engine_that_knows_says_all_by_the_pilot() -> None:
    text = format_summary({**BASE, "kills_map": 2.0, "kills_by_pilot": 2.0})
    assert "kills 2, all by the pilot" in text and "monsters killing" not in text


def test_a_count_never_reported_is_unknown_not_zero() -> None:
    assert "kills on the map unknown" in format_summary(BASE)
