"""The audit: re-check a record line by line against the spec and against what happened before it.

It does not replay the engine (DOOM demos desync when anything changes); it replays everything the
record itself determines, and trusts no line's word for it:

  * form: every line is JSON, of a known type, valid against the record's JSON Schema and read
    through its class (vdsg/record_lines.py); a malformed line is one sentence naming the line;
  * the chain: each line carries the SHA-256 of the line before;
  * the orders: the standing orders are rebuilt from the header's orders and the intake lines, in
    order, through the same intake code the runtime uses (`hear`, `StandingOrders.take`); every
    intake line must be the verdict that replay gives, and every decision's `orders` must be the
    replayed standing set at that decision;
  * each decision: numbered without gaps, game time not going back, and, from its own atoms,
    orders and scores: A(s), the receipts, A_O(s) or the fallback, the executed goal through
    spec.select, and the mask of the actuator's buttons;
  * the end line (vdsg-record/3): the engine's last report, after the last decision and within one
    decision's game time of it, with an outcome exactly when the engine said the episode was over;
  * the summary: every figure the decisions and the end line determine (decision and trigger
    counts, damage by source, the death's goal and last hit, the outcome, the health at the end,
    game time) is re-derived and compared. A `vdsg-record/2` record, written before the end line,
    is still read; its outcome is held only to what its decisions show, and the report says so;
  * the end: a signature line (vdsg/signing.py) is checked with the public key given; without a
    signature, the record's integrity rests on its head, the last line's SHA-256, printed when the
    run ended. A torn last line (a full disk, a kill mid-write) is reported apart from tampering,
    and the whole lines before it are audited.

Nothing a record holds is printed raw: every sentence goes through `printable`.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Sequence

from vdsg.decision import admit, choose, goal_names, goals_from_names
from vdsg.engines.base import Outcome
from vdsg.intake import StandingOrders, hear
from vdsg.record import FORMAT, GENESIS, line_hash, read_record, spec_hash
from vdsg.record_lines import (
    CHAIN_KEY,
    LINE_TYPES,
    ActionLine,
    DecisionLine,
    EndLine,
    HeaderLine,
    IntakeLine,
    Line,
    LineError,
    OrderEntry,
    READABLE_FORMATS,
    SignatureLine,
    SummaryLine,
    load_schema,
    parse_line,
)
from vdsg.spec import BOOL, Goal, apply_mask, mask_command
from vdsg.spec.buttons import pressed_names

# Exit codes of `vdsg audit` (docs/record.md): one per kind of answer.
PASSED = 0  # every line holds (a signature, when asked for, verifies)
FAILED = 1  # a line was changed, is malformed, or says something the replay contradicts
UNREADABLE = 2  # the record or the key could not be read at all (bad input, vdsg's exit 2)
TORN = 3  # the last line was cut off mid-write (a full disk or a kill); the whole lines before it passed

CLOSED = "closed"  # a Gymnasium wrapper's summary outcome (vdsg/doom/gymnasium_wrapper.py CLOSED)
RUN_STOPPED_EARLY = (Outcome.INTERRUPTED.value, Outcome.ENGINE_FAILED.value)  # the referee's, not the engine's
GAME_TIME_SLACK_S = 0.005  # the summary's game time is rounded to 0.01 s
QUOTE_LIMIT = 80  # characters of a recorded value quoted in a sentence


def printable(text: object) -> str:
    """`text` with every control character (C0, DEL, C1, line and paragraph separators, bidi and
    other format characters) and every lone surrogate shown as a visible escape (`\\x1b`,
    `\\u2028`), so nothing an audited record holds can move the cursor, retitle the terminal or
    ring its bell."""
    text = str(text)
    if text.isascii() and text.isprintable():
        return text
    out = []
    for ch in text:
        code = ord(ch)
        if ch.isprintable() and not 0xD800 <= code <= 0xDFFF:
            out.append(ch)
        elif code < 0x100:
            out.append({"\n": "\\n", "\r": "\\r", "\t": "\\t"}.get(ch, f"\\x{code:02x}"))
        else:
            out.append(f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}")
    return "".join(out)


def quote(value: object, limit: int = QUOTE_LIMIT) -> str:
    """A recorded value for a sentence: its start only, escaped."""
    text = value if isinstance(value, str) else json.dumps(value, ensure_ascii=False, default=str)
    if len(text) > limit:
        text = text[:limit] + f"… ({len(text)} characters)"
    return printable(text)


@dataclass
class AuditReport:
    path: str
    lines: int = 0
    decisions: int = 0
    events: int = 0
    first_bad_line: int | None = None  # 1-based
    problem: str | None = None
    has_summary: bool = False
    head: str | None = None  # SHA-256 of the last whole line, when the chain holds to there
    torn_line: int | None = None  # the number of the partial last line, when the file ends mid-line
    torn_bytes: int = 0
    signed_by: str | None = None  # the signature line's key id, when the record is signed
    signature_checked: bool = False
    actions: int = 0  # button-level steps (action lines: a Gymnasium wrapper's record)
    notes: list[str] = field(default_factory=list)

    @property
    def passed(self) -> bool:
        """Every whole line holds and the record ends where it should (a torn record does not pass)."""
        return self.first_bad_line is None and self.torn_line is None

    @property
    def exit_code(self) -> int:
        if self.first_bad_line is not None:
            return FAILED
        return TORN if self.torn_line is not None else PASSED

    def sentence(self) -> str:
        if self.first_bad_line is not None:
            torn = (f" (and line {self.torn_line} is torn)" if self.torn_line is not None
                    and self.torn_line != self.first_bad_line else "")
            return printable(f"FAILED at line {self.first_bad_line}: {self.problem}{torn}")
        steps = f"{self.decisions} decisions" + (f", {self.actions} button-level steps" if self.actions else "")
        events = f"{self.events} event" + ("" if self.events == 1 else "s")
        checked = f"{steps} and {events} re-checked against the spec and the replayed orders"
        if self.torn_line is not None:
            return printable(
                f"torn last line, {self.decisions} decisions intact: line {self.torn_line} holds {self.torn_bytes} "
                f"bytes and no newline (a full disk or a kill mid-write); the {self.torn_line - 1} whole lines "
                f"before it passed ({checked}); head of the intact prefix SHA-256 {self.head}")
        tail = "" if self.has_summary else " (incomplete: the run ended without a summary line)"
        if self.signature_checked:
            seal = f"signature by key {self.signed_by} verified over the head and the record's length"
        elif self.signed_by is not None:
            seal = (f"signed by key {self.signed_by}, signature not checked (give --key PUBLIC); "
                    f"until then its integrity rests on the head printed when the run ended")
        else:
            seal = "unsigned: its integrity rests on the head printed when the run ended (compare them)"
        notes = "".join(f"; {note}" for note in self.notes)
        return printable(f"passed: {checked}{tail}; head SHA-256 {self.head}; {seal}{notes}")

    def to_json(self) -> dict:
        return {
            "path": self.path, "passed": self.passed, "exit_code": self.exit_code, "lines": self.lines,
            "decisions": self.decisions, "actions": self.actions, "events": self.events, "first_bad_line": self.first_bad_line,
            "problem": self.problem, "has_summary": self.has_summary, "head": self.head,
            "torn_line": self.torn_line, "torn_bytes": self.torn_bytes, "signed_by": self.signed_by,
            "signature_checked": self.signature_checked, "notes": self.notes,
        }


class _Bad(Exception):
    pass


def audit(path: str | Path, *, key: Any = None) -> AuditReport:
    """Audit one record; the report names the first broken line, if any.

    `key`: a vdsg.signing.Verifier (the public key); with one, the record must end with a signature
    it verifies. RecordError when the file cannot be read at all."""
    record = read_record(Path(path))
    report = AuditReport(str(path), lines=len(record.lines))
    if record.torn is not None:
        report.torn_line = len(record.lines) + 1
        report.torn_bytes = len(record.torn)
    # First the chain: an edit of line k shows as line k + 1 not carrying k's hash, and "changed
    # after it was written" is the strongest thing to say about k, before any check of k's content.
    entries: list[dict] = []
    stop: tuple[int, str] | None = None  # (line, problem) where the chain or the JSON gives out
    prev = GENESIS
    for number, raw in enumerate(record.lines, start=1):
        try:
            entry = _parse_json(raw)
        except _Bad as bad:
            stop = (number, str(bad))
            break
        if entry.get(CHAIN_KEY) != prev:
            edited = max(1, number - 1)
            stop = (edited, f"line {edited} was changed after it was written: line {number} does not carry "
                            f"its SHA-256 (or line {number}'s `prev` was changed, or a line is missing)")
            break
        entries.append(entry)
        prev = line_hash(raw)
    checked = len(entries) if stop is None else stop[0] - 1
    replay = _Replay(report, key)
    prev = GENESIS
    for number, (raw, entry) in enumerate(zip(record.lines[:checked], entries), start=1):
        try:
            replay.line(number, entry, _typed(number, entry), prev)
        except _Bad as bad:
            report.first_bad_line, report.problem = number, str(bad)
            return report
        except (RecursionError, MemoryError):
            report.first_bad_line, report.problem = number, "a line too deeply nested to read"
            return report
        prev = line_hash(raw)
        replay.size += len(raw) + 1
    if stop is not None:
        report.first_bad_line, report.problem = stop
        return report
    report.head = prev
    try:
        replay.end(record.torn is not None)
    except _Bad as bad:
        report.first_bad_line = report.lines
        report.problem = str(bad)
    return report


def audit_exit_code(reports: Sequence[AuditReport], unreadable: int = 0) -> int:
    """One exit code for several records: a failure outweighs an unreadable record, which
    outweighs a torn one (exit codes above)."""
    if any(r.exit_code == FAILED for r in reports):
        return FAILED
    if unreadable:
        return UNREADABLE
    return TORN if any(r.exit_code == TORN for r in reports) else PASSED


# --- form ------------------------------------------------------------------------------------------


def _no_duplicates(pairs: list[tuple[str, Any]]) -> dict:
    out = dict(pairs)
    if len(out) != len(pairs):
        seen: set[str] = set()
        twice = next(k for k, _ in pairs if k in seen or seen.add(k))
        raise _Bad(f"a JSON object names the key `{quote(twice)}` twice (readers disagree on which one counts)")
    return out


def _parse_json(raw: bytes) -> dict:
    try:
        text = raw.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise _Bad(f"not UTF-8 text (byte {exc.start} of the line)") from None
    try:
        entry = json.loads(text, object_pairs_hook=_no_duplicates)
    except json.JSONDecodeError as exc:
        raise _Bad(f"not JSON ({exc.msg} at column {exc.colno})") from None
    except RecursionError:
        raise _Bad("a line too deeply nested to read (not a line vdsg writes)") from None
    except ValueError as exc:  # an integer with more digits than Python converts
        raise _Bad(f"not JSON vdsg can read ({quote(str(exc))})") from None
    if not isinstance(entry, dict):
        raise _Bad("not a JSON object")
    return entry


_VALIDATORS: dict[str, Any] = {}


def _validator(type_name: str):
    """The JSON Schema validator of one line type (the shipped schema's own definition of it)."""
    validator = _VALIDATORS.get(type_name)
    if validator is None:
        import jsonschema

        schema = load_schema()
        cls = LINE_TYPES[type_name]
        # The line type's definition with its references written out in place (the schema has no
        # cycles): the same schema, checked without resolving a reference per nested value.
        one = _inline(schema["$defs"][cls.__name__], schema["$defs"])
        validator = _VALIDATORS[type_name] = jsonschema.Draft202012Validator(one)
    return validator


def _inline(node: Any, defs: dict) -> Any:
    if isinstance(node, dict):
        ref = node.get("$ref")
        if isinstance(ref, str) and ref.startswith("#/$defs/"):
            rest = {k: v for k, v in node.items() if k != "$ref"}
            return {**_inline(defs[ref[len("#/$defs/"):]], defs), **_inline(rest, defs)}
        return {k: _inline(v, defs) for k, v in node.items()}
    if isinstance(node, list):
        return [_inline(v, defs) for v in node]
    return node


def _typed(number: int, entry: dict) -> Line:
    if "type" not in entry:
        raise _Bad("a line without a `type`")
    kind = entry["type"]
    if not isinstance(kind, str) or kind not in LINE_TYPES:
        raise _Bad(f"a line of unknown type `{quote(kind)}` (a record holds {', '.join(LINE_TYPES)} lines)")
    if number == 1:
        _check_format(entry)
    # The line's class names the field in its own words; the schema, read by jsonschema, is the
    # second reader, so a line the classes would take and the shipped schema would not is refused too.
    try:
        typed = parse_line(entry)
    except LineError as exc:
        raise _Bad(f"malformed {kind} line: {quote(str(exc), 200)}") from None
    except (KeyError, TypeError, ValueError, AttributeError) as exc:
        raise _Bad(f"malformed {kind} line: {quote(str(exc))}") from None
    validator = _validator(kind)
    if not validator.is_valid(entry):
        errors = sorted(validator.iter_errors(entry), key=lambda e: (len(e.absolute_path), list(map(str, e.absolute_path))))
        error = errors[0]
        where = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in error.absolute_path).lstrip(".")
        what = f"`{quote(where)}` " if where else ""
        raise _Bad(f"malformed {kind} line: {what}does not fit the record's schema ({quote(error.message, 120)})")
    return typed


