"""Reading a UDMF map (a TEXTMAP lump) into the same DoomMap records as a classic map.

The TEXTMAP text is parsed by the Lark grammar in udmf.lark (the format's own grammar: blocks
`name { key = value; }` and global assignments such as `namespace = "zdoom";`), then the blocks
become records. What a UDMF map says in words the classic format says in bits, so the records are
the classic ones:
- linedef flags: `blocking`, `blockmonsters`, `twosided`, `dontpegtop`, `dontpegbottom`, `secret`,
  `blocksound`, `dontdraw`, `mapped` are DOOM's bits 0-8; `passuse` (translated namespaces) bit 9;
  ZDoom's `blockplayers` and `blockeverything` stop the player as `blocking` does, so they set the
  impassable bit;
- thing flags: `skill1`/`skill2` → easy, `skill3` → medium, `skill4`/`skill5` → hard, `ambush` →
  deaf, no `single` → multiplayer only, no `dm` / no `coop` → Boom's not-in-deathmatch /
  not-in-coop bits, `friend` → MBF's friendly bit;
- line specials: the `doom`, `heretic`, `strife` and `zdoomtranslated` namespaces number specials
  as DOOM does, with the target tag in `arg0`; `zdoom` and `hexen` number them as Hexen does, and
  vdsg/doom/hexen_specials.py translates the doors, lifts and exits (anything else is kept as minus
  its Hexen number, so no DOOM table mistakes it for something it is not);
- a sector's tag is its `id`; its special is kept as the namespace numbers it (the navigator reads
  no sector special).
A malformed TEXTMAP is a WadError naming the line and column; a block that lacks a required field
or points at a record that does not exist is a WadError naming the block.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache
from importlib import resources
from typing import Any

from lark import Lark, Token, Transformer, UnexpectedInput, v_args

from vdsg.doom.hexen_specials import Activation, to_doom
from vdsg.doom.wad import (THING_DEAF, THING_EASY, THING_HARD, THING_MEDIUM, THING_MULTIPLAYER,
                           DoomMap, Linedef, Sector, Thing)
from vdsg.errors import WadError

TRANSLATED_NAMESPACES = frozenset({"doom", "heretic", "strife", "zdoomtranslated"})
HEXEN_NAMESPACES = frozenset({"zdoom", "hexen", "vavoom"})
NAMESPACES = TRANSLATED_NAMESPACES | HEXEN_NAMESPACES

LINE_FLAG_BITS = {"blocking": 0x0001, "blockmonsters": 0x0002, "twosided": 0x0004,
                  "dontpegtop": 0x0008, "dontpegbottom": 0x0010, "secret": 0x0020,
                  "blocksound": 0x0040, "dontdraw": 0x0080, "mapped": 0x0100}
LINE_PASSUSE = 0x0200
PLAYER_BLOCKERS = ("blockplayers", "blockeverything")
THING_NOT_DEATHMATCH = 0x0020
THING_NOT_COOP = 0x0040
THING_FRIENDLY = 0x0080


@dataclass(frozen=True)
class Value:
    """One value as written: its kind ('integer', 'float', 'string', 'keyword'), value and line."""

    kind: str
    value: Any
    line: int


@dataclass(frozen=True)
class Block:
    """One `name { ... }` block: its lowercased name, fields by lowercased key, and its line."""

    name: str
    fields: dict[str, Value]
    line: int


@dataclass(frozen=True)
class TextMap:
    """A parsed TEXTMAP: the global assignments and the blocks in file order."""

    globals: dict[str, Value]
    blocks: tuple[Block, ...]

    def of(self, name: str) -> list[Block]:
        return [b for b in self.blocks if b.name == name]


@lru_cache(maxsize=1)
def _parser() -> Lark:
    grammar = resources.files("vdsg.doom").joinpath("udmf.lark").read_text(encoding="utf-8")
    return Lark(grammar, parser="lalr", lexer="contextual", propagate_positions=False,
                maybe_placeholders=False, transformer=_ToRecords())


def parse_textmap(text: str, where: str = "textmap") -> TextMap:
    """Parse TEXTMAP text; WadError `<where>: line L, column C: ...` when it is not UDMF."""
    try:
        items = _parser().parse(text)
    except UnexpectedInput as exc:
        raise WadError(f"{where} is malformed at line {exc.line}, column {exc.column}: "
                       f"{_what_was_found(exc, text)}") from None
    globals_: dict[str, Value] = {}
    blocks: list[Block] = []
    for item in items:
        if isinstance(item, Block):
            blocks.append(item)
        else:
            key, value = item
            globals_[key] = value
    return TextMap(globals_, tuple(blocks))


@v_args(inline=True)
class _ToRecords(Transformer):
    def start(self, *items):
        return list(items)

    def block(self, name: Token, *assignments):
        fields: dict[str, Value] = {}
        for key, value in assignments:
            fields[key] = value  # a repeated key: the last one stands, as in the engine
        return Block(str(name).lower(), fields, name.line)

    def assignment(self, key: Token, value: Value):
        return str(key).lower(), value

    def integer(self, token: Token):
        text = str(token)
        sign = -1 if text.startswith("-") else 1
        digits = text.lstrip("+-")
        if digits[:2] in ("0x", "0X"):
            number = int(digits[2:], 16)
        elif len(digits) > 1 and digits.startswith("0"):
            number = int(digits[1:], 8)
        else:
            number = int(digits)
        return Value("integer", sign * number, token.line)

    def float(self, token: Token):
        return Value("float", float(str(token)), token.line)

    def string(self, token: Token):
        return Value("string", _unescape(str(token)[1:-1]), token.line)

    def keyword(self, token: Token):
        word = str(token).lower()
        if word in ("true", "false"):
            return Value("keyword", word == "true", token.line)
        return Value("keyword", str(token), token.line)


def _unescape(body: str) -> str:
    """A backslash escapes the character after it (`\\"` is a quote, `\\\\` a backslash)."""
    out, i = [], 0
    while i < len(body):
        if body[i] == "\\" and i + 1 < len(body):
            out.append(body[i + 1])
            i += 2
        else:
            out.append(body[i])
            i += 1
    return "".join(out)


def _what_was_found(exc: UnexpectedInput, text: str) -> str:
    token = getattr(exc, "token", None)
    if token is not None and getattr(token, "type", "") == "$END":
        return "the text ends inside a block or an assignment"
    if token is not None:
        shown = str(token)
    else:
        pos = getattr(exc, "pos_in_stream", None)
        shown = text[pos:pos + 1] if isinstance(pos, int) and pos < len(text) else ""
    shown = "".join(ch if ch.isprintable() else "?" for ch in shown[:30])
    return f"unexpected `{shown}`" if shown else "unexpected end of text"


# ----- records -------------------------------------------------------------------------------


@lru_cache(maxsize=8)
def build_udmf_map(name: str, path: str, text: str) -> DoomMap:
    """A DoomMap from TEXTMAP text (`name` and `path` say where it came from, for errors).

    The records are immutable, so the last few maps read are kept: a bench that plays one scenario
    episode after episode parses its TEXTMAP once per process, not once per episode."""
    where = f"map `{name}` in `{path}`"
    textmap = parse_textmap(text, f"the textmap of {where}")
    reader = _Reader(where)
    namespace_value = textmap.globals.get("namespace")
    if namespace_value is None or namespace_value.kind != "string":
        raise WadError(f"the textmap of {where} does not name its namespace")
    namespace = namespace_value.value.lower()
    if namespace not in NAMESPACES:
        raise WadError(f"{where} is in the udmf namespace `{namespace_value.value}`, which is not supported")
    translated = namespace in TRANSLATED_NAMESPACES

    vertices = tuple((reader.number(b, "x"), reader.number(b, "y")) for b in textmap.of("vertex"))
    sectors = tuple(Sector(i, reader.number(b, "heightfloor", 0.0), reader.number(b, "heightceiling", 0.0),
                           reader.integer(b, "special", 0), reader.integer(b, "id", 0),
                           reader.text(b, "texturefloor", ""))
                    for i, b in enumerate(textmap.of("sector")))
    side_sector = []
    for b in textmap.of("sidedef"):
        sector = reader.integer(b, "sector")
        if not 0 <= sector < len(sectors):
            raise WadError(f"{where} is corrupt (the sidedef at line {b.line} names sector {sector}, "
                           f"of {len(sectors)})")
        side_sector.append(sector)

    linedefs = []
    for i, b in enumerate(textmap.of("linedef")):
        v1, v2 = reader.integer(b, "v1"), reader.integer(b, "v2")
        front, back = reader.integer(b, "sidefront"), reader.integer(b, "sideback", -1)
        if not (0 <= v1 < len(vertices) and 0 <= v2 < len(vertices)):
            raise WadError(f"{where} is corrupt (the linedef at line {b.line} points at a vertex that does not exist)")
        if not (0 <= front < len(side_sector)) or not (back == -1 or 0 <= back < len(side_sector)):
            raise WadError(f"{where} is corrupt (the linedef at line {b.line} points at a sidedef that does not exist)")
        flags = sum(bit for key, bit in LINE_FLAG_BITS.items() if reader.flag(b, key))
        if any(reader.flag(b, key) for key in PLAYER_BLOCKERS):
            flags |= LINE_FLAG_BITS["blocking"]
        special = reader.integer(b, "special", 0)
        args = tuple(reader.integer(b, f"arg{k}", 0) for k in range(5))
        if translated:
            if reader.flag(b, "passuse"):
                flags |= LINE_PASSUSE
            doom_special, tag = special, args[0]
        else:
            how = Activation(use=reader.flag(b, "playeruse"), cross=reader.flag(b, "playercross"),
                             impact=reader.flag(b, "impact"), repeat=reader.flag(b, "repeatspecial"))
            doom_special, tag = to_doom(special, args, how)
        linedefs.append(Linedef(i, vertices[v1], vertices[v2], flags, doom_special, tag,
                                side_sector[front], None if back == -1 else side_sector[back]))

    things = tuple(Thing(i, reader.integer(b, "type"), reader.number(b, "x"), reader.number(b, "y"),
                         float(reader.integer(b, "angle", 0)), _thing_flags(reader, b))
                   for i, b in enumerate(textmap.of("thing")))
    return DoomMap(name, path, vertices, tuple(linedefs), sectors, things)


def _thing_flags(reader: "_Reader", b: Block) -> int:
    flags = 0
    if reader.flag(b, "skill1") or reader.flag(b, "skill2"):
        flags |= THING_EASY
    if reader.flag(b, "skill3"):
        flags |= THING_MEDIUM
    if reader.flag(b, "skill4") or reader.flag(b, "skill5"):
        flags |= THING_HARD
    if reader.flag(b, "ambush"):
        flags |= THING_DEAF
    if not reader.flag(b, "single"):
        flags |= THING_MULTIPLAYER
    if not reader.flag(b, "dm"):
        flags |= THING_NOT_DEATHMATCH
    if not reader.flag(b, "coop"):
        flags |= THING_NOT_COOP
    if reader.flag(b, "friend"):
        flags |= THING_FRIENDLY
    return flags


_REQUIRED = object()


class _Reader:
    """Typed field access with errors that name the block and the field."""

    def __init__(self, where: str):
        self.where = where

    def _get(self, b: Block, key: str, default):
        value = b.fields.get(key)
        if value is None:
            if default is _REQUIRED:
                raise WadError(f"{self.where} is corrupt (the {b.name} at line {b.line} has no `{key}`)")
            return None
        return value

    def integer(self, b: Block, key: str, default: Any = _REQUIRED) -> int:
        value = self._get(b, key, default)
        if value is None:
            return default
        if value.kind != "integer":
            raise WadError(f"{self.where} is corrupt (`{key}` at line {value.line} is not an integer)")
        return int(value.value)

    def number(self, b: Block, key: str, default: Any = _REQUIRED) -> float:
        value = self._get(b, key, default)
        if value is None:
            return default
        if value.kind not in ("integer", "float"):
            raise WadError(f"{self.where} is corrupt (`{key}` at line {value.line} is not a number)")
        return float(value.value)

    def text(self, b: Block, key: str, default: Any = _REQUIRED) -> str:
        value = self._get(b, key, default)
        if value is None:
            return default
        if value.kind != "string":
            raise WadError(f"{self.where} is corrupt (`{key}` at line {value.line} is not a quoted string)")
        return str(value.value)

    def flag(self, b: Block, key: str) -> bool:
        value = b.fields.get(key)
        if value is None:
            return False
        if value.kind != "keyword" or not isinstance(value.value, bool):
            raise WadError(f"{self.where} is corrupt (`{key}` at line {value.line} is not true or false)")
        return value.value
