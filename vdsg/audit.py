"""The audit: re-check a record decision by decision against the spec, from what it recorded.

It does not replay the engine (DOOM demos desync when anything changes). For every decision line it
recomputes A(s) from the recorded atoms, the receipts from the recorded orders, A_O(s) or the
fallback, the executed goal from the recorded scores through spec.select, and the mask from the
recorded actuator buttons — and checks each against what the line says. The hash chain catches an
edit anywhere: the line after an edited one no longer carries the edited line's hash. The last
line is checked by its hash, the record's head, which the report gives for comparing with the head
printed when the run ended.
"""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from vdsg.decision import admit, choose, goal_names, goals_from_names
from vdsg.record import FORMAT, GENESIS, line_hash, read_lines
from vdsg.record_lines import CHAIN_KEY, DecisionLine, HeaderLine, Line, LineError, SummaryLine, parse_line
from vdsg.spec import BOOL, Goal, apply_mask, mask_command
from vdsg.spec.buttons import pressed_names


@dataclass
class AuditReport:
    path: str
    lines: int = 0
    decisions: int = 0
    events: int = 0
    first_bad_line: int | None = None  # 1-based
    problem: str | None = None
    has_summary: bool = False
    head: str | None = None  # SHA-256 of the last line, when the chain holds to the end
    notes: list[str] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        return self.first_bad_line is None

    def sentence(self) -> str:
        if not self.passed:
            return f"FAILED at line {self.first_bad_line}: {self.problem}"
        tail = "" if self.has_summary else " (incomplete: the run ended without a summary line)"
        return (f"passed: {self.decisions} decisions and {self.events} events re-checked against the spec{tail}; "
                f"head SHA-256 {self.head} (the last line's: compare it with the one printed when the run ended)")

    def to_json(self) -> dict:
        return {
            "path": self.path, "passed": self.passed, "lines": self.lines, "decisions": self.decisions,
            "events": self.events, "first_bad_line": self.first_bad_line, "problem": self.problem,
            "has_summary": self.has_summary, "head": self.head, "notes": self.notes,
        }


class _Bad(Exception):
    pass


def audit(path: str | Path) -> AuditReport:
    """Audit one record; the report names the first broken line, if any."""
    raw = read_lines(Path(path))
    report = AuditReport(str(path), lines=len(raw))
    prev = GENESIS
    for number, line in enumerate(raw, start=1):
        try:
            try:
                entry = json.loads(line)
            except (json.JSONDecodeError, UnicodeDecodeError):
                raise _Bad("not a JSON object") from None
            if not isinstance(entry, dict):
                raise _Bad("not a JSON object")
            if entry.get(CHAIN_KEY) != prev:
                # One edit to line k leaves k's own `prev` intact and breaks the chain at k + 1.
                edited = max(1, number - 1)
                report.first_bad_line = edited
                report.problem = (f"line {edited} was changed after it was written: line {number} does not carry "
                                  f"its SHA-256 (or line {number}'s `prev` was changed, or a line is missing)")
                return report
            if number == 1:
                _check_format(entry)
            try:
                typed = parse_line(entry)
            except LineError as exc:
                raise _Bad(f"malformed {entry.get('type')} line: {exc}") from None
            _check_line(typed, number, report)
        except _Bad as bad:
            report.first_bad_line = number
            report.problem = str(bad)
            return report
        except (KeyError, TypeError, ValueError) as exc:
            report.first_bad_line = number
            report.problem = f"malformed line: {exc}"
            return report
        prev = line_hash(line)
    report.head = prev
    return report


def _check_format(entry: dict[str, Any]) -> None:
    """The first line names the format; a record of another format is refused before its fields are read."""
    if entry.get("type") != "header":
        raise _Bad(f"the first line is not a `{FORMAT}` header")
    found = entry.get("format")
    if found != FORMAT:
        raise _Bad(f"the record is of format `{found}`; this audit reads `{FORMAT}` only")


def _check_line(line: Line, number: int, report: AuditReport) -> None:
    if number == 1:
        if not isinstance(line, HeaderLine):  # INVARIANT: _check_format saw a header
            raise _Bad(f"the first line is not a `{FORMAT}` header")
        return
    if isinstance(line, HeaderLine):
        raise _Bad("a second header")
    if report.has_summary:
        raise _Bad("a line after the summary")
    if isinstance(line, DecisionLine):
        _check_decision(line)
        report.decisions += 1
    elif isinstance(line, SummaryLine):
        report.has_summary = True
    else:  # intake and note lines: events, read through their classes, checked for form only
        report.events += 1


def _check_decision(d: DecisionLine) -> None:
    atoms = d.atoms
    try:
        orders = d.spec_orders()
    except (KeyError, ValueError) as exc:
        raise _Bad(f"malformed decision line: an order the spec cannot name ({exc})") from None
    admission = admit(atoms, orders)
    if goals_from_names(d.admissible) != admission.admissible:
        raise _Bad(f"A(s) recorded as {list(d.admissible)} but the atoms give {goal_names(admission.admissible)}")
    recorded = [(r.order, r.status, r.reason) for r in d.receipts]
    expected = [(r.order, r.status.value, r.reason) for r in admission.receipts]
    if recorded != expected:
        raise _Bad(f"receipts recorded as {recorded} but the preconditions give {expected}")
    domain = goals_from_names(d.domain)
    if not domain <= admission.admissible:
        raise _Bad("A_O(s) is not inside A(s)")
    if domain != admission.domain or d.met != admission.met:
        raise _Bad(f"A_O(s) recorded as {list(d.domain)} but the spec gives {goal_names(admission.domain)}")
    goal = Goal[d.goal]
    if goal not in domain:
        raise _Bad(f"the executed goal {goal.name} is outside the domain {list(d.domain)}")
    if len(d.scores) != len(Goal):
        raise _Bad(f"{len(d.scores)} scores recorded; the spec has {len(Goal)} goals")
    if choose(admission, d.scores) != goal:
        raise _Bad(f"the executed goal {goal.name} is not what spec.select picks from the recorded scores")
    buttons = d.command()
    masked = mask_command(buttons, atoms, orders)
    if pressed_names(masked.pressed) != list(d.masked.pressed) or masked.turn_deg != d.masked.turn_deg:
        raise _Bad(f"buttons after the mask recorded as {d.masked.to_json()} but the mask gives {pressed_names(masked.pressed)}")
    final = apply_mask(BOOL, buttons.pressed, atoms, orders)
    leaked = [name for name, on, gone in zip(pressed_names(tuple([True] * len(final))), final, admission.removed) if on and gone]
    if leaked:  # INVARIANT: l_final_mask — cannot happen when the line above holds
        raise _Bad(f"removed buttons reached the engine: {leaked}")