def _check_format(entry: dict[str, Any]) -> None:
    """The first line names the format; a record of another format is refused before its fields are read."""
    if entry.get("type") != "header":
        raise _Bad(f"the first line is not a `{FORMAT}` header")
    found = entry.get("format")
    if found not in READABLE_FORMATS:
        raise _Bad(f"the record is of format `{quote(found)}`; this audit reads "
                   f"{' and '.join(f'`{f}`' for f in READABLE_FORMATS)} only")


# --- replay ----------------------------------------------------------------------------------------


def _standing_orders_for(header: HeaderLine) -> StandingOrders:
    """A fresh set of standing orders, made as the run made its own (vdsg/session.py build_run: with
    the arsenal of the engine the config names), so every phrase replays to the verdict the run gave
    it. A record not built by build_run (a user's own referee) replays with no arsenal, as it ran."""
    engine = (header.config or {}).get("engine")
    if not isinstance(engine, str):
        return StandingOrders()
    from vdsg.errors import EngineError
    from vdsg.session import arsenal_of

    try:
        return StandingOrders(arsenal=arsenal_of(engine))
    except EngineError:
        return StandingOrders()


def _order_entries(standing) -> tuple[OrderEntry, ...]:
    return tuple(OrderEntry.of(s.order, s.id, s.text) for s in standing)


