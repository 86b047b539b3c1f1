"""The navigator: the engine-neutral plan loop, grid, routes, exploration and give-up memory.

`Navigator` (navigator.py) plans over a level's `MapSource` (mapsource.py), which each engine's
package implements on these parts (vdsg/doom/mapsource.py, vdsg/wolf/mapsource.py);
`NavigatorRouter` (steering.py) is the navigator as the actuator's Router, for both engines.
"""

from vdsg.navigator.grid import Body, Cell, Grid
from vdsg.navigator.mapsource import MapSource, Observed
from vdsg.navigator.navigator import ExitCheck, Navigator, Plan
from vdsg.navigator.pickups import GiveUp, GiveUpMemory, Pickup

__all__ = ["Body", "Cell", "ExitCheck", "GiveUp", "GiveUpMemory", "Grid", "MapSource", "Navigator", "Observed",
           "Pickup", "Plan"]
