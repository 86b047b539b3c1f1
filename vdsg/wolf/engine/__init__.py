"""The bundled Wolfenstein 3D engine (issue 6): Wolf3D's rules where the runtime depends on them.

Read README.md here first. The public surface is the adapter and the payload it reports:
`WolfEngine` (engine.py) and `WolfDetail` with its parts (detail.py).
"""

from .detail import ActorInfo, DoorInfo, PlayerInfo, StaticInfo, TileGrid, UseTarget, WolfDetail
from .engine import UNITS, WolfEngine
from .render import ColumnTeacher

__all__ = ["WolfEngine", "UNITS", "WolfDetail", "ActorInfo", "DoorInfo", "PlayerInfo", "StaticInfo", "TileGrid",
           "UseTarget", "ColumnTeacher"]
