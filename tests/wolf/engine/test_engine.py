"""WolfEngine against the Engine protocol: call order, units, determinism, commands, errors."""

from __future__ import annotations

import math

import numpy as np
import pytest

from vdsg.engines.base import Engine, Outcome
from vdsg.wolf.engine import WolfDetail, WolfEngine
from vdsg.wolf.engine.controls import exact_turn_schedule
from vdsg.errors import EngineError, MapFormatError, WadError
from vdsg.spec import Button, ButtonVector, Weapon

from .helpers import IDLE, command


@pytest.fixture(scope="module")
def engine():
    with WolfEngine() as e:
        yield e


def test_it_is_an_engine_with_wolf_units(engine: WolfEngine) -> None:
    assert isinstance(engine, Engine)
    u = engine.units
    assert (u.length_unit, u.tics_per_second, u.tics_per_decision) == ("tile", 70, 8)
    assert u.player_radius == 0x5800 / 0x10000
    assert u.fov_deg == pytest.approx(2 * math.degrees(math.atan(160 / 218.75)))
    assert u.metres(1.0) == pytest.approx(2.4384)


def test_reset_observation(engine: WolfEngine) -> None:
    obs = engine.reset(0)
    assert obs.tic == 0 and not obs.terminal and obs.outcome is None
    assert (obs.pose.x, obs.pose.y, obs.pose.angle_deg) == (3.5, -3.5, 0.0)  # y is north: minus the row
    assert obs.health == 100 and obs.armour is None
    assert obs.frame.shape == (200, 320, 3) and obs.frame.dtype == np.uint8
    d = obs.detail
    assert isinstance(d, WolfDetail)
    assert d.player.weapons == (Weapon.KNIFE, Weapon.PISTOL) and d.player.weapon == Weapon.PISTOL
    assert d.player.ammo == 8 and d.player.keys == () and d.player.lives == 3
    assert len(d.teacher.hit_kind) == 320 and d.grid.wall_code.shape == (64, 64)
    assert set(obs.counters) >= {"kills", "kill_total", "damage_dealt", "damage_taken", "shots_fired",
                                 "shots_hit", "treasure", "score"}
    assert obs.counters["kill_total"] == 2


def test_same_seed_same_frames() -> None:
    script = [command(Button.FORWARD)] * 6 + [command(Button.USE)] + [command(Button.TURN_LEFT)] * 3
    script += [command(Button.TRIGGER), IDLE] * 10

    def run(seed: int) -> list[np.ndarray]:
        with WolfEngine() as e:
            frames = [e.reset(seed).frame]
            for c in script:
                obs = e.step(c, 8)
                frames.append(obs.frame)
                if obs.terminal:
                    break
            frames.append(np.array([obs.health, obs.counters["damage_taken"], e.world.rnd.draws]))
            return frames

    first, again = run(5), run(5)
    assert len(first) == len(again) and all(np.array_equal(a, b) for a, b in zip(first, again))


def test_step_runs_exactly_the_tics(engine: WolfEngine) -> None:
    engine.reset(1)
    assert engine.step(IDLE, 8).tic == 8
    assert engine.step(IDLE, 3).tic == 11


def test_exact_turn_over_a_decision(engine: WolfEngine) -> None:
    engine.reset(0)
    obs = engine.step(command(Button.TURN_LEFT, turn_deg=37.4), 8)
    assert obs.pose.angle_deg == 37
    obs = engine.step(command(Button.TURN_RIGHT, turn_deg=-50.0), 8)
    assert obs.pose.angle_deg == 347
    schedule = exact_turn_schedule(37.4, 8)
    assert sum(schedule) == 37 and set(schedule) == {4, 5}  # as even as whole degrees allow
    assert sum(exact_turn_schedule(-50, 8)) == -50 and exact_turn_schedule(0.4, 8) == [0] * 8


