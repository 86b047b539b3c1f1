"""The causal plan on small maps: each kind of machinery on the way to the exit is used."""

from __future__ import annotations

from vdsg.doom.levelplan import LevelPlanner, precheck
from vdsg.doom.machinery import Machinery
from vdsg.doom.wad import LINE_IMPASSABLE, LINE_TWO_SIDED, DoomMap, Linedef, Sector, Thing
from tests.navigator.synthetic import ALL_SKILLS, Room, Special, build_map

EXIT_SWITCH = 11


def _plan(rooms, specials, things=(), start=(64, 64)):
    return LevelPlanner(build_map(rooms, tuple(specials), things, start=start)).plan()


def _door_between(special_on_faces=None, tag=0):
    """Room A (start), a closed door sector, room B with the exit switch on its east wall."""
    rooms = [Room(0, 0, 256, 256), Room(256, 96, 272, 160, ceiling=0, tag=tag), Room(272, 0, 528, 256)]
    specials = [Special(528, 112, 528, 144, EXIT_SWITCH, front=2)]
    if special_on_faces:
        specials += [Special(256, 96, 256, 160, special_on_faces, front=0),
                     Special(272, 96, 272, 160, special_on_faces, front=2)]
    return rooms, specials


def test_a_keyed_door_needs_its_key_first():
    rooms, specials = _door_between(26)
    plan = _plan(rooms, specials, things=((5, 200, 200),))
    assert plan.reachable and [s.kind for s in plan.steps] == ["key", "push", "exit"]
    assert plan.keys_needed == ["blue"] and plan.steps[1].line is not None
    assert plan.sentence().startswith("to the exit: the blue key in") and "blue door" in plan.sentence()
    locked = _plan(rooms, specials)
    assert not locked.reachable and "blue" in locked.missing


def test_a_remote_switch_opens_the_door_by_tag():
    rooms, specials = _door_between(tag=7)
    specials.append(Special(0, 96, 0, 160, 103, tag=7, front=0))
    plan = _plan(rooms, specials)
    assert [s.kind for s in plan.steps] == ["switch", "exit"]
    assert plan.steps[0].sectors == (1,) and plan.steps[0].facing_deg is not None
    assert "switch that opens a door" in plan.sentence()
    assert not _plan(*_door_between(tag=7)).reachable


def test_a_lift_lowered_by_a_switch_is_ridden_up():
    rooms = [Room(0, 0, 256, 256, ceiling=256), Room(256, 64, 320, 192, floor=96, ceiling=256, tag=5),
             Room(320, 0, 576, 256, floor=96, ceiling=256)]
    specials = [Special(0, 96, 0, 160, 62, tag=5, front=0),
                Special(576, 112, 576, 144, EXIT_SWITCH, front=2)]
    plan = _plan(rooms, specials)
    assert [s.kind for s in plan.steps] == ["switch", "exit"]
    assert "lowers a lift" in plan.steps[0].words
    assert not _plan(rooms, specials[1:]).reachable


def test_a_teleporter_crosses_to_a_room_with_no_other_way_in():
    rooms = [Room(0, 0, 256, 256), Room(256, 96, 320, 160), Room(600, 0, 856, 256, tag=3)]
    specials = [Special(256, 96, 256, 160, 97, tag=3, front=0),
                Special(856, 112, 856, 144, EXIT_SWITCH, front=2)]
    plan = _plan(rooms, specials, things=((14, 700, 128),))
    assert [s.kind for s in plan.steps] == ["teleport", "exit"]
    assert not _plan(rooms, specials).reachable  # no destination thing: the missing piece
    assert "exit line" in _plan(rooms, specials).missing


def test_a_walk_over_line_opens_a_door_elsewhere():
    rooms, specials = _door_between(tag=4)
    rooms.append(Room(0, 256, 256, 512))
    specials.append(Special(0, 256, 256, 256, 2, tag=4, front=0))
    plan = _plan(rooms, specials)
    assert [s.kind for s in plan.steps] == ["walk", "exit"]
    assert "line to cross that opens a door" in plan.sentence()


