"""vdsg: commanded admission control for autonomous agents (read README.md, then DESIGN)."""

__version__ = "0.1.0"
