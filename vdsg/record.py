"""The record: append-only JSON lines — a header, one line per decision or event, a summary.

Every line carries `prev`, the SHA-256 of the previous line's bytes (the header's is the hash of
nothing), so an edit anywhere breaks the chain at the next line. The last line has no next line:
its hash, the record's head, is printed when the run ends and by `vdsg audit`, so an edit of the
last line shows as a head that differs from the one printed. Each line is flushed as it is
written. The buttons a decision executes are parsed back from the line just written (DOOM's
G_WriteDemoTiccmd): what the record says ran is what ran, by construction.
"""

from __future__ import annotations

import errno
import hashlib
import json
import math
import os
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

from vdsg import __version__
from vdsg.errors import RecordError

GENESIS = hashlib.sha256(b"").hexdigest()
FORMAT = "vdsg-record/1"


def spec_hash() -> str:
    """SHA-256 over the contract's source files, so a record names the exact spec it ran under."""
    digest = hashlib.sha256()
    root = resources.files("vdsg.spec")
    for entry in sorted((p for p in root.iterdir() if p.name.endswith(".py")), key=lambda p: p.name):
        digest.update(entry.name.encode())
        digest.update(entry.read_bytes())
    return digest.hexdigest()


def line_hash(line: bytes) -> str:
    return hashlib.sha256(line).hexdigest()


def encode_number(x: float) -> Any:
    """JSON has no NaN or infinity: write them as strings a reader turns back."""
    if isinstance(x, float) and not math.isfinite(x):
        return "nan" if math.isnan(x) else ("inf" if x > 0 else "-inf")
    return x


def decode_number(x: Any) -> float:
    if isinstance(x, str):
        return float(x)
    if isinstance(x, bool) or not isinstance(x, (int, float)):
        raise ValueError(f"`{x!r}` is not a number")
    return float(x)


def default_path(root: Path = Path("runs")) -> Path:
    """`record.jsonl` in a new run folder of its own (vdsg/runs.py: made exclusively, never shared)."""
    from vdsg.runs import new_run_folder

    return new_run_folder(root) / "record.jsonl"


@dataclass
class RecordWriter:
    """Writes one record. Use as a context manager; `close()` without a summary leaves no summary."""

    path: Path
    _file: Any = None
    _prev: str = GENESIS
    lines: int = 0

    def __post_init__(self) -> None:
        self.path = Path(self.path)
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._file = open(self.path, "xb")
        except FileExistsError:
            raise RecordError(f"a record already exists at `{self.path}`; choose another --record path") from None
        except OSError as exc:
            raise RecordError(f"cannot write a record at `{self.path}`: {exc.strerror or exc}") from None

    def header(self, fields: Mapping[str, Any]) -> bytes:
        body = {"type": "header", "format": FORMAT, "version": __version__, "spec_hash": spec_hash()}
        body.update(fields)
        return self.write(body)

    def write(self, body: Mapping[str, Any]) -> bytes:
        """Append one line (with its `prev`), flush it, and return exactly the bytes written."""
        if self._file is None:
            raise RecordError(f"the record `{self.path}` is closed")
        entry = dict(body)
        entry["prev"] = self._prev
        data = json.dumps(entry, separators=(",", ":"), allow_nan=False).encode()
        try:
            self._file.write(data + b"\n")
            self._file.flush()
        except OSError as exc:
            if exc.errno == errno.ENOSPC:
                raise RecordError(
                    f"disk full: the record `{self.path}` holds {self.lines} lines and stops there"
                ) from None
            raise RecordError(f"cannot append to `{self.path}`: {exc.strerror or exc}") from None
        self._prev = line_hash(data)
        self.lines += 1
        return data

    @property
    def head(self) -> str:
        """SHA-256 of the last line written (of nothing, before the first): what `vdsg audit` prints
        for a record whose chain holds, so a copy of it kept elsewhere covers the last line too."""
        return self._prev

    def close(self) -> None:
        if self._file is not None:
            try:
                self._file.close()
            except OSError:
                pass
            self._file = None

    def __enter__(self) -> "RecordWriter":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def read_lines(path: Path) -> list[bytes]:
    """The raw lines of a record (without their newlines); RecordError when it cannot be read."""
    try:
        data = Path(path).read_bytes()
    except OSError as exc:
        raise RecordError(f"cannot read `{path}`: {exc.strerror or exc}") from None
    if not data:
        raise RecordError(f"`{path}` is empty")
    lines = data.split(b"\n")
    if lines[-1] == b"":
        lines.pop()
    return lines


def fsync_quietly(path: Path) -> None:
    """Best effort to push a finished record to disk (used once, at the end of a run)."""
    try:
        fd = os.open(path, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)
    except OSError:
        pass