def _orders_text(entries: Sequence[OrderEntry]) -> str:
    return "[" + ", ".join(f"#{e.id} `{quote(e.text, 40)}`" for e in entries) + "]"


class _Replay:
    """What the lines so far determine: the standing orders, the decisions' numbers and figures."""

    def __init__(self, report: AuditReport, key: Any) -> None:
        self.report = report
        self.key = key
        self.header: HeaderLine | None = None
        self.standing = StandingOrders()
        self.pending_header: list[str] = []  # the header's orders not yet taken, in order
        self.expected: list[IntakeLine] = []  # the rest of the current phrase's verdict lines
        self.expected_at = 0  # the line the current phrase began on
        self.last_tic: int | None = None
        self.last: DecisionLine | None = None
        self.triggers = 0
        self.hits: list[dict] = []
        self.summary: SummaryLine | None = None
        self.end_line: EndLine | None = None  # the engine's last report (vdsg-record/3)
        self.signature: SignatureLine | None = None
        self.trigger_actions = 0  # action lines whose sent buttons act as the trigger
        self.episodes = 0  # a wrapper's `episode start` notes
        self.returns: list[float | None] = []  # a wrapper's `episode end` notes' returns
        self.size = 0  # bytes of the whole lines before the current one

    # one line --------------------------------------------------------------------------------------

    def line(self, number: int, entry: dict, typed: Line, prev: str) -> None:
        if number == 1:
            self._header(typed)
            return
        if isinstance(typed, HeaderLine):
            raise _Bad("a second header")
        if self.signature is not None:
            raise _Bad("a line after the signature (the signature is the record's last line)")
        if isinstance(typed, SignatureLine):
            self._signature(number, typed, prev)
            return
        if self.summary is not None:
            raise _Bad("a line after the summary (only a signature may follow it)")
        if not isinstance(typed, IntakeLine) and self.expected:
            raise _Bad(self._missing_verdict())
        if self.end_line is not None and not isinstance(typed, SummaryLine):
            raise _Bad(f"a {typed.TYPE} line after the end line (the engine's last report is followed by the summary)")
        if isinstance(typed, DecisionLine):
            self._decision(typed)
            self.report.decisions += 1
        elif isinstance(typed, ActionLine):
            self._action(typed)
            self.report.actions += 1
        elif isinstance(typed, IntakeLine):
            self._intake(number, typed)
            self.report.events += 1
        elif isinstance(typed, EndLine):
            self._end(typed)
        elif isinstance(typed, SummaryLine):
            self._summary(typed)
            self.summary = typed
            self.report.has_summary = True
        else:  # a note: a sentence, nothing is decided from it (a wrapper's episode events are counted)
            if typed.event == "episode start":
                self.episodes += 1
            elif typed.event == "episode end":
                self.returns.append(typed.episode_return)
            self.report.events += 1

    def end(self, torn: bool) -> None:
        """At the end of the whole lines: what a record that stops here must still hold."""
        if self.key is not None and self.signature is None:
            if torn:
                self.report.notes.append("the signature could not be checked: the record is torn before its end")
                return
            raise _Bad("the record is unsigned, and a key was given to check its signature "
                       "(a signature line removed, or a record written without --sign)")

    # the header ------------------------------------------------------------------------------------

    def _header(self, header: Line) -> None:
        if not isinstance(header, HeaderLine):  # INVARIANT: _check_format saw a header
            raise _Bad(f"the first line is not a `{FORMAT}` header")
        ours = spec_hash()
        if header.spec_hash != ours:
            raise _Bad(f"the record ran under another spec: its `spec_hash` is {header.spec_hash}, the spec this "
                       f"audit runs under hashes to {ours} (audit it with the vdsg that wrote it, version "
                       f"`{quote(header.version, 40)}`, or the spec was edited)")
        self.header = header
        if header.format != FORMAT:
            self.report.notes.append(
                f"a `{quote(header.format)}` record, written before the end line: its summary's outcome is held only "
                f"to what its decisions show, not derived from the engine's last report")
        self.pending_header = list(header.orders)
        self.standing = _standing_orders_for(header)

    # orders ----------------------------------------------------------------------------------------

    def _intake(self, number: int, line: IntakeLine) -> None:
        boundary = self.report.decisions + self.report.actions  # a record holds decisions or action lines
        if line.n != boundary:
            raise _Bad(f"an intake line for decision {line.n}, where decision {boundary} is next "
                       f"(a phrase is taken at the boundary before the next decision)")
        if self.expected:
            want = self.expected.pop(0)
            if line != want:
                raise _Bad(self._mismatch(line, want, f"the verdicts of the phrase begun at line {self.expected_at}"))
            return
        if line.source == "header":
            if not self.pending_header:
                raise _Bad(f"an intake line for the header's order `{quote(line.text)}`, which the header does not list "
                           f"(the header's orders are {quote(list(self.header.orders))})")
            if line.text != self.pending_header[0]:
                raise _Bad(f"an intake line for the header's order `{quote(line.text)}`, where the header's next order "
                           f"is `{quote(self.pending_header[0])}`")
            self.pending_header.pop(0)
        result = self.standing.take(hear(line.text))
        verdicts = [IntakeLine(n=line.n, verdict=verdict, text=result.text, detail=detail,
                               orders=_order_entries(concerned), source=line.source)
                    for verdict, detail, concerned in result.verdicts()]
        want = verdicts.pop(0)
        if line != want:
            raise _Bad(self._mismatch(line, want, "replaying the phrase through intake"))
        self.expected, self.expected_at = verdicts, number

    def _mismatch(self, line: IntakeLine, want: IntakeLine, how: str) -> str:
        for key in ("n", "verdict", "text", "detail", "orders", "source"):
            got, expected = getattr(line, key), getattr(want, key)
            if got != expected:
                if key == "orders":
                    got, expected = _orders_text(got), _orders_text(expected)
                else:
                    got, expected = f"`{quote(got)}`", f"`{quote(expected)}`"
                return f"intake line's `{key}` recorded as {got}, but {how} gives {expected}"
        return f"intake line differs from what {how} gives"  # INVARIANT: unreachable when line != want

    def _missing_verdict(self) -> str:
        want = self.expected[0]
        return (f"the phrase `{quote(want.text)}` (line {self.expected_at}) has no intake line for its "
                f"`{want.verdict}` verdict{' (' + quote(want.detail) + ')' if want.detail else ''}: "
                f"replaying it through intake gives {len(self.expected) + 1} lines")

    # decisions -------------------------------------------------------------------------------------

    def _decision(self, d: DecisionLine) -> None:
        n = self.report.decisions
        if self.pending_header:
            raise _Bad(f"decision {d.n} before the header's order `{quote(self.pending_header[0])}` was taken "
                       f"(the header's orders are taken before the first decision, each with an intake line)")
        if d.n != n:
            raise _Bad(f"a decision numbered {d.n} where decision {n} is next (decisions missing, swapped or renumbered)")
        if self.last_tic is not None and d.tic < self.last_tic:
            raise _Bad(f"decision {d.n} at tic {d.tic}, before the previous decision's tic {self.last_tic} "
                       f"(game time does not go back)")
        if "tic" in d.facts and d.facts["tic"] != d.tic:
            raise _Bad(f"decision {d.n} at tic {d.tic}, but its facts were observed at tic {quote(d.facts['tic'])}")
        replayed = _order_entries(self.standing.entries)
        if d.orders != replayed:
            raise _Bad(f"decision {d.n}'s orders recorded as {_orders_text(d.orders)}, but the header's orders and the "
                       f"intake lines before it give {_orders_text(replayed)}")
        _check_against_spec(d)
        self._damage(d)
        self.last_tic, self.last = d.tic, d
        if "trigger" in d.masked.pressed:
            self.triggers += 1

    def _action(self, a: ActionLine) -> None:
        """A button-level step: numbered without gaps, under the replayed standing orders, checked
        against the spec and the header's `acts_as` table (`_check_action`)."""
        n = self.report.actions
        if self.header.acts_as is None:
            raise _Bad("a button-level (action) line in a record whose header has no `acts_as` table")
        if self.pending_header:
            raise _Bad(f"step {a.n} before the header's order `{quote(self.pending_header[0])}` was taken "
                       f"(the header's orders are taken before the first step, each with an intake line)")
        if a.n != n:
            raise _Bad(f"an action line numbered {a.n} where step {n} is next (steps missing, swapped or renumbered)")
        replayed = _order_entries(self.standing.entries)
        if a.orders != replayed:
            raise _Bad(f"step {a.n}'s orders recorded as {_orders_text(a.orders)}, but the header's orders and the "
                       f"intake lines before it give {_orders_text(replayed)}")
        _check_action(a, self.header.acts_as)
        if "trigger" in a.sent_as:
            self.trigger_actions += 1

    def _damage(self, d: DecisionLine) -> None:
        taken = d.facts.get("damage_taken")
        if d.damage is None:
            if isinstance(taken, (int, float)) and not isinstance(taken, bool) and taken > 0:
                raise _Bad(f"decision {d.n}'s facts say {quote(taken)} damage taken, but it has no `damage` entry")
            return
        amount = d.damage.get("amount")
        if taken is not None and amount != taken:
            raise _Bad(f"decision {d.n}'s damage entry says {quote(amount)}, its facts {quote(taken)} damage taken")
        if not isinstance(amount, (int, float)) or isinstance(amount, bool) or not math.isfinite(amount):
            raise _Bad(f"decision {d.n}'s damage `amount` is not a number (got `{quote(amount)}`)")
        if not isinstance(d.damage.get("source"), str):
            raise _Bad(f"decision {d.n}'s damage `source` is not a string (got `{quote(d.damage.get('source'))}`)")
        self.hits.append(d.damage)

    # the engine's last report ---------------------------------------------------------------------

    def _end(self, e: EndLine) -> None:
        """The end line (vdsg-record/3): after the last decision, at most one decision's game time
        later, its outcome given exactly when the engine said the episode was over."""
        header = self.header
        if header.format != FORMAT:
            raise _Bad(f"an end line in a `{quote(header.format)}` record (the end line came with `{FORMAT}`)")
        if header.acts_as is not None:
            raise _Bad("an end line in a Gymnasium wrapper's record (its episodes end in notes)")
        decisions = self.report.decisions
        if e.n != decisions:
            raise _Bad(f"the end line follows {e.n} decisions; the record holds {decisions}")
        if e.terminal != (e.outcome is not None):
            raise _Bad("the end line says the engine ended the episode but gives no outcome" if e.terminal
                       else f"the end line gives the outcome `{quote(e.outcome)}` but says the episode went on")
        last = self.last
        if last is not None:
            if e.tic < last.tic:
                raise _Bad(f"the end line at tic {e.tic}, before the last decision's tic {last.tic} "
                           f"(game time does not go back)")
            tpd = header.units.get("tics_per_decision")
            if _is_count(tpd) and e.tic > last.tic + tpd:
                raise _Bad(f"the end line at tic {e.tic} is more than one decision's game time after the last "
                           f"decision's tic {last.tic} ({tpd} tics a decision)")
        self.end_line = e

    # the summary -----------------------------------------------------------------------------------

    def _summary(self, s: SummaryLine) -> None:
        decisions = self.report.decisions
        outcomes = [o.value for o in Outcome]
        if self.header.acts_as is not None:  # a wrapper's record ends when the wrapper is closed
            outcomes.append(CLOSED)
        if s.outcome not in outcomes:
            raise _Bad(f"the summary's outcome `{quote(s.outcome)}` is not one of {', '.join(outcomes)}")
        if s.decisions != decisions:
            raise _Bad(f"the summary counts {s.decisions} decisions; the record holds {decisions}")
        self._steps(s)
        if s.trigger_decisions != self.triggers:
            raise _Bad(f"the summary counts {s.trigger_decisions} trigger decisions; {self.triggers} decisions "
                       f"executed the trigger")
        by_source = _by_source(self.hits)
        if s.damage_by_source != by_source:
            raise _Bad(f"the summary's damage by source is {quote(s.damage_by_source)}; the decisions' damage "
                       f"entries add up to {quote(by_source)}")
        taken = sum(h["amount"] for h in self.hits)
        if s.damage_taken is not None and s.damage_taken + 1e-6 < taken:
            raise _Bad(f"the summary says {s.damage_taken:g} damage taken; the decisions' damage entries already "
                       f"add up to {taken:g}")
        header = self.header
        if header.max_decisions is not None and decisions > header.max_decisions:
            raise _Bad(f"{decisions} decisions, over the header's budget of {header.max_decisions}")
        died = s.outcome == Outcome.DIED.value
        if died != (s.death is not None):
            raise _Bad("the summary says the pilot died but gives no `death`" if died
                       else f"the summary gives a `death` but its outcome is `{quote(s.outcome)}`")
        last = self.last
        if last is not None and last.vitals.health <= 0 and not died:
            raise _Bad(f"the last decision shows health {last.vitals.health:g}, but the summary's outcome is "
                       f"`{quote(s.outcome)}`, not `died`")
        if died and s.health_end is not None and s.health_end > 0:
            raise _Bad(f"the summary says the pilot died with health {s.health_end:g} at the end")
        if died:
            self._death(s.death, by_source)
        self._timed_out(s, decisions)
        if header.format == FORMAT and header.acts_as is None:
            self._outcome(s, decisions)
        if last is not None:
            units = header.units
            tps, tpd = units.get("tics_per_second"), units.get("tics_per_decision")
            if _positive(tps) and _is_count(tpd):
                low, high = last.tic / tps, (last.tic + tpd) / tps
                if not low - GAME_TIME_SLACK_S <= s.game_time_s <= high + GAME_TIME_SLACK_S:
                    raise _Bad(f"the summary's game time {s.game_time_s:g} s is not within one decision of the last "
                               f"decision's tic {last.tic} ({low:.2f} to {high:.2f} s)")

    def _steps(self, s: SummaryLine) -> None:
        """A wrapper's counts: its action lines, those that sent the trigger, its episodes and returns."""
        actions = self.report.actions
        if s.actions is None:
            if actions:
                raise _Bad(f"the record holds {actions} action lines, but the summary does not count them (`actions`)")
        elif s.actions != actions:
            raise _Bad(f"the summary counts {s.actions} action lines; the record holds {actions}")
        if s.trigger_actions is not None and s.trigger_actions != self.trigger_actions:
            raise _Bad(f"the summary counts {s.trigger_actions} steps that sent the trigger; {self.trigger_actions} "
                       f"action lines sent buttons acting as it")
        if s.episodes is not None and s.episodes != self.episodes:
            raise _Bad(f"the summary counts {s.episodes} episodes; the record's notes begin {self.episodes}")
        if s.returns is not None and list(s.returns) != self.returns:
            raise _Bad(f"the summary's returns are {quote(list(s.returns))}; the record's episode-end notes give "
                       f"{quote(self.returns)}")

    def _outcome(self, s: SummaryLine, decisions: int) -> None:
        """vdsg-record/3: the summary's outcome, health and game time are the end line's, the engine's
        last report; where the engine said the episode went on, only the decision budget, an
        interruption or an engine failure stopped the run."""
        e = self.end_line
        if e is None:
            if decisions or s.outcome not in RUN_STOPPED_EARLY:
                raise _Bad(f"the summary says `{quote(s.outcome)}` after {decisions} decisions, but no end line gives "
                           f"the engine's last report (written before the summary whenever the engine answered)")
            return
        if e.terminal:
            if s.outcome != e.outcome:
                raise _Bad(f"the summary's outcome is `{quote(s.outcome)}`, but the engine reported `{quote(e.outcome)}` "
                           f"(the end line)")
        elif s.outcome not in (Outcome.TIMED_OUT.value, *RUN_STOPPED_EARLY):
            raise _Bad(f"the summary's outcome is `{quote(s.outcome)}`, but the engine reported the episode going on "
                       f"(the end line): only the decision budget, an interruption or an engine failure stops it there")
        elif s.outcome == Outcome.TIMED_OUT.value:
            budget = self.header.max_decisions
            if budget is None or decisions < budget:
                raise _Bad(f"the summary says the run timed out, but the engine reported the episode going on (the end "
                           f"line) and {decisions} decisions are within the budget "
                           f"{'(none)' if budget is None else f'of {budget}'}")
        if s.outcome in RUN_STOPPED_EARLY and not s.error:
            raise _Bad(f"the summary's outcome is `{quote(s.outcome)}` but it gives no `error` saying why")
        if s.health_end != e.health:
            raise _Bad(f"the summary's health at the end is {quote(s.health_end)}; the engine's last report (the end "
                       f"line) gives {e.health:g}")
        tps = self.header.units.get("tics_per_second")
        if _positive(tps) and abs(s.game_time_s - round(e.tic / tps, 2)) > 1e-9:
            raise _Bad(f"the summary's game time is {s.game_time_s:g} s; the engine's last report (the end line) is at "
                       f"tic {e.tic}, {round(e.tic / tps, 2):g} s")

    def _timed_out(self, s: SummaryLine, decisions: int) -> None:
        """`timed out` means the decision budget was spent, or game time reached the header's limit."""
        if s.outcome != Outcome.TIMED_OUT.value:
            return
        header = self.header
        if header.max_decisions is not None and decisions >= header.max_decisions:
            return
        limit = (header.config or {}).get("timeout_s")
        units = header.units
        tps, tpd = units.get("tics_per_second"), units.get("tics_per_decision")
        if not (_positive(limit) and _positive(tps) and _is_count(tpd)):
            return  # no limit in the header to hold the outcome to
        if s.game_time_s + tpd / tps + GAME_TIME_SLACK_S < limit:
            raise _Bad(f"the summary says the run timed out at {s.game_time_s:g} s of game time, short of the limit "
                       f"of {limit:g} s in the header (and {decisions} decisions, within the budget)")

    def _death(self, death: dict, by_source: dict) -> None:
        goal = self.last.goal if self.last is not None else None
        if death.get("goal_at_death") != goal:
            raise _Bad(f"the summary's death names the goal `{quote(death.get('goal_at_death'))}`; the last decision "
                       f"executed `{quote(goal)}`")
        last_hit = self.hits[-1] if self.hits else None
        if death.get("last_hit") != last_hit:
            raise _Bad(f"the summary's death names the last hit {quote(death.get('last_hit'))}; the decisions' last "
                       f"damage entry is {quote(last_hit)}")
        if death.get("by_source") != by_source:
            raise _Bad(f"the summary's death gives damage by source {quote(death.get('by_source'))}; the decisions' "
                       f"damage entries add up to {quote(by_source)}")

    # the signature ---------------------------------------------------------------------------------

    def _signature(self, number: int, line: SignatureLine, prev: str) -> None:
        if self.expected:
            raise _Bad(self._missing_verdict())
        self.signature = line
        self.report.signed_by = line.key_id
        if self.key is None:
            return
        problem = self.key.problem(line, prev, number - 1, self.size, self.header.format)
        if problem is not None:
            raise _Bad(f"the signature does not hold: {problem}")
        self.report.signature_checked = True


