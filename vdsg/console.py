"""The console: sentences, one per change of goal or receipt — never one per frame.

Three modes: `text` (sentences for a person), `json` (one JSON object per event, for machines),
`quiet` (the summary only). The console never decides anything; it only says what was decided.
"""

from __future__ import annotations

import json
import sys
from typing import Any, Mapping, Sequence, TextIO

from vdsg.errors import printable
from vdsg.spec import Receipt, Status


class Console:
    def __init__(self, mode: str = "text", stream: TextIO | None = None) -> None:
        if mode not in ("text", "json", "quiet"):
            raise ValueError(f"unknown console mode `{mode}`")
        self.mode = mode
        self.stream = stream if stream is not None else sys.stdout
        self._goal_line: tuple[str, str] | None = None
        self._receipts: dict[str, tuple[Status, str | None]] = {}

    # --- events --------------------------------------------------------------------------------

    def say(self, time_s: float | None, text: str, **fields: Any) -> None:
        """One sentence (text mode) or one event object (json mode)."""
        if self.mode == "quiet":
            return
        if self.mode == "json":
            event = {"t": None if time_s is None else round(time_s, 2), "say": text}
            event.update(fields)
            self.stream.write(json.dumps(event, default=str) + "\n")
        else:
            stamp = "       " if time_s is None else f"{time_s:6.1f}s"
            self.stream.write(f"{stamp}  {printable(text)}\n")
        self.stream.flush()

    def intake(self, time_s: float | None, verdict: str, text: str, detail: str = "") -> None:
        """An order phrase accepted, refused or cancelled at intake."""
        tail = f" — {detail}" if detail else ""
        self.say(time_s, f"order `{text}` {verdict}{tail}", event="intake", verdict=verdict, order=text)

    def decision(
        self, time_s: float, goal: str, reason: str, target: str, receipts: Sequence[Receipt], key: str = ""
    ) -> None:
        """Speak only when a receipt changes, or the goal or the identity of what it pursues (`key`)."""
        for r in receipts:
            state = (r.status, r.reason)
            if self._receipts.get(r.order) != state:
                self._receipts[r.order] = state
                self.say(time_s, f"order {r.sentence()}", event="receipt", **r.to_json())
        line = (goal, key or target)
        if line != self._goal_line:
            self._goal_line = line
            where = f"; {target}" if target else ""
            self.say(time_s, f"{goal}: {reason}{where}", event="goal", goal=goal, reason=reason, target=target)

    def forget_receipt(self, order_text: str) -> None:
        self._receipts.pop(order_text, None)

    def summary(self, summary: Mapping[str, Any]) -> None:
        """Always printed, in every mode (quiet included)."""
        if self.mode == "json":
            self.stream.write(json.dumps({"summary": summary}, default=str) + "\n")
        else:
            self.stream.write(format_summary(summary) + "\n")  # each line through printable
        self.stream.flush()


def _n(value: Any) -> str:
    """A count for a sentence; `unknown` where the engine never said."""
    return "unknown" if value is None else f"{value:.0f}"


def _kills(s: Mapping[str, Any]) -> str:
    if s.get("kills_by_pilot") is not None:
        return f"kills {_n(s.get('kills_by_pilot'))}, all by the pilot (the engine counts only the pilot's)"
    return f"kills on the map {_n(s.get('kills_map'))} (the engine's count: it includes monsters killing each other)"


def format_summary(s: Mapping[str, Any]) -> str:
    lines = [
        f"outcome: {s.get('outcome')} after {s.get('decisions')} decisions, {s.get('game_time_s') or 0:.1f} s of game time",
        f"damage dealt {_n(s.get('damage_dealt'))} ({_n(s.get('shots_on_target'))} shots on target), "
        f"damage taken {_n(s.get('damage_taken'))}, health at the end {_n(s.get('health_end'))}",
        _kills(s),
    ]
    death = s.get("death")
    if death:
        lines.append(f"death: {death.get('sentence', '')}")
    if s.get("record"):
        head = f" (head SHA-256 {s['record_head']})" if s.get("record_head") else ""
        lines.append(f"record: {s['record']}{head}")
    return "\n".join(printable(line) for line in lines)
