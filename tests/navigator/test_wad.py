"""Reading maps with omgifol: the records, map names, PWAD override, and every WadError."""

from __future__ import annotations

import omg
import pytest

from vdsg.errors import WadError
from vdsg.doom.wad import load_map, normalise_map_name
from tests.navigator.synthetic import Room, build_map


def test_e1m1_record_counts_are_the_wads(e1m1):
    assert (len(e1m1.vertices), len(e1m1.linedefs), len(e1m1.sectors), len(e1m1.things)) == (
        1196, 1175, 182, 292)
    start = e1m1.player_start()
    assert (start.x, start.y, start.angle_deg) == (-416.0, 256.0, 0.0)
    exit_line = next(ln for ln in e1m1.linedefs if ln.special == 11)
    assert (exit_line.v1, exit_line.v2, exit_line.front, exit_line.back) == (
        (-400.0, 1280.0), (-400.0, 1312.0), 67, None)
    assert exit_line.impassable and not exit_line.two_sided


def test_thing_flags_decide_presence_by_skill(e1m1):
    monsters = {3004, 9, 3001, 3002, 58}
    counts = {skill: sum(t.type in monsters and t.present_at(skill) for t in e1m1.things)
              for skill in (1, 3, 5)}
    assert counts == {1: 17, 3: 29, 5: 46}  # docs/doom.md §4, equal to ViZDoom's object counts


@pytest.mark.parametrize("name, expected", [("e1m1", "E1M1"), (" E2M3 ", "E2M3"), ("map07", "MAP07")])
def test_map_names_of_both_styles(name, expected):
    assert normalise_map_name(name) == expected


@pytest.mark.parametrize("name", ["E1", "MAP1", "level1", "E10M1", ""])
def test_a_bad_map_name_is_refused(name):
    with pytest.raises(WadError, match="is not a map name"):
        normalise_map_name(name)


def test_missing_file(tmp_path):
    path = tmp_path / "nothing.wad"
    with pytest.raises(WadError) as info:
        load_map(str(path), "E1M1")
    assert f"`{path}`" in str(info.value) and "does not exist" in str(info.value)
    assert not path.exists()  # omgifol would have created it; the reader checks first


def test_a_file_that_is_not_a_wad(tmp_path):
    path = tmp_path / "notes.wad"
    path.write_text("this is not a WAD file\n" * 4)
    with pytest.raises(WadError, match="is not a wad file") as info:
        load_map(str(path), "E1M1")
    assert f"`{path}`" in str(info.value)
    assert "\n" not in str(info.value)


def test_an_unknown_map(iwad):
    with pytest.raises(WadError, match=r"map `E9M9` is not in") as info:
        load_map(iwad, "e9m9")
    assert f"`{iwad}`" in str(info.value)


def test_a_later_pwad_overrides_the_map(tmp_path, iwad):
    small = build_map([Room(0, 0, 256, 256)], start=(64, 64), name="E1M1")
    editor = omg.MapEditor()
    for x, y in small.vertices:
        editor.vertexes.append(omg.Vertex(int(x), int(y)))
    index = {v: i for i, v in enumerate(small.vertices)}
    editor.sectors.append(omg.Sector(z_floor=0, z_ceil=128))
    for line in small.linedefs:
        editor.sidedefs.append(omg.Sidedef(sector=0))
        editor.linedefs.append(omg.Linedef(vx_a=index[line.v1], vx_b=index[line.v2],
                                           front=len(editor.sidedefs) - 1, flags=1))
    editor.things.append(omg.Thing(x=64, y=64, type=1, angle=90, flags=7))
    wad = omg.WAD()
    wad.maps["E1M1"] = editor.to_lumps()
    path = tmp_path / "small.wad"
    wad.to_file(str(path))
    overridden = load_map(iwad, "E1M1", [str(path)])
    assert overridden.source == str(path)
    assert len(overridden.linedefs) == len(small.linedefs)
    assert overridden.player_start().angle_deg == 90.0
    # A map the PWAD lacks still comes from the IWAD.
    assert load_map(iwad, "E1M2", [str(path)]).source == iwad


def test_a_skill_out_of_range_is_refused(iwad):
    from vdsg.errors import EngineError
    from vdsg.doom.mapsource import navigator_from_wad

    with pytest.raises(EngineError, match="skill `7` is not between 1 and 5"):
        navigator_from_wad(iwad, "E1M1", skill=7)