def _positive(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool) and math.isfinite(v) and v > 0


def _is_count(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool) and v >= 0


def _by_source(hits: Sequence[dict]) -> dict:
    """Damage by attributed source, as the referee's damage ledger adds it up (vdsg/damage.py)."""
    table: dict[str, dict] = {}
    for h in hits:
        row = table.setdefault(h["source"], {"damage": 0.0, "hits": 0, "in_view": 0})
        row["damage"] += h["amount"]
        row["hits"] += 1
        row["in_view"] += int(bool(h.get("in_view")))
    return table


def _admit_recorded(line: DecisionLine | ActionLine, line_word: str, step_word: str):
    """The spec's admission of a recorded line (a decision, or a wrapper's button-level step),
    checked against the A(s) and receipts the line says: (atoms, orders, admission)."""
    atoms = line.atoms
    try:
        orders = line.spec_orders()
    except (KeyError, ValueError) as exc:
        raise _Bad(f"malformed {line_word} line: an order the spec cannot name ({quote(str(exc))})") from None
    admission = admit(atoms, orders)
    if goals_from_names(line.admissible) != admission.admissible:
        raise _Bad(f"A(s) recorded as {list(line.admissible)} but the atoms give {goal_names(admission.admissible)}")
    recorded = [(r.order, r.status, r.reason) for r in line.receipts]
    expected = [(r.order, r.status.value, r.reason) for r in admission.receipts]
    if recorded != expected:
        raise _Bad(f"{step_word} {line.n}'s receipts recorded as {quote(recorded, 200)} but the preconditions of its "
                   f"orders give {quote(expected, 200)}")
    return atoms, orders, admission


