"""UDMF maps: the TEXTMAP grammar, the reader's records, the same grid as the classic form, and
every map the vizdoom package ships."""

from __future__ import annotations

import glob
import os
from dataclasses import replace

import numpy as np
import omg
import pytest

from tests.navigator.synthetic import Room, Special, build_map
from tests.navigator.textmap_writer import textmap, write_pwad
from vdsg.doom.doors import analyse
from vdsg.doom.grid import DoomGrid, doom_body
from vdsg.doom.hexen_specials import Activation, to_doom, untranslated
from vdsg.doom.udmf import build_udmf_map, parse_textmap
from vdsg.doom.wad import DoomMap, load_map
from vdsg.errors import WadError

EXIT = 11


def classic_wad(doom_map: DoomMap, path) -> str:
    """The map as a classic PWAD (omgifol's MapEditor), one sidedef per used side."""
    editor = omg.MapEditor()
    index = {v: i for i, v in enumerate(doom_map.vertices)}
    for x, y in doom_map.vertices:
        editor.vertexes.append(omg.Vertex(int(x), int(y)))
    for s in doom_map.sectors:
        editor.sectors.append(omg.Sector(z_floor=int(s.floor), z_ceil=int(s.ceiling), type=s.special, tag=s.tag))
    for line in doom_map.linedefs:
        editor.sidedefs.append(omg.Sidedef(sector=line.front))
        front = len(editor.sidedefs) - 1
        back = 0xFFFF
        if line.back is not None:
            editor.sidedefs.append(omg.Sidedef(sector=line.back))
            back = len(editor.sidedefs) - 1
        editor.linedefs.append(omg.Linedef(vx_a=index[line.v1], vx_b=index[line.v2], front=front, back=back,
                                           flags=line.flags, action=line.special, tag=line.tag))
    for t in doom_map.things:
        editor.things.append(omg.Thing(x=int(t.x), y=int(t.y), type=t.type, angle=int(t.angle_deg), flags=t.flags))
    wad = omg.WAD()
    wad.maps[doom_map.name] = editor.to_lumps()
    wad.to_file(str(path))
    return str(path)


def small_level() -> DoomMap:
    """A start room, a manual door, a lift room called by switch and walk-over, an exit switch,
    a blue-keyed door and a blue key: every kind of special the navigator plans through."""
    rooms = [Room(0, 0, 256, 256), Room(256, 96, 272, 160, ceiling=0), Room(272, 0, 464, 256),
             Room(464, 32, 528, 160, floor=64, ceiling=192, tag=1), Room(528, 0, 720, 192, floor=64, ceiling=192),
             Room(720, 64, 736, 128, floor=64, ceiling=64), Room(736, 0, 900, 192, floor=64, ceiling=192)]
    specials = (Special(256, 96, 256, 160, 1, front=0), Special(272, 96, 272, 160, 1, front=2),
                Special(464, 32, 464, 160, 62, tag=1, front=2), Special(528, 32, 528, 160, 88, tag=1, front=4),
                Special(720, 64, 720, 128, 26, front=4), Special(736, 64, 736, 128, 26, front=6),
                Special(900, 80, 900, 112, EXIT, front=6))
    return build_map(rooms, specials, things=((5, 600, 100), (2011, 300, 40)), start=(48, 48), name="MAP01")


def same_records(a: DoomMap, b: DoomMap) -> None:
    assert (a.name, a.vertices, a.sectors, a.things) == (b.name, b.vertices, b.sectors, b.things)
    assert a.linedefs == b.linedefs


def same_grid(a: DoomMap, b: DoomMap, skill: int = 3) -> None:
    ga = DoomGrid(a, analyse(a, skill), doom_body(), skill)
    gb = DoomGrid(b, analyse(b, skill), doom_body(), skill)
    assert (ga.grid.origin, ga.grid.nx, ga.grid.ny) == (gb.grid.origin, gb.grid.nx, gb.grid.ny)
    for field in ("free", "edges", "protected", "lock", "edge_cost"):
        assert np.array_equal(getattr(ga.grid, field), getattr(gb.grid, field)), field
    assert np.array_equal(ga.centre_sector, gb.centre_sector)
    assert ga.grid.free.any()


# ----- classic and UDMF give the same map ---------------------------------------------------------


@pytest.mark.parametrize("namespace", ["doom", "zdoom"])
def test_a_small_map_reads_the_same_in_both_formats(tmp_path, namespace):
    classic = load_map(classic_wad(small_level(), tmp_path / "classic.wad"), "MAP01")
    udmf_path = write_pwad(classic, tmp_path / "udmf.wad", namespace)
    udmf = load_map(str(udmf_path), "MAP01")
    assert udmf.source == str(udmf_path)
    same_records(classic, udmf)
    same_grid(classic, udmf)
    features = analyse(udmf, 3)
    assert sorted(features.doors) == [1, 5] and features.doors[5].key == "blue"
    assert sorted(features.lifts) == [3]
    assert features.exits and {ex.trigger for ex in features.exits} == {"switch"}


