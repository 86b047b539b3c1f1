"""The evidence memory and the actor that consults it: the rule policy as the prior, overridden
only where the pilot's own past episodes say, with enough evidence, that another goal pays more.

The memory (`EvidenceMemory`) keeps, per situation signature and goal, what followed when the
pilot pursued that goal there: how many encounters, their mean return-to-go and its spread, and how
many ended in the pilot's death. It learns from records (`learn_from_record`), one encounter at a
time — an encounter is a contiguous run of decisions in one signature with one goal — never one
frame at a time, so a long fight counts once, not once per decision. It is a JSON file with a
version field (docs/memory.md describes it).

The actor (`MemoryActor`) asks the rule actor first and keeps its proposal unless, among the goals
the contract permits now, one has at least `min_encounters` encounters here, the rules' own choice
has as many, and the other's mean return beats the rules' by the margin (and by `z` standard
errors of the difference) without failing more often. Then it lifts that goal above every other
score and says why in the reason ("memory: ATTACK here returned +4.1 over 23 encounters; the rules
chose SEARCH (-2.0 over 19)"). The scores still go through spec.select over the permitted domain,
so an order binds the memory exactly as it binds the rules (Proposition 2).

Signatures are a small discretisation of what the record holds for every decision: the four
boolean atoms, the weapon in hand, a health band (fractions of the engine's full health) and the
distance band of the nearest enemy in view (metres, through the engine's units_per_metre). The
live signature is computed from the same JSON the referee writes (atoms and facts), so what is
learned from a record and what is looked up in play are the same function of the same fields.
"""

from __future__ import annotations

import json
import math
import os
import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Mapping

from vdsg.actors.base import Proposal
from vdsg.actors.rules import RuleActor
from vdsg.atoms_from_facts import atoms_from_facts
from vdsg.engines.base import Units
from vdsg.errors import MemoryFileError, RecordError
from vdsg.facts import Facts
from vdsg.record import line_hash
from vdsg.spec import BOOL, GOALS, PRIORITY, Goal, select

FORMAT = "vdsg-memory"
VERSION = 1

# How a return is counted, by what the record holds (the first that every decision line has wins).
RETURN_REWARD = "scenario reward"  # each decision line's `reward`: reward since the previous line
RETURN_DEALT_MINUS_TAKEN = "damage dealt minus damage taken"  # `damage_dealt` (cumulative) on every line
RETURN_MINUS_TAKEN = "minus damage taken"  # facts.damage_taken, always present
RETURN_KINDS = (RETURN_REWARD, RETURN_DEALT_MINUS_TAKEN, RETURN_MINUS_TAKEN)

DIED = "died"  # the summary's outcome for a death (vdsg.engines.base.Outcome.DIED)


@dataclass(frozen=True)
class Bands:
    """The cuts of the signature: health as fractions of full health, enemy distance in metres."""

    health_fractions: tuple[float, ...] = (1.0 / 3.0, 2.0 / 3.0)
    enemy_metres: tuple[float, ...] = (3.0, 10.0)

    def to_json(self) -> dict:
        return {"health_fractions": list(self.health_fractions), "enemy_metres": list(self.enemy_metres)}


HEALTH_BAND_NAMES = ("low", "mid", "high")
ENEMY_BAND_NAMES = ("near", "mid", "far")


@dataclass(frozen=True)
class Scale:
    """What the signature needs from an engine's Units."""

    full_health: float
    units_per_metre: float
    tics_per_second: float

    @staticmethod
    def of(units: Units | Mapping[str, Any]) -> "Scale":
        get = units.get if isinstance(units, Mapping) else lambda k: getattr(units, k)
        try:
            return Scale(float(get("full_health")), float(get("units_per_metre")), float(get("tics_per_second")))
        except (TypeError, ValueError, KeyError, AttributeError):
            raise MemoryFileError("the units lack full_health, units_per_metre or tics_per_second") from None

    def to_json(self) -> dict:
        return {"full_health": self.full_health, "units_per_metre": self.units_per_metre,
                "tics_per_second": self.tics_per_second}

    def agrees(self, other: "Scale") -> bool:
        return all(math.isclose(a, b, rel_tol=1e-9) for a, b in
                   zip(vars(self).values(), vars(other).values()))


