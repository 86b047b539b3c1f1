"""One house per engine: the code that knows DOOM lives in vdsg/doom/, the code that knows
Wolfenstein 3D in vdsg/wolf/, and the engine-neutral runtime imports neither.

The arrows may only point into an engine's house from the composition root (vdsg/session.py, which
builds a run for the engine a config names) and from a command that exists for one engine alone
(`vdsg calibrate depth` fits ViZDoom's depth buffer). The two engine houses do not import each other.
"""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
HOUSES = ("vdsg.doom", "vdsg.wolf")
MAY_ENTER = {
    "vdsg/session.py": HOUSES,  # the composition root
    "vdsg/commands/calibrate.py": ("vdsg.doom",),  # a DOOM-only command
}


def modules_imported(path: Path) -> set[str]:
    """Every absolute module a file imports, at any depth (function-level imports count too)."""
    found: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and not node.level and node.module:
            found.add(node.module)
    return found


def house_of(module: str) -> str | None:
    return next((h for h in HOUSES if module == h or module.startswith(h + ".")), None)


def neutral_files() -> list[Path]:
    return sorted(p for p in (ROOT / "vdsg").rglob("*.py")
                  if not any(p.is_relative_to(ROOT / "vdsg" / h.split(".")[1]) for h in HOUSES))


@pytest.mark.parametrize("path", neutral_files(), ids=lambda p: str(p.relative_to(ROOT)))
def test_engine_neutral_code_imports_no_engine_house(path: Path) -> None:
    allowed = MAY_ENTER.get(str(path.relative_to(ROOT)), ())
    entered = sorted(m for m in modules_imported(path) if house_of(m) and house_of(m) not in allowed)
    assert not entered, f"{path.relative_to(ROOT)} imports {entered}"


@pytest.mark.parametrize("house", HOUSES)
def test_the_engine_houses_do_not_import_each_other(house: str) -> None:
    folder = ROOT / "vdsg" / house.split(".")[1]
    other = next(h for h in HOUSES if h != house)
    crossing = sorted(f"{p.relative_to(ROOT)}: {m}" for p in folder.rglob("*.py")
                      for m in modules_imported(p) if house_of(m) == other)
    assert not crossing, crossing


def test_the_bundled_engine_knows_nothing_of_the_runtime() -> None:
    """vdsg/wolf/engine/ is an engine: it may use the engine protocol (and its shared episode guard)
    and errors, nothing above."""
    allowed = ("vdsg.engines.base", "vdsg.engines.guard", "vdsg.errors", "vdsg.spec", "vdsg.wolf.engine")
    engine = ROOT / "vdsg" / "wolf" / "engine"
    above = sorted(f"{p.relative_to(ROOT)}: {m}" for p in engine.rglob("*.py") for m in modules_imported(p)
                   if m.startswith("vdsg") and not any(m == a or m.startswith(a + ".") for a in allowed))
    assert not above, above