def test_e1m1_in_the_doom_namespace_is_the_same_map_and_grid(tmp_path, iwad, e1m1):
    udmf = load_map(iwad, "E1M1", [str(write_pwad(e1m1, tmp_path / "e1m1.wad", "doom"))])
    same_records(e1m1, udmf)
    same_grid(e1m1, udmf)


def test_e1m1_in_the_zdoom_namespace_is_the_same_grid(tmp_path, iwad, e1m1):
    udmf = load_map(iwad, "E1M1", [str(write_pwad(e1m1, tmp_path / "e1m1.wad", "zdoom"))])
    assert (udmf.vertices, udmf.sectors, udmf.things) == (e1m1.vertices, e1m1.sectors, e1m1.things)
    differ = [(a, b) for a, b in zip(e1m1.linedefs, udmf.linedefs) if a != b]
    # Only the specials the writer had no Hexen translation for differ, and they read back as
    # untranslated (minus the number written) with the geometry unchanged.
    assert differ and all(b.special == -a.special and replace(b, special=a.special) == a for a, b in differ)
    assert untranslated(udmf) == [(b.index, a.special) for a, b in differ]
    same_grid(e1m1, udmf)
    fa, fb = analyse(e1m1, 3), analyse(udmf, 3)
    assert fa.doors == fb.doors and fa.lifts == fb.lifts and fa.exits == fb.exits and fa.keys == fb.keys


# ----- every scenario the vizdoom package ships ---------------------------------------------------


def shipped_scenarios() -> list[str]:
    import vizdoom

    return sorted(glob.glob(os.path.join(os.path.dirname(vizdoom.__file__), "scenarios", "*.wad")))


def test_the_package_ships_udmf_scenarios():
    paths = shipped_scenarios()
    assert len(paths) >= 10
    for path in paths:
        wad = omg.WadIO(path)
        try:
            names = [e.name for e in wad.entries]
        finally:
            wad.close()
        assert names[names.index("MAP01") + 1] == "TEXTMAP", path


def test_map_names_lists_classic_and_udmf_maps(iwad):
    from vdsg.doom.wad import map_names

    assert map_names(iwad)[:2] == ["E1M1", "E1M2"] and len(map_names(iwad)) >= 9
    for path in shipped_scenarios():
        assert "MAP01" in map_names(path), path


@pytest.mark.parametrize("path", shipped_scenarios(), ids=os.path.basename)
def test_every_shipped_scenario_map_loads_with_a_grid(path):
    doom_map = load_map(path, "MAP01")
    assert doom_map.linedefs and doom_map.sectors and doom_map.things
    grid = DoomGrid(doom_map, analyse(doom_map, 3), doom_body(), 3)
    assert grid.grid.free.sum() > 0
    starts = {t.type for t in doom_map.things} & {1, 11}  # a player start or a deathmatch start
    assert starts


# ----- the grammar's lexical rules ------------------------------------------------------------------


def test_values_of_every_kind():
    tm = parse_textmap('''
        NameSpace = "zdoom";   // a comment
        /* a block
           comment */ thing // between
        {
          X = -16.5; y = 2.5e1; type = 0x7D9; angle = 010; id = +3;
          comment = "say \\"hi\\" \\\\ there"; ambush = TRUE; dm = false; renderstyle = add;
        }
    ''')
    assert tm.globals["namespace"].value == "zdoom"
    (thing,) = tm.of("thing")
    f = thing.fields
    assert f["x"].value == -16.5 and f["y"].value == 25.0 and f["x"].kind == "float"
    assert (f["type"].value, f["angle"].value, f["id"].value) == (2009, 8, 3)
    assert f["comment"].value == 'say "hi" \\ there'
    assert f["ambush"].value is True and f["dm"].value is False
    assert (f["renderstyle"].kind, f["renderstyle"].value) == ("keyword", "add")


def test_a_lone_zero_and_a_repeated_key():
    tm = parse_textmap("namespace = \"doom\"; vertex { x = 0; x = 5; y = 0.0; }")
    (v,) = tm.of("vertex")
    assert v.fields["x"].value == 5 and v.fields["y"].value == 0.0


