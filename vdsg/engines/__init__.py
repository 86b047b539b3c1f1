
from typing import Any


def __getattr__(name: str) -> Any:
    """`vdsg.engines.check_engine` (and its error and report), imported when first asked for."""
    if name in ("check_engine", "ConformanceError", "ConformanceReport"):
        from vdsg.engines import conformance

        return getattr(conformance, name)
    raise AttributeError(f"module `vdsg.engines` has no attribute `{name}`")
