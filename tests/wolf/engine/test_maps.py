"""The text map form, the shipped maps (text and generated binary agree), and level validation."""

from __future__ import annotations

from importlib import resources

import pytest

from vdsg.wolf.engine.constants import AMBUSHTILE, AREATILE, ELEVATORTILE, MAPSIZE
from vdsg.wolf.engine.level import setup_level
from vdsg.wolf.engine.maptext import map_from_text
from vdsg.wolf.engine.shipped import GAMEMAPS_NAME, MAPHEAD_NAME, build_shipped, shipped_levels, shipped_map_file
from vdsg.errors import MapFormatError

from .helpers import box_map


def test_regenerating_the_shipped_maps_gives_identical_bytes() -> None:
    folder = resources.files("vdsg.wolf.engine") / "maps"
    maphead, gamemaps = build_shipped()
    assert maphead == (folder / MAPHEAD_NAME).read_bytes()
    assert gamemaps == (folder / GAMEMAPS_NAME).read_bytes()


@pytest.mark.parametrize("slot", [0, 1, 2])
def test_each_shipped_map_has_what_the_issue_asks_for(slot: int) -> None:
    planes = shipped_map_file().load(slot)
    world = setup_level(planes, 0, 0, slot)  # easiest skill: what every skill has
    kinds = {a.kind for a in world.actors}
    locks = {d.lock for d in world.doors}
    items = {s.item for s in world.statics if s.bonus}
    assert len(world.doors) >= 2 and locks & {1, 2}, "doors and a locked door"
    assert "guard" in kinds
    for lock, key in ((1, "gold_key"), (2, "silver_key")):
        if lock in locks:
            assert key in items, "every locked door has its key on the map"
    assert items & {"ammo", "food", "first_aid"}
    assert ELEVATORTILE in planes.plane0


def test_shipped_maps_rise_in_difficulty() -> None:
    counts = [len(setup_level(planes, 3, 0, i).actors) for i, planes in enumerate(shipped_levels())]
    assert counts == sorted(counts) and counts[0] < counts[-1]


def test_areas_are_floor_regions_between_doors() -> None:
    planes = box_map({(10, y): "#" for y in range(1, 31)} | {(10, 5): "|"})
    west, east = planes.plane0[5 * MAPSIZE + 9], planes.plane0[5 * MAPSIZE + 11]
    assert west >= AREATILE and east >= AREATILE and west != east
    assert planes.plane0[20 * MAPSIZE + 3] == west  # one region, one area


def test_legend_entries_and_ambush_floor() -> None:
    planes = box_map({(3, 3): ">", (5, 5): "Q", (6, 6): "S"}, legend="  Q: officer stand east hard ambush")
    assert planes.plane1[5 * MAPSIZE + 5] == 116 + 72  # officer, hard tier, facing east
    assert planes.plane0[5 * MAPSIZE + 5] == AMBUSHTILE


@pytest.mark.parametrize("text, message", [
    ("map:\n" + "#" * 64, "no `name:`"),
    ("name: x\nmap:\n" + ("#" * 64 + "\n") * 63, "63 rows"),
    ("name: x\nmap:\n" + ("#" * 64 + "\n") * 10 + "#" * 63 + "\n" + ("#" * 64 + "\n") * 53, "63 characters"),
    ("name: x\nmap:\n" + ("#" * 64 + "\n") * 10 + "#" * 10 + "@" + "#" * 53 + "\n" + ("#" * 64 + "\n") * 53,
     "`@`"),
    ("name: x\nmap:\n" + "." + "#" * 63 + "\n" + ("#" * 64 + "\n") * 63, "edge"),
    ("name: x\nlegend:\n  q: dragon stand east\nmap:\n" + ("#" * 64 + "\n") * 63 + "#q" + "#" * 62 + "\n",
     "unknown legend entry"),
])
def test_bad_map_text_is_a_one_line_error(text: str, message: str) -> None:
    with pytest.raises(MapFormatError, match=message) as info:
        map_from_text(text)
    assert "\n" not in str(info.value)


def test_a_map_without_a_player_start_is_refused() -> None:
    with pytest.raises(MapFormatError, match="no player start"):
        setup_level(box_map({(6, 6): "S"}), 2, 0)


def test_a_map_without_an_elevator_is_refused() -> None:
    with pytest.raises(MapFormatError, match="no elevator"):
        setup_level(box_map({(3, 3): ">"}), 2, 0)


def test_a_map_open_at_its_edge_is_refused() -> None:
    planes = box_map({(3, 3): ">", (6, 6): "S"})
    plane0 = list(planes.plane0)
    plane0[5 * 64] = plane0[5 * 64 + 1]  # a floor on the west edge
    with pytest.raises(MapFormatError, match="open at its edge"):
        setup_level(type(planes)(planes.name, tuple(plane0), planes.plane1), 2, 0)


def test_difficulty_tiers_spawn_only_at_their_skill() -> None:
    legend = "  m: guard stand east medium\n  H: guard stand east hard"
    planes = box_map({(3, 3): ">", (6, 6): "S", (5, 5): "4", (7, 7): "m", (9, 9): "H"}, legend=legend)
    assert [len(setup_level(planes, skill, 0).actors) for skill in range(4)] == [1, 1, 2, 3]
