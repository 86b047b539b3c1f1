"""The senses the runtime owns: each reports a value and its own error (DESIGN §3).

odometer — pace and turn gain measured from the engine's own poses;
eye — column labels, cards and a range profile from the rendered frame, taught by a teacher
(teacher_doom on DOOM) and reporting its agreement with that teacher and its ranging error.
"""

from vdsg.senses.base import Reading, Sense
from vdsg.senses.odometer import Odometer

__all__ = ["Odometer", "Reading", "Sense"]
