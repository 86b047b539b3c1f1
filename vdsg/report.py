"""One page of pictures, drawn with matplotlib: a run from its record, or a bench from its folder.

A run (`vdsg report RECORD.jsonl`): the map with the route walked, coloured by the goal executed
there, and where damage was taken and from whom; the goal timeline; the receipts timeline (when each
order was in force, refused or cancelled, and when the operator spoke); health, armour and ammunition.
A bench (`vdsg report BENCH_DIR`): per-episode outcomes and game times, the causes of death, and a
row per map when several maps were played. Everything comes from the files; no engine is run.
A Gymnasium wrapper's record (button-level steps, no decisions) gets a page of what it holds: per
step, the buttons asked for, removed by the orders and sent; the atoms; the receipts and the
operator's phrases; each episode's return. It says on the page what such a record lacks.

matplotlib draws with its Agg backend (no display); it is selected before pyplot is imported.
"""

from __future__ import annotations

import json
from collections import Counter
from pathlib import Path
from typing import Any, Sequence

from vdsg.errors import RecordError, VdsgError
from vdsg.spec import GOALS
from vdsg.spec.atoms import BOOLEAN_ATOMS
from vdsg.record_lines import BUTTON_NAMES
from vdsg.viewer_record import BUTTON_LEVEL_LACKS, RecordedRun, read_record

PAGE_INCHES = (16.0, 10.0)
DPI = 100  # so a page is 1600 x 1000 pixels
GOAL_ORDER = tuple(g.name for g in GOALS)
GOAL_COLOURS = dict(zip(GOAL_ORDER, ("#2ca02c", "#9467bd", "#8c564b", "#d62728", "#ff7f0e", "#17becf", "#1f77b4")))
STATUS_COLOURS = {"in force": "#2ca02c", "refused": "#ff7f0e", "cancelled": "#7f7f7f"}
OUTCOME_COLOURS = {"exit reached": "#2ca02c", "died": "#d62728", "timed out": "#ff7f0e",
                   "interrupted": "#7f7f7f", "engine failed": "#000000"}


def _pyplot():
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def _save(fig, out: Path) -> Path:
    try:
        out.parent.mkdir(parents=True, exist_ok=True)
        fig.savefig(out, dpi=DPI)
    except OSError as exc:
        raise RecordError(f"cannot write `{out}`: {exc.strerror or exc}") from None
    except ValueError as exc:  # matplotlib: a file name whose extension is no image format it writes
        raise RecordError(f"cannot write `{out}`: {str(exc).splitlines()[0]}") from None
    finally:
        _pyplot().close(fig)
    return out


# --- one run -----------------------------------------------------------------------------------------


def run_page(run: RecordedRun, out: Path) -> Path:
    """Draw one run's page into `out` (a PNG of PAGE_INCHES at DPI)."""
    plt = _pyplot()
    fig = plt.figure(figsize=PAGE_INCHES, layout="constrained")
    grid = fig.add_gridspec(4, 2, width_ratios=(1.05, 1.0), height_ratios=(1.0, 1.0, 1.0, 1.0))
    ax_map = fig.add_subplot(grid[:, 0])
    ax_goal = fig.add_subplot(grid[0, 1])
    ax_orders = fig.add_subplot(grid[1, 1], sharex=ax_goal)
    ax_vitals = fig.add_subplot(grid[2, 1], sharex=ax_goal)
    ax_ammo = fig.add_subplot(grid[3, 1], sharex=ax_goal)
    s = run.summary
    ending = (f"{s.outcome} after {s.decisions} decisions, {s.game_time_s:.1f} s of game time" if s is not None
              else f"no summary (the run did not finish writing): {len(run.decisions)} decisions")
    fig.suptitle(f"{run.engine} · seed {run.header.seed} · actor {run.header.actor} — {ending}\n{run.path}",
                 fontsize=13)
    times = [run.game_time(d.tic) for d in run.decisions]
    _draw_map(ax_map, run)
    _draw_goals(ax_goal, run, times)
    _draw_receipts(ax_orders, run, times, run.units.seconds_per_decision, run.decisions)
    _draw_vitals(ax_vitals, run, times)
    _draw_ammo(ax_ammo, run, times)
    ax_ammo.set_xlabel("game time (s)")
    for ax in (ax_goal, ax_orders, ax_vitals):
        ax.tick_params(labelbottom=False)
    return _save(fig, out)