def test_a_floor_raised_by_a_switch_bridges_a_pit():
    rooms = [Room(0, 0, 256, 256), Room(256, 0, 384, 256, floor=-128, tag=6), Room(384, 0, 640, 256)]
    specials = [Special(0, 96, 0, 160, 18, tag=6, front=0),
                Special(640, 112, 640, 144, EXIT_SWITCH, front=2)]
    plan = _plan(rooms, specials)
    assert [s.kind for s in plan.steps] == ["switch", "exit"]
    assert "raises a floor" in plan.steps[0].words
    assert not _plan(rooms, specials[1:]).reachable


def test_the_secret_exit_only_when_no_normal_exit_is_reachable():
    rooms, specials = _door_between(26)
    specials.append(Special(0, 96, 0, 160, 51, front=0))
    plan = _plan(rooms, specials)
    assert plan.reachable and plan.secret
    with_key = _plan(rooms, specials, things=((5, 200, 200),))
    assert with_key.reachable and not with_key.secret


def test_a_boss_sector_opens_when_the_bosses_die():
    rooms, specials = _door_between(tag=666)
    plan = _plan(rooms, specials)
    assert [s.kind for s in plan.steps] == ["kill", "exit"] and plan.steps[0].line is None
    assert "kill the bosses" in plan.sentence()


def test_a_step_says_where_to_stand_and_which_way_to_face():
    rooms, specials = _door_between(tag=7)
    specials.append(Special(0, 96, 0, 160, 103, tag=7, front=0))
    switch = _plan(rooms, specials).steps[0]
    x, y = switch.stand[0]
    assert 0 < x <= 64 and switch.aim[0] == 0.0 and 96 <= switch.aim[1] <= 160  # on the switch
    assert 90 < switch.facing_deg < 270  # facing west, at the switch


def test_a_strip_two_radii_wide_between_higher_floors_is_bridged():
    # A 32-unit strip 24 below the floor before it, 8 below the one after: the body's box always
    # overlaps one of the higher floors, so the engine steps 0 → 8 and never climbs out of the strip.
    rooms = [Room(0, 0, 264, 256), Room(264, 0, 296, 256, floor=-24), Room(296, 0, 552, 256, floor=8)]
    doom_map = build_map(rooms, (Special(552, 112, 552, 144, EXIT_SWITCH, front=2),), start=(64, 64))
    assert not LevelPlanner(doom_map).plan().reachable  # the strict grid drops into the strip
    plan, planner = precheck(doom_map)
    assert plan.reachable and plan.relaxed and [s.kind for s in plan.steps] == ["exit"]
    assert planner.regions.doom_grid.touch_edge
    assert plan.unroutable == ["the exit (reached only on the relaxed grid)"]
    assert plan.sentence().endswith("not on the navigator's grid: the exit (reached only on the relaxed grid)")
    wider = [rooms[0], Room(264, 0, 328, 256, floor=-24), Room(328, 0, 584, 256, floor=8)]
    too_wide = build_map(wider, (Special(584, 112, 584, 144, EXIT_SWITCH, front=2),), start=(64, 64))
    plan = precheck(too_wide)[0]  # 64 wide: no grid bridges it, a running jump does
    assert plan.reachable and plan.unroutable and "running jump" in plan.sentence()


def _trench(width: float, far_floor: float = 64.0):
    """A ledge at 64, a trench at 0 `width` units wide, a far ledge with the exit switch."""
    rooms = [Room(0, 0, 384, 256, floor=64, ceiling=256), Room(384, 0, 384 + width, 256, ceiling=256),
             Room(384 + width, 0, 640 + width, 256, floor=far_floor, ceiling=256)]
    exit_switch = Special(640 + width, 112, 640 + width, 144, EXIT_SWITCH, front=2)
    return build_map(rooms, (exit_switch,), start=(64, 128))


