"""The call-order guards every engine shares (the contract in vdsg/engines/base.py, points 2–4).

An engine keeps one EpisodeGuard and asks it before it does anything: `reset()` before a reset,
`step(command, tics)` before a step, `observed(obs)` with each Observation it returns, and
`close()` (True the first time only) when it is closed. Each refusal is the same EngineError in
every engine, so a caller learns one set of messages.
"""

from __future__ import annotations

from vdsg.engines.base import Observation
from vdsg.errors import EngineError
from vdsg.spec import MaskedCommand


class EpisodeGuard:
    """Where one engine stands in its call order: never started, in an episode, ended, closed."""

    __slots__ = ("started", "terminal", "closed")

    def __init__(self) -> None:
        self.started = False
        self.terminal = False
        self.closed = False

    def require_open(self) -> None:
        if self.closed:
            raise EngineError("the engine is closed")

    def reset(self) -> None:
        """Before a reset: refused once closed; afterwards an episode is under way."""
        self.require_open()
        self.started, self.terminal = True, False

    def step(self, command: object, tics: object) -> None:
        """Before a step: the engine is open, an episode runs and has not ended, the command is masked."""
        self.require_open()
        if not isinstance(command, MaskedCommand):
            raise EngineError(f"the engine accepts only a MaskedCommand (made by spec.mask_command), "
                              f"not `{type(command).__name__}`")
        if not self.started:
            raise EngineError("step called before reset")
        if self.terminal:
            raise EngineError("step called after the episode ended; reset first")
        if isinstance(tics, bool) or not isinstance(tics, int) or tics < 1:
            raise EngineError(f"tics `{tics}` is not a positive whole number")

    def observed(self, obs: Observation) -> Observation:
        """Note whether `obs` ended the episode; returns it unchanged."""
        self.terminal = obs.terminal
        return obs

    def close(self) -> bool:
        """True the first time (the engine should release what it holds), False after."""
        first = not self.closed
        self.closed = True
        return first
