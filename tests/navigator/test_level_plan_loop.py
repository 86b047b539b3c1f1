"""The level plan in the navigator's loop, on small built maps: the pilot pursues the plan's next
step when the exit is not routable (a keyed door's key, a remote switch, a lift's switch, a line
to cross, a teleporter), sees each step done, and the watchdog gives up a step that never pays."""

from __future__ import annotations

from vdsg.doom.levelplan import Plan, Step
from vdsg.doom.mapsource import DoomMapSource
from vdsg.doom.progress import PlanProgress
from vdsg.navigator.navigator import Navigator
from tests.navigator.synthetic import Room, Special, build_map

EXIT_SWITCH = 11


def _navigator(rooms, specials, things=(), start=(64, 64)) -> Navigator:
    return Navigator(DoomMapSource(build_map(rooms, tuple(specials), things, start=start)))


def _door_between(tag=0, special_on_faces=None):
    rooms = [Room(0, 0, 256, 256), Room(256, 96, 272, 160, ceiling=0, tag=tag), Room(272, 0, 528, 256)]
    specials = [Special(528, 112, 528, 144, EXIT_SWITCH, front=2)]
    if special_on_faces:
        specials += [Special(256, 96, 256, 160, special_on_faces, front=0),
                     Special(272, 96, 272, 160, special_on_faces, front=2)]
    return rooms, specials


def _at_step(nav: Navigator, step_index: int = 0):
    step = nav.source.level_plan.steps[step_index]
    (x, y), facing = step.stand[0], step.facing_deg
    return x, y, facing if facing is not None else 0.0


def test_the_header_carries_the_plan_as_sentences():
    rooms, specials = _door_between(tag=7)
    specials.append(Special(0, 96, 0, 160, 103, tag=7, front=0))
    account = _navigator(rooms, specials).source.plan_account()
    assert account["reachable"] and account["sentences"][0].startswith("to the exit: the switch")
    assert account["sentences"][1].startswith("step 1: switch: the switch that opens a door")


def test_a_remote_switch_is_walked_to_pressed_and_seen_done():
    rooms, specials = _door_between(tag=7)
    specials.append(Special(0, 96, 0, 160, 103, tag=7, front=0))
    nav = _navigator(rooms, specials)
    first = nav.plan(128, 128, 0.0)
    assert first.target_kind == "step" and "switch that opens a door" in first.reason
    assert "0 of 2 steps done" in first.reason
    x, y, facing = _at_step(nav)
    plans = [nav.plan(x, y, facing) for _ in range(2)]
    assert [p.use_now for p in plans] == [True, False]  # pressed once, released the next decision
    assert any("plan step 1 done" in n and "pressed" in n for n in plans[1].notes)
    nav.source.update_heights([(1, 0.0, 128.0)])  # the door opened
    assert nav.plan(x, y, facing).target_kind == "exit"


def test_a_press_the_engine_did_not_take_is_pressed_again():
    rooms, specials = _door_between(tag=7)
    specials.append(Special(0, 96, 0, 160, 103, tag=7, front=0))
    nav = _navigator(rooms, specials)
    x, y, facing = _at_step(nav)
    notes = [n for _ in range(2) for n in nav.plan(x, y, facing).notes]
    assert any("plan step 1 done" in n and "pressed" in n for n in notes)
    state = nav.source.progress.states[0]
    for _ in range(nav.source.answer_within() + 1):  # looked at, the door never moves
        nav.source.update_heights([(1, 0.0, 0.0)])
        notes += nav.plan(x + 64, y, facing).notes
    assert any("plan step 1 again: pressed, but nothing it moves moved" in n for n in notes)
    assert not state.done and state.again == 1
    plans = [nav.plan(x, y, facing) for _ in range(3)]
    assert "using it" in plans[0].reason and any(p.use_now for p in plans)  # pressed once more