def test_a_running_jump_crosses_a_trench_no_stair_climbs_out_of():
    # The engine's fall (2, 3, 4 ... units a tic) and a run-up of 320 units: the box crosses some
    # 90 units of open gap before it has fallen 24, so a 112-wide trench is crossed, a 160-wide not.
    assert not LevelPlanner(_trench(112)).plan().reachable  # no jump on the plain grid
    plan, planner = precheck(_trench(112))
    assert plan.reachable and not plan.relaxed and [s.kind for s in plan.steps] == ["exit"]
    assert len(plan.unroutable) == 1 and plan.unroutable[0].startswith("a running jump from (392, ")  # the only one
    jump = next(iter(planner.regions.jump_links.values()))
    assert jump.run_up[0] < 100 and jump.landing_point[0] > 384 + 112 - 16  # on the far ledge
    assert not precheck(_trench(160))[0].reachable
    assert not precheck(_trench(112, far_floor=96))[0].reachable  # 32 above the takeoff: too high


def test_two_switches_raising_one_floor_by_a_fixed_amount_add_up():
    # The pit is 64 deep; each switch raises its floor 32 from where it is: both are needed.
    rooms = [Room(0, 0, 256, 256), Room(256, 0, 384, 256, floor=-64, tag=5), Room(384, 0, 640, 256)]
    exit_switch = Special(640, 112, 640, 144, EXIT_SWITCH, front=2)
    one = [Special(0, 96, 0, 160, 14, tag=5, front=0), exit_switch]
    assert not _plan(rooms, one).reachable
    two = one + [Special(0, 16, 0, 64, 14, tag=5, front=0)]
    plan = _plan(rooms, two)
    assert [s.kind for s in plan.steps] == ["switch", "switch", "exit"]


def test_a_map_with_no_exit_line_ends_when_its_bosses_die():
    rooms = [Room(0, 0, 512, 512)]
    assert "no exit line" in _plan(rooms, []).missing
    plan = _plan(rooms, [], things=((16, 400, 400),))  # a Cyberdemon
    assert plan.reachable and [s.kind for s in plan.steps] == ["kill"]
    assert "kill the Cyberdemon" in plan.sentence()


def _vertex_on_a_cell_row():
    """A room cut by a diagonal from a vertex on its west wall at y = 200 (a row of cell centres:
    16-unit cells centred at 8 + 16k): below it the floor at 0, above it a ledge at 64. The
    diagonal comes first in the WAD, the west wall's upper piece after it; the exit switch is on
    the east wall, north of the row, on the low floor."""
    low, ledge = 0, 1
    walls = [((0, 200), (512, 456), LINE_TWO_SIDED, 0, low, ledge),
             ((512, 0), (0, 0), LINE_IMPASSABLE, 0, low, None),
             ((512, 456), (512, 340), LINE_IMPASSABLE, 0, low, None),
             ((512, 340), (512, 300), LINE_IMPASSABLE, EXIT_SWITCH, low, None),
             ((512, 300), (512, 0), LINE_IMPASSABLE, 0, low, None),
             ((0, 0), (0, 200), LINE_IMPASSABLE, 0, low, None),
             ((0, 200), (0, 512), LINE_IMPASSABLE, 0, ledge, None),
             ((0, 512), (512, 512), LINE_IMPASSABLE, 0, ledge, None),
             ((512, 512), (512, 456), LINE_IMPASSABLE, 0, ledge, None)]
    lines = tuple(Linedef(i, v1, v2, flags, special, 0, front, back)
                  for i, (v1, v2, flags, special, front, back) in enumerate(walls))
    vertices = tuple(sorted({ln.v1 for ln in lines} | {ln.v2 for ln in lines}))
    sectors = (Sector(low, 0.0, 128.0, 0, 0), Sector(ledge, 64.0, 192.0, 0, 0))
    return DoomMap("MAP01", "<synthetic>", vertices, lines, sectors,
                   (Thing(0, 1, 256.0, 64.0, 90.0, ALL_SKILLS),))


