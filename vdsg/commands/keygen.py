"""`vdsg keygen [--out DIR]`: a new Ed25519 key pair for signing records (`play --sign`, `bench --sign`).

Writes DIR/vdsg-record.key (the private key, PEM PKCS#8, permissions 0600) and DIR/vdsg-record.pub
(the public key, PEM, for `vdsg audit --key`). An existing key file is never overwritten.
"""

from __future__ import annotations

import argparse
from pathlib import Path

NAME = "keygen"
HELP = "make an Ed25519 key pair: the private key signs records (play/bench --sign), the public key checks them (audit --key)"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--out", metavar="DIR", default=".",
                        help="the folder for vdsg-record.key and vdsg-record.pub (default: the current folder)")


def run(args: argparse.Namespace) -> int:
    from vdsg.audit import printable
    from vdsg.signing import generate, load_verifier

    private_path, public_path = generate(Path(args.out))
    key_id = load_verifier(public_path).key_id
    print(printable(f"private key: {private_path} (permissions 0600: keep it to the machine that plays)"))
    print(printable(f"public key:  {public_path} (give it to `vdsg audit --key`)"))
    print(f"key id: {key_id}")
    return 0