def _check_against_spec(d: DecisionLine) -> None:
    atoms, orders, admission = _admit_recorded(d, "decision", "decision")
    domain = goals_from_names(d.domain)
    if not domain <= admission.admissible:
        raise _Bad("A_O(s) is not inside A(s)")
    if domain != admission.domain or d.met != admission.met:
        raise _Bad(f"A_O(s) recorded as {list(d.domain)} but the spec gives {goal_names(admission.domain)}")
    goal = Goal[d.goal]
    if goal not in domain:
        raise _Bad(f"the executed goal {goal.name} is outside the domain {list(d.domain)}")
    if choose(admission, d.scores) != goal:
        raise _Bad(f"the executed goal {goal.name} is not what spec.select picks from the recorded scores")
    buttons = d.command()
    masked = mask_command(buttons, atoms, orders)
    if pressed_names(masked.pressed) != list(d.masked.pressed) or masked.turn_deg != d.masked.turn_deg:
        raise _Bad(f"buttons after the mask recorded as {quote(d.masked.to_json())} but the mask gives "
                   f"{pressed_names(masked.pressed)}")
    final = apply_mask(BOOL, buttons.pressed, atoms, orders)
    leaked = [name for name, on, gone in zip(pressed_names(tuple([True] * len(final))), final, admission.removed) if on and gone]
    if leaked:  # INVARIANT: l_final_mask — cannot happen when the line above holds
        raise _Bad(f"removed buttons reached the engine: {leaked}")


