"""Is there a display to show a window on? Asked before an engine is told to open one.

ViZDoom asked for a visible window without an X display dies with SIGSEGV inside its init (exit
139, no message, no record). So `--visible` first connects to the X server the way Xlib would:
DISPLAY names `[host]:N[.S]`; a local display is the socket /tmp/.X11-unix/XN (or the abstract
socket of that name), a remote one TCP port 6000+N.
"""

from __future__ import annotations

import os
import re
import socket

from vdsg.errors import EngineError

DISPLAY_NAME = re.compile(r"^(?P<host>[^:]*):(?P<number>\d+)(?:\.\d+)?$")
CONNECT_TIMEOUT_S = 2.0


class NoDisplayError(EngineError):
    """The engine was asked for a window and there is no display to open it on (exit 3)."""

    exit_code = 3


def display_problem(environ: dict | None = None) -> str | None:
    """None when an X display accepts a connection, else why not, in one line."""
    env = os.environ if environ is None else environ
    name = env.get("DISPLAY", "")
    if not name:
        return "--visible needs a display, and DISPLAY is not set (run without --visible, or under xvfb-run)"
    match = DISPLAY_NAME.match(name)
    if match is None:
        return f"--visible needs a display, and DISPLAY `{name}` is not of the form `:0` or `host:0`"
    host, number = match.group("host"), int(match.group("number"))
    try:
        if host in ("", "unix") or host.startswith("/"):
            _connect_local(number)
        else:
            socket.create_connection((host, 6000 + number), timeout=CONNECT_TIMEOUT_S).close()
    except OSError as exc:
        return f"--visible needs a display, and the X display `{name}` does not answer ({exc.strerror or exc})"
    return None


def _connect_local(number: int) -> None:
    path = f"/tmp/.X11-unix/X{number}"
    last: OSError | None = None
    for address in (path, "\0" + path):
        sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        sock.settimeout(CONNECT_TIMEOUT_S)
        try:
            sock.connect(address)
            return
        except OSError as exc:
            last = exc
        finally:
            sock.close()
    raise last if last is not None else OSError("no socket")


def require_display() -> None:
    problem = display_problem()
    if problem is not None:
        raise NoDisplayError(problem)
