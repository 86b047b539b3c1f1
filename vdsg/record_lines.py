"""The record's lines, typed: what each line holds, written once and read once.

Every line of a record is one of the classes below, registered by its `type` (`LINE_TYPES`).
`to_json()` gives the object written (the writer adds the chain's `prev`); `from_json()` is strict:
a wrong type, a missing key or an unknown key raises `LineError` naming the field, as a dotted path
(`orders[1].kind`). The JSON Schema of the record (vdsg/record.schema.json, docs/record.md) is
generated from these same declarations (`record_schema()`), so the schema exists once.

Numbers JSON cannot hold: a score may be NaN or ±infinity, and spec.select treats each of them
differently (a NaN never displaces a member already found; -inf loses to every finite score). A
decision line writes `scores` as numbers with `null` where a score is not finite, and the value itself
in `scores_nonfinite` (`[{"index": 3, "value": "-inf"}]`, absent when every score is finite), so
duckdb and pandas type `scores` as a list of doubles and nothing is lost.
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field, fields
from importlib import resources
from typing import Any, Callable, ClassVar, Sequence

from vdsg.engines.base import Outcome
from vdsg.errors import RecordError
from vdsg.spec import GOALS, NO_GOAL, NO_WEAPON, WEAPONS, Atoms, Goal, Kind, Order, Status, weapon_name
from vdsg.spec.atoms import BOOLEAN_ATOMS
from vdsg.spec.buttons import BUTTONS, from_names, pressed_names
from vdsg.spec.mask import ButtonVector, MaskedCommand

FORMAT = "vdsg-record/3"  # what this vdsg writes: /2 plus the `end` line (docs/record.md, "Formats")
READABLE_FORMATS = ("vdsg-record/2", FORMAT)  # what it reads and audits
CHAIN_KEY = "prev"  # written by RecordWriter on every line: the SHA-256 of the line before


class LineError(RecordError):
    """A record line that does not match its type: names the field (a dotted path) and the problem."""

    def __init__(self, where: str | int | tuple = (), problem: str = "") -> None:
        # The path is built only when an error climbs out of a nested value (`within`), so reading a
        # well-formed line formats no path at all.
        self.path: tuple = where if isinstance(where, tuple) else (where,)
        self.problem = problem
        super().__init__(problem)

    def within(self, key: str | int) -> "LineError":
        return LineError((key, *self.path), self.problem)

    @property
    def field(self) -> str:
        out = ""
        for part in self.path:
            out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else part)
        return out

    def __str__(self) -> str:
        return f"`{self.field}` {self.problem}"


# --- codecs: one JSON kind each, its check, its encoding and its schema --------------------------


@dataclass(frozen=True)
class Codec:
    schema: dict
    read: Callable[[Any, str], Any]  # JSON value -> typed value; LineError on anything else
    write: Callable[[Any], Any] = lambda value: value  # typed value -> JSON value


def _is_int(v: Any) -> bool:
    return isinstance(v, int) and not isinstance(v, bool)


def _is_number(v: Any) -> bool:
    return isinstance(v, (int, float)) and not isinstance(v, bool)


def _expect(test: Callable[[Any], bool], what: str) -> Callable[[Any, str], Any]:
    def read(value: Any) -> Any:
        if not test(value):
            raise LineError((), f"is not {what} (got `{value!r}`)")
        return value
    return read


def _finite_number(value: Any) -> Any:
    if not _is_number(value) or (isinstance(value, float) and not math.isfinite(value)):
        raise LineError((), f"is not a finite number (got `{value!r}`)")
    return value


INTEGER = Codec({"type": "integer"}, _expect(_is_int, "an integer"))
NUMBER = Codec({"type": "number"}, _finite_number)
STRING = Codec({"type": "string"}, _expect(lambda v: isinstance(v, str), "a string"))
BOOLEAN = Codec({"type": "boolean"}, _expect(lambda v: isinstance(v, bool), "a boolean"))
OBJECT = Codec({"type": "object"}, _expect(lambda v: isinstance(v, dict), "a JSON object"))
ANY = Codec({}, lambda value: value)
SHA256 = Codec({"type": "string", "pattern": "^[0-9a-f]{64}$"},
               _expect(lambda v: isinstance(v, str) and len(v) == 64 and all(c in "0123456789abcdef" for c in v),
                       "a SHA-256 in hex"))


def nullable(inner: Codec) -> Codec:
    def read(value: Any) -> Any:
        return None if value is None else inner.read(value)
    return Codec({"anyOf": [inner.schema, {"type": "null"}]}, read,
                 lambda value: None if value is None else inner.write(value))


def one_of(values: Sequence[str]) -> Codec:
    allowed = tuple(values)
    return Codec({"enum": list(allowed)},
                 _expect(lambda v: isinstance(v, str) and v in allowed, "one of " + ", ".join(f"`{a}`" for a in allowed)))


def array(inner: Codec) -> Codec:
    def read(value: Any) -> tuple:
        if not isinstance(value, list):
            raise LineError((), f"is not a list (got `{value!r}`)")
        try:
            return tuple(map(inner.read, value))
        except LineError as exc:
            bad = next(i for i, item in enumerate(value) if not _reads(inner, item))
            raise exc.within(bad) from None
    return Codec({"type": "array", "items": inner.schema}, read, lambda value: [inner.write(v) for v in value])


def _reads(codec: Codec, value: Any) -> bool:
    try:
        codec.read(value)
    except LineError:
        return False
    return True


def mapping(inner: Codec) -> Codec:
    def read(value: Any) -> dict:
        if not isinstance(value, dict):
            raise LineError((), f"is not a JSON object (got `{value!r}`)")
        out = {}
        for k, v in value.items():
            try:
                out[k] = inner.read(v)
            except LineError as exc:
                raise exc.within(k) from None
        return out
    return Codec({"type": "object", "additionalProperties": inner.schema}, read,
                 lambda value: {k: inner.write(v) for k, v in value.items()})


def entry(cls: type["Entry"]) -> Codec:
    """A nested object whose keys are exactly an Entry class's fields."""
    return Codec({"$ref": f"#/$defs/{cls.__name__}"}, cls.from_json,
                 lambda value: value.to_json())