def signature(atoms: Mapping[str, Any], facts: Mapping[str, Any], scale: Scale, bands: Bands = Bands()) -> str:
    """The situation signature of one decision, from its record fields `atoms` and `facts`.

    For example `enemy=yes health_pickup=no resupply=no behind=yes hand=pistol hp=mid foe=near`.
    """
    def yes(name: str) -> str:
        return "yes" if atoms.get(name) else "no"

    health = float(facts.get("health") or 0.0)
    hp = HEALTH_BAND_NAMES[_band(health / scale.full_health, bands.health_fractions)]
    seen = [float(e["distance"]) for e in facts.get("enemies_in_view") or ()]
    foe = "none" if not seen else ENEMY_BAND_NAMES[_band(min(seen) / scale.units_per_metre, bands.enemy_metres)]
    return (f"enemy={yes('enemy_in_view')} health_pickup={yes('health_in_view')} "
            f"resupply={yes('resupply_on_radar')} behind={yes('ground_behind')} "
            f"hand={atoms.get('in_hand', 'none')} hp={hp} foe={foe}")


def _band(value: float, cuts: tuple[float, ...]) -> int:
    return sum(1 for cut in cuts if value >= cut)


@dataclass
class Evidence:
    """What followed one goal in one signature, over its encounters."""

    encounters: int = 0
    return_sum: float = 0.0
    return_squares: float = 0.0
    failures: int = 0

    @property
    def mean(self) -> float:
        return self.return_sum / self.encounters if self.encounters else 0.0

    @property
    def variance(self) -> float:
        if self.encounters < 2:
            return 0.0
        return max(0.0, (self.return_squares - self.encounters * self.mean ** 2) / (self.encounters - 1))

    @property
    def standard_error(self) -> float:
        return math.sqrt(self.variance / self.encounters) if self.encounters else math.inf

    @property
    def failure_rate(self) -> float:
        return self.failures / self.encounters if self.encounters else 0.0

    def add(self, ret: float, failed: bool) -> None:
        self.encounters += 1
        self.return_sum += ret
        self.return_squares += ret * ret
        self.failures += int(failed)


@dataclass(frozen=True)
class Encounter:
    """A contiguous run of decisions in one signature with one goal, and what followed it."""

    situation: str
    goal: Goal
    first: int  # decision number n of its first decision
    decisions: int
    ret: float
    failed: bool


@dataclass(frozen=True)
class Learned:
    """What one learn_from_record call took in (nothing, with `already`, for a record seen before)."""

    episodes: int
    decisions: int
    encounters: int
    already: bool = False


