"""Everything that knows DOOM: the ViZDoom adapter, the WAD's geometry and specials, the situation
report, the navigator's map of a DOOM level, the eye's teacher and the calibration walks.

Nothing outside this package and the composition root (vdsg/session.py) imports it.
"""