def json_field(codec: Codec, *, key: str | None = None, optional: bool = False, doc: str = "", **kw: Any) -> Any:
    """A dataclass field that is one JSON key. `optional`: absent (and not written) when None."""
    if optional:
        kw.setdefault("default", None)
    return field(metadata={"codec": codec, "key": key, "optional": optional, "doc": doc}, **kw)


# --- the generic object: fields in, fields out ----------------------------------------------------


class Entry:
    """A JSON object with a fixed set of keys, one per dataclass field (nested in lines, or a line)."""

    EXTRA_KEYS: ClassVar[tuple[str, ...]] = ()  # keys a subclass reads and writes itself

    @classmethod
    def _spec(cls) -> list[tuple[str, str, Codec, bool, str]]:
        spec = cls.__dict__.get("_spec_cache")
        if spec is None:
            spec = [(f.name, f.metadata.get("key") or f.name, f.metadata["codec"], f.metadata["optional"],
                     f.metadata["doc"]) for f in fields(cls) if "codec" in f.metadata]
            setattr(cls, "_spec_cache", spec)
        return spec

    @classmethod
    def _known_keys(cls) -> set[str]:
        return {key for _, key, _, _, _ in cls._spec()} | set(cls.EXTRA_KEYS)

    @classmethod
    def _read_fields(cls, data: Any, skip: Sequence[str] = ()) -> dict[str, Any]:
        if not isinstance(data, dict):
            raise LineError((), f"is not a JSON object (got `{data!r}`)")
        known = cls._known_keys() | set(skip)
        for key in data:
            if key not in known:
                raise LineError(key, f"is not a field of {cls._what()}")
        values: dict[str, Any] = {}
        for name, key, codec, optional, _ in cls._spec():
            if key not in data:
                if not optional:
                    raise LineError(key, f"is missing from {cls._what()}")
                values[name] = None
                continue
            try:
                values[name] = codec.read(data[key])
            except LineError as exc:
                raise exc.within(key) from None
        return values

    @classmethod
    def _what(cls) -> str:
        return f"a {cls.__name__}"

    @classmethod
    def from_json(cls, data: Any) -> Any:
        return cls(**cls._read_fields(data))

    def to_json(self) -> dict:
        out: dict[str, Any] = {}
        for name, key, codec, optional, _ in self._spec():
            value = getattr(self, name)
            if optional and value is None:
                continue
            out[key] = codec.write(value)
        return out

    @classmethod
    def json_schema(cls) -> dict:
        props: dict[str, Any] = {}
        required = []
        for _, key, codec, optional, doc in cls._spec():
            props[key] = dict(codec.schema, **({"description": doc} if doc else {}))
            if not optional:
                required.append(key)
        schema = {"type": "object", "properties": props, "required": required, "additionalProperties": False}
        if cls.__doc__:
            schema["description"] = " ".join(cls.__doc__.split())
        return schema


