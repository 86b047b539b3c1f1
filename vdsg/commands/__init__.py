"""One module per `vdsg` subcommand (see vdsg/cli.py for the shape each one has)."""