def steps_page(run: RecordedRun, out: Path) -> Path:
    """Draw a Gymnasium wrapper's record (button-level steps) into `out`: what it holds, by step."""
    plt = _pyplot()
    fig = plt.figure(figsize=PAGE_INCHES, layout="constrained")
    grid = fig.add_gridspec(4, 1, height_ratios=(1.5, 1.0, 0.8, 0.8))
    ax_buttons = fig.add_subplot(grid[0])
    ax_orders = fig.add_subplot(grid[1], sharex=ax_buttons)
    ax_atoms = fig.add_subplot(grid[2], sharex=ax_buttons)
    ax_returns = fig.add_subplot(grid[3])
    episodes = run.episodes()
    env = (run.header.gymnasium or {}).get("env", "?") if isinstance(run.header.gymnasium, dict) else "?"
    fig.suptitle(f"{run.engine} · {env} · seed {run.header.seed} · {len(run.actions)} steps over {len(episodes)} "
                 f"episode{'s' * (len(episodes) != 1)}\n{BUTTON_LEVEL_LACKS}\n{run.path}", fontsize=12)
    steps = [a.n for a in run.actions]
    _draw_buttons(ax_buttons, run)
    _draw_receipts(ax_orders, run, steps, 1.0, run.actions)
    _draw_atoms(ax_atoms, run, steps)
    for start, _, _ in episodes:
        for ax in (ax_buttons, ax_orders, ax_atoms):
            ax.axvline(start, color="#000000", linewidth=0.8, alpha=0.5)
    ax_atoms.set_xlabel("step (over the record; a black line: an episode starts)")
    for ax in (ax_buttons, ax_orders):
        ax.tick_params(labelbottom=False)
    _draw_returns(ax_returns, episodes)
    return _save(fig, out)


def _draw_buttons(ax, run: RecordedRun) -> None:
    ax.set_title("the contract buttons at each step: sent as asked, removed by the orders, added by the mask")
    used = [b for b in BUTTON_NAMES if any(b in a.buttons.pressed or b in a.sent_as for a in run.actions)]
    rows = {b: i for i, b in enumerate(used)}
    kinds = {"sent as asked": ("#2ca02c", []), "removed by the orders": ("#d62728", []),
             "added by the mask": ("#1f77b4", [])}
    for a in run.actions:
        for b in a.buttons.pressed:
            kinds["sent as asked" if b in a.sent_as else "removed by the orders"][1].append((a.n, rows[b]))
        for b in a.sent_as:
            if b not in a.buttons.pressed:
                kinds["added by the mask"][1].append((a.n, rows[b]))
    for label, (colour, points) in kinds.items():
        if points:
            ax.scatter([x for x, _ in points], [y for _, y in points], marker="|", s=60, color=colour,
                       label=f"{label} ({len(points)})")
    if used:
        ax.set_yticks(range(len(used)), used)
        ax.set_ylim(len(used) - 0.5, -1.5)
        ax.legend(loc="upper right", fontsize=8, ncol=3)
    else:
        ax.text(0.5, 0.5, "the policy asked for no button", ha="center", va="center", transform=ax.transAxes)
    ax.grid(True, axis="x", alpha=0.3)


