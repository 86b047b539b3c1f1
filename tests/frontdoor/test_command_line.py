"""The command line refuses bad input in one line before an engine starts (exit 2), or says that
there is no display (exit 3); `vdsg audit` audits every path it is given."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from vdsg import session
from vdsg.cli import main
from vdsg.runs import new_run_folder

from tests.runtime.fixtures import fake_run


@pytest.fixture
def no_engine(monkeypatch):
    """Fail the test if any engine is built: every check here must come first."""

    def refuse(*_a, **_k):
        raise AssertionError("an engine was started before the input was checked")

    monkeypatch.setattr(session, "build_engine", refuse)


def _one_line(capsys) -> str:
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1, err
    return err[0]


@pytest.mark.parametrize("value", ["0.01", "0", "-1", "1e20", "1e308", "inf", "nan", "86401"])
def test_timeout_out_of_bounds_is_refused_with_the_bounds(value, capsys, no_engine):
    assert main(["play", "--timeout", value]) == 2
    line = _one_line(capsys)
    assert "--timeout must be from 0.114286 s (one decision) to 86400 s of game time" in line


def test_timeout_bounds_are_the_engine_s_own_decision(capsys, no_engine):
    low, _ = session.timeout_bounds("wolf")
    assert low == session.engine_units("wolf").seconds_per_decision
    assert main(["play", "--engine", "wolf", "--timeout", f"{low / 2}"]) == 2
    assert f"from {low:g} s (one decision)" in _one_line(capsys)


def test_a_timeout_that_is_neither_seconds_nor_fit_is_refused(capsys, no_engine):
    assert main(["play", "--timeout", "soon"]) == 2
    assert _one_line(capsys) == "vdsg: --timeout must be a number of seconds or `fit`, not `soon`"


@pytest.mark.parametrize("argv", [["--engine", "wolf"], ["--scenario", "basic"]])
def test_a_fitted_timeout_is_refused_where_there_is_no_doom_level_plan(argv, capsys, no_engine):
    assert main(["play", *argv, "--timeout", "fit"]) == 2
    assert "--timeout fit needs a DOOM map's level plan" in _one_line(capsys)


def test_the_default_limit_is_fitted_on_a_doom_map_only():
    from vdsg.commands.play import config_from
    from vdsg.cli import build_parser

    def config(*argv):
        return config_from(build_parser().parse_args(["play", *argv]))

    assert config().fit_timeout and config("--timeout", "FIT").fit_timeout
    assert not config("--timeout", "90").fit_timeout and config("--timeout", "90").timeout_s == 90
    wolf = config("--engine", "wolf")
    assert not wolf.fit_timeout and wolf.timeout_s == 180
    scenario = config("--scenario", "basic")
    assert not scenario.fit_timeout and scenario.timeout_s is None


def test_an_empty_map_name_is_refused(capsys, no_engine):
    assert main(["play", "--map", ""]) == 2
    assert "--map must name a map" in _one_line(capsys)


def test_a_file_given_as_data_is_said_to_be_a_file(tmp_path, capsys, no_engine):
    data = tmp_path / "GAMEMAPS.WL6"
    data.write_bytes(b"x")
    assert main(["play", "--engine", "wolf", "--data", str(data)]) == 2
    assert f"--data `{data}` is a file, not a folder" in _one_line(capsys)


@pytest.mark.parametrize("kind", ["device", "folder", "existing", "parent is a file"])
def test_the_record_path_is_checked_before_the_engine_starts(kind, tmp_path, capsys, no_engine):
    if kind == "device":
        path, expected = "/dev/full", "`/dev/full` is not a regular file"
    elif kind == "folder":
        path, expected = str(tmp_path), "is a folder, not a record file"
    elif kind == "existing":
        (tmp_path / "r.jsonl").write_text("{}\n")
        path, expected = str(tmp_path / "r.jsonl"), "a record already exists at"
    else:
        (tmp_path / "f").write_text("")
        path, expected = str(tmp_path / "f" / "r.jsonl"), "is a file, not a folder"
    assert main(["play", "--record", path, "--timeout", "1"]) == 2
    assert expected in _one_line(capsys)


def test_visible_without_a_display_exits_3_with_a_reason(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
    for display in (None, ":97"):
        if display is not None:
            env["DISPLAY"] = display
        done = subprocess.run(
            [sys.executable, "-m", "vdsg.cli", "play", "--visible", "--timeout", "1", "--quiet",
             "--record", str(tmp_path / f"r{display}.jsonl")],
            capture_output=True, text=True, env=env, timeout=120,
        )
        assert done.returncode == 3, (done.returncode, done.stderr)
        lines = done.stderr.strip().splitlines()
        assert len(lines) == 1 and "--visible needs a display" in lines[0]


def test_run_folders_made_in_the_same_second_are_never_shared(tmp_path, monkeypatch):
    monkeypatch.setattr(time, "strftime", lambda *_: "20260101-000000")
    made: list[Path] = []
    lock = threading.Lock()

    def make() -> None:
        for _ in range(20):
            folder = new_run_folder(tmp_path)
            with lock:
                made.append(folder)

    threads = [threading.Thread(target=make) for _ in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert len(made) == 80 and len(set(made)) == 80 and all(p.is_dir() for p in made)


def test_two_plays_in_the_same_second_get_two_records(tmp_path, monkeypatch):
    from vdsg.record import default_path

    monkeypatch.setattr(time, "strftime", lambda *_: "20260101-000000")
    first, second = default_path(tmp_path), default_path(tmp_path)
    assert first != second and first.parent != second.parent


def test_bench_without_out_makes_a_folder_of_its_own(tmp_path, monkeypatch):
    import vdsg.commands.bench as bench

    made = []
    monkeypatch.setattr(bench, "new_run_folder", lambda prefix="": made.append(prefix) or (_ for _ in ()).throw(
        SystemExit(0)))
    monkeypatch.setattr(bench, "_preflight", lambda config: None)
    with pytest.raises(SystemExit):
        main(["bench", "--seeds", "1"])
    assert made == ["bench-"]


def test_audit_of_several_paths_audits_each_and_names_the_missing_one(tmp_path, capsys):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    _, a = fake_run(tmp_path / "a", max_decisions=5)
    _, b = fake_run(tmp_path / "b", max_decisions=5)
    missing = tmp_path / "missing.jsonl"
    capsys.readouterr()
    assert main(["audit", str(a), str(missing), str(b)]) == 2
    captured = capsys.readouterr()
    assert f"{a}: " in captured.out and f"{b}: " in captured.out
    assert f"`{missing}`" in captured.err and "1 of 3 record(s) could not be read" in captured.err


def test_audit_json_reports_the_missing_one_too(tmp_path, capsys):
    _, a = fake_run(tmp_path, max_decisions=3)
    capsys.readouterr()
    assert main(["audit", "--json", str(a), str(tmp_path / "nope")]) == 2
    reports = [json.loads(line) for line in capsys.readouterr().out.splitlines()]
    assert len(reports) == 2 and reports[1]["passed"] is False and "nope" in reports[1]["error"]


def test_each_command_module_is_named_as_the_cli_loads_it_alone():
    """`vdsg NAME …` imports only NAME's module (its NAME is its file name with - for _); anything
    else loads every command, so help and a wrong name still list them all."""
    import importlib
    import subprocess
    import sys

    from vdsg import cli

    for module in cli.COMMAND_MODULES:
        assert importlib.import_module(f"vdsg.commands.{module}").NAME == module.replace("_", "-")
    assert cli._named_command(["check-spec", "--json"]) == ("check_spec",)
    assert cli._named_command(["check_spec"]) == cli.COMMAND_MODULES
    assert cli._named_command(["--help"]) == cli._named_command([]) == cli.COMMAND_MODULES
    probe = ("import sys; from vdsg.cli import main; main(['orders', 'hold fire']); "
             "print(sorted(m for m in sys.modules if m.startswith('vdsg.commands.')))")
    done = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, timeout=120)
    assert done.stdout.strip().splitlines()[-1] == "['vdsg.commands.orders']"
    wrong = subprocess.run([sys.executable, "-m", "vdsg.cli", "check_spec"], capture_output=True, text=True,
                           timeout=120)
    assert wrong.returncode == 2 and "'check-spec'" in wrong.stderr and "'play'" in wrong.stderr
