"""The senses the runtime owns: each reports a value and its own error (docs/design.md §3).

odometer — pace and turn gain measured from the engine's own poses;
eye — column labels, cards and a range profile from the rendered frame, taught by a teacher
(vdsg/doom/teacher.py on DOOM, vdsg/wolf/teacher.py on Wolfenstein) and reporting its agreement with that teacher and its ranging error.
The stuck rule and its escape, which read both, live in vdsg.stuck.
"""

from vdsg.senses.base import Reading, Sense
from vdsg.senses.eye.cards import Card
from vdsg.senses.eye.classes import Seen
from vdsg.senses.eye.model import Eye, EyeSettings, Look
from vdsg.senses.eye.lesson import Lesson
from vdsg.senses.odometer import Odometer, OdometerSettings
from vdsg.senses.eye.ranging import RangeProfile

__all__ = ["Card", "Eye", "EyeSettings", "Lesson", "Look", "Odometer", "OdometerSettings", "RangeProfile",
           "Reading", "Seen", "Sense"]