def _draw_atoms(ax, run: RecordedRun, steps: Sequence[int]) -> None:
    ax.set_title("the atoms the spec read at each step")
    for row, name in enumerate(BOOLEAN_ATOMS):
        for on, start, width in _spans([bool(getattr(a.atoms, name)) for a in run.actions], steps, 1.0):
            if on:
                ax.broken_barh([(start, width)], (row - 0.35, 0.7), color="#17becf")
    ax.set_yticks(range(len(BOOLEAN_ATOMS)), BOOLEAN_ATOMS)
    ax.set_ylim(len(BOOLEAN_ATOMS) - 0.5, -0.5)
    ax.grid(True, axis="x", alpha=0.3)
    _limits(ax, steps, 1.0)


def _draw_returns(ax, episodes: Sequence[tuple[int, int | None, float | None]]) -> None:
    ax.set_title("each episode's return (the environment's own reward)")
    ended = [(i, e) for i, e in enumerate(episodes, start=1) if e[2] is not None]
    if ended:
        ax.bar([i for i, _ in ended], [e[2] for _, e in ended], color="#1f77b4")
        ax.set_xticks([i for i, _ in ended], [f"{i}" + (f" (seed {e[1]})" if e[1] is not None else "") for i, e in ended],
                      fontsize=8)
        ax.axhline(0, color="#000000", linewidth=0.8)
    else:
        ax.text(0.5, 0.5, "no episode ended in this record", ha="center", va="center", transform=ax.transAxes)
    ax.set_xlabel("episode")
    ax.grid(True, axis="y", alpha=0.3)


def _spans(values: Sequence[Any], times: Sequence[float], step: float) -> list[tuple[Any, float, float]]:
    """Runs of equal values as (value, start, width) in game time; each decision lasts `step` seconds."""
    out: list[list] = []
    for value, t in zip(values, times):
        if out and out[-1][0] == value:
            out[-1][2] = t + step - out[-1][1]
        else:
            out.append([value, t, step])
    return [tuple(x) for x in out]


def _draw_map(ax, run: RecordedRun) -> None:
    units = run.units
    unit = units.length_unit
    lines = run.decisions
    ax.set_title("the route walked, coloured by the goal executed; hits taken")
    ax.set_xlabel(f"x, east ({unit})")
    ax.set_ylabel(f"y, north ({unit})")
    ax.set_aspect("equal", adjustable="datalim")
    ax.grid(True, alpha=0.3)
    if not lines:
        ax.text(0.5, 0.5, "no decisions in this record", ha="center", va="center", transform=ax.transAxes)
        return
    from matplotlib.collections import LineCollection

    xs = [d.pose.x for d in lines]
    ys = [d.pose.y for d in lines]
    segments = [((xs[i], ys[i]), (xs[i + 1], ys[i + 1])) for i in range(len(lines) - 1)]
    colours = [GOAL_COLOURS.get(lines[i].goal, "#333333") for i in range(len(lines) - 1)]
    ax.add_collection(LineCollection(segments, colors=colours, linewidths=2.5))
    ax.plot(xs, ys, linestyle="none")  # for the limits
    ax.plot(xs[0], ys[0], marker="o", markersize=11, color="black", linestyle="none", label="start")
    ax.plot(xs[-1], ys[-1], marker="s", markersize=11, color="black", markerfacecolor="white", linestyle="none",
            label="end")
    used = [g for g in GOAL_ORDER if any(d.goal == g for d in lines[:-1])]
    for g in used:
        ax.plot([], [], color=GOAL_COLOURS[g], linewidth=3, label=g)
    hits = [d for d in lines if d.damage]
    sources = sorted({str(d.damage.get("source", "unattributed")) for d in hits})
    markers = "XPD*^v<>"
    for k, source in enumerate(sources):
        mine = [d for d in hits if str(d.damage.get("source", "unattributed")) == source]
        amount = sum(float(d.damage.get("amount", 0) or 0) for d in mine)
        ax.scatter([d.pose.x for d in mine], [d.pose.y for d in mine], s=[40 + 6 * float(d.damage.get("amount", 0) or 0)
                                                                          for d in mine],
                   marker=markers[k % len(markers)], color="#d62728", edgecolors="black", linewidths=0.6, zorder=5,
                   label=f"hit by {source} ({len(mine)}×, {amount:.0f} points)")
    ax.legend(loc="best", fontsize=9, framealpha=0.85)


