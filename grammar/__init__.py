"""The order grammar (docs/design.md §2): `orders.lark`, shipped as package data of vdsg.grammar.

The grammar file is the one definition of the order vocabulary; the intake parser and the phrase
fuzzers both read it through `grammar_text()`, never from a path in the checkout.
"""

from __future__ import annotations

from functools import cache
from importlib import resources

GRAMMAR_FILE = "orders.lark"


@cache
def grammar_text() -> str:
    """The text of orders.lark, read from the installed package."""
    return resources.files(__name__).joinpath(GRAMMAR_FILE).read_text(encoding="utf-8")