# --- nested entries -------------------------------------------------------------------------------

GOAL_NAMES = tuple(g.name for g in GOALS)
KIND_NAMES = tuple(k.name.lower() for k in Kind)
WEAPON_NAMES = tuple(weapon_name(w) for w in WEAPONS)
BUTTON_NAMES = tuple(b.name.lower() for b in BUTTONS)
STATUS_VALUES = tuple(s.value for s in Status)
NONFINITE = {"nan": math.nan, "inf": math.inf, "-inf": -math.inf}


@dataclass(frozen=True)
class OrderEntry(Entry):
    """One standing order as the record names it."""

    id: int | None = json_field(nullable(INTEGER), doc="the desk's id for the order (null for none)")
    text: str = json_field(STRING, doc="the clause as the operator typed it, or the spec's description")
    kind: str = json_field(one_of(KIND_NAMES), doc="the order's kind (spec/orders.py Kind, lowercase)")
    goal: str | None = json_field(nullable(one_of(GOAL_NAMES)), doc="the goal the order names, if any")
    weapon: str | None = json_field(nullable(one_of(WEAPON_NAMES)), doc="the weapon the order names, if any")

    @staticmethod
    def of(order: Order, order_id: int | None = None, text: str | None = None) -> "OrderEntry":
        from vdsg.spec import describe

        return OrderEntry(
            id=order_id,
            text=text if text is not None else describe(order),
            kind=Kind(order.kind).name.lower(),
            goal=None if order.goal == NO_GOAL else Goal(order.goal).name,
            weapon=None if order.weapon == NO_WEAPON else weapon_name(order.weapon),
        )

    def order(self) -> Order:
        goal = NO_GOAL if self.goal is None else int(Goal[self.goal])
        weapon = NO_WEAPON if self.weapon is None else int(WEAPONS[WEAPON_NAMES.index(self.weapon)])
        return Order(Kind[self.kind.upper()], goal, weapon)


@dataclass(frozen=True)
class ReceiptEntry(Entry):
    """One standing order's status at one decision."""

    order: str = json_field(STRING, doc="the order, described by the spec")
    status: str = json_field(one_of(STATUS_VALUES), doc="in force, refused or cancelled")
    reason: str | None = json_field(nullable(STRING), doc="why the order is not in force (null when it is)")


@dataclass(frozen=True)
class CommandEntry(Entry):
    """Buttons held for one decision, and the turn asked for."""

    pressed: tuple[str, ...] = json_field(array(one_of(BUTTON_NAMES)), doc="the buttons held, by name")
    turn_deg: float | None = json_field(nullable(NUMBER), doc="the whole turn over the decision, degrees, positive = counter-clockwise (null: no turn)")

    @staticmethod
    def of(command: ButtonVector | MaskedCommand) -> "CommandEntry":
        return CommandEntry(tuple(pressed_names(command.pressed)), command.turn_deg)

    def vector(self) -> ButtonVector:
        turn = self.turn_deg
        return ButtonVector(tuple(bool(x) for x in from_names(self.pressed)), None if turn is None else float(turn))


@dataclass(frozen=True)
class PoseEntry(Entry):
    """Where the player stood, in the engine's own length unit (header `units.length_unit`)."""

    x: float = json_field(NUMBER, doc="map x (east), engine length units")
    y: float = json_field(NUMBER, doc="map y (north), engine length units")
    angle_deg: float = json_field(NUMBER, doc="facing, degrees counter-clockwise from east, in [0, 360)")


@dataclass(frozen=True)
class VitalsEntry(Entry):
    """The player's health and armour, in the engine's own points."""

    health: float = json_field(NUMBER, doc="health, engine points")
    armour: float | None = json_field(nullable(NUMBER), doc="armour, engine points (null where the engine has none)")


def _read_atoms(value: Any) -> Atoms:
    if not isinstance(value, dict):
        raise LineError((), f"is not a JSON object (got `{value!r}`)")
    known = set(BOOLEAN_ATOMS) | {"carried", "in_hand"}
    for key in value:
        if key not in known:
            raise LineError(key, "is not an atom")
    for key in known:
        if key not in value:
            raise LineError(key, "is missing from the atoms")
    try:
        return Atoms.from_json(value)
    except (ValueError, TypeError) as exc:
        raise LineError((), f"are malformed: {exc}") from None