def _draw_goals(ax, run: RecordedRun, times: Sequence[float]) -> None:
    step = run.units.seconds_per_decision
    ax.set_title("goal executed at each decision")
    rows = {g: i for i, g in enumerate(GOAL_ORDER)}
    for goal, start, width in _spans([d.goal for d in run.decisions], times, step):
        ax.broken_barh([(start, width)], (rows[goal] - 0.4, 0.8), color=GOAL_COLOURS[goal])
    ax.set_yticks(range(len(GOAL_ORDER)), GOAL_ORDER)
    ax.set_ylim(len(GOAL_ORDER) - 0.5, -0.5)
    ax.grid(True, axis="x", alpha=0.3)
    _limits(ax, times, step)


def _draw_receipts(ax, run: RecordedRun, times: Sequence[float], step: float, lines: Sequence[Any]) -> None:
    """The receipts of `lines` (decisions, or a wrapper's steps) at `times`, each lasting `step`."""
    ax.set_title("orders: when each was in force, refused or cancelled; what the operator said")
    orders: list[str] = []
    for d in lines:
        for r in d.receipts:
            if r.order not in orders:
                orders.append(r.order)
    for row, order in enumerate(orders):
        states = []
        for d in lines:
            states.append(next(((r.status, r.reason) for r in d.receipts if r.order == order), None))
        for state, start, width in _spans(states, times, step):
            if state is not None:
                status, reason = state
                ax.broken_barh([(start, width)], (row - 0.35, 0.7), color=STATUS_COLOURS.get(status, "#333333"))
                if reason:  # why it was not in force, written on its span
                    ax.text(start, row, f" {_short(reason, 70)}", va="center", ha="left", fontsize=8, clip_on=True)
    at = {d.n: t for d, t in zip(lines, times)}
    # Phrases taken before the first decision (step) are the standing orders above; the ones marked
    # here were spoken during the run.
    first = lines[0].n if lines else 0
    spoken = [(at.get(k.n, times[-1] if times else 0.0), k) for k in run.intakes if k.n > first]
    top = len(orders)
    for t, k in spoken:
        colour = {"accepted": "#2ca02c", "refused": "#ff7f0e"}.get(k.verdict, "#7f7f7f")
        ax.plot(t, top, marker="v", markersize=9, color=colour, linestyle="none")
        ax.annotate(f"`{_short(k.text, 24)}` {k.verdict}", (t, top), xytext=(4, -3), textcoords="offset points",
                    fontsize=8, va="top")
    labels = [_short(o) for o in orders] + (["operator spoke"] if spoken else [])
    ax.set_yticks(range(len(labels)), labels)
    ax.set_ylim(max(len(labels), 1) - 0.5, -1.5)  # a free band at the top for the legend
    from matplotlib.patches import Patch

    if not orders and not spoken:
        ax.text(0.5, 0.5, "no orders were given", ha="center", va="center", transform=ax.transAxes)
    else:
        ax.legend(handles=[Patch(color=c, label=s) for s, c in STATUS_COLOURS.items()], loc="upper right", fontsize=8, ncol=3)
    ax.grid(True, axis="x", alpha=0.3)
    _limits(ax, times, step)


