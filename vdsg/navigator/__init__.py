"""The navigator: the engine-neutral grid, routes, exploration and give-up memory.

Each engine's package builds its own map of a level on these parts (vdsg/doom/navigator.py,
vdsg/wolf/navigator.py).
"""

from vdsg.navigator.grid import Body, Cell, Grid
from vdsg.navigator.pickups import GiveUp, GiveUpMemory, Pickup

__all__ = ["Body", "Cell", "GiveUp", "GiveUpMemory", "Grid", "Pickup"]
