"""The same episodes as Ray tasks: on a cluster (`vdsg bench --ray ADDRESS`) or a local Ray instance.

Each task plays one episode with the same function a local worker process runs (`run_episode`),
into a record on the task's own disk, and answers with the row and the record's bytes (and the Rerun
recording's, under `--rerun`): nothing assumes a shared filesystem; a signing key (`--sign`) is read
by the task, so on a cluster it must be at the same path on every node. The driver writes each record into the bench's out folder and audits
it there, so every row's audit is the driver's own. A task whose worker dies is an `engine failed`
row. Ctrl-C cancels the tasks not finished and returns the rows finished so far.

`ray` is an optional extra (`pip install 'vdsg[cluster]'`); on a cluster every node needs vdsg
installed as the driver has it. Ray's own logging is kept off the console (the bench's table and
progress lines are the only output).
"""

from __future__ import annotations

import logging
import os
import socket
import tempfile
from dataclasses import replace
from pathlib import Path
from typing import Any, Callable, Sequence

from vdsg.bench.runner import BenchResult
from vdsg.bench.table import Row, failed_row
from vdsg.bench.worker import Episode, Player, audit_row, one_line, play_episode, run_episode
from vdsg.errors import VdsgError

# Set before Ray starts (a setting of the driver's own wins): no log deduplication summaries on the console.
QUIET_ENV = {"RAY_DEDUP_LOGS": "0"}
CONNECT_TIMEOUT_S = 5.0  # how long an address may take to accept a connection before it is refused


def import_ray() -> Any:
    try:
        import ray
    except ImportError:
        raise VdsgError("`--ray` needs Ray: pip install 'vdsg[cluster]'") from None
    return ray


def connect(address: str | None, workers: int) -> Any:
    """Join the cluster at `address`, or start a local instance with `workers` CPUs; ray, connected.

    An instance this process already holds (a test's, a notebook's) is used as it is.
    """
    ray = import_ray()
    if ray.is_initialized():
        return ray
    if address is not None:
        _reachable(address)
    for key, value in QUIET_ENV.items():
        os.environ.setdefault(key, value)
    options: dict[str, Any] = {"logging_level": logging.ERROR, "log_to_driver": False, "include_dashboard": False}
    if address is None:
        # `local`: a new instance even when RAY_ADDRESS or a `ray start` on this machine names a
        # cluster (Ray would join that one, and refuse num_cpus there); --ray ADDRESS joins a cluster.
        options["num_cpus"] = workers
    try:
        ray.init(address=address if address is not None else "local", **options)
    except Exception as exc:  # ConnectionError, AuthenticationError, ValueError for a malformed address, ...
        where = f"at `{address}`" if address else "locally"
        raise VdsgError(f"cannot start Ray {where}: {one_line(exc)}") from None
    return ray


def _reachable(address: str) -> None:
    """Refuse an address nothing answers at, at once: Ray itself retries an unreachable one for minutes,
    logging as it goes. `auto` (the cluster this machine belongs to) is left to Ray."""
    if address == "auto":
        return
    hostport = address.removeprefix("ray://")
    host, _, port = hostport.rpartition(":")
    if not host or not port.isdigit() or not 0 < int(port) < 65536:
        raise VdsgError(f"`{address}` is not a Ray address (HOST:PORT, ray://HOST:PORT or auto)")
    try:
        socket.create_connection((host.strip("[]"), int(port)), timeout=CONNECT_TIMEOUT_S).close()
    except OSError as exc:
        raise VdsgError(f"cannot reach a Ray cluster at `{address}`: {exc.strerror or exc}") from None


def _task(play: Player, episode: Episode) -> tuple[Row | None, bytes | None, bytes | None]:
    """On a Ray worker: play into a record (and a Rerun recording, when asked) on this node's disk;
    the row, the record's bytes and the recording's bytes."""
    with tempfile.TemporaryDirectory(prefix="vdsg-ray-") as tmp:
        local = replace(episode, record_path=str(Path(tmp) / Path(episode.record_path).name),
                        rerun_path=str(Path(tmp) / Path(episode.rerun_path).name) if episode.rerun_path else None)
        row = run_episode(play, local)
        path = Path(local.record_path)
        rerun = Path(local.rerun_path) if local.rerun_path else None
        return (row, path.read_bytes() if path.exists() else None,
                rerun.read_bytes() if rerun is not None and rerun.exists() else None)


def run_bench_on_ray(
    episodes: Sequence[Episode],
    *,
    address: str | None,
    workers: int,
    play: Player = play_episode,
    on_row: Callable[[Row], None] | None = None,
) -> BenchResult:
    """Play every episode as a Ray task; each record lands at its episode's path on this machine."""
    ray = connect(address, workers)
    remote = ray.remote(num_cpus=1, max_retries=0)(_task)
    result = BenchResult(requested=len(episodes))
    pending = {remote.remote(play, e): e for e in episodes}
    try:
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1)
            for ref in done:
                episode = pending.pop(ref)
                row = _gather(ray, ref, episode)
                if row is not None:
                    result.rows.append(row)
                    if on_row is not None:
                        on_row(row)
    except KeyboardInterrupt:
        result.interrupted = True
        for ref in pending:
            ray.cancel(ref, force=True)
    return result


def _gather(ray: Any, ref: Any, episode: Episode) -> Row | None:
    """The task's row, its record written on the driver's disk and audited here."""
    try:
        row, data, recording = ray.get(ref)
    except Exception as exc:  # the worker died, or the task could not be sent or run
        return audit_row(failed_row(episode.seed, f"the Ray task failed: {one_line(exc)}", map=episode.map),
                         episode.record_path)
    if data is not None:
        try:
            Path(episode.record_path).write_bytes(data)
        except OSError as exc:
            return replace(failed_row(episode.seed, f"cannot write the record `{episode.record_path}`: "
                                                    f"{exc.strerror or exc}", map=episode.map), record=None)
    if recording is not None and episode.rerun_path:
        try:
            Path(episode.rerun_path).write_bytes(recording)
        except OSError as exc:
            return replace(failed_row(episode.seed, f"cannot write the recording `{episode.rerun_path}`: "
                                                    f"{exc.strerror or exc}", map=episode.map), record=None)
    if row is None:
        return None
    return audit_row(replace(row, record=episode.record_path), episode.record_path)
