"""ViZDoom's own scenarios: a `.cfg` by name (one the vizdoom package ships) or by path.

A scenario is a ViZDoom configuration file. ViZDoom itself loads it (`DoomGame.load_config`), so its
buttons, episode time-out, living reward, death penalty and start time are the scenario's own; this
module only finds the file and reads the few keys the runtime must know before the engine starts —
the scenario's WAD, the IWAD it plays on, its map and skill — so the map check and the navigator
read the same map the engine plays. The format is ViZDoom's: `key = value` lines, `#` comments,
lists in braces; keys are case-insensitive (ViZDoom's ConfigLoader).
"""

from __future__ import annotations

import os
import re
from dataclasses import dataclass
from pathlib import Path

from vdsg.errors import WadError

# The keys read here (the rest is ViZDoom's to read).
_SCALAR = re.compile(r"^\s*([A-Za-z_][A-Za-z0-9_]*)\s*=\s*([^{#]*?)\s*(?:#.*)?$")


def scenarios_folder() -> Path:
    """The `scenarios/` folder of the installed vizdoom package."""
    import vizdoom

    return Path(os.path.dirname(vizdoom.__file__)) / "scenarios"


def shipped_scenarios() -> list[str]:
    """The scenarios the vizdoom package ships: every `scenarios/*.cfg` whose scenario WAD is there
    too (the game configurations `doom.cfg`, `freedoom1.cfg`, … name no WAD of their own)."""
    names = []
    for cfg in sorted(scenarios_folder().glob("*.cfg")):
        wad = _read_keys(cfg).get("doom_scenario_path")
        if wad and (cfg.parent / wad).is_file():
            names.append(cfg.stem)
    return names


@dataclass(frozen=True)
class Scenario:
    """A scenario's file and the keys the runtime reads before the engine starts."""

    name: str  # the file's stem: `deathmatch`
    config: Path
    scenario_wad: Path | None  # doom_scenario_path, resolved against the file's folder
    game_wad: Path | None  # doom_game_path, resolved likewise (None: ViZDoom's default IWAD)
    map_name: str | None  # doom_map (None: ViZDoom's default, the first map)
    skill: int | None  # doom_skill (None: ViZDoom's default)
    mode: str | None  # mode (PLAYER, ASYNC_PLAYER, …)


def resolve_scenario(name_or_path: str) -> Scenario:
    """A shipped scenario by name (`deathmatch`, `basic.cfg`) or a `.cfg` by path; WadError otherwise."""
    text = str(name_or_path).strip()
    if not text:
        raise WadError("the scenario is empty; give a name such as `deathmatch` or a path to a `.cfg`")
    path = Path(text)
    if not path.is_file():
        stem = path.name[:-4] if path.name.lower().endswith(".cfg") else path.name
        shipped = scenarios_folder() / f"{stem}.cfg"
        if path.parent != Path(".") or not shipped.is_file():
            raise WadError(f"no scenario `{text}`: not a file, nor one of the shipped scenarios "
                           f"({', '.join(shipped_scenarios())})")
        path = shipped
    keys = _read_keys(path)
    here = path.parent

    def wad(key: str) -> Path | None:
        value = keys.get(key)
        if not value:
            return None
        found = Path(value) if Path(value).is_absolute() else here / value
        if not found.is_file():
            raise WadError(f"scenario `{path}` names {key} `{value}`, which is not a file")
        return found

    skill = keys.get("doom_skill")
    if skill is not None and not re.fullmatch(r"[1-5]", skill):
        raise WadError(f"scenario `{path}` has doom_skill `{skill}`, not one of 1..5")
    return Scenario(
        name=path.stem, config=path, scenario_wad=wad("doom_scenario_path"), game_wad=wad("doom_game_path"),
        map_name=keys["doom_map"].upper() if keys.get("doom_map") else None,
        skill=int(skill) if skill is not None else None, mode=(keys.get("mode") or None),
    )


def _read_keys(path: Path) -> dict[str, str]:
    """The scalar `key = value` lines of a ViZDoom configuration (keys lower-cased; later wins)."""
    try:
        text = path.read_text(encoding="utf-8", errors="replace")
    except OSError as exc:
        raise WadError(f"cannot read scenario `{path}`: {exc.strerror or exc}") from None
    keys: dict[str, str] = {}
    depth = 0
    for raw in text.splitlines():
        line = raw.split("#", 1)[0]
        if depth == 0:
            match = _SCALAR.match(line)
            if match and match.group(2):
                keys[match.group(1).lower()] = match.group(2).strip()
        depth += line.count("{") - line.count("}")
    return keys
