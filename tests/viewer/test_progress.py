"""vdsg/progress.py: a bar only on a terminal and never when quiet; otherwise nothing at all."""

from __future__ import annotations

import io

from vdsg import progress


class Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def test_no_bar_off_a_terminal_or_when_quiet(monkeypatch):
    monkeypatch.setattr(progress.sys, "stderr", io.StringIO())
    assert not progress.wanted() and not progress.Progress(10, "x").drawn
    monkeypatch.setattr(progress.sys, "stderr", Terminal())
    assert progress.wanted() and not progress.wanted(quiet=True)
    assert not progress.Progress(10, "x", quiet=True).drawn


def test_a_bar_on_a_terminal_counts_and_clears(monkeypatch):
    screen = Terminal()
    monkeypatch.setattr(progress.sys, "stderr", screen)
    assert list(progress.tracked(range(5), 5, "walking", unit="decision")) == [0, 1, 2, 3, 4]
    drawn = screen.getvalue()
    assert drawn.startswith("\rwalking:") and "/5" in drawn and drawn.endswith("\r")  # drawn, then cleared


def test_off_a_terminal_say_is_a_plain_line(monkeypatch, capsys):
    with progress.Progress(3, "bench") as bar:
        bar.say("[1/3] seed 1: exit reached")
        bar.update()
    assert capsys.readouterr().err == "[1/3] seed 1: exit reached\n"
