"""Signed records: an Ed25519 key pair, the signature line a record ends with, and its check.

A record is signed once, at its end: the signature covers the record's head (the SHA-256 of the
line before the signature) and its length (line count and byte length), the way CloudTrail signs
its digest files. The hash chain ties every earlier line to the head, so one signature covers the
whole record, and the length makes a record cut short or grown at its end a different statement.
Without a key, a record's integrity rests on the head printed when its run ended.

Keys are PEM files: the private key PKCS#8 (unencrypted, written with 0600 permissions), the
public key SubjectPublicKeyInfo. The `cryptography` package does the Ed25519 arithmetic.
"""

from __future__ import annotations

import hashlib
import os
from dataclasses import dataclass
from pathlib import Path

from vdsg.errors import VdsgError
from vdsg.record_lines import FORMAT, SIGNATURE_ALGORITHM, SignatureLine, signed_statement

PRIVATE_NAME = "vdsg-record.key"
PUBLIC_NAME = "vdsg-record.pub"


class KeyFileError(VdsgError):
    """A key file is missing, unreadable, or not an Ed25519 key of the kind asked for."""


def _crypto():
    from cryptography.exceptions import InvalidSignature
    from cryptography.hazmat.primitives import serialization
    from cryptography.hazmat.primitives.asymmetric.ed25519 import Ed25519PrivateKey, Ed25519PublicKey

    return serialization, Ed25519PrivateKey, Ed25519PublicKey, InvalidSignature


def _raw_public(public) -> bytes:
    serialization, *_ = _crypto()
    return public.public_bytes(serialization.Encoding.Raw, serialization.PublicFormat.Raw)


def key_id(public) -> str:
    """SHA-256 (hex) of the raw 32-byte public key: what a signature line names its key by."""
    return hashlib.sha256(_raw_public(public)).hexdigest()


@dataclass(frozen=True)
class Signer:
    """A private key that signs a record's end."""

    private: object

    @property
    def key_id(self) -> str:
        return key_id(self.private.public_key())

    def verifier(self) -> "Verifier":
        """The public half, to check what this key signed."""
        return Verifier(self.private.public_key())

    def signature_line(self, head: str, lines: int, size: int, record_format: str = FORMAT) -> SignatureLine:
        signature = self.private.sign(signed_statement(head, lines, size, record_format))
        return SignatureLine(algorithm=SIGNATURE_ALGORITHM, key_id=self.key_id, head=head, lines=lines,
                             bytes=size, signature=signature.hex())


@dataclass(frozen=True)
class Verifier:
    """A public key that checks a record's signature line."""

    public: object
    path: str = ""

    @property
    def key_id(self) -> str:
        return key_id(self.public)

    def problem(self, line: SignatureLine, head: str, lines: int, size: int,
                record_format: str = FORMAT) -> str | None:
        """Why the signature line does not vouch for the record before it (None when it does);
        `record_format`: the format its header names (the signed statement begins with it)."""
        *_, invalid = _crypto()
        if line.key_id != self.key_id:
            return (f"the record is signed by key {line.key_id[:16]}…, not by the key given "
                    f"({self.key_id[:16]}…)")
        claimed = (line.head, line.lines, line.bytes)
        if claimed != (head, lines, size):
            return (f"the signature line claims head {line.head[:16]}…, {line.lines} lines, {line.bytes} bytes; "
                    f"the record before it has head {head[:16]}…, {lines} lines, {size} bytes")
        try:
            self.public.verify(bytes.fromhex(line.signature), signed_statement(head, lines, size, record_format))
        except invalid:
            return "the Ed25519 signature does not verify with the key given: the signed statement was altered"
        return None


def generate(out_dir: Path) -> tuple[Path, Path]:
    """A new key pair in `out_dir`: (private key file, public key file). Existing files are never overwritten."""
    serialization, private_cls, _, _ = _crypto()
    out_dir = Path(out_dir)
    private_path, public_path = out_dir / PRIVATE_NAME, out_dir / PUBLIC_NAME
    for path in (private_path, public_path):
        if path.exists() or path.is_symlink():
            raise KeyFileError(f"`{path}` already exists; keygen never overwrites a key (choose another --out)")
    try:
        out_dir.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise KeyFileError(f"cannot make `{out_dir}`: {exc.strerror or exc}") from None
    private = private_cls.generate()
    private_pem = private.private_bytes(serialization.Encoding.PEM, serialization.PrivateFormat.PKCS8,
                                        serialization.NoEncryption())
    public_pem = private.public_key().public_bytes(serialization.Encoding.PEM,
                                                   serialization.PublicFormat.SubjectPublicKeyInfo)
    _write_new(private_path, private_pem, 0o600)
    try:
        _write_new(public_path, public_pem, 0o644)
    except KeyFileError:
        private_path.unlink(missing_ok=True)
        raise
    return private_path, public_path


def _write_new(path: Path, data: bytes, mode: int) -> None:
    """Create `path` exclusively with `mode` (not widened by the umask's absence, nor narrowed for the private key)."""
    try:
        fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_EXCL, mode)
    except FileExistsError:
        raise KeyFileError(f"`{path}` already exists; keygen never overwrites a key (choose another --out)") from None
    except OSError as exc:
        raise KeyFileError(f"cannot write `{path}`: {exc.strerror or exc}") from None
    try:
        os.fchmod(fd, mode)
        view = memoryview(data)
        while view:
            view = view[os.write(fd, view):]
        os.fsync(fd)
    except OSError as exc:
        os.close(fd)
        path.unlink(missing_ok=True)
        raise KeyFileError(f"cannot write `{path}`: {exc.strerror or exc}") from None
    os.close(fd)


def _read(path: Path, what: str) -> bytes:
    try:
        data = Path(path).read_bytes()
    except IsADirectoryError:
        raise KeyFileError(f"`{path}` is a folder, not a {what} file") from None
    except OSError as exc:
        raise KeyFileError(f"cannot read the {what} `{path}`: {exc.strerror or exc}") from None
    if len(data) > 64 * 1024:
        raise KeyFileError(f"`{path}` is not a {what} file (an Ed25519 PEM key is a few hundred bytes)")
    return data


def load_signer(path: str | Path) -> Signer:
    """The private key in `path` (written by `vdsg keygen`), or KeyFileError naming the problem."""
    serialization, private_cls, _, _ = _crypto()
    data = _read(Path(path), "private key")
    try:
        private = serialization.load_pem_private_key(data, password=None)
    except (ValueError, TypeError):
        raise KeyFileError(f"`{path}` is not an unencrypted PEM private key (make one with `vdsg keygen`)") from None
    except Exception as exc:  # the backend's own refusal of a key type it cannot read
        raise KeyFileError(f"`{path}` is not a private key vdsg can read ({type(exc).__name__})") from None
    if not isinstance(private, private_cls):
        raise KeyFileError(f"`{path}` is not an Ed25519 private key (make one with `vdsg keygen`)")
    return Signer(private)


def load_verifier(path: str | Path) -> Verifier:
    """The public key in `path`, or KeyFileError naming the problem."""
    serialization, _, public_cls, _ = _crypto()
    data = _read(Path(path), "public key")
    try:
        public = serialization.load_pem_public_key(data)
    except (ValueError, TypeError):
        raise KeyFileError(f"`{path}` is not a PEM public key (`vdsg keygen` writes one beside the private key)") from None
    except Exception as exc:
        raise KeyFileError(f"`{path}` is not a public key vdsg can read ({type(exc).__name__})") from None
    if not isinstance(public, public_cls):
        raise KeyFileError(f"`{path}` is not an Ed25519 public key")
    return Verifier(public, str(path))
