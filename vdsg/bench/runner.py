"""Many episodes on a pool of worker processes, each one a row — even when its worker dies.

Workers are spawned, never forked: ViZDoom does not survive a fork after it has started, and a
spawned worker starts from a clean interpreter. What a worker does is in worker.py.

Ctrl-C: pending episodes are cancelled, the running ones are asked to stop (they end with an
`interrupted` summary, so their records stay auditable), and the rows finished so far are returned.

A worker that dies breaks the whole pool, and the executor then stops the others. Each worker says
which seed it starts under which process id, so the episode whose process died is an `engine
failed` row with that process's exit code; an episode stopped only because its pool broke is
played again on a fresh pool (its partial record kept aside as `seed-N.stopped-K.jsonl`), as is an
episode that had not started — each at most MAX_ATTEMPTS times.
"""

from __future__ import annotations

import multiprocessing
import os
import signal
import time
from concurrent.futures import FIRST_COMPLETED, Future, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Callable, Sequence

from vdsg.bench.table import Row, failed_row
from vdsg.bench.worker import (
    STOP_SIGNAL,
    TERMINATED_EXIT,
    Episode,
    Player,
    audit_row,
    init_worker,
    one_line,
    play_episode,
    run_episode,
)
from vdsg.engines.base import Outcome
from vdsg.session import RunConfig

STOP_GRACE_S = 15.0  # how long stopped workers get to write their summary and audit it
MAX_ATTEMPTS = 2
# Exit codes of a worker stopped because the pool broke (it closed its engine, or was idle).
STOPPED_BY_POOL = {TERMINATED_EXIT, -signal.SIGTERM}


@dataclass
class BenchResult:
    rows: list[Row] = field(default_factory=list)
    requested: int = 0
    interrupted: bool = False


def episodes_for(config: RunConfig, seeds: Sequence[int], out_dir: Path,
                 maps: Sequence[str] | None = None) -> list[Episode]:
    """Every seed on the config's map (records `seed-N.jsonl`), or on each of several maps (records
    `<map>-seed-N.jsonl`, map by map)."""
    if not maps or len(maps) == 1:
        one = replace(config, map=maps[0]) if maps else config
        return [Episode(s, replace(one, seed=s), str(out_dir / f"seed-{s}.jsonl")) for s in seeds]
    return [Episode(s, replace(config, seed=s, map=m), str(out_dir / f"{m}-seed-{s}.jsonl"), map=m)
            for m in maps for s in seeds]


def run_bench(
    episodes: Sequence[Episode],
    *,
    workers: int,
    play: Player = play_episode,
    on_row: Callable[[Row], None] | None = None,
) -> BenchResult:
    """Play every episode on at most `workers` processes; `on_row` is called as each one finishes."""
    result = BenchResult(requested=len(episodes))
    attempts = {e.key: 0 for e in episodes}
    todo = list(episodes)

    def finish(row: Row) -> None:
        result.rows.append(row)
        if on_row is not None:
            on_row(row)

    while todo and not result.interrupted:
        for e in todo:
            attempts[e.key] += 1
        todo = _Pool(todo, workers, play, attempts, finish, result).run()
    return result