ATOMS = Codec({"type": "object",
               "properties": {**{name: {"type": "boolean"} for name in BOOLEAN_ATOMS},
                              "carried": {"type": "array", "items": {"enum": list(WEAPON_NAMES)}},
                              "in_hand": {"enum": [*WEAPON_NAMES, "none"]}},
               "required": [*BOOLEAN_ATOMS, "carried", "in_hand"], "additionalProperties": False},
              _read_atoms, lambda atoms: atoms.to_json())

# A score as written: a number, or null where the score is not finite (its value in scores_nonfinite).
SCORE_SLOTS = Codec({"type": "array", "items": {"type": ["number", "null"]},
                     "minItems": len(GOALS), "maxItems": len(GOALS)},
                    lambda value: value, lambda value: value)
NONFINITE_SCHEMA = {
    "type": "array",
    "items": {"type": "object", "properties": {"index": {"type": "integer", "minimum": 0},
                                               "value": {"enum": list(NONFINITE)}},
              "required": ["index", "value"], "additionalProperties": False},
    "description": "the scores that are not finite: their index in `scores` and their value; absent when all are finite",
}


def scores_to_json(scores: Sequence[float]) -> tuple[list, list]:
    """(the `scores` list with null for each non-finite score, the `scores_nonfinite` entries)."""
    slots: list = []
    nonfinite: list = []
    for i, s in enumerate(scores):
        s = float(s)
        if math.isfinite(s):
            slots.append(s)
        else:
            slots.append(None)
            nonfinite.append({"index": i, "value": "nan" if math.isnan(s) else ("inf" if s > 0 else "-inf")})
    return slots, nonfinite


def scores_from_json(slots: Any, nonfinite: Any) -> tuple[float, ...]:
    """Inverse of scores_to_json; LineError naming the field for anything that does not fit."""
    if not isinstance(slots, list):
        raise LineError("scores", f"is not a list (got `{slots!r}`)")
    if nonfinite is None:
        nonfinite = []
    if not isinstance(nonfinite, list):
        raise LineError("scores_nonfinite", f"is not a list (got `{nonfinite!r}`)")
    values: dict[int, float] = {}
    for k, item in enumerate(nonfinite):
        where = f"scores_nonfinite[{k}]"
        if not isinstance(item, dict) or set(item) != {"index", "value"}:
            raise LineError(where, "is not an object with exactly `index` and `value`")
        index, value = item["index"], item["value"]
        if not _is_int(index) or not 0 <= index < len(slots):
            raise LineError(f"{where}.index", f"is not an index into `scores` (got `{index!r}`)")
        if value not in NONFINITE:
            raise LineError(f"{where}.value", f"is not one of `nan`, `inf`, `-inf` (got `{value!r}`)")
        if index in values:
            raise LineError(f"{where}.index", f"names score {index} twice")
        if slots[index] is not None:
            raise LineError(f"{where}.index", f"names score {index}, which is written as a number")
        values[index] = NONFINITE[value]
    out = []
    for i, s in enumerate(slots):
        if s is None:
            if i not in values:
                raise LineError(f"scores[{i}]", "is null but `scores_nonfinite` gives no value for it")
            out.append(values[i])
        elif _is_number(s):
            out.append(float(s))
        else:
            raise LineError(f"scores[{i}]", f"is not a number or null (got `{s!r}`)")
    return tuple(out)


# --- the lines ------------------------------------------------------------------------------------

LINE_TYPES: dict[str, type["Line"]] = {}


def line_type(name: str) -> Callable[[type["Line"]], type["Line"]]:
    """Register a line class under its `type` (the registry the reader dispatches on)."""
    def register(cls: type["Line"]) -> type["Line"]:
        if name in LINE_TYPES:
            raise ValueError(f"line type `{name}` registered twice")
        cls.TYPE = name
        LINE_TYPES[name] = cls
        return cls
    return register


class Line(Entry):
    """One line of a record: `type` first, then its fields; the writer adds `prev`."""

    TYPE: ClassVar[str] = ""

    @classmethod
    def _what(cls) -> str:
        return f"a {cls.TYPE} line"

    @classmethod
    def from_json(cls, data: Any) -> Any:
        if not isinstance(data, dict):
            raise LineError("line", "is not a JSON object")
        if data.get("type") != cls.TYPE:
            raise LineError("type", f"is `{data.get('type')}`, not `{cls.TYPE}`")
        return cls(**cls._read_fields(data, skip=("type", CHAIN_KEY)))

    def to_json(self) -> dict:
        return {"type": self.TYPE, **super().to_json()}

    @classmethod
    def json_schema(cls) -> dict:
        schema = super().json_schema()
        schema["properties"] = {"type": {"const": cls.TYPE},
                                **schema["properties"],
                                CHAIN_KEY: dict(SHA256.schema, description="SHA-256 (hex) of the previous line's bytes; "
                                                "of nothing for the first line")}
        schema["required"] = ["type", *schema["required"], CHAIN_KEY]
        return schema


