"""Bad inputs to `vdsg play` on DOOM and to `vdsg audit` (issue 3): one line on stderr, exit code 2.

Each case runs the CLI's `main` in the test's process, from a fresh working folder, and checks the
whole of stderr: exactly one line, starting `vdsg:`, naming the problem, and no traceback (an
exception escaping `main` fails the test). Two cases run it in a fresh process, as a user would, so
the interpreter's own exit code and everything it writes to the terminal are checked too: the
unparseable order and the good short run with its audit. They are marked `engine` because the good
paths next to them start ViZDoom.
"""

from __future__ import annotations

import subprocess

import pytest

from vdsg.cli import main

from .helpers import vdsg_cli

pytestmark = pytest.mark.engine

SHORT = ("--timeout", "1", "--quiet")


def corrupt_wad(folder):
    """A file that calls itself an IWAD but whose directory points past its end."""
    path = folder / "corrupt.wad"
    path.write_bytes(b"IWAD" + (5).to_bytes(4, "little") + (0x7FFFFFF0).to_bytes(4, "little") + bytes(64))
    return path


def noise_wad(folder):
    path = folder / "noise.wad"
    path.write_bytes(bytes((i * 131 + 17) % 256 for i in range(4096)))
    return path


@pytest.fixture
def vdsg_here(tmp_path, monkeypatch, capsys):
    """`vdsg ARGS` through `main` in this process, in `tmp_path`; the result as a subprocess's would be
    (an argument parser's own refusal, SystemExit, counts as its exit code)."""
    monkeypatch.chdir(tmp_path)

    def run(*args: str) -> subprocess.CompletedProcess:
        capsys.readouterr()
        try:
            code = main(list(args))
        except SystemExit as exc:
            code = exc.code if isinstance(exc.code, int) else 1
        out = capsys.readouterr()
        return subprocess.CompletedProcess(["vdsg", *args], code, out.out, out.err)

    return run


def assert_one_line_error(result, *words: str) -> str:
    lines = result.stderr.splitlines()
    assert result.returncode == 2, (result.returncode, result.stderr)
    assert "Traceback" not in result.stderr and "Traceback" not in result.stdout
    assert len(lines) == 1, lines
    assert lines[0].startswith("vdsg: ")
    for word in words:
        assert word in lines[0], (word, lines[0])
    return lines[0]


@pytest.mark.parametrize("limit", ["-5", "0", "nan", "inf"])
def test_a_time_limit_that_is_not_a_positive_number_is_one_line_and_exit_2(tmp_path, vdsg_here, limit):
    result = vdsg_here("play", "--timeout", limit)
    assert_one_line_error(result, "--timeout must be from", "(one decision)", f"`{limit}`")
    assert not (tmp_path / "runs").exists()


@pytest.mark.parametrize(
    "args, words",
    [
        (("--iwad", "missing/DOOM.WAD"), ("no WAD file", "`missing/DOOM.WAD`")),
        (("--wad", "missing/scenario.wad"), ("no WAD file", "`missing/scenario.wad`")),
        (("--map", "E9M9"), ("map `E9M9`", "freedoom1.wad")),
        (("--map", "banana"), ("map `banana`",)),
        (("--skill", "0"), ("skill `0`", "1..5")),
        (("--skill", "6"), ("skill `6`", "1..5")),
        (("--resolution", "800x600"), ("resolution `800x600`", "320x240", "640x480")),
        (("--seed", "-1"), ("--seed must not be negative", "`-1`")),
    ],
    ids=["missing-iwad", "missing-pwad", "unknown-map", "not-a-map-name", "skill-0", "skill-6", "resolution",
         "negative-seed"],
)
def test_bad_play_input_is_one_line_and_exit_2(tmp_path, vdsg_here, args, words):
    result = vdsg_here("play", *args, *SHORT)
    assert_one_line_error(result, *words)
    assert not (tmp_path / "runs").exists()  # refused before any record was opened


@pytest.mark.parametrize("make", [corrupt_wad, noise_wad], ids=["bad-directory", "noise"])
@pytest.mark.parametrize("flag", ["--iwad", "--wad"])
def test_corrupt_wad_is_one_line_and_exit_2(tmp_path, vdsg_here, make, flag):
    wad = make(tmp_path)
    result = vdsg_here("play", flag, str(wad), *SHORT)
    assert_one_line_error(result, f"`{wad}`")
    assert "is not a WAD" in result.stderr or "is corrupt" in result.stderr, result.stderr


def test_audit_of_a_missing_record_is_one_line_and_exit_2(vdsg_here):
    result = vdsg_here("audit", "no/such/record.jsonl")
    assert_one_line_error(result, "cannot read", "`no/such/record.jsonl`")


def test_unparseable_order_is_refused_before_the_game_starts(tmp_path):
    """A typo in --order would silently play a whole episode without the intended limit: refuse it.

    The line names the phrase, the column and what the grammar expected; no engine starts and no
    record is opened.
    """
    record = tmp_path / "record.jsonl"
    result = vdsg_cli("play", "--order", "flarp the gun", "--timeout", "1", "--record", str(record), cwd=tmp_path)
    line = assert_one_line_error(result, "`flarp the gun`", "column 1", "expected")
    assert "unparseable" in line
    assert not record.exists()


def test_a_good_short_run_exits_0_and_its_record_passes_the_audit(tmp_path):
    """The same command line without the bad input works: the refusals above are about the input."""
    record = tmp_path / "record.jsonl"
    played = vdsg_cli("play", "--order", "hold fire", "--timeout", "1", "--quiet", "--record", str(record),
                      cwd=tmp_path)
    assert played.returncode == 0 and played.stderr == "", played.stderr
    audited = vdsg_cli("audit", str(record), cwd=tmp_path)
    assert audited.returncode == 0 and "passed" in audited.stdout
