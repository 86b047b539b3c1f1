"""The reaper: ViZDoom's engine process never outlives the vdsg process that started it.

ViZDoom's `init()` forks its engine (the `vizdoom` executable) from a thread of ours, and that
process ignores SIGTERM and keeps running when we die: a `kill -9` of vdsg, or a SIGTERM that
lands while the engine starts, leaves it orphaned, holding a core. We cannot set a parent-death
signal (prctl PR_SET_PDEATHSIG) in a child the library forks, so a small watcher does the work:
started just before `init()`, it learns the engine's process id (a child of ours whose command is
`vizdoom`) from /proc, and holds the read end of a pipe whose write end only we hold. When we
close the engine we say `done` and it leaves quietly; when we die in any way, the kernel closes
the pipe, and it kills the engine process it saw (checking its start time, so a reused pid is
never hit). It ignores SIGINT and SIGTERM, so Ctrl-C to the process group leaves the cleanup to us.

Run as a script (`python -I reaper.py PARENT_PID NAME`), it imports nothing from vdsg.
"""

from __future__ import annotations

import os
import select
import signal
import subprocess
import sys
from pathlib import Path

POLL_S = 0.02  # how often the watcher looks for the engine process while it is being started
DONE = b"done\n"


def _stat(pid: int) -> tuple[int, str, int] | None:
    """(ppid, comm, start time in clock ticks) of a live process, or None."""
    try:
        data = Path(f"/proc/{pid}/stat").read_bytes()
    except OSError:
        return None
    head, _, rest = data.rpartition(b")")
    comm = head.split(b"(", 1)[1].decode("latin-1")
    fields = rest.split()
    # fields[0] is the state; ppid is field 4 of stat (fields[1]); starttime is field 22 (fields[19]).
    return int(fields[1]), comm, int(fields[19])


def _children(parent: int) -> set[int]:
    """The parent's child processes: from /proc/PID/task/TID/children where the kernel keeps that
    list, else by reading every process's parent id."""
    found: set[int] = set()
    listed = False
    try:
        tasks = os.listdir(f"/proc/{parent}/task")
    except OSError:
        return found
    for tid in tasks:
        try:
            found.update(int(p) for p in Path(f"/proc/{parent}/task/{tid}/children").read_text().split())
            listed = True
        except OSError:
            continue
    if not listed:
        for entry in os.listdir("/proc"):
            if entry.isdigit():
                info = _stat(int(entry))
                if info is not None and info[0] == parent:
                    found.add(int(entry))
    return found


def watch(parent: int, name: str, pipe) -> None:
    """The watcher's loop (in the watcher process)."""
    seen: dict[int, int] = {}  # pid -> start time
    while True:
        timeout = None if seen else POLL_S
        ready, _, _ = select.select([pipe], [], [], timeout)
        if not seen:
            for pid in _children(parent):
                info = _stat(pid)
                if info is not None and info[0] == parent and info[1] == name:
                    seen[pid] = info[2]
        if ready:
            data = os.read(pipe.fileno(), 64)
            if data.startswith(DONE):
                return
            if not data:  # the parent is gone: its engine goes too
                for pid, started in seen.items():
                    info = _stat(pid)
                    if info is not None and info[2] == started and info[1] == name:
                        try:
                            os.kill(pid, signal.SIGKILL)
                        except OSError:
                            pass
                return


class Reaper:
    """The parent's side: start the watcher before the engine starts; `release()` after it closed."""

    def __init__(self, name: str) -> None:
        self._proc: subprocess.Popen | None = subprocess.Popen(
            [sys.executable, "-I", __file__, str(os.getpid()), name],
            stdin=subprocess.PIPE, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, close_fds=True,
        )

    @property
    def pid(self) -> int | None:
        return None if self._proc is None else self._proc.pid

    def release(self) -> None:
        """The engine is closed: the watcher leaves without killing anything."""
        proc, self._proc = self._proc, None
        if proc is None:
            return
        try:
            assert proc.stdin is not None
            proc.stdin.write(DONE)
            proc.stdin.close()
        except OSError:
            pass
        try:
            proc.wait(timeout=2.0)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


if __name__ == "__main__":
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(sig, signal.SIG_IGN)
    watch(int(sys.argv[1]), sys.argv[2], sys.stdin.buffer)