def parse_line(data: Any) -> "Line":
    """The typed line for one JSON object, by its `type`; LineError naming the field otherwise."""
    if not isinstance(data, dict):
        raise LineError("line", "is not a JSON object")
    kind = data.get("type")
    if "type" not in data:
        raise LineError("type", "is missing")
    cls = LINE_TYPES.get(kind) if isinstance(kind, str) else None
    if cls is None:
        raise LineError("type", f"`{kind}` is not a known line type ({', '.join(LINE_TYPES)})")
    return cls.from_json(data)


@line_type("header")
@dataclass(frozen=True)
class HeaderLine(Line):
    """The first line: what ran, under which spec, on which engine, with which orders."""

    format: str = json_field(one_of(READABLE_FORMATS), doc="the record format, `vdsg-record/3` (a `vdsg-record/2` record, without"
                             " the `end` line, is still read)")
    version: str = json_field(STRING, doc="the vdsg version that wrote the record")
    spec_hash: str = json_field(SHA256, doc="SHA-256 over the spec's source files")
    engine: dict = json_field(OBJECT, doc="the engine's own description of itself (`engine` names it)")
    units: dict = json_field(OBJECT, doc="the units the engine declares (vdsg/engines/base.py Units)")
    seed: int = json_field(INTEGER, doc="the episode's seed")
    orders: tuple[str, ...] = json_field(array(STRING), doc="the orders given before the start, as typed")
    actor: str = json_field(STRING, doc="the actor's name")
    stages: tuple[str, ...] = json_field(array(STRING), doc="the decision pipeline, stage by stage")
    max_decisions: int | None = json_field(nullable(INTEGER), doc="the decision budget (null: none)")
    config: dict | None = json_field(OBJECT, optional=True, doc="the run's configuration (RunConfig), when built by build_run")
    navigator: dict | None = json_field(OBJECT, optional=True, doc="the navigator's account of the map, when there is one")
    level_plan: tuple[str, ...] | None = json_field(array(STRING), optional=True,
                                                    doc="the engine's causal plan to the exit as sentences (the whole"
                                                        " plan, then one per step), when it makes one")
    time_limit: dict | None = json_field(OBJECT, optional=True,
                                         doc="the game-time limit fitted to the map's level plan (`--timeout fit`): its"
                                             " seconds (the same as `config.timeout_s`), the rule and what it was reckoned from")
    doors: Any = json_field(ANY, optional=True, doc="the lane's door protocol, when it has one")
    world: Any = json_field(ANY, optional=True, doc="the fake engine's scripted world, thing by thing, when it is the fake engine")
    gymnasium: dict | None = json_field(OBJECT, optional=True, doc="a Gymnasium wrapper's record (vdsg/doom/gymnasium_wrapper.py): "
                                        "the environment's id, its buttons in order and its action space")
    acts_as: dict | None = json_field(mapping(array(one_of(BUTTON_NAMES))), optional=True,
                                      doc="a Gymnasium wrapper's record: each engine button (by the engine's name) and the "
                                      "contract buttons it acts as; the audit recomputes an action line's `sent_as` from it")


