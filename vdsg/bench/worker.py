"""Inside one bench worker process: play one episode, audit its record, answer with a row.

Signals, because ViZDoom's engine is a process of its own that outlives a worker killed under it:
  - SIGINT is ignored: only the parent reacts to Ctrl-C (a terminal's Ctrl-C reaches every process
    of the group, ViZDoom's too, and would race the worker's summary);
  - STOP_SIGNAL (the parent's stop request, on Ctrl-C) interrupts the episode once: the referee
    writes an `interrupted` summary and the record stays auditable;
  - SIGTERM (the executor's way to clear a broken pool) closes the engine, then the worker exits
    with TERMINATED_EXIT — so no orphaned engine is left behind spinning.
"""

from __future__ import annotations

import io
import os
import signal
import threading
import time
from contextlib import contextmanager
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Callable, Iterator

from vdsg.audit import audit
from vdsg.bench.survey import survey
from vdsg.bench.table import Row, failed_row, row_from_summary
from vdsg.console import Console
from vdsg.engines.base import Outcome
from vdsg.errors import VdsgError
from vdsg.session import RunConfig, build_run
from vdsg.signing import load_signer

STOP_SIGNAL = signal.SIGUSR1
TERMINATED_EXIT = 128 + signal.SIGTERM  # the exit code of a worker that closed its engine on SIGTERM

_started: Any = None  # the queue this worker reports (seed, pid) on when an episode starts
_stopping: Any = None  # set by the parent on Ctrl-C: start no further episode


@dataclass(frozen=True)
class Episode:
    """One seed to play: the run's configuration (with that seed and map) and where its record goes.

    `map` is set when a bench plays several maps (the same seed then recurs, once per map);
    `key`, the record's file stem, names the episode uniquely either way.
    """

    seed: int
    config: RunConfig
    record_path: str
    map: str | None = None
    sign_key: str | None = None  # a private key file (`bench --sign`): the record is signed, and its audit checks it
    rerun_path: str | None = None  # where the episode's Rerun recording goes (`bench --rerun`), if anywhere

    @property
    def key(self) -> str:
        return Path(self.record_path).stem


Player = Callable[[Episode], dict]


def play_episode(episode: Episode) -> dict:
    """The default player: build the run as `vdsg play` would and play it; the referee's summary."""
    signer = load_signer(episode.sign_key) if episode.sign_key else None
    built = build_run(episode.config, record_path=Path(episode.record_path), console=Console("quiet", io.StringIO()),
                      signer=signer)
    if episode.rerun_path is not None:
        from vdsg.viewer import attach_rerun

        try:
            attach_rerun(built, Path(episode.rerun_path))
        except BaseException:
            built.close()
            raise
    return built.play()


class _Terminated(BaseException):
    """SIGTERM during an episode: unwinds through the referee (which catches only its own errors)
    and through `Run.play`'s `finally`, which closes the engine."""


def init_worker(started_queue: Any, stopping: Any) -> None:
    global _started, _stopping
    _started, _stopping = started_queue, stopping
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    signal.signal(STOP_SIGNAL, signal.SIG_IGN)


@contextmanager
def _episode_signals() -> Iterator[None]:
    if threading.current_thread() is not threading.main_thread():
        yield  # signal handlers can be set only on the main thread (a host that runs tasks elsewhere)
        return
    def stop(signum, frame):
        signal.signal(STOP_SIGNAL, signal.SIG_IGN)  # once: the summary and the audit must finish
        raise KeyboardInterrupt

    def terminate(signum, frame):
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        raise _Terminated

    signal.signal(STOP_SIGNAL, stop)
    signal.signal(signal.SIGTERM, terminate)
    try:
        yield
    finally:
        signal.signal(STOP_SIGNAL, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_DFL)


def run_episode(play: Player, episode: Episode) -> Row | None:
    """Play one episode and audit its record; any failure becomes the row's error, never an exception.

    None when the bench was stopped before this episode began (there is nothing to report).
    """
    started = time.perf_counter()
    record = Path(episode.record_path)
    try:
        with _episode_signals():
            try:
                # Checked after the handlers are in place, so a stop request cannot fall in between.
                if _stopping is not None and _stopping.is_set():
                    return None
                if _started is not None:
                    _started.put((episode.key, os.getpid()))
                summary = play(episode)
                row = row_from_summary(episode.seed, summary, record=episode.record_path, map=episode.map)
            except KeyboardInterrupt:  # stopped while the run was being built, before the referee's loop
                if not record.exists():
                    return None
                row = Row(episode.seed, Outcome.INTERRUPTED.value, error="interrupted before its first decision",
                          map=episode.map)
            except Exception as exc:  # a worker must answer with a row whatever went wrong in it
                row = failed_row(episode.seed, one_line(exc), map=episode.map)
    except _Terminated:
        os._exit(TERMINATED_EXIT)  # the engine is closed; the pool that sent SIGTERM reads no result
    row = audit_row(replace(row, wall_s=round(time.perf_counter() - started, 2)), episode.record_path,
                    sign_key=episode.sign_key)
    return surveyed_row(row)


def surveyed_row(row: Row) -> Row:
    """The row with its record's survey (the longest idle run, the explored share); a record that
    cannot be surveyed (none, or its map no longer readable) leaves the row as it was."""
    if row.record is None or not Path(row.record).exists():
        return row
    try:
        found = survey(row.record)
    except (OSError, VdsgError):
        return row
    return replace(row, longest_idle=found.longest_idle,
                   explored=None if found.explored is None else round(found.explored, 4))


def audit_row(row: Row, record_path: str, sign_key: str | None = None) -> Row:
    """The row with the audit of its record (none when no record was written); with `sign_key`,
    the record's signature is checked with that key's public half."""
    if not Path(record_path).exists():
        return replace(row, record=None)
    try:
        key = load_signer(sign_key).verifier() if sign_key else None
        report = audit(record_path, key=key)
    except VdsgError as exc:
        return replace(row, record=record_path, audit_passed=False, audit=str(exc))
    if report.passed and row.record_head is not None and report.head != row.record_head:
        return replace(row, record=record_path, audit_passed=False,
                       audit=f"FAILED at line {report.lines}: the last line is not the one written "
                             f"(its SHA-256 is {report.head}, the referee wrote {row.record_head})")
    return replace(row, record=record_path, audit_passed=report.passed, audit=report.sentence())


def one_line(exc: BaseException) -> str:
    """An error as one line: a VdsgError's own message, anything else prefixed with its type."""
    lines = str(exc).strip().splitlines()
    text = lines[0] if lines else ""
    if isinstance(exc, VdsgError) and text:
        return text
    return f"{type(exc).__name__}: {text}" if text else type(exc).__name__