def test_a_press_whose_door_moved_stays_done():
    rooms, specials = _door_between(tag=7)
    specials.append(Special(0, 96, 0, 160, 103, tag=7, front=0))
    nav = _navigator(rooms, specials)
    x, y, facing = _at_step(nav)
    for _ in range(2):
        nav.plan(x, y, facing)
    nav.source.update_heights([(1, 0.0, 8.0)])  # the door began to open
    notes = [n for _ in range(nav.source.answer_within() + 1) for n in nav.plan(x, y, facing).notes]
    assert nav.source.progress.states[0].done and not any("again" in n for n in notes)


def test_a_keyed_door_sends_the_pilot_for_its_key():
    rooms, specials = _door_between(special_on_faces=26)
    nav = _navigator(rooms, specials, things=((5, 200, 200),))
    assert nav.plan(64, 64, 0.0).target_kind == "key"
    nav.key_taken("blue")
    plan = nav.plan(200, 200, 0.0)
    assert plan.target_kind in ("exit", "door") and any("plan step 1 done" in n or "blue key" in n
                                                        for n in plan.notes)


def _lift_map():
    rooms = [Room(0, 0, 256, 256, ceiling=256), Room(256, 64, 320, 192, floor=96, ceiling=256, tag=5),
             Room(320, 0, 576, 256, floor=96, ceiling=256)]
    specials = [Special(0, 96, 0, 160, 62, tag=5, front=0),
                Special(576, 112, 576, 144, EXIT_SWITCH, front=2)]
    return rooms, specials


def test_a_lift_learned_blocked_after_a_wait_in_vain_is_open_again_once_its_switch_is_pressed():
    nav = _navigator(*_lift_map())
    nav.plan(128, 128, 0.0)
    lift_cells = nav.source.doom_grid.inc_cell[nav.source.doom_grid.inc_sector == 1]
    nav.learn_blocked([nav.grid.unflat(int(c)) for c in lift_cells], protected_too=True)  # a wait in vain
    nav._set_aside[nav.source.exit_targets[0].key] = nav.decision + 100
    assert nav.grid.learned.any()
    x, y, facing = _at_step(nav)
    notes = [n for _ in range(2) for n in nav.plan(x, y, facing).notes]  # pressed: the step is done
    assert any("plan step 1 done" in n for n in notes)
    assert any("set off is open to the route again" in n for n in notes)
    assert not nav.grid.learned.reshape(-1)[lift_cells].any() and not nav._set_aside


def test_a_lift_switch_is_pressed_and_the_lowered_lift_counts_as_done():
    nav = _navigator(*_lift_map())
    nav.plan(128, 128, 0.0)
    x, y, facing = _at_step(nav)
    assert nav.plan(x, y, facing).use_now  # the plan wants the lift's switch pressed
    nav.source.update_heights([(1, 0.0, 256.0)])  # the lift came down
    assert any("plan step 1 done" in n for n in nav.plan(x, y, facing).notes)


def test_the_watchdog_gives_up_a_lift_that_never_comes():
    nav = _navigator(*_lift_map())
    nav.watch_decisions = 10
    notes = []
    for _ in range(nav.watch_decisions + 3):  # the pilot waits at the lift; its heights never change
        notes += nav.plan(240, 128, 0.0).notes
    assert nav.watchdog_fired >= 1
    assert any(f"no progress toward the exit switch in {nav.watch_decisions} decisions" in n for n in notes)


def test_a_walk_over_line_is_crossed_and_seen_done():
    rooms, specials = _door_between(tag=4)
    rooms.append(Room(0, 256, 256, 512))
    specials.append(Special(0, 256, 256, 256, 2, tag=4, front=0))
    nav = _navigator(rooms, specials)
    plan = nav.plan(128, 200, 90.0)
    assert plan.target_kind == "step" and "line to cross" in plan.reason
    assert all(p[1] > 256 for p in [nav.grid.centre(int(c)) for c in nav._steps[0].cells])
    crossed = nav.plan(128, 300, 90.0)
    assert any("plan step 1 done" in n and "crossed" in n for n in crossed.notes)


