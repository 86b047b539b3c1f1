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