def _draw_vitals(ax, run: RecordedRun, times: Sequence[float]) -> None:
    ax.set_title("health and armour")
    ax.plot(times, [d.vitals.health for d in run.decisions], color="#d62728", label="health", drawstyle="steps-post")
    armour = [d.vitals.armour for d in run.decisions]
    if any(a is not None for a in armour):
        ax.plot(times, [float("nan") if a is None else a for a in armour], color="#1f77b4", label="armour", drawstyle="steps-post")
    hits = [(t, float(d.damage.get("amount", 0) or 0)) for d, t in zip(run.decisions, times) if d.damage]
    if hits:
        ax.vlines([t for t, _ in hits], 0, [a for _, a in hits], color="#000000", linewidth=1.5, label="hit (points)")
    ax.set_ylabel("points")
    ax.set_ylim(bottom=0)
    ax.legend(loc="lower left", fontsize=9)
    ax.grid(True, alpha=0.3)


def _draw_ammo(ax, run: RecordedRun, times: Sequence[float]) -> None:
    ax.set_title("ammunition by weapon")
    weapons: list[str] = []
    for d in run.decisions:
        for w, a in (d.facts.get("ammo") or {}).items():
            if isinstance(a, (int, float)) and not isinstance(a, bool) and w not in weapons:
                weapons.append(w)
    for w in weapons:
        values = []
        for d in run.decisions:
            a = (d.facts.get("ammo") or {}).get(w)
            values.append(float(a) if isinstance(a, (int, float)) and not isinstance(a, bool) else float("nan"))
        ax.plot(times, values, label=w, drawstyle="steps-post")
    ax.set_ylabel("rounds")
    ax.set_ylim(bottom=0)
    if weapons:
        ax.legend(loc="best", fontsize=9, ncol=min(4, len(weapons)))
    else:
        ax.text(0.5, 0.5, "the record counts no ammunition", ha="center", va="center", transform=ax.transAxes)
    ax.grid(True, alpha=0.3)


def _limits(ax, times: Sequence[float], step: float) -> None:
    if times:
        ax.set_xlim(0, times[-1] + step)


def _short(text: str, width: int = 34) -> str:
    return text if len(text) <= width else text[: width - 1] + "…"


# --- a bench -----------------------------------------------------------------------------------------


def read_bench(folder: Path) -> dict:
    """The bench.json a `vdsg bench` left in `folder`; one-line errors for anything else."""
    path = Path(folder) / "bench.json"
    try:
        report = json.loads(path.read_text(encoding="utf-8"))
    except FileNotFoundError:
        raise VdsgError(f"`{folder}` holds no bench.json; is it a folder `vdsg bench` wrote?") from None
    except OSError as exc:
        raise VdsgError(f"cannot read `{path}`: {exc.strerror or exc}") from None
    except ValueError:
        raise VdsgError(f"`{path}` is not JSON") from None
    if not isinstance(report, dict) or not isinstance(report.get("rows"), list) \
            or not all(isinstance(r, dict) and "seed" in r and "outcome" in r for r in report["rows"]):
        raise VdsgError(f"`{path}` is not a bench report (no rows with a seed and an outcome)")
    return report


def _cause(row: dict) -> str:
    death = row.get("death")
    if not isinstance(death, dict):
        return ""
    goal = death.get("goal")
    return f"{death.get('source', 'unattributed')}" + (f" during {goal}" if goal else "")


