"""The eye: column labels, cards and a range profile from the rendered frame, taught by an engine's
own buffers (a teacher in that engine's package) and reporting its agreement and ranging error."""

from vdsg.senses.eye.model import Eye, EyeSettings, Look

__all__ = ["Eye", "EyeSettings", "Look"]