@dataclass
class EvidenceMemory:
    """Evidence per (situation signature, goal), learned from records and kept in a JSON file."""

    horizon_s: float = 10.0  # an encounter's return counts the rewards of this much game time from its start
    bands: Bands = Bands()
    scale: Scale | None = None  # the engine's units, fixed by the first record learned
    return_kind: str | None = None  # how returns are counted, fixed by the first record learned
    evidence: dict[tuple[str, Goal], Evidence] = field(default_factory=dict)
    learned: list[dict] = field(default_factory=list)

    # --- reading the evidence --------------------------------------------------------------------

    def get(self, situation: str, goal: Goal) -> Evidence:
        return self.evidence.get((situation, Goal(goal)), Evidence())

    def situations(self) -> set[str]:
        return {s for s, _ in self.evidence}

    # --- learning --------------------------------------------------------------------------------

    def learn_from_record(self, path: str | os.PathLike) -> Learned:
        """Take in every episode of a record; a record already learned (by its head) adds nothing."""
        path = Path(path)
        lines = _read_record(path)
        head = line_hash(lines[-1][1])
        if any(entry.get("head") == head for entry in self.learned):
            return Learned(0, 0, 0, already=True)
        episodes = _episodes(lines, path)
        if not episodes:
            raise RecordError(f"`{path}` holds no episode (no header line)")
        # Everything is checked and split before anything is added, so a record refused half-way
        # leaves the memory as it was.
        scale, kind = self.scale, self.return_kind
        found: list[Encounter] = []
        decisions = 0
        for header, decision_lines, summary in episodes:
            try:
                episode_scale = Scale.of(header.get("units") or {})
            except MemoryFileError:
                raise RecordError(f"`{path}` has a header without the engine's units") from None
            if scale is None:
                scale = episode_scale
            elif not scale.agrees(episode_scale):
                raise MemoryFileError(f"`{path}` was played with other units than this memory holds "
                                      f"({episode_scale.to_json()} against {scale.to_json()})")
            episode_kind = _return_kind(decision_lines)
            if kind is None:
                kind = episode_kind
            elif episode_kind != kind:
                raise MemoryFileError(f"`{path}` gives its return as {episode_kind}; this memory counts {kind}")
            try:
                found += encounters_of(decision_lines, summary, scale, self.bands, self.horizon_s, kind)
            except RecordError as exc:
                raise RecordError(f"`{path}` {exc}") from None
            decisions += len(decision_lines)
        self.scale, self.return_kind = scale, kind
        for enc in found:
            self.evidence.setdefault((enc.situation, enc.goal), Evidence()).add(enc.ret, enc.failed)
        encounters = len(found)
        self.learned.append({"record": str(path), "head": head, "decisions": decisions, "encounters": encounters})
        return Learned(len(episodes), decisions, encounters)

    # --- the file --------------------------------------------------------------------------------

    def to_json(self) -> dict:
        return {
            "format": FORMAT,
            "version": VERSION,
            "horizon_s": self.horizon_s,
            "bands": self.bands.to_json(),
            "units": None if self.scale is None else self.scale.to_json(),
            "return": self.return_kind,
            "learned": list(self.learned),
            "evidence": [
                {"situation": s, "goal": g.name, "encounters": e.encounters, "return_sum": e.return_sum,
                 "return_squares": e.return_squares, "failures": e.failures}
                for (s, g), e in sorted(self.evidence.items(), key=lambda kv: (kv[0][0], kv[0][1]))
            ],
        }

    def save(self, path: str | os.PathLike) -> None:
        """Write the memory (a temporary file renamed into place, so a crash leaves the old one)."""
        path = Path(path)
        data = json.dumps(self.to_json(), indent=1, allow_nan=False)
        try:
            path.parent.mkdir(parents=True, exist_ok=True)
            fd, tmp = tempfile.mkstemp(prefix=path.name + ".", suffix=".tmp", dir=path.parent)
            with os.fdopen(fd, "w", encoding="utf-8") as out:
                out.write(data + "\n")
            os.replace(tmp, path)
        except OSError as exc:
            raise MemoryFileError(f"cannot write the memory `{path}`: {exc.strerror or exc}") from None

    @classmethod
    def load(cls, path: str | os.PathLike) -> "EvidenceMemory":
        """Read a memory file; MemoryFileError (one line) when it is missing, corrupt or of another version."""
        path = Path(path)
        try:
            text = path.read_text(encoding="utf-8")
        except FileNotFoundError:
            raise MemoryFileError(f"memory file `{path}` does not exist") from None
        except (OSError, UnicodeDecodeError) as exc:
            raise MemoryFileError(f"cannot read the memory `{path}`: {getattr(exc, 'strerror', None) or exc}") from None
        try:
            data = json.loads(text)
        except json.JSONDecodeError as exc:
            raise MemoryFileError(f"memory file `{path}` is not json (line {exc.lineno}, column {exc.colno})") from None
        try:
            return cls.from_json(data)
        except MemoryFileError as exc:
            raise MemoryFileError(f"memory file `{path}` {exc}") from None

    @classmethod
    def from_json(cls, data: Any) -> "EvidenceMemory":
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise MemoryFileError(f"is not a {FORMAT} file")
        if data.get("version") != VERSION:
            raise MemoryFileError(f"has version `{data.get('version')}`; this vdsg reads version {VERSION}")
        try:
            horizon = _positive(data["horizon_s"], "horizon_s")
            bands = Bands(tuple(_number(x, "bands") for x in data["bands"]["health_fractions"]),
                          tuple(_number(x, "bands") for x in data["bands"]["enemy_metres"]))
            units = data["units"]
            scale = None if units is None else Scale.of(units)
            kind = data["return"]
            if kind is not None and kind not in RETURN_KINDS:
                raise MemoryFileError(f"counts returns as `{kind}`, which this vdsg does not know")
            learned = data["learned"]
            if not isinstance(learned, list) or not all(isinstance(x, dict) for x in learned):
                raise MemoryFileError("has a `learned` list that is not a list of objects")
            evidence: dict[tuple[str, Goal], Evidence] = {}
            for i, row in enumerate(data["evidence"]):
                goal = row["goal"]
                if goal not in Goal.__members__:
                    raise MemoryFileError(f"names an unknown goal `{goal}` in evidence row {i}")
                n, k = row["encounters"], row["failures"]
                if not (_is_count(n) and _is_count(k)) or k > n or n == 0:
                    raise MemoryFileError(f"has impossible counts in evidence row {i}")
                if not isinstance(row["situation"], str):
                    raise MemoryFileError(f"has a situation that is not text in evidence row {i}")
                key = (row["situation"], Goal[goal])
                if key in evidence:
                    raise MemoryFileError(f"holds evidence row {i} twice")
                evidence[key] = Evidence(n, _number(row["return_sum"], "return_sum"),
                                         _number(row["return_squares"], "return_squares"), k)
        except (KeyError, TypeError) as exc:
            raise MemoryFileError(f"lacks the field {exc}") from None
        return cls(horizon, bands, scale, kind, evidence, list(learned))


