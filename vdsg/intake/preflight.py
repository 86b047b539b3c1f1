"""Orders given on the command line, checked before any engine starts (`play`, `play --interactive`, `bench`).

They are taken in order on a fresh set of standing orders, exactly as the referee will take them,
so a phrase that conflicts with an earlier `--order` is refused here too, naming it. A refusal is
one line and exit 2 (an IntakeError): a run must not quietly start without an order it was given.
"""

from __future__ import annotations

from typing import Sequence

from vdsg.errors import IntakeError

from vdsg.errors import printable

from .standing import Arsenal, StandingOrders


def preflight_orders(texts: Sequence[str], arsenal: Arsenal | None = None) -> StandingOrders:
    """The standing orders the texts make, or IntakeError for the first one intake refuses.

    `arsenal`: the weapons of the engine the run is for (an order naming another is refused)."""
    standing = StandingOrders(arsenal=arsenal)
    for text in texts:
        result = standing.intake(text)
        if result.refusal is not None:
            raise IntakeError(f"--order `{printable(result.text)}` refused: {result.refusal}")
    return standing
