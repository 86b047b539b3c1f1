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
import os
from dataclasses import dataclass
from importlib import resources
from pathlib import Path
from typing import Any, Mapping

from vdsg import __version__
from vdsg.errors import RecordError
from vdsg.record_lines import FORMAT, Line, SummaryLine, parse_line

GENESIS = hashlib.sha256(b"").hexdigest()


def spec_hash() -> str:
    """SHA-256 over the contract's source files, so a record names the exact spec it ran under."""
    digest = hashlib.sha256()
    root = resources.files("vdsg.spec")
    for entry in sorted((p for p in root.iterdir() if p.name.endswith(".py")), key=lambda p: p.name):
        digest.update(entry.name.encode())
        digest.update(entry.read_bytes())
    return digest.hexdigest()


def header_identity() -> dict[str, str]:
    """The header's first fields: the record format, the vdsg version, the spec's hash."""
    return {"format": FORMAT, "version": __version__, "spec_hash": spec_hash()}


def line_hash(line: bytes) -> str:
    return hashlib.sha256(line).hexdigest()


def default_path(root: Path = Path("runs")) -> Path:
    """`record.jsonl` in a new run folder of its own (vdsg/runs.py: made exclusively, never shared)."""
    from vdsg.runs import new_run_folder

    return new_run_folder(root) / "record.jsonl"


@dataclass
class RecordWriter:
    """Writes one record. Use as a context manager; `close()` without a summary leaves no summary.

    Each line goes to the file in one unbuffered write, so a line is on its way to the disk when
    `write` returns (nothing waits in a buffer to be lost or half-written at exit), and the file is
    fsynced once the summary is written. A write that fails (a full disk) is undone back to the
    last whole line where the file system allows it, and the writer takes no line after it: a kill
    or a crash mid-write leaves at most one partial last line, never a partial line in the middle.

    `signer` (vdsg/signing.py): the record ends with a signature line over its head and length,
    written after the summary (or at `close()` for a run that ended without one)."""

    path: Path
    signer: Any = None
    _fd: int | None = None
    _prev: str = GENESIS
    lines: int = 0
    size: int = 0  # bytes written, newlines included
    signed: bool = False
    _broken: str | None = None  # why the writer stopped taking lines

    def __post_init__(self) -> None:
        self.path = Path(self.path)
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            self._fd = os.open(self.path, os.O_WRONLY | os.O_CREAT | os.O_EXCL | os.O_APPEND, 0o644)
        except FileExistsError:
            raise RecordError(f"a record already exists at `{self.path}`; choose another --record path") from None
        except OSError as exc:
            raise RecordError(f"cannot write a record at `{self.path}`: {exc.strerror or exc}") from None

    def write(self, line: Line | Mapping[str, Any]) -> bytes:
        """Append one line (with its `prev`), and return exactly the bytes written.

        A typed line (vdsg/record_lines.py) is written as it is; a plain mapping is first read through
        its line class, so nothing that is not a line of the format reaches the record (LineError).
        A summary line is fsynced, then signed when the writer has a signer."""
        typed = line if isinstance(line, Line) else parse_line(dict(line))
        data = self._append(typed)
        if isinstance(typed, SummaryLine):
            self._sync()
            if self.signer is not None:
                self.sign()
        return data

    def sign(self) -> None:
        """Append the signature line over everything written so far (once), and fsync it."""
        if self.signer is None or self.signed or self._fd is None or self._broken is not None:
            return
        self._append(self.signer.signature_line(self._prev, self.lines, self.size))
        self.signed = True
        self._sync()

    def _append(self, typed: Line) -> bytes:
        if self._fd is None:
            raise RecordError(f"the record `{self.path}` is closed")
        if self._broken is not None:
            raise RecordError(self._broken)
        entry = typed.to_json()
        entry["prev"] = self._prev
        data = json.dumps(entry, separators=(",", ":"), allow_nan=False).encode()
        buffer = memoryview(data + b"\n")
        before = (self._prev, self.lines, self.size)
        after = (line_hash(data), self.lines + 1, self.size + len(data) + 1)
        try:
            while buffer:
                buffer = buffer[os.write(self._fd, buffer):]
            self._prev, self.lines, self.size = after
        except OSError as exc:
            self._broken = self._failure(exc)
            self._undo_partial_line()
            raise RecordError(self._broken) from None
        except BaseException:
            # An interrupt (Ctrl-C, the bench's stop signal) raised by a handler between two bytecodes:
            # the line may be wholly written with the chain not yet moved on, or half written. The
            # file says which, so the summary written next still chains onto the last whole line.
            self._settle(before, after)
            raise
        return data

    def _settle(self, before: tuple[str, int, int], after: tuple[str, int, int]) -> None:
        try:
            written = os.fstat(self._fd).st_size
        except OSError:
            written = before[2]
        if written == after[2]:
            self._prev, self.lines, self.size = after
        else:
            self._prev, self.lines, self.size = before
            if written != before[2]:
                self._undo_partial_line()

    def _failure(self, exc: OSError) -> str:
        if exc.errno == errno.ENOSPC:
            return f"disk full: the record `{self.path}` holds {self.lines} lines and stops there"
        return f"cannot append to `{self.path}`: {exc.strerror or exc}; the record holds {self.lines} lines"

    def _undo_partial_line(self) -> None:
        """Cut a half-written line off again (ftruncate frees blocks even on a full disk); if the file
        system refuses, the partial line stays the record's last, and `vdsg audit` says so."""
        try:
            os.ftruncate(self._fd, self.size)
        except OSError:
            pass

    def _sync(self) -> None:
        try:
            os.fsync(self._fd)
        except OSError as exc:
            # The lines are written; whether they reached the disk is what fsync could not say.
            raise RecordError(f"cannot flush the record `{self.path}` to disk: {exc.strerror or exc}") from None

    @property
    def head(self) -> str:
        """SHA-256 of the last line written (of nothing, before the first): what `vdsg audit` prints
        for a record whose chain holds, so a copy of it kept elsewhere covers the last line too."""
        return self._prev

    def close(self) -> None:
        if self._fd is not None:
            try:
                if self.lines:
                    self.sign()
            except RecordError:
                pass
            finally:
                try:
                    os.close(self._fd)
                except OSError:
                    pass
                self._fd = None

    def __enter__(self) -> "RecordWriter":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


@dataclass(frozen=True)
class RecordBytes:
    """A record as read from disk: its whole lines, and a torn last line when the file does not end
    with a newline (a full disk, or a kill mid-write)."""

    lines: list[bytes]
    torn: bytes | None = None


def read_record(path: Path) -> RecordBytes:
    """The record's whole lines (without their newlines) and its torn tail, if any; RecordError when
    it cannot be read."""
    try:
        data = Path(path).read_bytes()
    except IsADirectoryError:
        raise RecordError(f"`{path}` is a folder, not a record") from None
    except OSError as exc:
        raise RecordError(f"cannot read `{path}`: {exc.strerror or exc}") from None
    if not data:
        raise RecordError(f"`{path}` is empty")
    lines = data.split(b"\n")
    tail = lines.pop()  # b"" when the file ends with a newline, as every whole record does
    return RecordBytes(lines, tail or None)


def read_lines(path: Path) -> list[bytes]:
    """The raw lines of a record (without their newlines), a torn last line included; RecordError
    when it cannot be read."""
    record = read_record(path)
    return record.lines + ([record.torn] if record.torn is not None else [])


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
