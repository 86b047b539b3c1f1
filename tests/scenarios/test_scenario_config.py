"""A scenario's configuration: found by name or path, its buttons mapped onto the runtime's, the
missing ones named and never pressed, a bad name refused in one line."""

from __future__ import annotations

import pytest

from vdsg.cli import main
from vdsg.doom.adapter import KEY_TURN_DEG_PER_TIC, VizDoomEngine
from vdsg.doom.scenario import resolve_scenario, scenarios_folder, shipped_scenarios
from vdsg.errors import WadError
from vdsg.spec import BUTTONS, Button, MaskedCommand


def test_the_shipped_scenarios_are_the_cfg_files_with_their_own_wad():
    names = shipped_scenarios()
    assert {"basic", "deathmatch", "defend_the_center", "health_gathering", "my_way_home", "cig"} <= set(names)
    assert "doom" not in names and "freedoom1" not in names  # game configurations, no scenario WAD


def test_a_scenario_by_name_and_by_path_is_the_same_file():
    by_name = resolve_scenario("deathmatch")
    by_path = resolve_scenario(str(scenarios_folder() / "deathmatch.cfg"))
    assert by_name == by_path == resolve_scenario("deathmatch.cfg")
    assert by_name.scenario_wad.name == "deathmatch.wad" and by_name.skill == 3


def test_an_unknown_scenario_is_one_line_naming_it(capsys):
    with pytest.raises(WadError, match="no scenario `arena51`"):
        resolve_scenario("arena51")
    assert main(["play", "--scenario", "arena51", "--quiet"]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("vdsg: no scenario `arena51`") and len(err.splitlines()) == 1


def test_a_scenario_with_a_bad_skill_is_refused(tmp_path):
    cfg = tmp_path / "bad.cfg"
    cfg.write_text(f"doom_scenario_path = {scenarios_folder() / 'basic.wad'}\ndoom_skill = 9\n")
    with pytest.raises(WadError, match="doom_skill `9`"):
        resolve_scenario(str(cfg))


def test_scenario_is_a_doom_option(capsys):
    assert main(["play", "--engine", "wolf", "--scenario", "basic", "--quiet"]) == 2
    assert "--scenario is a DOOM option" in capsys.readouterr().err


@pytest.mark.engine
def test_the_runtime_buttons_a_scenario_lacks_are_named_and_never_pressed():
    with VizDoomEngine(scenario=resolve_scenario("basic"), timeout_s=1.0) as engine:
        scenario = engine.describe()["scenario"]
        assert scenario["buttons"] == ["MOVE_LEFT", "MOVE_RIGHT", "ATTACK"]
        assert "forward" in scenario["buttons_unavailable"] and "trigger" not in scenario["buttons_unavailable"]
        everything = MaskedCommand(tuple(True for _ in BUTTONS), None)
        assert engine._action(everything, 4) == [1.0, 1.0, 1.0]
        turning = MaskedCommand(tuple(b is Button.FORWARD for b in BUTTONS), 90.0)
        assert engine._action(turning, 4) == [0.0, 0.0, 0.0]  # no turn, no forward in `basic`


@pytest.mark.engine
def test_without_an_exact_turn_a_large_turn_holds_the_turn_button():
    with VizDoomEngine(scenario=resolve_scenario("defend_the_center"), timeout_s=1.0) as engine:
        assert engine.describe()["scenario"]["exact_turn"] == "turn buttons"
        names = engine.describe()["scenario"]["buttons"]
        left, right = names.index("TURN_LEFT"), names.index("TURN_RIGHT")
        still = tuple(False for _ in BUTTONS)
        big = KEY_TURN_DEG_PER_TIC * 4
        assert engine._action(MaskedCommand(still, big), 4)[left] == 1.0
        assert engine._action(MaskedCommand(still, -big), 4)[right] == 1.0
        assert engine._action(MaskedCommand(still, 0.1 * big), 4) == [0.0, 0.0, 0.0]


@pytest.mark.engine
def test_a_map_with_only_deathmatch_starts_starts_as_a_deathmatch_game():
    with VizDoomEngine(scenario=resolve_scenario("multi_duel"), timeout_s=1.0) as engine:
        assert engine.describe()["scenario"]["deathmatch"] is True
        start = engine.doom_map.spawn_start()
        assert start.type == 11
        assert not engine.reset(1).terminal