def _check_action(a: ActionLine, acts_as: dict[str, Sequence[str]]) -> None:
    """A button-level step: receipts and A(s) from the atoms, the mask from the requested buttons,
    and every engine button sent acting only as contract buttons the mask left pressed."""
    atoms, orders, admission = _admit_recorded(a, "action", "step")
    if list(a.removed) != pressed_names(admission.removed):
        raise _Bad(f"removed buttons recorded as {list(a.removed)} but the orders give {pressed_names(admission.removed)}")
    masked = mask_command(a.command(), atoms, orders)
    if pressed_names(masked.pressed) != list(a.masked.pressed) or masked.turn_deg != a.masked.turn_deg:
        raise _Bad(f"buttons after the mask recorded as {quote(a.masked.to_json())} but the mask gives "
                   f"{pressed_names(masked.pressed)}")
    unknown = [b for b in a.sent if b not in acts_as]
    if unknown:
        raise _Bad(f"sent button `{quote(unknown[0])}` is not in the header's `acts_as` table")
    sent_as = sorted({c for b in a.sent for c in acts_as[b]})
    if sent_as != sorted(a.sent_as):
        raise _Bad(f"the sent buttons act as {sent_as}, not {sorted(a.sent_as)} as recorded")
    allowed = set(pressed_names(masked.pressed))
    leaked = [c for c in sent_as if c not in allowed]
    if leaked:
        raise _Bad(f"buttons the mask did not leave reached the engine: {leaked}")
