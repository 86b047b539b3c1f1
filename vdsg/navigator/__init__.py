"""The navigator: from the map's own geometry (WAD + live sector heights) to a route per decision.

Public surface: `Navigator` (the facade the runtime calls), its `Plan`, the give-up memory's
`Pickup`, the engine-neutral `Grid`/`Body`/`Cell`, and `load_map` for reading a DOOM map.
"""

from vdsg.navigator.grid import Body, Cell, Grid
from vdsg.navigator.navigator import ExitCheck, Navigator, Plan
from vdsg.navigator.pickups import GiveUp, GiveUpMemory, Pickup
from vdsg.navigator.wad import DoomMap, load_map

__all__ = ["Body", "Cell", "DoomMap", "ExitCheck", "GiveUp", "GiveUpMemory", "Grid", "Navigator",
           "Pickup", "Plan", "load_map"]