def _number(x: Any, name: str) -> float:
    if isinstance(x, bool) or not isinstance(x, (int, float)) or not math.isfinite(x):
        raise MemoryFileError(f"has a `{name}` that is not a finite number")
    return float(x)


def _positive(x: Any, name: str) -> float:
    value = _number(x, name)
    if value <= 0:
        raise MemoryFileError(f"has a `{name}` that is not positive")
    return value


def _is_count(x: Any) -> bool:
    return isinstance(x, int) and not isinstance(x, bool) and x >= 0


# ----- records -> encounters ----------------------------------------------------------------------


def _read_record(path: Path) -> list[tuple[dict, bytes]]:
    try:
        raw = path.read_bytes()
    except FileNotFoundError:
        raise RecordError(f"record `{path}` does not exist") from None
    except OSError as exc:
        raise RecordError(f"cannot read `{path}`: {exc.strerror or exc}") from None
    out = []
    for number, line in enumerate(raw.split(b"\n"), start=1):
        if not line:
            continue
        try:
            body = json.loads(line)
        except (json.JSONDecodeError, UnicodeDecodeError):
            raise RecordError(f"`{path}` line {number} is not json") from None
        if not isinstance(body, dict):
            raise RecordError(f"`{path}` line {number} is not a json object")
        out.append((body, line))
    if not out:
        raise RecordError(f"`{path}` is empty")
    return out


def _episodes(lines: list[tuple[dict, bytes]], path: Path) -> list[tuple[dict, list[dict], dict | None]]:
    """(header, decision lines, summary or None) per episode, in order."""
    episodes: list[tuple[dict, list[dict], dict | None]] = []
    for body, _ in lines:
        kind = body.get("type")
        if kind == "header":
            episodes.append((body, [], None))
        elif not episodes:
            raise RecordError(f"`{path}` does not start with a header line")
        elif kind == "decision":
            episodes[-1][1].append(body)
        elif kind == "summary":
            header, decisions, _ = episodes[-1]
            episodes[-1] = (header, decisions, body)
    return episodes


def _return_kind(decisions: list[dict]) -> str:
    if decisions and all(_finite(d.get("reward")) for d in decisions):
        return RETURN_REWARD
    if decisions and all(_finite(d.get("damage_dealt")) for d in decisions):
        return RETURN_DEALT_MINUS_TAKEN
    return RETURN_MINUS_TAKEN


def _finite(x: Any) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool) and math.isfinite(x)


def step_rewards(decisions: list[dict], summary: dict | None, kind: str) -> list[float]:
    """The reward that followed each decision: what the next line (the summary, for the last one)
    reports as happened since it. Damage taken is `facts.damage_taken`; the summary's totals give
    the last step (total minus what the lines already counted)."""
    taken = [float((d.get("facts") or {}).get("damage_taken") or 0.0) for d in decisions]
    out = []
    for i in range(len(decisions)):
        last = i + 1 == len(decisions)
        if kind == RETURN_REWARD:
            if not last:
                out.append(float(decisions[i + 1]["reward"]))
            else:
                total = (summary or {}).get("return")
                counted = sum(float(d["reward"]) for d in decisions)
                out.append(float(total) - counted if _finite(total) else 0.0)
            continue
        if not last:
            loss = taken[i + 1]
        else:
            total = (summary or {}).get("damage_taken")
            loss = max(0.0, float(total) - sum(taken)) if _finite(total) else 0.0
        gain = 0.0
        if kind == RETURN_DEALT_MINUS_TAKEN:
            after = decisions[i + 1]["damage_dealt"] if not last else (summary or {}).get("damage_dealt")
            gain = float(after) - float(decisions[i]["damage_dealt"]) if _finite(after) else 0.0
        out.append(gain - loss)
    return out


