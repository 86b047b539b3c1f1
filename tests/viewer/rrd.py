"""Reading a .rrd file back with Rerun's own reader, into plain rows per entity (for the viewer tests)."""

from __future__ import annotations

import subprocess
import sys
import warnings
from collections import defaultdict
from pathlib import Path

MAGIC = b"RRF2"  # the first bytes of every .rrd file this SDK writes


def read_rrd(path: Path) -> dict[str, list[dict]]:
    """entity path → its rows in file order, each {"decision": n or None, component: value}."""
    from rerun.chunk import RrdReader

    rows: dict[str, list[dict]] = defaultdict(list)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # a file without its footer warns here: make that a failure
        chunks = list(RrdReader(str(path)).stream())
    for chunk in chunks:
        batch = chunk.to_record_batch()
        names = [n for n in batch.schema.names if ":" in n]
        steps = batch.column("decision").to_pylist() if "decision" in batch.schema.names else [None] * batch.num_rows
        columns = {n: batch.column(n).to_pylist() for n in names}
        for i in range(batch.num_rows):
            row = {"decision": steps[i]}
            row.update({n: columns[n][i] for n in names})
            rows[chunk.entity_path].append(row)
    for entity in rows.values():
        entity.sort(key=lambda r: -1 if r["decision"] is None else r["decision"])
    return dict(rows)


def component(rows: list[dict], name: str) -> list:
    """One component's values over an entity's rows (rows without it are skipped)."""
    return [r[name] for r in rows if r.get(name) is not None]


def verify_rrd(path: Path) -> tuple[bool, str]:
    """Rerun's own verification of a file: the footer (the SDK's check) and `rerun rrd verify`
    (the CLI installed with the SDK, beside this Python). (passed, what it said)."""
    from rerun_bindings import check_for_rrd_footer

    if not check_for_rrd_footer(str(path)):
        return False, "no RRD footer"
    cli = Path(sys.executable).parent / "rerun"
    done = subprocess.run([str(cli), "rrd", "verify", str(path)], capture_output=True, text=True, timeout=120)
    said = (done.stdout + done.stderr).strip().splitlines()
    return done.returncode == 0, said[-1] if said else ""