def test_a_row_through_a_shared_vertex_takes_the_sector_just_above_it():
    # At y = 200 the diagonal and the wall's upper piece both cross at x = 0; just above the row
    # the diagonal lies east of the wall, so the row east of the vertex is the low floor, not the
    # ledge (read the other way, a wall of 64-unit steps would cut the room in two).
    doom_map = _vertex_on_a_cell_row()
    planner = LevelPlanner(doom_map)
    grid = planner.regions.doom_grid
    row = grid.centre_sector[grid.grid.cell_of(256.0, 200.0).iy]
    xs = grid.grid.centres_x()
    assert set(row[(xs > 0) & (xs < 512)]) == {0}
    assert Machinery(doom_map).sector_at(256.0, 200.0) == 0
    assert Machinery(doom_map).sector_at(256.0, 400.0) == 1
    plan = planner.plan()
    assert plan.reachable and not plan.relaxed and [s.kind for s in plan.steps] == ["exit"]


def test_a_lift_goes_down_to_a_neighbour_that_a_line_lowered_first():
    # The pilot starts in a pit (-112) with two switches: one lowers the floor beside the lift
    # into the pit (8 → -112), the other calls the lift (up at 40). At the map's start heights
    # the lift's low end is 8, out of reach from the pit; the engine reckons it when called, so
    # with the floor beside it lowered first it comes down to -112 and carries the pilot up.
    rooms = [Room(0, 0, 256, 256, floor=-112), Room(256, 0, 384, 256, floor=8, tag=1),
             Room(384, 64, 448, 192, floor=40, tag=2), Room(448, 0, 704, 256, floor=40)]
    specials = [Special(0, 32, 0, 96, 23, tag=1, front=0), Special(0, 160, 0, 224, 62, tag=2, front=0),
                Special(704, 112, 704, 144, EXIT_SWITCH, front=3)]
    doom_map = build_map(rooms, tuple(specials), start=(128, 128))
    machinery = Machinery(doom_map)
    lift = next(m for m in machinery.mechanisms.values() if m.special.number == 62)
    assert min(f for f, _ in lift.heights[2]) == 8.0  # reckoned at the start
    assert machinery.lift_low_ends(lift.line, {1: {8.0}}) == {}
    assert machinery.lift_low_ends(lift.line, {1: {-112.0}}) == {2: {(-112.0, 128.0)}}
    plan = LevelPlanner(doom_map).plan()
    assert plan.reachable and [s.kind for s in plan.steps] == ["switch", "switch", "exit"]
    assert {plan.steps[0].sectors, plan.steps[1].sectors} == {(1,), (2,)}


def test_a_gate_joins_with_one_sector_moved_and_its_neighbour_at_its_start_height():
    # A lift (up at 64) between a floor at 0 and a ledge at 64; a line can drop that floor into a
    # pit (-128). Crossing needs the floor at its start height and the lift down: each moved
    # sector's heights are tried in every combination, not only the same rank for all.
    rooms = [Room(0, 0, 256, 256), Room(256, 0, 384, 256, tag=1),
             Room(384, 64, 448, 192, floor=64, tag=2), Room(448, 0, 704, 256, floor=64),
             Room(256, 256, 384, 320, floor=-128)]
    specials = [Special(0, 32, 0, 96, 23, tag=1, front=0), Special(0, 160, 0, 224, 62, tag=2, front=0),
                Special(704, 112, 704, 144, EXIT_SWITCH, front=3)]
    planner = LevelPlanner(build_map(rooms, tuple(specials), start=(128, 128)))
    regions, machinery = planner.regions, planner.machinery
    both = {s: states for m in machinery.mechanisms.values() for s, states in m.heights.items()}
    assert both[1] == ((-128.0, 128.0),) and (0.0, 128.0) in both[2]
    start = regions.place_of(regions.nearest_free(128, 128)[0])[1]
    ledge = regions.place_of(regions.nearest_free(576, 128)[0])[1]
    gate = next(g for g in regions.gates if 2 in g.sectors)
    links, _ = regions.gate_links(gate, both)
    assert ledge in links[start]