def encounters_of(decisions: list[dict], summary: dict | None, scale: Scale, bands: Bands,
                  horizon_s: float, kind: str) -> list[Encounter]:
    """Split one episode's decision lines into encounters and give each its return and failure."""
    if not decisions:
        return []
    rewards = step_rewards(decisions, summary, kind)
    tics = [int(d.get("tic", 0)) for d in decisions]
    situations = [signature(d.get("atoms") or {}, d.get("facts") or {}, scale, bands) for d in decisions]
    goals = []
    for d in decisions:
        try:
            goals.append(Goal[d["goal"]])
        except KeyError:
            raise RecordError(f"decision {d.get('n')} names an unknown goal `{d.get('goal')}`") from None
    horizon = horizon_s * scale.tics_per_second
    died = (summary or {}).get("outcome") == DIED
    end_tic = tics[-1] + (tics[-1] - tics[-2] if len(tics) > 1 else 0)
    out: list[Encounter] = []
    start = 0
    for i in range(1, len(decisions) + 1):
        if i < len(decisions) and (situations[i], goals[i]) == (situations[start], goals[start]):
            continue
        t0 = tics[start]
        ret = sum(r for r, t in zip(rewards[start:], tics[start:]) if t < t0 + horizon)
        failed = died and end_tic <= t0 + horizon
        out.append(Encounter(situations[start], goals[start], int(decisions[start].get("n", start)),
                             i - start, ret, failed))
        start = i
    return out


# ----- the actor ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class MemoryThresholds:
    """When the evidence may overrule the rules."""

    min_encounters: int = 10  # both the alternative and the rules' choice, in this signature
    damage_margin: float = 0.05  # of full health: the least gain worth a change, for damage returns
    reward_margin: float = 1.0  # in the scenario's reward: the same, for scenario returns
    z: float = 2.0  # and the gain must exceed this many standard errors of the difference


OVERRIDE_LIFT = 1.0  # above the highest score the rules gave


class MemoryActor:
    """The rule actor, overruled by the evidence memory where it says another permitted goal pays."""

    name = "memory"

    def __init__(self, units: Units, memory: EvidenceMemory, thresholds: MemoryThresholds = MemoryThresholds(),
                 rules: RuleActor | None = None) -> None:
        self.units = units
        self.memory = memory
        self.t = thresholds
        self.scale = Scale.of(units)
        if memory.scale is not None and not memory.scale.agrees(self.scale):
            raise MemoryFileError(f"the memory was learned with other units ({memory.scale.to_json()}) "
                                  f"than this engine declares ({self.scale.to_json()})")
        self.rules = rules or RuleActor(units)
        self.overrides = 0

    def reset(self, seed: int) -> None:
        self.rules.reset(seed)

    def margin(self) -> float:
        if self.memory.return_kind == RETURN_REWARD:
            return self.t.reward_margin
        return self.t.damage_margin * self.scale.full_health

    def propose(self, facts: Facts, domain: frozenset[Goal]) -> Proposal:
        prior = self.rules.propose(facts, domain)
        if not self.memory.evidence:
            return prior
        mask = tuple(g in domain for g in GOALS)
        chosen = Goal(select(BOOL, mask, prior.scores))
        here = signature(atoms_from_facts(facts).to_json(), facts.to_json(), self.scale, self.memory.bands)
        reference = self.memory.get(here, chosen)
        if reference.encounters < self.t.min_encounters:
            return prior
        better = self._better(here, chosen, reference, domain)
        if better is None:
            return prior
        goal, evidence = better
        scores = list(prior.scores)
        scores[goal] = max(prior.scores) + OVERRIDE_LIFT
        reason = (f"memory: {goal.name} here returned {evidence.mean:+.1f} over {evidence.encounters} "
                  f"encounters ({evidence.failures} failed); the rules chose {chosen.name} "
                  f"({reference.mean:+.1f} over {reference.encounters}, {reference.failures} failed)")
        reasons = dict(prior.reasons)
        reasons[goal] = reason
        self.overrides += 1
        return Proposal(tuple(scores), reasons, prior.default_reason)

    def _better(self, here: str, chosen: Goal, reference: Evidence,
                domain: Iterable[Goal]) -> tuple[Goal, Evidence] | None:
        best: tuple[Goal, Evidence] | None = None
        margin = self.margin()
        for goal in PRIORITY:
            if goal == chosen or goal not in domain:
                continue
            ev = self.memory.get(here, goal)
            if ev.encounters < self.t.min_encounters:
                continue
            gain = ev.mean - reference.mean
            noise = self.t.z * math.sqrt(ev.standard_error ** 2 + reference.standard_error ** 2)
            if gain < margin or gain <= noise or ev.failure_rate > reference.failure_rate:
                continue
            if best is None or ev.mean > best[1].mean:
                best = (goal, ev)
        return best
