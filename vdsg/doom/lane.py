"""The DOOM lane: ViZDoom's observations, the WAD's own geometry, and the senses the runtime owns."""

from __future__ import annotations

import math

import numpy as np

from vdsg.engines.base import Observation, Pose
from vdsg.facts import Facts
from vdsg.lane import Lane
from vdsg.doom.teacher import DoomTeacherAdapter
from vdsg.senses.eye.sense import EyeSense
from vdsg.senses.motion import MotionSense
from vdsg.doom.door_rays import DoorRays
from vdsg.navigator.grid import key_mask
from vdsg.doom.levelplan import FIT_FACTOR, FIT_FLOOR_S
from vdsg.doom.mapsource import doom_navigator, navigator_from_wad
from vdsg.navigator.navigator import Navigator, level_plan_header, navigator_header
from vdsg.navigator.steering import NavigatorRouter
from vdsg.doom.bestiary import fast_monsters
from vdsg.doom.floors import hurting_sectors
from vdsg.doom.situation import DoomSituation


class DoomLaneSituation:
    """The DOOM situation report, after telling the navigator what changed (heights, keys)."""

    def __init__(self, report: DoomSituation, nav: Navigator | None) -> None:
        self.inner = report
        self.nav = nav
        self._keys: frozenset[str] = frozenset()

    def report(self, obs: Observation) -> Facts:
        if self.nav is not None and obs.detail is not None:
            self.nav.update(obs.detail)
        facts = self.inner.report(obs)
        if self.nav is not None:
            for colour in facts.keys_held - self._keys:
                self.nav.key_taken(colour)
            self._keys = facts.keys_held
        return facts


class GridGround:
    """Open ground around the pilot, from the navigator's grid (the situation report's Ground)."""

    def __init__(self, nav: Navigator) -> None:
        self.nav = nav

    def rooms(self, pose: Pose, bearings_deg: tuple[float, ...], horizon: float) -> tuple[float, ...]:
        """How far (up to `horizon`) the cells stay open along each bearing relative to the heading,
        sampled every half cell (all bearings at once: one look at the grid's open cells)."""
        grid = self.nav.grid
        open_cells = grid.open_cells(key_mask(self.nav.keys_held))
        step = grid.cell / 2
        d = np.arange(1, int(horizon // step) + 1) * step  # (S,) distances along each ray
        a = np.radians(pose.angle_deg + np.asarray(bearings_deg, dtype=float))[:, None]  # (B, 1)
        ix = np.floor((pose.x + d * np.cos(a) - grid.origin[0]) / grid.cell).astype(np.int64)
        iy = np.floor((pose.y + d * np.sin(a) - grid.origin[1]) / grid.cell).astype(np.int64)
        inside = (ix >= 0) & (ix < grid.nx) & (iy >= 0) & (iy < grid.ny)
        flat = np.where(inside, iy * grid.nx + ix, 0)
        ok = inside & open_cells[flat]  # (B, S)
        first_closed = np.where(ok.all(axis=1), d.size, np.argmin(ok, axis=1))
        room = np.where(first_closed == d.size, horizon, first_closed * step)  # the last open sample
        return tuple(float(r) for r in room)


def doom_lane(cfg, engine) -> Lane:
    nav = None
    if cfg.navigate and getattr(engine, "doom_map", None) is not None:
        nav = doom_navigator(engine.doom_map, engine.skill)  # the map the engine already read (a scenario's)
    elif cfg.navigate:
        nav = navigator_from_wad(str(engine.iwad), engine.map_name, [str(p) for p in engine.pwads], engine.skill)
    if nav is not None:
        nav.watch_decisions = watch_decisions(engine.units, nav.source.slowest_cycle_tics())
        nav.source.tics_per_decision = engine.units.tics_per_decision
    report = DoomSituation(engine.units, ground=GridGround(nav) if nav is not None else None,
                           fast_monsters=fast_monsters(engine.skill),
                           hurting_sectors=hurting_sectors(nav.source.map) if nav is not None else frozenset())
    if nav is not None:
        report.set_reachability(lambda pickup_id: pickup_id not in nav.memory.given_up)
    situation = DoomLaneSituation(report, nav)
    header = {"navigator": None if nav is None else doom_navigator_header(nav)}
    if nav is not None:
        header["level_plan"] = level_plan_header(nav)
        if cfg.fit_timeout:
            limit = nav.source.time_limit(engine.units)
            engine.set_timeout(limit["seconds"])
            header["time_limit"] = {**limit, "rule": TIME_LIMIT_RULE}
    motion = MotionSense(engine.units, nav)
    senses: list = [motion]
    if cfg.eye:
        rays = None
        if nav is not None:
            from vdsg.doom.teacher import door_tolerance

            door_rays = DoorRays(nav.source.map, list(nav.source.features.doors), door_tolerance(engine.units))
            rays = door_rays.along
        senses.append(EyeSense(engine.units, DoomTeacherAdapter(engine.units, rays), odometer=motion.odometer))
    return Lane(situation=situation, router=NavigatorRouter(nav) if nav else None, escape=motion,
                senses=tuple(senses), header=header, extras={"navigator": nav})


TIME_LIMIT_RULE = (f"{FIT_FACTOR:g} x the plan's walk at the player's top running speed plus one of the map's "
                   f"slowest door or lift cycles per step, at least {FIT_FLOOR_S:g} s")
WATCH_SLACK_SECONDS = 3.0  # beyond the slowest door or lift cycle: turning, braking, a door's opening


def watch_decisions(units, slowest_cycle_tics: int) -> int:
    """The no-progress watchdog's window: the map's slowest door or lift cycle (a lift called at
    the far end of its travel comes within it) plus WATCH_SLACK_SECONDS, in decisions."""
    tics = slowest_cycle_tics + WATCH_SLACK_SECONDS * units.tics_per_second
    return int(math.ceil(tics / units.tics_per_decision))


def doom_navigator_header(nav: Navigator) -> dict:
    """The navigator's account of a DOOM map; whether the exit is reachable is the level plan's
    verdict (keys, switches, lines to cross, lifts and teleporters), not the bare grid's."""
    account = nav.source.plan_account()
    fields = navigator_header(nav, list(nav.exit_check.exits))
    fields["exit_reachable"] = account["reachable"]
    fields["exit_reachable_only_secret"] = account["reachable"] and account["secret"]
    fields["exit_reachable_with_map_keys"] = account["reachable"]
    if not account["reachable"]:
        fields["exit_missing"] = account["missing"]
    return fields
