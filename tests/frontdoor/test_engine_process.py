"""ViZDoom's engine process never outlives vdsg: kill -9, SIGTERM during the engine's start."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from vdsg.doom.reaper import _children, _stat

pytestmark = pytest.mark.engine

HOLDER = """
import sys, time
from vdsg.doom.adapter import VizDoomEngine
engine = VizDoomEngine()
print("ready", flush=True)
time.sleep(120)
"""


def _engine_children(pid: int) -> list[int]:
    return [c for c in _children(pid) if (_stat(c) or (0, "", 0))[1] == "vizdoom"]


def _gone(pid: int, within_s: float = 5.0) -> bool:
    deadline = time.monotonic() + within_s
    while time.monotonic() < deadline:
        info = _stat(pid)
        if info is None or Path(f"/proc/{pid}/status").read_text().find("State:\tZ") >= 0:
            return True
        time.sleep(0.05)
    return False


def test_kill_9_of_the_owner_takes_the_engine_process_with_it():
    owner = subprocess.Popen([sys.executable, "-c", HOLDER], stdout=subprocess.PIPE, text=True)
    try:
        assert owner.stdout.readline().strip() == "ready"
        engines = _engine_children(owner.pid)
        assert len(engines) == 1
        owner.kill()
        owner.wait()
        assert _gone(engines[0]), "the vizdoom process outlived a kill -9 of its owner"
    finally:
        owner.kill()


@pytest.mark.parametrize("after_s", [0.0, 1.0, 2.5])
def test_sigterm_while_the_engine_starts_leaves_no_engine_process(tmp_path, after_s):
    play = subprocess.Popen(
        [sys.executable, "-m", "vdsg.cli", "play", "--quiet", "--timeout", "5", "--no-eye",
         "--record", str(tmp_path / "r.jsonl")],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
    )
    seen: list[int] = []
    deadline = time.monotonic() + 30
    while not seen and time.monotonic() < deadline and play.poll() is None:
        seen = _engine_children(play.pid)  # the engine has been forked: it is starting now
        time.sleep(0.01)
    assert seen, "vdsg never started an engine process"
    time.sleep(after_s)  # at its init, or while the run around it is being built
    play.send_signal(signal.SIGTERM)
    play.communicate(timeout=60)
    assert all(_gone(pid) for pid in seen), "the vizdoom process outlived a SIGTERM during its start"
