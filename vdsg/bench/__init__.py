"""`vdsg bench`'s parts: the pool of workers (runner.py), what one worker does (worker.py),
and the per-episode table and summary (table.py)."""

from vdsg.bench.runner import BenchResult, Episode, episodes_for, play_episode, run_bench
from vdsg.bench.table import Death, Row, format_summary, format_table, progress_line, summarise

__all__ = [
    "BenchResult", "Death", "Episode", "Row", "episodes_for", "format_summary", "format_table", "play_episode",
    "progress_line", "run_bench", "summarise",
]