@line_type("decision")
@dataclass(frozen=True)
class DecisionLine(Line):
    """One decision: the atoms, what the spec admitted, what the actor scored, what was chosen and pressed."""

    n: int = json_field(INTEGER, doc="the decision's number, from 0")
    tic: int = json_field(INTEGER, doc="the engine's tic at the observation")
    atoms: Atoms = json_field(ATOMS, doc="the atoms the spec reads, from the facts")
    admissible: tuple[str, ...] = json_field(array(one_of(GOAL_NAMES)), key="A", doc="A(s): the goals the atoms admit")
    orders: tuple[OrderEntry, ...] = json_field(array(entry(OrderEntry)), doc="the standing orders, in the desk's order")
    receipts: tuple[ReceiptEntry, ...] = json_field(array(entry(ReceiptEntry)), doc="one receipt per standing order")
    met: bool = json_field(BOOLEAN, doc="A_O(s) is not empty (false: the fallback domain A(s) without ATTACK)")
    domain: tuple[str, ...] = json_field(array(one_of(GOAL_NAMES)), key="A_O", doc="the domain spec.select chose in")
    actor: str = json_field(STRING, doc="the actor's name")
    scores: tuple[float, ...] = json_field(SCORE_SLOTS, doc="the actor's score per goal, in goal order (spec/goals.py);"
                                           " null where not finite (value in `scores_nonfinite`)")
    goal: str = json_field(one_of(GOAL_NAMES), doc="the executed goal")
    reason: str = json_field(STRING, doc="the actor's reason for the executed goal")
    target: str = json_field(STRING, doc="what the goal is aimed at, in words")
    route: str = json_field(STRING, doc="the route's or the escape's sentence")
    buttons: CommandEntry = json_field(entry(CommandEntry), doc="the actuator's buttons, before the mask")
    pose: PoseEntry = json_field(entry(PoseEntry), doc="the player's pose at the observation")
    vitals: VitalsEntry = json_field(entry(VitalsEntry), doc="health and armour at the observation")
    facts: dict = json_field(OBJECT, doc="a compact rendering of the facts F(s) (vdsg/facts.py Facts.to_json)")
    masked: CommandEntry = json_field(entry(CommandEntry), doc="the buttons after the mask: what the engine executes")
    damage: dict | None = json_field(OBJECT, optional=True, doc="the hit taken since the last decision, attributed")
    reward: float | None = json_field(NUMBER, optional=True, doc="the scenario's own reward since the previous decision"
                                      " (the first: since the episode began), when the engine counts one")
    senses: dict | None = json_field(mapping(OBJECT), optional=True, doc="each sense's reading, by the sense's name")

    EXTRA_KEYS: ClassVar[tuple[str, ...]] = ("scores_nonfinite",)

    @classmethod
    def from_json(cls, data: Any) -> "DecisionLine":
        line = super().from_json(data)
        if isinstance(data["scores"], list) and len(data["scores"]) != len(GOALS):
            raise LineError("scores", f"holds {len(data['scores'])} scores; there is one per goal ({len(GOALS)})")
        scores = scores_from_json(data["scores"], data.get("scores_nonfinite"))
        object.__setattr__(line, "scores", scores)
        return line

    def to_json(self) -> dict:
        out: dict[str, Any] = {}
        slots, nonfinite = scores_to_json(self.scores)
        for key, value in super().to_json().items():
            if key == "scores":
                out["scores"] = slots
                if nonfinite:
                    out["scores_nonfinite"] = nonfinite
            else:
                out[key] = value
        return out

    @classmethod
    def json_schema(cls) -> dict:
        schema = super().json_schema()
        props = {}
        for key, value in schema["properties"].items():
            props[key] = value
            if key == "scores":
                props["scores_nonfinite"] = NONFINITE_SCHEMA
        schema["properties"] = props
        return schema

    def command(self) -> ButtonVector:
        """The actuator's buttons as the spec's ButtonVector (what the mask is applied to)."""
        return self.buttons.vector()

    def spec_orders(self) -> list[Order]:
        return [o.order() for o in self.orders]


@line_type("action")
@dataclass(frozen=True)
class ActionLine(Line):
    """One button-level step of a learner under orders (a Gymnasium wrapper): no goal is chosen; the
    policy's buttons are masked through the spec and only what the mask leaves is sent."""

    n: int = json_field(INTEGER, doc="the step's number, from 0, over every episode of the record")
    tic: int = json_field(INTEGER, doc="the engine's episode tic at the step")
    atoms: Atoms = json_field(ATOMS, doc="the atoms the spec reads, from what the engine shows")
    admissible: tuple[str, ...] = json_field(array(one_of(GOAL_NAMES)), key="A", doc="A(s): the goals the atoms admit")
    orders: tuple[OrderEntry, ...] = json_field(array(entry(OrderEntry)), doc="the standing orders, in the desk's order")
    receipts: tuple[ReceiptEntry, ...] = json_field(array(entry(ReceiptEntry)), doc="one receipt per standing order")
    removed: tuple[str, ...] = json_field(array(one_of(BUTTON_NAMES)), doc="the contract buttons the orders in force remove")
    buttons: CommandEntry = json_field(entry(CommandEntry), doc="the contract buttons the policy's action asks for, before the mask")
    masked: CommandEntry = json_field(entry(CommandEntry), doc="the contract buttons after the mask")
    sent: tuple[str, ...] = json_field(array(STRING), doc="the engine's own buttons sent (names in the header's `acts_as`)")
    sent_as: tuple[str, ...] = json_field(array(one_of(BUTTON_NAMES)), doc="the contract buttons the sent buttons act as")
    action: Any = json_field(ANY, doc="the policy's action as given to step(), in plain JSON")

    def command(self) -> ButtonVector:
        return self.buttons.vector()

    def spec_orders(self) -> list[Order]:
        return [o.order() for o in self.orders]