class _Pool:
    """One executor over `todo`, until every episode has a row or the pool broke."""

    def __init__(self, todo, workers, play, attempts, finish, result) -> None:
        self.attempts, self.finish, self.result = attempts, finish, result
        context = multiprocessing.get_context("spawn")
        self.started = context.SimpleQueue()
        self.stopping = context.Event()
        self.pids: dict[str, int] = {}  # episode key → the pid that started it
        self.executor = ProcessPoolExecutor(max_workers=max(1, min(workers, len(todo))), mp_context=context,
                                            initializer=init_worker, initargs=(self.started, self.stopping))
        self.futures: dict[Future, Episode] = {self.executor.submit(run_episode, play, e): e for e in todo}
        # Processes are spawned as work is submitted and never replaced, so this is all of them.
        self.processes = dict(getattr(self.executor, "_processes", None) or {})
        self.reported: set[Future] = set()

    def run(self) -> list[Episode]:
        """The episodes to play again on a fresh pool."""
        again: list[Episode] = []
        try:
            while len(self.reported) < len(self.futures):
                done, _ = wait(set(self.futures) - self.reported, return_when=FIRST_COMPLETED)
                for future in done:
                    self.reported.add(future)
                    row = self._row_of(future, self.futures[future])
                    if row is None:
                        again.append(self.futures[future])
                    else:
                        self.finish(row)
        except KeyboardInterrupt:
            self.result.interrupted = True
            for row in self._stop():
                self.finish(row)
            return []
        finally:
            self.executor.shutdown(wait=not self.result.interrupted, cancel_futures=True)
        return again

    def _row_of(self, future: Future, episode: Episode) -> Row | None:
        """The row a finished future stands for; None when the episode is to be played again."""
        try:
            row = future.result()
        except BrokenProcessPool:
            return self._after_break(episode)
        except Exception as exc:  # e.g. an episode that cannot be sent to a worker
            return audit_row(failed_row(episode.seed, one_line(exc), map=episode.map), episode.record_path)
        return row if row is not None else self._again(episode, "never started")

    def _after_break(self, episode: Episode) -> Row | None:
        self._drain_started()
        for process in self.processes.values():
            process.join(timeout=10.0)  # the executor is stopping them; their exit codes tell who died
        # The executor's own thread reaps the same processes: when its waitpid wins the race, ours
        # sees no child and the exit code appears only once that thread has stored it.
        deadline = time.monotonic() + 5.0
        while any(p.exitcode is None for p in self.processes.values()) and time.monotonic() < deadline:
            time.sleep(0.01)
        pid = self.pids.get(episode.key)
        code = self.processes[pid].exitcode if pid in self.processes else None
        if pid is not None and code not in STOPPED_BY_POOL:
            row = failed_row(episode.seed, f"the worker process died during this episode (exit code {code})",
                             map=episode.map)
            return audit_row(row, episode.record_path)
        return self._again(episode, "stopped each time by another worker's death" if pid is not None else "never started")

    def _again(self, episode: Episode, why: str) -> Row | None:
        """None (play it again on a fresh pool) while attempts remain; else an `engine failed` row."""
        tries = self.attempts[episode.key]
        if tries >= MAX_ATTEMPTS:
            return audit_row(failed_row(episode.seed, f"{why} in {tries} attempts", map=episode.map),
                             episode.record_path)
        record = Path(episode.record_path)
        if record.exists() and record.stat().st_size == 0:
            record.unlink()  # stopped between creating its record and writing the header: nothing to keep
        elif record.exists():
            record.rename(record.with_name(f"{record.stem}.stopped-{tries}{record.suffix}"))
        return None

    def _drain_started(self) -> None:
        while not self.started.empty():
            key, pid = self.started.get()
            self.pids[key] = pid

    def _stop(self) -> list[Row]:
        """Ctrl-C: cancel what has not started, ask the running workers to stop, collect their rows.

        An episode that had not written a record had not started and gives no row.
        """
        unreported = {f: e for f, e in self.futures.items() if f not in self.reported}
        running = [f for f in unreported if not f.cancel()]
        self.stopping.set()  # before the signal: a worker between episodes then starts no other
        for pid in self.processes:
            try:
                os.kill(pid, STOP_SIGNAL)  # idle workers ignore it
            except ProcessLookupError:
                pass
        wait(running, timeout=STOP_GRACE_S)
        if any(not f.done() for f in running):
            self._terminate()
        rows = []
        for future in running:
            episode = unreported[future]
            if future.done() and not future.cancelled() and future.exception() is None:
                if future.result() is not None:
                    rows.append(future.result())
            elif Path(episode.record_path).exists():
                stub = Row(episode.seed, Outcome.INTERRUPTED.value, error="stopped before it wrote a summary",
                           map=episode.map)
                rows.append(audit_row(stub, episode.record_path))
        return rows

    def _terminate(self) -> None:
        """Still busy after the grace period: SIGTERM lets each worker close its engine first."""
        for process in self.processes.values():
            if process.is_alive():
                process.terminate()
        for process in self.processes.values():
            process.join(timeout=5.0)
            if process.is_alive():
                process.kill()  # its engine may be orphaned; nothing else is left to try