def test_binary_turn_rate(engine: WolfEngine) -> None:
    engine.reset(0)
    assert engine.step(command(Button.TURN_LEFT), 8).pose.angle_deg == 14  # 1.75 a tic
    assert engine.step(command(Button.TURN_LEFT, Button.SPEED), 8).pose.angle_deg == 14 + 28


def test_weapon_selection(engine: WolfEngine) -> None:
    engine.reset(0)
    obs = engine.step(command(Button.SELECT_1), 8)
    assert obs.detail.player.weapon == Weapon.KNIFE
    obs = engine.step(command(Button.SELECT_3), 8)  # no machine gun carried: ignored
    assert obs.detail.player.weapon == Weapon.KNIFE
    obs = engine.step(command(Button.SELECT_2), 8)
    assert obs.detail.player.weapon == Weapon.PISTOL


def test_firing_counts_shots_and_costs_ammo(engine: WolfEngine) -> None:
    engine.reset(0)
    obs = engine.step(command(Button.TRIGGER), 8)
    obs = engine.step(IDLE, 16)
    assert obs.counters["shots_fired"] == 1 and obs.detail.player.ammo == 7


def test_call_order_errors() -> None:
    e = WolfEngine()
    with pytest.raises(EngineError, match="before reset"):
        e.step(IDLE, 8)
    e.reset(0)
    with pytest.raises(EngineError, match="MaskedCommand"):
        e.step(ButtonVector(tuple(False for _ in Button)), 8)  # an unmasked command is refused
    with pytest.raises(EngineError, match="tics"):
        e.step(IDLE, 0)
    e.close()
    e.close()  # idempotent
    with pytest.raises(EngineError, match="closed"):
        e.reset(0)


def test_timeout_ends_the_episode() -> None:
    with WolfEngine(timeout_tics=20) as e:
        e.reset(0)
        assert not e.step(IDLE, 8).terminal
        obs = e.step(IDLE, 100)
        assert obs.terminal and obs.outcome == Outcome.TIMED_OUT and obs.tic == 20
        with pytest.raises(EngineError, match="ended"):
            e.step(IDLE, 8)


def test_death_ends_the_episode_without_a_restart() -> None:
    with WolfEngine() as e:
        obs = e.reset(0)
        while obs.detail.use_target.what != "door":
            obs = e.step(command(Button.FORWARD), 8)
        e.step(command(Button.USE), 8)  # open the hall's door and let the guard do the rest
        for _ in range(400):
            obs = e.step(IDLE, 8)
            if obs.terminal:
                break
        assert obs.outcome == Outcome.DIED and obs.health == 0 and obs.detail.level_end == "died"
        assert obs.detail.player.lives == 3  # no level restart, no life spent


@pytest.mark.parametrize("kwargs, error, message", [
    ({"difficulty": 4}, EngineError, "difficulty"),
    ({"map_number": 9}, EngineError, "map `9`"),
    ({"timeout_tics": 0}, EngineError, "timeout"),
    ({"data_dir": "/nonexistent/wolf"}, WadError, "does not exist"),
])
def test_bad_configuration_is_a_one_line_error(kwargs: dict, error: type, message: str) -> None:
    with pytest.raises(error, match=message) as info:
        WolfEngine(**kwargs)
    assert "\n" not in str(info.value)


def test_data_dir_without_maps(tmp_path) -> None:
    with pytest.raises(WadError, match="no MAPHEAD"):
        WolfEngine(data_dir=tmp_path)


def test_data_dir_with_a_corrupt_map_file(tmp_path) -> None:
    (tmp_path / "maphead.wl6").write_bytes(b"\xcd\xab" + b"\x00" * 30)
    (tmp_path / "GAMEMAPS.WL6").write_bytes(b"TED5v1.0")
    with pytest.raises(MapFormatError, match="truncated"):
        WolfEngine(data_dir=tmp_path)


def test_describe(engine: WolfEngine) -> None:
    info = engine.describe()
    assert info["engine"].startswith("wolf") and info["map_number"] == 1 and info["map_name"] == "Cellar"
    assert info["data_source"] == "shipped" and info["difficulty"] == 2