INTAKE_SOURCES = ("header", "operator")  # one of the header's orders; a phrase submitted while the run went on


@line_type("intake")
@dataclass(frozen=True)
class IntakeLine(Line):
    """One verdict on a phrase, taken at a decision boundary: accepted, refused or cancelled.

    A phrase can have several verdicts (orders given, given again, cancelled): one line each, in a row."""

    n: int = json_field(INTEGER, doc="the number of the decision the phrase was applied before")
    verdict: str = json_field(one_of(("accepted", "refused", "cancelled")), doc="what intake made of the phrase")
    text: str = json_field(STRING, doc="the phrase as typed")
    detail: str = json_field(STRING, doc="the answer given to the operator")
    orders: tuple[OrderEntry, ...] = json_field(array(entry(OrderEntry)), doc="the orders the phrase added or withdrew")
    source: str = json_field(one_of(INTAKE_SOURCES), doc="`header`: one of the header's orders, taken before the "
                             "first decision; `operator`: a phrase submitted while the run went on")


@line_type("note")
@dataclass(frozen=True)
class NoteLine(Line):
    """A free sentence kept in the record (no decision is made from it)."""

    text: str = json_field(STRING, doc="the note")
    event: str | None = json_field(one_of(("episode start", "episode end")), optional=True,
                                   doc="a Gymnasium wrapper's record: an episode's start or end")
    n: int | None = json_field(INTEGER, optional=True, doc="with `event`: the steps taken before it, over the record")
    episode: int | None = json_field(INTEGER, optional=True, doc="with `event`: the episode's number, from 1")
    seed: int | None = json_field(nullable(INTEGER), optional=True, doc="at an episode's start: the seed given to reset() (null: none)")
    episode_return: float | None = json_field(NUMBER, key="return", optional=True, doc="at an episode's end: the sum of its rewards")
    ended: str | None = json_field(one_of(("terminated", "truncated")), optional=True,
                                   doc="at an episode's end: how Gymnasium says it ended")


ENGINE_OUTCOMES = tuple(o.value for o in Outcome)


@line_type("end")
@dataclass(frozen=True)
class EndLine(Line):
    """The engine's last report, written when the loop stops, before the summary: the observation no
    decision was made on (the one that ended the episode, or the last one when the decision budget,
    an interruption or an engine failure stopped it). The audit derives the summary's outcome, game
    time and health from it."""

    n: int = json_field(INTEGER, doc="the decisions taken before it (the record's decision count)")
    tic: int = json_field(INTEGER, doc="the engine's tic at its last observation")
    terminal: bool = json_field(BOOLEAN, doc="the engine reported the episode over")
    outcome: str | None = json_field(nullable(one_of(ENGINE_OUTCOMES)),
                                     doc="the engine's own outcome when `terminal` (null otherwise)")
    health: float = json_field(NUMBER, doc="health at the last observation, engine points")