def bench_page(report: dict, folder: Path, out: Path) -> Path:
    """Draw one bench's page into `out`."""
    plt = _pyplot()
    rows = report["rows"]
    maps = [m for m in dict.fromkeys(r.get("map") for r in rows) if m is not None]
    several = len(maps) > 1
    fig = plt.figure(figsize=PAGE_INCHES, layout="constrained")
    grid = fig.add_gridspec(2, 2, height_ratios=(1.2, 1.0))
    ax_time = fig.add_subplot(grid[0, :])
    ax_outcome = fig.add_subplot(grid[1, 0])
    ax_death = fig.add_subplot(grid[1, 1])
    config = report.get("config") or {}
    counts = Counter(r["outcome"] for r in rows)
    said = ", ".join(f"{n} {o}" for o, n in counts.most_common())
    named = [str(m) for m in (report.get("maps") or maps) if m is not None]
    fig.suptitle(f"bench of {len(rows)} episodes · {config.get('engine', '?')} · "
                 f"{('maps ' if several else 'map ') + ', '.join(named) if named else 'the default map'} · "
                 f"actor {config.get('actor', '?')} — {said}\n{folder}", fontsize=13)

    labels = [(f"{r.get('map')} " if several else "") + f"seed {r['seed']}" for r in rows]
    times = [r.get("game_time_s") or 0.0 for r in rows]
    colours = [OUTCOME_COLOURS.get(r["outcome"], "#333333") for r in rows]
    ax_time.bar(range(len(rows)), times, color=colours)
    for i, r in enumerate(rows):
        cause = _cause(r)
        if cause:
            ax_time.text(i, times[i], cause, rotation=90, ha="center", va="bottom", fontsize=8)
    ax_time.set_xticks(range(len(rows)), labels, rotation=60 if len(rows) > 12 else 0, ha="right" if len(rows) > 12 else "center",
                       fontsize=8 if len(rows) > 24 else 10)
    ax_time.set_ylabel("game time (s)")
    ax_time.set_title("each episode: its game time, coloured by outcome (the cause of death above each death)")
    top = max(times) if times else 1.0
    ax_time.set_ylim(0, top * 1.45 + 1)
    from matplotlib.patches import Patch

    ax_time.legend(handles=[Patch(color=OUTCOME_COLOURS.get(o, "#333333"), label=f"{o} ({n})") for o, n in counts.most_common()],
                   loc="upper right", fontsize=9)
    ax_time.grid(True, axis="y", alpha=0.3)

    groups = maps if several else [None]
    outcomes = [o for o in OUTCOME_COLOURS if o in counts] + [o for o in counts if o not in OUTCOME_COLOURS]
    left = [0] * len(groups)
    for outcome in outcomes:
        values = [sum(1 for r in rows if r["outcome"] == outcome and (g is None or r.get("map") == g)) for g in groups]
        ax_outcome.barh(range(len(groups)), values, left=left, height=0.5, color=OUTCOME_COLOURS.get(outcome, "#333333"), label=outcome)
        left = [a + b for a, b in zip(left, values)]
    ax_outcome.set_yticks(range(len(groups)), [str(g) for g in groups] if several else ["all episodes"])
    ax_outcome.invert_yaxis()
    ax_outcome.set_xlabel("episodes")
    ax_outcome.xaxis.get_major_locator().set_params(integer=True)
    ax_outcome.set_title("outcomes per map" if several else "outcomes")
    ax_outcome.legend(loc="lower right", fontsize=9)
    ax_outcome.grid(True, axis="x", alpha=0.3)

    causes = Counter(_cause(r) for r in rows if _cause(r))
    if causes:
        names = [c for c, _ in causes.most_common()]
        ax_death.barh(range(len(names)), [causes[c] for c in names], color="#d62728")
        ax_death.set_yticks(range(len(names)), [_short(c, 40) for c in names])
        ax_death.invert_yaxis()
        ax_death.set_xlabel("deaths")
        ax_death.xaxis.get_major_locator().set_params(integer=True)
    else:
        ax_death.text(0.5, 0.5, "no episode died", ha="center", va="center", transform=ax_death.transAxes)
        ax_death.set_xticks([])
        ax_death.set_yticks([])
    ax_death.set_title("causes of death: the last hit's source and the goal at the time")
    ax_death.grid(True, axis="x", alpha=0.3)
    return _save(fig, out)


def report_record(record: Path, out: Path | None = None) -> Path:
    run = read_record(record)
    page = steps_page if run.button_level else run_page
    return page(run, Path(out) if out else Path(record).with_suffix(".png"))


def report_bench(folder: Path, out: Path | None = None) -> Path:
    report = read_bench(folder)
    return bench_page(report, Path(folder), Path(out) if out else Path(folder) / "bench.png")
