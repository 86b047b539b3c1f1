"""The navigator's plan loop is engine-neutral: nothing in vdsg/navigator/ imports an engine package."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

NAVIGATOR = Path(__file__).resolve().parents[2] / "vdsg" / "navigator"
ENGINE_PACKAGES = ("vdsg.doom", "vdsg.wolf", "vdsg.engines.vizdoom", "vizdoom")


def imported_modules(path: Path) -> set[str]:
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module:
            names.add(node.module)
    return names


@pytest.mark.parametrize("module", sorted(p.name for p in NAVIGATOR.glob("*.py")))
def test_the_navigator_imports_no_engine_package(module: str) -> None:
    found = {m for m in imported_modules(NAVIGATOR / module)
             if any(m == e or m.startswith(e + ".") for e in ENGINE_PACKAGES)}
    assert not found, f"vdsg/navigator/{module} imports {sorted(found)}"
