"""Run folders: one new folder per `play` or `bench`, never shared, never reused.

The name is the local time to the second, then the process id and a random suffix, and the folder
is made with an exclusive mkdir: two runs started in the same second, in one process or two, get
two folders, and a folder that exists is never written into.
"""

from __future__ import annotations

import os
import secrets
import time
from pathlib import Path

from vdsg.errors import RecordError

ROOT = Path("runs")
ATTEMPTS = 16


def new_run_folder(root: Path = ROOT, prefix: str = "") -> Path:
    """Create and return a folder no other run has, under `root` (created if missing)."""
    stamp = time.strftime("%Y%m%d-%H%M%S")
    try:
        root.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise RecordError(f"cannot make the runs folder `{root}`: {exc.strerror or exc}") from None
    for _ in range(ATTEMPTS):
        folder = root / f"{prefix}{stamp}-{os.getpid()}-{secrets.token_hex(3)}"
        try:
            folder.mkdir()
        except FileExistsError:
            continue
        except OSError as exc:
            raise RecordError(f"cannot make a run folder in `{root}`: {exc.strerror or exc}") from None
        return folder
    raise RecordError(f"could not make a new run folder in `{root}` after {ATTEMPTS} tries")


def check_new_file(path: Path, what: str = "record") -> None:
    """A file a run is about to create, checked before any engine starts: one line naming the problem.

    A folder, a device (`/dev/full`), an existing file, a missing or unwritable parent folder are
    each said as what they are."""
    if path.is_dir():
        raise RecordError(f"`{path}` is a folder, not a {what} file; give a file path")
    if path.exists() or path.is_symlink():
        if not path.is_file():
            raise RecordError(f"`{path}` is not a regular file (a device or a socket); a {what} must be a new file")
        raise RecordError(f"a {what} already exists at `{path}`; choose another path")
    parent = path.parent
    if parent.exists() and not parent.is_dir():
        raise RecordError(f"cannot write `{path}`: `{parent}` is a file, not a folder")
    try:
        parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise RecordError(f"cannot write `{path}`: {exc.strerror or exc}") from None
    if not os.access(parent, os.W_OK | os.X_OK):
        raise RecordError(f"cannot write `{path}`: the folder `{parent}` is not writable")
