"""The repository's own shape: what the design card fixes, checked on the files themselves.

- spec/ is the contract, written once: it imports only the standard library and itself (Z3 only
  through its logic interface), never the runtime;
- the per-decision path never imports Z3 (it runs at order intake and in check-spec only);
- every package folder is installed (a folder missing from pyproject's list would import from a
  checkout and vanish from a wheel), and every package-data pattern matches a file;
- the reading path stays inside the repository: every `docs/X.md §N` cited anywhere names a file
  that exists and a section heading in it (a quoted phrase after the citation appears in it), and
  nothing cites a design document or engine notes that a clone does not contain.
"""

from __future__ import annotations

import ast
import re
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


# --- the reading path stays inside the repository ------------------------------------------------

TEXT_SUFFIXES = (".py", ".md", ".lark", ".toml", ".txt", ".cfg", ".ini", ".json", ".yml", ".yaml")
NOT_OURS = {".git", ".venv", "__pycache__", ".hypothesis", ".pytest_cache", "runs", "build", "dist"}
CITING_FOLDERS = ("docs", "vdsg", "spec", "proofs", "grammar", "examples", "tests", "benchmarks")
# `docs/design.md §1, §2`, `docs/doom.md §1.1–1.3, §5`, `docs/design.md's "one field, one meaning"`.
CITED_TAIL = (r"\.md(?:'s)?"
              r"(?P<sections>(?:[ ,;:]*§\s*\d+(?:\.\d+)*(?:\s*[–-]\s*§?\d+(?:\.\d+)*)?)*)"
              r"(?:[ ,;:]*[\"“](?P<phrase>[^\"”\n]{3,80})[\"”])?")
CITATION = re.compile(r"docs/(?P<doc>[A-Za-z0-9_-]+)" + CITED_TAIL)
# Inside docs/ a document links its neighbours by their bare name: `[design.md §1](design.md)`.
SIBLING_CITATION = re.compile(r"(?:docs/|(?<=\[))(?P<doc>[A-Za-z0-9_-]+)" + CITED_TAIL)
SECTION = re.compile(r"§\s*(\d+(?:\.\d+)*)(?:\s*[–-]\s*§?(\d+(?:\.\d+)*))?")
HEADING = re.compile(r"^#+\s+§(\d+(?:\.\d+)*)\b", re.MULTILINE)
# What a clone does not contain: the design notes and engine notes the project was started from.
# This module names them in order to forbid them, so it is the one file not searched for them.
# The names are built from pieces so that this file, which must name them, does not cite them;
# joined at run time, not with `+` between literals, which the compiler folds into one constant
# (the compiled module under __pycache__ would then hold the name whole).
OUTSIDE = (re.compile(r"\bDESIGN\b"), re.compile(re.escape("/".join(("..", "shared")))),
           re.compile(re.escape("/".join(("shared", "reference")))),
           re.compile(r"doom-facts|doom-linedefs|wolf3d-rules"))


def text_files(*tops: str) -> list[Path]:
    """The repository's own text files under `tops` (files or folders), nothing generated."""
    found: list[Path] = []
    for top in tops:
        path = ROOT / top
        if path.is_file():
            found.append(path)
            continue
        for file in sorted(path.rglob("*")):
            rel = file.relative_to(ROOT)
            if file.is_file() and file.suffix in TEXT_SUFFIXES and not NOT_OURS & set(rel.parts) \
                    and not any(part.endswith(".egg-info") for part in rel.parts):
                found.append(file)
    return found


def citations() -> list[tuple[str, str, tuple[str, ...], str | None]]:
    """(where, doc, sections, quoted phrase) for every `docs/X.md` citation in the tree."""
    out = []
    for file in text_files("README.md", "Makefile", *CITING_FOLDERS):
        if file == Path(__file__).resolve():  # it writes citations as examples
            continue
        text = file.read_text(encoding="utf-8", errors="replace")
        pattern = SIBLING_CITATION if file.parent == ROOT / "docs" else CITATION
        for match in pattern.finditer(text):
            line = text.count("\n", 0, match.start()) + 1
            sections = tuple(s for pair in SECTION.findall(match["sections"]) for s in pair if s)
            out.append((f"{file.relative_to(ROOT)}:{line}", match["doc"], sections, match["phrase"]))
    return out


def test_the_tree_cites_docs_at_all() -> None:
    """The check below is not vacuous: the code does cite the documents by section."""
    cited = {(doc, s) for _, doc, sections, _ in citations() for s in sections}
    assert {("design", "1"), ("doom", "5"), ("wolf", "4")} <= cited


def citation_problem(doc: str, sections: tuple[str, ...], phrase: str | None) -> str | None:
    path = ROOT / "docs" / f"{doc}.md"
    if not path.is_file():
        return f"docs/{doc}.md does not exist"
    text = path.read_text(encoding="utf-8")
    missing = [s for s in sections if s not in set(HEADING.findall(text))]
    if missing:
        return f"docs/{doc}.md has no section heading §{', §'.join(missing)}"
    if phrase is not None and " ".join(phrase.split()).lower() not in " ".join(text.split()).lower():
        return f"docs/{doc}.md does not say `{phrase}`"
    return None


def test_every_docs_citation_names_a_file_and_a_section_that_exist() -> None:
    problems = [f"{where}: {problem}" for where, doc, sections, phrase in citations()
                if (problem := citation_problem(doc, sections, phrase)) is not None]
    assert not problems, "\n".join(problems)


def test_the_citation_check_catches_a_bad_citation() -> None:
    assert citation_problem("design", ("1",), None) is None
    assert citation_problem("design", ("99",), None) is not None
    assert citation_problem("no-such-document", (), None) is not None
    assert citation_problem("design", ("1",), "a phrase the design never says") is not None
    match = CITATION.search('see docs/doom.md §1.1–1.3, §5 and more')
    assert match is not None
    assert [s for pair in SECTION.findall(match["sections"]) for s in pair if s] == ["1.1", "1.3", "5"]
    assert all(any(p.search(t) for p in OUTSIDE) for t in (
        " ".join(("see DESIGN", "§3")), "/".join(("..", "shared", "x.md")), "/".join(("shared", "reference", "")),
        "-".join(("doom", "facts §2"))))
    assert not any(p.search("by design, the designer's docs/design.md") for p in OUTSIDE)


def test_nothing_cites_what_a_clone_does_not_contain() -> None:
    problems = []
    for file in text_files("README.md", "docs", "vdsg", "spec", "proofs", "grammar", "examples", "tests"):
        if file == Path(__file__).resolve():
            continue
        text = file.read_text(encoding="utf-8", errors="replace")
        for pattern in OUTSIDE:
            for hit in pattern.finditer(text):
                line = text.count("\n", 0, hit.start()) + 1
                problems.append(f"{file.relative_to(ROOT)}:{line} cites `{hit.group()}`")
    assert not problems, "outside the repository:\n" + "\n".join(problems)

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
