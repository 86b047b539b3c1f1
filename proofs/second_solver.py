"""A second, independent solver for check-spec's SMT-LIB output: cvc5 (PyPI `cvc5`, optional).

`vdsg check-spec --smt2 DIR` writes each obligation as a script whose expected answer is `unsat`;
`check(path)` reads one such file with cvc5's own SMT-LIB parser — no Python object shared with Z3
— and returns cvc5's answer: "unsat", "sat" or "unknown" (its time limit, or no verdict).
"""

from __future__ import annotations

import time
from pathlib import Path


def available() -> bool:
    try:
        import cvc5  # noqa: F401
    except ImportError:
        return False
    return True


def check(path: Path, timeout_s: float = 60.0) -> tuple[str, float]:
    """cvc5's verdict on one SMT-LIB file, and the seconds it took."""
    import cvc5

    solver = cvc5.Solver()
    solver.setOption("tlimit-per", str(int(timeout_s * 1000)))
    solver.setOption("produce-models", "false")
    symbols = cvc5.SymbolManager(solver.getTermManager()) if hasattr(solver, "getTermManager") else cvc5.SymbolManager(solver)
    parser = cvc5.InputParser(solver, symbols)
    parser.setFileInput(cvc5.InputLanguage.SMT_LIB_2_6, str(path))
    started = time.perf_counter()
    verdict = "unknown"
    while True:
        command = parser.nextCommand()
        if command.isNull():
            break
        answer = command.invoke(solver, symbols)
        if answer.strip() in ("sat", "unsat", "unknown"):
            verdict = answer.strip()
    return verdict, time.perf_counter() - started
