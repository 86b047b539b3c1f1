"""The repository's own shape: what the design card fixes, checked on the files themselves.

- spec/ is the contract, written once: it imports only the standard library and itself (Z3 only
  through its logic interface), never the runtime;
- the per-decision path never imports Z3 (it runs at order intake and in check-spec only);
- every package folder is installed (a folder missing from pyproject's list would import from a
  checkout and vanish from a wheel), and every package-data pattern matches a file.
"""

from __future__ import annotations

import ast
import importlib
import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PER_DECISION = ("vdsg/decision.py", "vdsg/referee.py", "vdsg/actuator.py", "vdsg/facts.py",
                "vdsg/atoms_from_facts.py", "vdsg/record.py")


def imports_of(path: Path) -> set[str]:
    """The top-level names a module imports (relative imports as '.')."""
    names: set[str] = set()
    for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            names.update(alias.name.split(".")[0] for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            names.add("." if node.level else (node.module or "").split(".")[0])
    return names


def pyproject() -> dict:
    return tomllib.loads((ROOT / "pyproject.toml").read_text(encoding="utf-8"))


@pytest.mark.parametrize("module", sorted(p.name for p in (ROOT / "spec").glob("*.py")))
def test_spec_imports_only_the_standard_library_and_itself(module: str) -> None:
    allowed = set(sys.stdlib_module_names) | {".", "__future__"}
    if module == "logic.py":
        allowed.add("z3")  # the one place a Z3 term is built: the logic interface itself
    foreign = imports_of(ROOT / "spec" / module) - allowed
    assert not foreign, f"spec/{module} imports {sorted(foreign)}"


@pytest.mark.parametrize("module", PER_DECISION)
def test_the_per_decision_path_does_not_import_z3(module: str) -> None:
    assert "z3" not in imports_of(ROOT / module), f"{module} imports z3"


def installed_folders() -> dict[str, Path]:
    setuptools = pyproject()["tool"]["setuptools"]
    dirs = setuptools["package-dir"]
    out = {}
    for package in setuptools["packages"]:
        parts = package.split(".")
        for n in range(len(parts), 0, -1):
            prefix = ".".join(parts[:n])
            if prefix in dirs:
                out[package] = ROOT / dirs[prefix] / Path(*parts[n:])
                break
    return out


def test_every_package_folder_is_installed() -> None:
    installed = {p.resolve() for p in installed_folders().values()}
    folders = {p.parent.resolve() for top in ("vdsg", "spec", "proofs", "grammar")
               for p in (ROOT / top).rglob("__init__.py")}
    missing = sorted(str(f.relative_to(ROOT)) for f in folders - installed)
    assert not missing, f"package folders missing from pyproject's packages: {missing}"


def test_every_installed_package_exists() -> None:
    for package, folder in installed_folders().items():
        assert (folder / "__init__.py").is_file(), f"{package} → {folder} has no __init__.py"


def test_every_package_data_pattern_matches_a_file() -> None:
    folders = installed_folders()
    for package, patterns in pyproject()["tool"]["setuptools"]["package-data"].items():
        for pattern in patterns:
            assert any(p.is_file() for p in folders[package].glob(pattern)), f"{package}: {pattern} matches nothing"


def test_ci_runs_the_readme_test_command_and_nothing_else() -> None:
    commands = [line.strip() for line in (ROOT / ".ci" / "run").read_text(encoding="utf-8").splitlines()
                if line.strip() and not line.lstrip().startswith("#")]
    assert commands[-1] == "make test"
    assert all(c.startswith(("set ", "cd ")) for c in commands[:-1]), commands
    assert "make test" in (ROOT / "README.md").read_text(encoding="utf-8")


# --- the public surface ----------------------------------------------------------------------------

EXAMPLE_SCRIPTS = sorted((ROOT / "examples").glob("*.py"))


@pytest.mark.parametrize("script", EXAMPLE_SCRIPTS, ids=lambda p: p.name)
def test_examples_import_only_the_top_level_vdsg(script: Path) -> None:
    import vdsg

    allowed = set(sys.stdlib_module_names) | {"__future__", "numpy"}
    for node in ast.walk(ast.parse(script.read_text(encoding="utf-8"))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                assert alias.name in allowed or alias.name == "vdsg", f"{script.name} imports `{alias.name}`"
        elif isinstance(node, ast.ImportFrom):
            module = node.module or ""
            if module == "vdsg":
                missing = [a.name for a in node.names if a.name not in vdsg.__all__]
                assert not missing, f"{script.name} imports {missing}, not public names of `vdsg`"
            else:
                assert module.split(".")[0] in allowed, f"{script.name} imports from `{module}`, not the top-level vdsg"


def test_every_public_name_resolves_to_its_defining_module() -> None:
    import vdsg

    for name, module in vdsg._EXPORTS.items():
        value = getattr(vdsg, name)
        assert value is getattr(importlib.import_module(module), name), name


def test_the_package_init_only_re_exports() -> None:
    tree = ast.parse((ROOT / "vdsg" / "__init__.py").read_text(encoding="utf-8"))
    defined = {n.name for n in tree.body if isinstance(n, (ast.FunctionDef, ast.ClassDef))}
    assert defined <= {"__getattr__", "__dir__", "_Package"}, defined


HEAVY = "{'vizdoom', 'z3', 'lark', 'numpy'}"


def loaded_after(statement: str) -> str:
    probe = f"import sys; {statement}; print(sorted({{m.split('.')[0] for m in sys.modules}} & {HEAVY}))"
    return subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True).stdout.strip()


def test_importing_vdsg_alone_loads_nothing_heavy() -> None:
    assert loaded_after("import vdsg") == "[]"


def test_the_public_names_start_neither_vizdoom_nor_z3() -> None:
    # the order grammar (lark) and numpy are the runtime's own; the engines and the prover come later
    assert loaded_after("from vdsg import Referee, RunConfig, build_run, audit, check_engine, Console") \
        == "['lark', 'numpy']"


@pytest.mark.parametrize("script", sorted((ROOT / "benchmarks").glob("*.py")), ids=lambda p: p.name)
def test_benchmarks_import_nothing_from_tests(script: Path) -> None:
    assert "tests" not in imports_of(script), f"benchmarks/{script.name} imports from tests/"
