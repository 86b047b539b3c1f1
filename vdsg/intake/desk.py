"""The order desk: vdsg.intake's StandingOrders as the referee sees them (vdsg/referee.py, OrderDesk)."""

from __future__ import annotations

from vdsg.intake import IntakeRefusal, StandingOrders, parse_phrase
from vdsg.referee import IntakeEvent


class Desk:
    """Standing orders with their ids and words; intake happens only through `take`."""

    def __init__(self, standing: StandingOrders | None = None) -> None:
        self._standing = standing if standing is not None else StandingOrders()

    def standing(self):
        return tuple((e.id, e.text, e.order) for e in self._standing.entries)

    def precheck(self, text: str) -> IntakeEvent | None:
        """A phrase the grammar cannot read is refused at once, before any decision boundary."""
        try:
            parse_phrase(text)
        except IntakeRefusal as refusal:
            return IntakeEvent("refused", text, str(refusal))
        return None

    def take(self, text: str) -> list[IntakeEvent]:
        result = self._standing.intake(text)
        if result.refusal is not None:
            return [IntakeEvent("refused", text, str(result.refusal))]
        events = []
        if result.accepted:
            events.append(IntakeEvent("accepted", text, "", tuple((s.id, s.text, s.order) for s in result.accepted)))
        if result.repeated:
            events.append(IntakeEvent("accepted", text, "already standing",
                                      tuple((s.id, s.text, s.order) for s in result.repeated)))
        if result.cancelled:
            events.append(IntakeEvent("cancelled", text, "", tuple((s.id, s.text, s.order) for s in result.cancelled)))
        return events or [IntakeEvent("accepted", text, "nothing to change")]
