"""The error tree: every failure a user can cause is a VdsgError with a one-line message.

Messages follow one style: lowercase, no final period, the user's own text in backticks.
The CLI turns any VdsgError into that line on stderr and exit code 2, never a traceback.
"""


class VdsgError(Exception):
    """Root of every error vdsg raises on purpose."""

    exit_code = 2


class IntakeError(VdsgError):
    """An order phrase was refused at intake (unparseable, contradictory, excluded)."""


class EngineError(VdsgError):
    """An engine could not be configured, started or stepped."""


class WadError(EngineError):
    """A WAD (or a Wolfenstein data file) is missing, corrupt, or lacks the map asked for."""


class MapFormatError(EngineError):
    """A map file is corrupt or truncated, or a map lacks a player start or an exit."""


class RecordError(VdsgError):
    """A record could not be written, or a record read back is malformed."""


class ActorError(VdsgError):
    """An actor returned something the referee cannot use (wrong length, not numbers)."""


class MemoryFileError(VdsgError):
    """An evidence memory file is missing, corrupt, of another version, or learned with other units."""


def printable(text: object) -> str:
    """`text` with every control character (C0, DEL, C1, line and paragraph separators, bidi
    controls) and every lone surrogate shown as visible escapes (`\\x1b`, `\\r`, `\\u2028`,
    `\\udcff`), so nothing printed can move the cursor, retitle the terminal or ring its bell.

    The one function the console, the CLI's error line and the audit's report all print through.
    """
    text = str(text)
    if text.isprintable() and text.isascii():
        return text
    return "".join(_escape(ch) for ch in text)


def _escape(ch: str) -> str:
    code = ord(ch)
    if ch == " " or (ch.isprintable() and not 0xD800 <= code <= 0xDFFF):
        return ch
    if ch == "\\":
        return ch
    named = {"\n": "\\n", "\r": "\\r", "\t": "\\t"}.get(ch)
    if named:
        return named
    if code < 0x100:
        return f"\\x{code:02x}"
    return f"\\u{code:04x}" if code < 0x10000 else f"\\U{code:08x}"