def test_a_teleporter_is_taken_and_the_exit_routed_from_its_far_side():
    rooms = [Room(0, 0, 256, 256), Room(256, 96, 320, 160), Room(600, 0, 856, 256, tag=3)]
    specials = [Special(256, 96, 256, 160, 97, tag=3, front=0),
                Special(856, 112, 856, 144, EXIT_SWITCH, front=2)]
    nav = _navigator(rooms, specials, things=((14, 700, 128),))
    plan = nav.plan(64, 64, 0.0)
    assert plan.target_kind == "step" and "teleporter" in plan.reason
    landed = nav.plan(700, 128, 0.0)
    assert any("plan step 1 done" in n for n in landed.notes)
    assert landed.target_kind == "exit"


def test_a_lift_gone_back_up_before_the_next_step_is_pressed_again():
    nav = _navigator(*_lift_map())
    source = nav.source
    plan = source.level_plan
    key = Step("key", None, None, "blue", (), ((540.0, 128.0),), None, (540.0, 128.0), 0, "the blue key")
    longer = Plan(True, False, [plan.steps[0], key, *plan.steps[1:]])
    source.progress = PlanProgress(longer, source.machinery, source.doom_grid, source.answer_within())
    x, y, facing = _at_step(nav)
    nav.plan(x, y, facing)
    source.update_heights([(1, 0.0, 256.0)])  # down
    notes = nav.plan(x, y, facing).notes
    source.update_heights([(1, 96.0, 256.0)])  # back up, the key not yet taken
    notes += nav.plan(x, y, facing).notes
    assert any("plan step 1 done" in n for n in notes)
    assert any("plan step 1 again" in n for n in notes)
    assert not source.progress.states[0].done


def _lift_plan_with_a_key_after(nav):
    source = nav.source
    plan = source.level_plan
    key = Step("key", None, None, "blue", (), ((540.0, 128.0),), None, (540.0, 128.0), 0, "the blue key")
    source.progress = PlanProgress(Plan(True, False, [plan.steps[0], key, *plan.steps[1:]]),
                                   source.machinery, source.doom_grid, source.answer_within())
    return source


def test_a_lift_that_keeps_going_back_is_set_off_again_at_most_twice():
    from vdsg.doom.progress import AGAIN_AT_MOST

    nav = _navigator(*_lift_map())
    source = _lift_plan_with_a_key_after(nav)
    x, y, facing = _at_step(nav)
    notes = []
    for _ in range(AGAIN_AT_MOST + 2):  # pressed, down, back up before the key: again and again
        notes += nav.plan(x, y, facing).notes
        source.update_heights([(1, 0.0, 256.0)])
        notes += nav.plan(x, y, facing).notes
        source.update_heights([(1, 96.0, 256.0)])
        notes += nav.plan(x, y, facing).notes
    again = [n for n in notes if "plan step 1 again" in n]
    assert len(again) == AGAIN_AT_MOST and again[-1].endswith("the last time")
    assert source.progress.states[0].done


def test_a_lift_ridden_and_left_is_not_pressed_again_when_it_goes_back():
    nav = _navigator(*_lift_map())
    source = _lift_plan_with_a_key_after(nav)
    x, y, facing = _at_step(nav)
    nav.plan(x, y, facing)
    source.update_heights([(1, 0.0, 256.0)])  # down
    notes = nav.plan(x, y, facing).notes
    notes += nav.plan(288, 128, 0.0).notes  # on the lift
    source.update_heights([(1, 96.0, 256.0)])  # up, with the pilot
    notes += nav.plan(288, 128, 0.0).notes
    notes += nav.plan(400, 128, 0.0).notes  # off it, at the top
    source.update_heights([(1, 0.0, 256.0)])  # the lift goes on moving: down, and up again
    notes += nav.plan(400, 128, 0.0).notes
    source.update_heights([(1, 96.0, 256.0)])
    notes += nav.plan(400, 128, 0.0).notes
    assert any("plan step 1 done" in n for n in notes)
    assert not any("plan step 1 again" in n for n in notes)
    assert source.progress.states[0].done and source.progress.states[0].entered


