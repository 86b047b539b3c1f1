"""A progress bar for long work on a terminal (calibrate, fuzz-orders, check-spec --smt2, bench).

Drawn with tqdm, on stderr, only when stderr is a terminal and the command was not asked to be
quiet (`--quiet`, `--json`); otherwise every call does nothing, so a pipe, a log file or a test
sees no bar. tqdm rather than rich: one small dependency-free module that draws one bar on stderr
and redraws it in place, which is all this needs (rich's layout and markup would go unused).
"""

from __future__ import annotations

import sys
from typing import Any, Iterable, Iterator, TypeVar

T = TypeVar("T")


def wanted(quiet: bool = False, stream: Any = None) -> bool:
    """A bar is drawn only on a terminal, and never when the command is quiet."""
    stream = sys.stderr if stream is None else stream
    if quiet:
        return False
    try:
        return bool(stream.isatty())
    except (AttributeError, ValueError):
        return False


class Progress:
    """A bar of `total` steps named `what`; a no-op when not `wanted`. Use as a context manager."""

    def __init__(self, total: int | None, what: str, *, quiet: bool = False, unit: str = "it") -> None:
        self._bar = None
        if wanted(quiet):
            from tqdm import tqdm

            self._bar = tqdm(total=total, desc=what, unit=unit, file=sys.stderr, leave=False, dynamic_ncols=True)

    @property
    def drawn(self) -> bool:
        return self._bar is not None

    def update(self, steps: int = 1) -> None:
        if self._bar is not None:
            self._bar.update(steps)

    def say(self, text: str) -> None:
        """A line on stderr that does not tear the bar (the bar is redrawn under it)."""
        if self._bar is not None:
            self._bar.write(text, file=sys.stderr)
        else:
            print(text, file=sys.stderr, flush=True)

    def close(self) -> None:
        if self._bar is not None:
            self._bar.close()
            self._bar = None

    def __enter__(self) -> "Progress":
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def tracked(items: Iterable[T], total: int | None, what: str, *, quiet: bool = False, unit: str = "it") -> Iterator[T]:
    """`items`, with a bar advancing once per item (when one is wanted)."""
    with Progress(total, what, quiet=quiet, unit=unit) as bar:
        for item in items:
            yield item
            bar.update()
