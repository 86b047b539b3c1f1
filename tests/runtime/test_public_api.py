"""The public surface: a fake run built through `vdsg.build_run`, and the referee's stage timer."""

from __future__ import annotations

import pytest

import vdsg
from vdsg import Console, EngineError, RunConfig, Thing, Weapon, audit, build_run

WORLD = (Thing(1, "enemy", 120, 0), Thing(2, "weapon", -60, 20, weapon=Weapon.SHOTGUN))


class Stages:
    def __init__(self) -> None:
        self.seen: list[str] = []

    def lap(self, stage: str) -> None:
        self.seen.append(stage)


def test_a_fake_run_through_build_run_is_recorded_and_audited(tmp_path) -> None:
    path = tmp_path / "record.jsonl"
    run = build_run(RunConfig(engine="fake", world=WORLD, timeout_s=2.0, orders=("hold fire",)), record_path=path,
                    console=Console("quiet"))
    summary = run.play()
    assert summary["outcome"] == "timed out" and summary["decisions"] == 20  # 2 s of 20 tics, 2 a decision
    report = audit(path)
    assert report.passed and report.decisions == 20


def test_the_stage_timer_hears_every_stage_in_order() -> None:
    stages = Stages()
    build_run(RunConfig(engine="fake", world=WORLD, timeout_s=0.2), timer=stages).play()
    one = ["orders", "situation", "admission", "actor", "actuator", "damage ledger", "record", "console and hooks",
           "engine"]
    assert stages.seen == ["reset"] + one * 2


def test_no_timer_by_default() -> None:
    assert build_run(RunConfig(engine="fake")).referee.timer is None


@pytest.mark.parametrize("config, problem", [
    (RunConfig(engine="fake", world=("not a thing",)), "the fake world holds `str`, not a vdsg Thing"),
    (RunConfig(engine="fake", map="E1M1"), "the fake engine takes no game data"),
    (RunConfig(engine="fake", timeout_s=0), "timeout `0` seconds is not positive"),
    (RunConfig(engine="quake"), "engine `quake` is not one of doom, wolf, fake"),
])
def test_a_bad_fake_config_is_one_line(config, problem) -> None:
    with pytest.raises(EngineError, match=problem):
        build_run(config)


def test_an_unknown_public_name_is_an_attribute_error() -> None:
    with pytest.raises(AttributeError, match="no attribute `Nothing`"):
        vdsg.Nothing  # noqa: B018
    assert "build_run" in dir(vdsg)
