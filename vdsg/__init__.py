"""vdsg: commanded admission control for autonomous agents (read README.md, then docs/design.md)."""

__version__ = "0.1.0"
