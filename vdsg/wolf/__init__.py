"""Everything that knows Wolfenstein 3D: the bundled engine (engine/), its situation report, the
navigator's map of a tile level, and the eye's teacher.

Nothing outside this package and the composition root (vdsg/session.py) imports it.
"""