@pytest.mark.parametrize("text, where", [
    ('namespace = "doom";\nvertex { x = 1 y = 2; }', "line 2, column 16: unexpected `y`"),
    ('namespace = "doom";\nvertex { x = "open; }', "line 2"),
    ('namespace = "doom";\n/* never closed\nvertex { x = 1; }', "line 2, column 1"),
    ('namespace = "doom";\nvertex { x = 1;', "the text ends"),
    ('namespace = "doom";\nvertex { x = \x07; }', "line 2, column 14: unexpected `?`"),
    ('namespace = "doom";\n  = 4;', "line 2, column 3"),
])
def test_a_malformed_textmap_is_one_line_naming_where(text, where):
    with pytest.raises(WadError) as info:
        build_udmf_map("MAP01", "x.wad", text)
    message = str(info.value)
    assert where in message and "\n" not in message and "\x07" not in message
    assert message.startswith("the textmap of map `MAP01` in `x.wad` is malformed")


@pytest.mark.parametrize("text, expected", [
    ("vertex { x = 1; y = 1; }", "does not name its namespace"),
    ('namespace = "skulltag";', "udmf namespace `skulltag`, which is not supported"),
    ('namespace = "doom"; vertex { x = 1; }', "the vertex at line 1 has no `y`"),
    ('namespace = "doom"; vertex { x = "one"; y = 1; }', "`x` at line 1 is not a number"),
    ('namespace = "doom"; vertex { x = 0; y = 0; } sector { } sidedef { sector = 0; }\n'
     'linedef { v1 = 0; v2 = 1; sidefront = 0; }', "linedef at line 2 points at a vertex"),
    ('namespace = "doom"; sidedef { sector = 3; }', "names sector 3, of 0"),
    ('namespace = "doom"; vertex { x = 0; y = 0; } vertex { x = 1; y = 0; } sector { } sidedef { sector = 0; }'
     ' linedef { v1 = 0; v2 = 1; sidefront = 0; blocking = 1; }', "`blocking` at line 1 is not true or false"),
])
def test_a_wrong_map_is_one_line_naming_the_block(text, expected):
    with pytest.raises(WadError, match="^map `MAP01` in `x.wad` |^the textmap of map") as info:
        build_udmf_map("MAP01", "x.wad", text)
    assert expected in str(info.value)


def test_a_malformed_textmap_in_a_wad_is_refused_by_load_map(tmp_path):
    path = tmp_path / "bad.wad"
    wad = omg.WadIO(str(path))
    wad.insert("MAP01", b"")
    wad.insert("TEXTMAP", b'namespace = "zdoom";\nthing { x = 1; y = 2 }\n')
    wad.insert("ENDMAP", b"")
    wad.save()
    wad.close()
    with pytest.raises(WadError, match=r"is malformed at line 2, column 22: unexpected `}`"):
        load_map(str(path), "MAP01")


# ----- Hexen specials -------------------------------------------------------------------------------


def test_hexen_doors_lifts_and_exits_become_doom_numbers():
    use, use_r = Activation(use=True), Activation(use=True, repeat=True)
    cross_r = Activation(cross=True, repeat=True)
    assert to_doom(12, (0, 16, 150), use_r) == (1, 0)  # Door_Raise on its own line: DR door
    assert to_doom(12, (0, 64, 150), use_r) == (117, 0)  # blazing
    assert to_doom(13, (0, 16, 150, 130), use_r) == (26, 0)  # any blue key
    assert to_doom(13, (0, 16, 150, 4), use_r) == (28, 0)  # the red skull
    assert to_doom(13, (7, 16, 150, 3), use) == (137, 7)  # a yellow-keyed switch door, once
    assert to_doom(11, (7, 16), cross_r) == (86, 7)
    assert to_doom(202, (7, 16, 1, 0, 0), use_r) == (61, 7)  # Generic_Door, open and stay
    assert to_doom(62, (3, 32, 105), cross_r) == (88, 3)
    assert to_doom(206, (3, 32, 105, 0), use) == (21, 3)
    assert to_doom(243, (0,), Activation(cross=True)) == (52, 0)
    assert to_doom(244, (0,), Activation(impact=True)) == (198, 0)
    assert to_doom(0, (), use) == (0, 0)


def test_what_has_no_doom_equivalent_is_kept_untranslated():
    assert to_doom(80, (1, 0, 0), Activation(use=True)) == (-80, 1)  # ACS_Execute
    assert to_doom(10, (4, 16), Activation(use=True)) == (-10, 4)  # Door_Close
    assert to_doom(12, (0, 16, 150), Activation(cross=True)) == (-12, 0)  # a manual door walked over
    assert to_doom(13, (0, 16, 150, 99), Activation(use=True)) == (-13, 0)  # an unknown lock
    assert to_doom(243, (0,), Activation()) == (-243, 0)  # an exit nothing sets off
    text = textmap(small_level(), "zdoom").replace("special = 12;", "special = 80;", 1)
    doom_map = build_udmf_map("MAP01", "x.wad", text)
    (line, number), = untranslated(doom_map)
    assert number == 80 and doom_map.linedefs[line].special == -80
