"""Nothing printed carries a raw control character; `--interactive` survives invalid bytes and says
when its input ends; a record never holds a lone surrogate; Ctrl-C never records a decision the
summary does not count."""

from __future__ import annotations

import io
import json
import os
import signal
import threading

import pytest

from vdsg.cli import main
from vdsg.commands.play import _read_orders_from_stdin
from vdsg.console import Console, format_summary
from vdsg.errors import printable
from vdsg.intake import hear
from vdsg.record import RecordWriter

from tests.runtime.fixtures import fake_run

NASTY = "\x1b]0;owned\x07\x1b[2J\x08\r\x9b\u2028\u202e"


def _no_raw_controls(text: str) -> None:
    for ch in text:
        assert ch in "\n" or ch.isprintable(), f"raw {ch!r} printed"


def test_printable_escapes_every_control_character_visibly():
    shown = printable("a" + NASTY + "b\udcff")
    _no_raw_controls(shown)
    assert shown == "a\\x1b]0;owned\\x07\\x1b[2J\\x08\\r\\x9b\\u2028\\u202eb\\udcff"
    assert printable("only use the shotgun, don’t move") == "only use the shotgun, don’t move"


def test_the_console_escapes_what_it_says():
    out = io.StringIO()
    console = Console("text", out)
    console.intake(1.0, "refused", "hold" + NASTY, "x" + NASTY)
    console.summary({"outcome": "died" + NASTY, "decisions": 1, "record": "r" + NASTY})
    _no_raw_controls(out.getvalue())
    assert "\\x1b]0;owned\\x07" in out.getvalue()
    _no_raw_controls(format_summary({"death": {"sentence": NASTY}}))


@pytest.mark.parametrize("argv", [
    ["orders", "hold" + NASTY + "fire"],
    ["play", "--order", "hold" + NASTY],
    ["play", "--map", "E1M1" + NASTY, "--timeout", "1"],
    ["play", "--engine", "wolf", "--map", "1" + NASTY, "--timeout", "1"],
    ["play", "--engine", NASTY],
    ["audit", "/nonexistent" + NASTY],
])
def test_error_lines_carry_no_raw_control_character(argv, capsys):
    try:
        code = main(argv)
    except SystemExit as exc:  # argparse's own usage errors
        code = exc.code
    assert code != 0
    captured = capsys.readouterr()
    _no_raw_controls(captured.err)
    _no_raw_controls(captured.out)
    assert "\\x1b" in captured.err + captured.out


def test_an_audited_field_with_an_escape_sequence_is_printed_escaped(tmp_path, capsys):
    _, path = fake_run(tmp_path, max_decisions=3)
    lines = path.read_bytes().splitlines()
    last = json.loads(lines[-1])
    last["type"] = "\x1b]0;owned\x07"
    lines[-1] = json.dumps(last).encode()
    path.write_bytes(b"\n".join(lines) + b"\n")
    capsys.readouterr()
    assert main(["audit", str(path)]) == 1
    out = capsys.readouterr().out
    _no_raw_controls(out)
    assert "\\x1b]0;owned\\x07" in out


class _Desk:
    """Stands in for the referee: collects what the reader submits (parsed, as the referee does)."""

    def __init__(self, fail_on: str | None = None) -> None:
        self.heard = []
        self.fail_on = fail_on

    def submit(self, text: str):
        if text == self.fail_on:
            raise RuntimeError("the desk broke")
        heard = hear(text)
        self.heard.append(heard)
        return heard


def test_interactive_refuses_an_invalid_line_and_reads_on_to_the_end():
    out = io.StringIO()
    desk = _Desk()
    stdin = io.BytesIO(b"hold fire\nhold \xff\xfe fire\nhold position\n")
    _read_orders_from_stdin(desk, Console("text", out), stdin).join(5)
    texts = [h.text for h in desk.heard]
    assert texts == ["hold fire", "hold \\udcff\\udcfe fire", "hold position"]
    assert desk.heard[0].refusal is None and desk.heard[2].refusal is None
    assert "column 6" in str(desk.heard[1].refusal)
    assert "end of standard input" in out.getvalue()


def test_interactive_reports_a_failure_and_goes_on():
    out = io.StringIO()
    desk = _Desk(fail_on="boom")
    _read_orders_from_stdin(desk, Console("text", out), io.BytesIO(b"boom\nhold fire\n")).join(5)
    assert [h.text for h in desk.heard] == ["hold fire"]
    assert "could not take `boom`: the desk broke" in out.getvalue()


def test_interactive_reports_a_read_error():
    class Broken:
        def readline(self):
            raise OSError("input/output error")

    out = io.StringIO()
    _read_orders_from_stdin(_Desk(), Console("text", out), Broken()).join(5)
    assert "cannot read standard input (input/output error)" in out.getvalue()


def _strings(value):
    if isinstance(value, str):
        yield value
    elif isinstance(value, dict):
        for k, v in value.items():
            yield k
            yield from _strings(v)
    elif isinstance(value, list):
        for v in value:
            yield from _strings(v)


def test_an_order_with_invalid_bytes_leaves_a_record_of_valid_unicode(tmp_path):
    bad = b"hold \xff fire".decode("utf-8", "surrogateescape")
    summary, path = fake_run(tmp_path, [bad, "hold position"], max_decisions=3)
    for line in path.read_bytes().splitlines():
        for text in _strings(json.loads(line)):
            text.encode("utf-8")  # a lone surrogate would raise: duckdb and pandas cannot load it


def test_ctrl_c_never_records_a_decision_the_summary_does_not_count(tmp_path, monkeypatch):
    """SIGINT arriving just as a decision line is written (as it does from a terminal's Ctrl-C)."""
    original = RecordWriter.write

    def write_then_interrupted(self, body):
        data = original(self, body)
        if getattr(body, "TYPE", None) == "decision" and getattr(body, "n", None) == 3:
            os.kill(os.getpid(), signal.SIGINT)
        return data

    monkeypatch.setattr(RecordWriter, "write", write_then_interrupted)
    assert threading.current_thread() is threading.main_thread()
    # A terminal's Ctrl-C meets Python's own handler; an earlier test in this process may have left
    # another one (the suite runs many in one worker), so the test sets the default it is about.
    previous = signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        summary, path = fake_run(tmp_path, max_decisions=20)
    finally:
        if previous is not None:
            signal.signal(signal.SIGINT, previous)
    lines = [json.loads(x) for x in path.read_bytes().splitlines()]
    decisions = [x for x in lines if x["type"] == "decision"]
    assert summary["outcome"] == "interrupted"
    assert summary["decisions"] == len(decisions) == 4
    assert lines[-1]["type"] == "summary" and lines[-1]["decisions"] == len(decisions)
