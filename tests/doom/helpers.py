"""Shared helpers for the real-engine DOOM tests: a witness on the engine boundary, short runs, records.

The witness sits between the Referee and the ViZDoom adapter and writes down every command that
actually reaches the engine and what the engine reported back, so a test can check what the
engine received rather than what the record claims. It can also send console commands (`give
shotgun`) just before a chosen decision's command is executed, which is how a test changes the
game mid-episode without touching the runtime.
"""

from __future__ import annotations

import io
import json
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, Sequence

from vdsg.console import Console
from vdsg.engines.base import Observation
from vdsg.doom.adapter import VizDoomEngine
from vdsg.session import Run, RunConfig, build_run
from vdsg.spec import Button, MaskedCommand

REPO = Path(__file__).resolve().parents[2]


@dataclass(frozen=True)
class Seen:
    """What the engine reported after one reset or step: its tic, pose and weapon in hand (slot)."""

    tic: int
    x: float
    y: float
    angle_deg: float
    selected_weapon: int | None


@dataclass
class Witness:
    """An Engine that forwards to a VizDoomEngine and keeps what crossed the boundary.

    `console_at[k]` is sent to the game just before decision k's command is executed, so its
    effect is visible from the observation decision k + 1 is made on.
    """

    inner: VizDoomEngine
    console_at: Mapping[int, str] = field(default_factory=dict)
    sent: list[MaskedCommand] = field(default_factory=list)
    seen: list[Seen] = field(default_factory=list)

    @property
    def name(self) -> str:
        return self.inner.name

    @property
    def units(self):
        return self.inner.units

    def describe(self) -> dict[str, Any]:
        return self.inner.describe()

    def reset(self, seed: int) -> Observation:
        self.sent.clear()
        self.seen.clear()
        return self._keep(self.inner.reset(seed))

    def step(self, command: MaskedCommand, tics: int) -> Observation:
        text = self.console_at.get(len(self.sent))
        if text is not None:
            self.inner.console_command(text)
        self.sent.append(command)
        return self._keep(self.inner.step(command, tics))

    def close(self) -> None:
        self.inner.close()

    def _keep(self, obs: Observation) -> Observation:
        weapon = None
        if obs.detail is not None:
            weapon = int(obs.detail.variables["SELECTED_WEAPON"])
        self.seen.append(Seen(obs.tic, obs.pose.x, obs.pose.y, obs.pose.angle_deg, weapon))
        return obs

    def presses(self, button: Button) -> list[int]:
        """Indices of the decisions whose command, as the engine received it, pressed `button`."""
        return [k for k, c in enumerate(self.sent) if c.pressed[button]]


@dataclass
class Played:
    """One finished short episode: its summary, its record and what the witness saw."""

    summary: dict
    record: Path
    witness: Witness

    def lines(self) -> list[dict]:
        return read_record(self.record)

    def decisions(self) -> list[dict]:
        return [line for line in self.lines() if line["type"] == "decision"]


def short_config(orders: Sequence[str] = (), *, timeout_s: float = 12.0, seed: int = 1, **kw: Any) -> RunConfig:
    """Embedded Freedoom E1M1 at skill 3 (the shipped default), a short game-time limit."""
    return RunConfig(engine="doom", orders=tuple(orders), timeout_s=timeout_s, seed=seed, **kw)


def build_witnessed(cfg: RunConfig, record: Path, console_at: Mapping[int, str] | None = None,
                    console: Console | None = None) -> tuple[Run, Witness]:
    run = build_run(cfg, record_path=record, console=console or Console("quiet", io.StringIO()))
    witness = Witness(run.engine, dict(console_at or {}))
    run.referee.engine = witness  # the Referee talks to the engine only through this attribute
    return run, witness


def play_witnessed(cfg: RunConfig, record: Path, console_at: Mapping[int, str] | None = None,
                   console: Console | None = None, submit_at: Mapping[int, str] | None = None) -> Played:
    """Play one short episode behind a witness; `submit_at[k]` is an order submitted for decision k."""
    run, witness = build_witnessed(cfg, record, console_at, console)
    for n, text in (submit_at or {}).items():
        submit_before(run, n, text)
    summary = run.play()
    return Played(summary, record, witness)


def submit_before(run: Run, n: int, text: str) -> None:
    """Submit `text` through the Referee's own API once decision n - 1 is made (it applies at n)."""
    if n == 0:
        raise ValueError("an order for decision 0 is a standing order: put it in RunConfig.orders")

    def hook(obs, facts, line) -> None:
        if line["n"] == n - 1:
            run.referee.submit(text)

    run.referee.hooks.on_decision.append(hook)


def read_record(path: Path) -> list[dict]:
    return [json.loads(line) for line in Path(path).read_bytes().splitlines()]


def receipt_of(decision: Mapping[str, Any], order_text: str) -> dict:
    """The receipt one decision line gives the order with these words."""
    for r in decision["receipts"]:
        if r["order"] == order_text:
            return r
    raise LookupError(f"no receipt for `{order_text}` in decision {decision['n']}")


def vdsg_cli(*args: str, cwd: Path, timeout_s: float = 60.0) -> subprocess.CompletedProcess:
    """`python -m vdsg.cli ARGS` in a fresh process, as a user would run it."""
    return subprocess.run(
        [sys.executable, "-m", "vdsg.cli", *args], cwd=cwd, capture_output=True, text=True, timeout=timeout_s,
    )


def flip_one_byte(src: Path, dest: Path, line_number: int) -> Path:
    """A copy of a record with one byte changed inside line `line_number` (1-based), JSON still valid.

    The byte is a digit of the line's `tic` value, so the line still parses and only the hash chain
    can tell; that is the edit the audit must catch and place.
    """
    lines = src.read_bytes().split(b"\n")
    line = lines[line_number - 1]
    at = line.index(b'"tic":') + len(b'"tic":')
    digit = line[at:at + 1]
    if not digit.isdigit():
        raise ValueError(f"line {line_number} has no numeric tic to change")
    lines[line_number - 1] = line[:at] + (b"1" if digit != b"1" else b"2") + line[at + 1:]
    dest.write_bytes(b"\n".join(lines))
    return dest