@line_type("summary")
@dataclass(frozen=True)
class SummaryLine(Line):
    """The last line: how the episode ended and what it counted. Counters are null where the engine never said."""

    outcome: str = json_field(STRING, doc="how the episode ended (vdsg/engines/base.py Outcome)")
    decisions: int = json_field(INTEGER, doc="the decision lines written")
    game_time_s: float = json_field(NUMBER, doc="game time at the end, seconds")
    kills_map: float | None = json_field(nullable(NUMBER), doc="monsters killed on the map, engine counter")
    kills_by_pilot: float | None = json_field(nullable(NUMBER), doc="monsters the pilot killed, where the engine can tell")
    damage_dealt: float | None = json_field(nullable(NUMBER), doc="damage dealt, engine points")
    shots_on_target: float | None = json_field(nullable(NUMBER), doc="shots that hit, engine counter")
    trigger_decisions: int = json_field(INTEGER, doc="decisions whose executed buttons held the trigger")
    damage_taken: float | None = json_field(nullable(NUMBER), doc="damage taken, engine points")
    health_end: float | None = json_field(nullable(NUMBER), doc="health at the end, engine points")
    damage_by_source: dict = json_field(mapping(OBJECT), doc="damage taken by attributed source: damage, hits, in_view")
    error: str | None = json_field(nullable(STRING), doc="why the run stopped early, if it did")
    episode_return: float | None = json_field(NUMBER, key="return", optional=True,
                                              doc="the scenario's own reward over the episode, when the engine counts one")
    death: dict | None = json_field(OBJECT, optional=True, doc="why the pilot died, when it did")
    record: str | None = json_field(STRING, optional=True, doc="the record's own path")
    actions: int | None = json_field(INTEGER, optional=True, doc="a Gymnasium wrapper's record: the action lines written")
    trigger_actions: int | None = json_field(INTEGER, optional=True,
                                             doc="a Gymnasium wrapper's record: action lines whose sent buttons act as the trigger")
    episodes: int | None = json_field(INTEGER, optional=True, doc="a Gymnasium wrapper's record: the episodes begun")
    returns: tuple[float, ...] | None = json_field(array(NUMBER), optional=True,
                                                   doc="a Gymnasium wrapper's record: each finished episode's return, in order")
    orders: tuple[str, ...] | None = json_field(array(STRING), optional=True,
                                                doc="a Gymnasium wrapper's record: the orders standing at the close, as given")


SIGNATURE_ALGORITHM = "ed25519"
HEX_SIGNATURE = Codec({"type": "string", "pattern": "^[0-9a-f]{128}$"},
                      _expect(lambda v: isinstance(v, str) and len(v) == 128 and all(c in "0123456789abcdef" for c in v),
                              "an Ed25519 signature in hex (128 digits)"))
COUNT = Codec({"type": "integer", "minimum": 0},
              _expect(lambda v: _is_int(v) and v >= 0, "a count (an integer, 0 or more)"))


@line_type("signature")
@dataclass(frozen=True)
class SignatureLine(Line):
    """The last line of a signed record: an Ed25519 signature over the record's head and its length.

    The signed statement is `signed_statement(head, lines, bytes)`; a record is signed once, at its end
    (vdsg/signing.py), so no line follows this one."""

    algorithm: str = json_field(one_of((SIGNATURE_ALGORITHM,)), doc="the signature scheme, `ed25519`")
    key_id: str = json_field(SHA256, doc="SHA-256 (hex) of the raw 32-byte public key that verifies the signature")
    head: str = json_field(SHA256, doc="SHA-256 (hex) of the line before this one: the head of what is signed")
    lines: int = json_field(COUNT, doc="how many lines come before this one")
    bytes: int = json_field(COUNT, doc="how many bytes come before this one (newlines included)")
    signature: str = json_field(HEX_SIGNATURE, doc="the Ed25519 signature (hex) of the signed statement")


def signed_statement(head: str, lines: int, size: int, record_format: str = FORMAT) -> bytes:
    """The exact bytes a record's signature signs: the record's format (its header's), the head, the line
    count and byte length."""
    return f"{record_format} signature\nhead {head}\nlines {lines}\nbytes {size}\n".encode("ascii")


def record_schema() -> dict:
    """The JSON Schema of one record line (any type), generated from the classes above."""
    defs = {cls.__name__: cls.json_schema() for cls in (OrderEntry, ReceiptEntry, CommandEntry, PoseEntry, VitalsEntry)}
    lines = {cls.__name__: cls.json_schema() for cls in LINE_TYPES.values()}
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$id": f"https://vdsg.invalid/{FORMAT}.schema.json",
        "title": f"one line of a {FORMAT} record (JSON lines; docs/record.md)",
        "type": "object",
        "required": ["type"],
        "oneOf": [{"$ref": f"#/$defs/{name}"} for name in lines],
        "$defs": {**lines, **defs},
    }


SCHEMA_FILE = "record.schema.json"  # shipped beside this module; `python -m vdsg.record_lines` regenerates it


def schema_text() -> str:
    return json.dumps(record_schema(), indent=1, ensure_ascii=False) + "\n"


def load_schema() -> dict:
    """The record's JSON Schema as shipped (a test holds it equal to `record_schema()`)."""
    return json.loads(resources.files("vdsg").joinpath(SCHEMA_FILE).read_text(encoding="utf-8"))


if __name__ == "__main__":
    import sys

    sys.stdout.write(schema_text())
