"""What an engine gives the navigator: the `MapSource` protocol.

The plan loop (vdsg/navigator/navigator.py) is the same for every engine; everything that knows
an engine's map, its doors, lifts, keys and USE button comes through this protocol. Positions and
lengths are in the engine's own length unit (DOOM map units, Wolfenstein tiles); angles are
degrees counter-clockwise from east. Each engine's package implements it (vdsg/doom/mapsource.py,
vdsg/wolf/mapsource.py).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Hashable, Iterable, Protocol, Sequence, runtime_checkable

from vdsg.navigator.grid import Body, Cell, Grid
from vdsg.navigator.pickups import Pickup
from vdsg.navigator.route import Target


class Ahead(Protocol):
    """What lies just ahead on the route, as the engine's look-ahead found it.

    mode: "walk" (string-pulled along the route), "arrive" (at the target: look at it), or one of
    the engine's own modes for dealing with a door or a lift on the way (its `way` words them).
    """

    waypoint: tuple[float, float]
    index: int  # index into the path of the cell the waypoint belongs to
    mode: str
    wait: bool  # hold position (a lift on its way, a door opening)


@dataclass(frozen=True)
class Observed:
    """What one observation changed in the map source.

    reshaped: the level's shape was rebuilt (its targets with it): the exploration target is dropped.
    keys: the keys the engine reports held (names the source's `key_name` accepts).
    """

    reshaped: bool = False
    keys: tuple[str, ...] = ()


@runtime_checkable
class MapSource(Protocol):
    """One level of one engine, as the navigator plans over it.

    The targets are read afresh at every plan (an observation may rebuild them); the grid object
    is the same for the source's life (a rebuild changes it in place and bumps its version).
    `reset`, `observe` and `use_now` (which remembers its last press) change the source's state.
    """

    grid: Grid
    body: Body
    spawn: tuple[float, float]  # the player's start, where the exits are checked from
    exit_targets: list[Target]
    key_targets: dict[str, Target]  # the keys placed on the map, by name
    keys_on_map: tuple[str, ...]  # their names, sorted
    exit_ids: tuple[Hashable, ...]  # the exits' own identities (DOOM linedefs, Wolf tiles)
    visit_radius: float  # the visited disc around the pilot, in length units
    start_search_cells: int  # how far to look for another start cell when the pilot's is not open
    route_cells: int | None  # how many route cells `walked_cost` reads (None: the plan's horizon)
    arrive_in_line: bool  # a pickup in a straight walkable line at the route's end is arrived at

    def reset(self) -> None:
        """A new episode: the USE state and any live state back to the level's own."""

    def observe(self, detail: Any, decision: int) -> Observed:
        """This observation's engine detail, before the plan of decision `decision` + 1."""

    def key_name(self, key: Any) -> str:
        """The key's name as the source's targets and `key_bits` know it; an error naming it if
        it is not a key of this engine."""

    def key_bits(self, keys: Iterable[str]) -> int:
        """The lock bits the keys open (the bit mask the grid's edges are keyed by)."""

    def cell_of(self, x: float, y: float) -> Cell | None:
        """The grid cell of a point; None off the grid."""

    def heading(self, angle_deg: float) -> float:
        """The angle to plan with: the engine's own when it reports one, else the pose's."""

    def pickup_target(self, pickup: Pickup) -> Target:
        """The route target of a wanted pickup: the cells from which it is taken."""

    def look_ahead(self, edges: Any, path: list[int], x: float, y: float, angle_deg: float) -> Ahead:
        """The waypoint along `path` (flat cells, the start first) and any door or lift first."""

    def arrive(self, point: tuple[float, float], index: int) -> Ahead:
        """The look-ahead of a pilot at its target: look at `point`, path cell `index`."""

    def walked_cost(self, cost: float, path: Sequence[int]) -> float:
        """The route's cost as length (cost units): `cost` less any penalty that is time, not way;
        `path` is the route's first `route_cells` cells."""

    def way(self, ahead: Ahead) -> tuple[str, str] | None:
        """(target_kind, words) when the look-ahead deals with a door or lift: "opening a door"
        in "opening a door on the way to the exit"; None when walking or arriving."""

    def locked_door_near(self, x: float, y: float, keys: int) -> str | None:
        """'at a blue door without the blue key' when the pilot is at a door it cannot open."""

    def use_now(self, x: float, y: float, angle_deg: float, keys_held: frozenset[str],
                ahead: Ahead | None) -> bool:
        """Press USE this decision; `ahead` is None when there is nowhere to go."""

    def plan_targets(self, x: float, y: float, keys_held: frozenset[str]) -> list[Target]:
        """The engine's level plan's pending steps as route targets, in plan order (a switch to
        press, a line to cross), after taking in the pilot at (x, y); [] without such a plan."""

    def plan_notes(self) -> list[str]:
        """What happened to the level plan since the last call (steps done or skipped)."""

    def plan_progress(self) -> str:
        """The progress along the level plan in words ('' without a plan)."""

    def give_up_step(self, target: Target, why: str) -> None:
        """Skip the plan step `target` (one of `plan_targets`) until the plan moves on."""

    def plan_account(self) -> dict | None:
        """The level plan for the record header (None: the engine makes none)."""