def test_a_door_to_push_is_never_set_off_again_by_the_plan():
    rooms, specials = _door_between(special_on_faces=1)  # a repeatable door: it closes again
    nav = _navigator(rooms, specials)
    state = nav.source.progress.states[0]
    assert state.step.kind == "push"
    x, y, facing = _at_step(nav)
    nav.plan(x, y, facing)
    nav.source.update_heights([(1, 0.0, 128.0)])  # open
    notes = nav.plan(x, y, facing).notes
    nav.source.update_heights([(1, 0.0, 0.0)])  # closed again before the exit
    notes += nav.plan(x, y, facing).notes
    assert state.done and not any("again" in n for n in notes)


def test_holding_for_a_lift_that_never_comes_ends_after_its_own_cycle():
    nav = _navigator(*_lift_map())
    nav.watch_decisions = 1000  # the watchdog alone would wait far longer
    lift_line = next(s.step.line for s in nav.source.progress.states if s.step.kind == "switch")
    cycle = nav.source.machinery.cycle_tics(lift_line)  # 96 down and up at 4 a tic, plus 105 waiting
    assert cycle == 2 * 96 // 4 + 105
    limit = -(-cycle // nav.source.tics_per_decision)
    plans = [nav.plan(240, 128, 0.0) for _ in range(limit + 3)]
    assert plans[0].wait  # the lift is up: the plan holds position for it
    ended = [p for p in plans if any("held position" in n for n in p.notes)]
    assert ended and ended[0].decision == limit + 1
    assert f"(its cycle: {limit})" in ended[0].notes[0]
    assert not ended[0].wait  # the next plan does something else
    assert "the way past it learned blocked" in ended[0].notes[0] and nav.grid.learned.any()
    assert max(len(list(run)) for held, run in __import__("itertools").groupby(p.wait for p in plans) if held) <= limit


def test_standing_on_a_lift_resting_at_its_top_is_no_ride():
    nav = _navigator(*_lift_map())
    plan = nav.plan(288, 128, 0.0)  # on the lift, up at the far room's height: the exit is routable
    assert not (plan.wait and "riding the lift" in plan.reason)


def test_a_second_wait_for_a_lift_that_just_overran_ends_at_once():
    nav = _navigator(*_lift_map())
    nav.watch_decisions = 1000
    limit = -(-nav.source.machinery.cycle_tics(
        next(s.step.line for s in nav.source.progress.states if s.step.kind == "switch")) // 4)
    plans = [nav.plan(240, 128, 0.0) for _ in range(limit + 1)]
    assert any("held position" in n for n in plans[-1].notes)
    assert not plans[-1].wait and plans[-1].target_kind == "step"  # off to the lift's switch
    nav.grid.learned[:] = False  # the way over the lift open again and the exit chosen again
    nav.grid.touch()
    nav._set_aside.clear()
    again = [nav.plan(240, 128, 0.0) for _ in range(3)]
    assert any("again" in n and "after it last overran" in n for p in again for n in p.notes)


def test_a_step_given_up_on_is_tried_again_after_a_while_a_few_times():
    """The watchdog gives the lift's switch up; with no other step done, the step comes back after
    RETRY_AFTER decisions, at most RETRIES_AT_MOST times."""
    from vdsg.doom.progress import RETRIES_AT_MOST, RETRY_AFTER

    nav = _navigator(*_lift_map())
    progress = nav.source.progress
    state = next(s for s in progress.states if s.step.kind == "switch")
    notes: list[str] = []
    for retry in range(RETRIES_AT_MOST + 1):
        nav.source.give_up_step(next(t for t in nav.source.plan_targets(240, 128, frozenset())
                                     if t.payload is state), "no progress")
        assert state.skipped and not nav.source.plan_targets(240, 128, frozenset())
        for _ in range(RETRY_AFTER):
            progress.observe(240.0, 128.0, frozenset(), None)
            notes += progress.take_notes()
        assert state.skipped == (retry == RETRIES_AT_MOST)
    tried = [n for n in notes if "tried again" in n]
    assert len(tried) == RETRIES_AT_MOST and tried[-1].endswith(state.step.words) and "the last time" in tried[-1]
