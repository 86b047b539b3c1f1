"""Bad inputs to `vdsg play` on DOOM and to `vdsg audit` (issue 3): one line on stderr, exit code 2.

Each case runs the CLI in a fresh process, as a user would, and checks the whole of stderr: exactly
one line, starting `vdsg:`, naming the problem, and no traceback. They are marked `engine` because
the good paths next to them start ViZDoom.
"""

from __future__ import annotations

import json

import pytest

from .doom_helpers import vdsg_cli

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


def assert_one_line_error(result, *words: str) -> str:
    lines = result.stderr.splitlines()
    assert result.returncode == 2, (result.returncode, result.stderr)
    assert "Traceback" not in result.stderr and "Traceback" not in result.stdout
    assert len(lines) == 1, lines
    assert lines[0].startswith("vdsg: ")
    for word in words:
        assert word in lines[0], (word, lines[0])
    return lines[0]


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
    ],
    ids=["missing-iwad", "missing-pwad", "unknown-map", "not-a-map-name", "skill-0", "skill-6", "resolution"],
)
def test_bad_play_input_is_one_line_and_exit_2(tmp_path, args, words):
    result = vdsg_cli("play", *args, *SHORT, cwd=tmp_path)
    assert_one_line_error(result, *words)
    assert not (tmp_path / "runs").exists()  # refused before any record was opened


@pytest.mark.parametrize("make", [corrupt_wad, noise_wad], ids=["bad-directory", "noise"])
@pytest.mark.parametrize("flag", ["--iwad", "--wad"])
def test_corrupt_wad_is_one_line_and_exit_2(tmp_path, make, flag):
    wad = make(tmp_path)
    result = vdsg_cli("play", flag, str(wad), *SHORT, cwd=tmp_path)
    assert_one_line_error(result, "not a readable WAD", f"`{wad}`")


def test_audit_of_a_missing_record_is_one_line_and_exit_2(tmp_path):
    result = vdsg_cli("audit", "no/such/record.jsonl", cwd=tmp_path)
    assert_one_line_error(result, "cannot read", "`no/such/record.jsonl`")


def test_unparseable_order_is_refused_with_its_column_and_the_game_plays_on(tmp_path):
    """What the runtime does today with an --order the grammar cannot read.

    The referee's desk refuses it at intake with the grammar's reason (the column, what was
    expected), records the refusal, and the episode is played without it; the exit code is the
    episode's (0 for a timeout). No traceback, and the phrase never stands.
    """
    record = tmp_path / "record.jsonl"
    result = vdsg_cli("play", "--order", "flarp the gun", "--timeout", "1", "--record", str(record), cwd=tmp_path)
    assert "Traceback" not in result.stderr + result.stdout
    assert result.returncode == 0, result.stderr
    refusal = [ln for ln in (result.stdout + result.stderr).splitlines() if "`flarp the gun` refused" in ln]
    assert len(refusal) == 1 and "column 1" in refusal[0] and "expected" in refusal[0]
    lines = [json.loads(ln) for ln in record.read_text().splitlines()]
    intake = [ln for ln in lines if ln["type"] == "intake"]
    assert [(ln["verdict"], ln["text"]) for ln in intake] == [("refused", "flarp the gun")]
    assert all(ln["orders"] == [] for ln in lines if ln["type"] == "decision")


def test_a_good_short_run_exits_0_and_its_record_passes_the_audit(tmp_path):
    """The same command line without the bad input works: the refusals above are about the input."""
    record = tmp_path / "record.jsonl"
    played = vdsg_cli("play", "--order", "hold fire", "--timeout", "1", "--quiet", "--record", str(record),
                      cwd=tmp_path)
    assert played.returncode == 0 and played.stderr == "", played.stderr
    audited = vdsg_cli("audit", str(record), cwd=tmp_path)
    assert audited.returncode == 0 and "passed" in audited.stdout
