"""Torn writes (a full disk, a kill mid-write) and signed records, through the API and the CLI."""

from __future__ import annotations

import contextlib
import errno
import json
import os
import signal
import stat
import subprocess
import sys
from pathlib import Path

import pytest

from vdsg.audit import FAILED, PASSED, TORN, UNREADABLE, audit
from vdsg.bench.worker import STOP_SIGNAL
from vdsg.cli import main
from vdsg.errors import RecordError
from vdsg.record import GENESIS, RecordWriter, line_hash
from vdsg.record_lines import NoteLine
from vdsg.session import RunConfig, build_run
from vdsg.signing import KeyFileError, generate, load_signer, load_verifier

from vdsg import tamper
from .test_tampering import ARENA, fake_record

SMALL_DISK = 64 * 1024


@pytest.fixture(scope="module")
def record(tmp_path_factory) -> Path:
    return fake_record(tmp_path_factory.mktemp("plain"))


@pytest.fixture(scope="module")
def keys(tmp_path_factory) -> tuple[Path, Path]:
    return generate(tmp_path_factory.mktemp("keys"))


def vdsg(*argv: str) -> tuple[int, str, str]:
    """The console script in a child process: its exit code, stdout and stderr."""
    done = subprocess.run([sys.executable, "-m", "vdsg.cli", *argv], capture_output=True, text=True, timeout=300)
    return done.returncode, done.stdout, done.stderr


# --- torn writes -----------------------------------------------------------------------------------


def test_a_record_cut_mid_line_is_torn_and_its_intact_prefix_is_audited(record, tmp_path):
    data = record.read_bytes()
    lines = data.split(b"\n")
    k = 10  # cut inside line 11
    cut = tmp_path / "torn.jsonl"
    cut.write_bytes(b"\n".join(lines[:k]) + b"\n" + lines[k][: len(lines[k]) // 2])
    report = audit(cut)
    intact = sum(json.loads(line)["type"] == "decision" for line in lines[:k])
    assert report.exit_code == TORN and report.torn_line == k + 1 and report.decisions == intact
    assert report.sentence().startswith(f"torn last line, {intact} decisions intact")
    assert report.head == tamper.hashlib.sha256(lines[k - 1]).hexdigest()


def test_a_torn_record_whose_prefix_was_changed_fails_as_tampering(record, tmp_path):
    entries = tamper.load(record)
    tamper.fire_anyway(entries[tamper.enemy_in_view(entries)[0]])
    data = b"".join(d + b"\n" for d in tamper.rehash(entries))
    cut = tmp_path / "torn.jsonl"
    cut.write_bytes(data[: len(data) - 40])
    report = audit(cut)
    assert report.exit_code == FAILED and "orders recorded as []" in report.problem


def test_a_torn_header_is_torn_with_nothing_intact(record, tmp_path):
    cut = tmp_path / "torn.jsonl"
    cut.write_bytes(record.read_bytes()[:30])
    report = audit(cut)
    assert report.exit_code == TORN and report.decisions == 0 and report.torn_line == 1


@contextlib.contextmanager
def small_disk(folder: Path, monkeypatch):
    """A 64 KiB file system that fills up: a loop-mounted tmpfs where `mount` works (CI runs as root),
    else the record's writes made to find a 64 KiB disk (a partial write, then ENOSPC)."""
    mounted = folder / "small"
    mounted.mkdir()
    done = subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={SMALL_DISK}", "tmpfs", str(mounted)],
                          capture_output=True)
    if done.returncode == 0:
        try:
            yield mounted
        finally:
            subprocess.run(["umount", str(mounted)], capture_output=True)
        return
    real_write, used = os.write, {"bytes": 0}

    def write(fd, data):
        room = SMALL_DISK - used["bytes"]
        if room <= 0:
            raise OSError(errno.ENOSPC, "No space left on device")
        written = real_write(fd, bytes(data[:room]))
        used["bytes"] += written
        return written

    monkeypatch.setattr("vdsg.record.os.write", write)
    yield mounted


def test_a_full_disk_leaves_whole_lines_and_an_audit_that_is_not_tampering(tmp_path, monkeypatch):
    with small_disk(tmp_path, monkeypatch) as disk:
        path = disk / "record.jsonl"
        run = build_run(RunConfig(engine="fake", orders=("hold fire",), timeout_s=60.0, world=ARENA), record_path=path)
        with pytest.raises(RecordError, match="disk full"):
            run.play()
        data = path.read_bytes()
        report = audit(path)
    assert 0 < len(data) <= SMALL_DISK
    whole, tail = data.split(b"\n")[:-1], data.split(b"\n")[-1]
    assert all(json.loads(line) for line in whole), "every line but the last is whole"
    assert tail == b"" or report.torn_line == len(whole) + 1, "at most one partial line, and only the last"
    assert report.exit_code in (PASSED, TORN) and report.decisions > 0, report.sentence()
    if report.exit_code == PASSED:
        assert not report.has_summary and "incomplete" in report.sentence()


def test_each_line_is_written_at_once_and_the_summary_is_fsynced(tmp_path, monkeypatch):
    synced = []
    real_fsync = os.fsync
    monkeypatch.setattr("vdsg.record.os.fsync", lambda fd: (synced.append(fd), real_fsync(fd)))
    path = tmp_path / "record.jsonl"
    run = build_run(RunConfig(engine="fake", timeout_s=1.0, world=ARENA), record_path=path)
    referee = run.referee
    sizes = []
    referee.hooks.on_decision.append(lambda obs, facts, line: sizes.append(path.stat().st_size))
    run.play()
    assert sizes == sorted(sizes) and sizes[0] > 0, "each decision line is on disk when the next stage runs"
    assert synced, "the summary was fsynced"


def _write_differently(monkeypatch, nth: int, write_nth) -> list:
    """The record's os.write as it is, but for its `nth` call, which `write_nth(real_write, fd,
    data)` makes; returns the list the calls are counted in."""
    real_write, calls = os.write, []

    def write(fd, data):
        calls.append(1)
        return write_nth(real_write, fd, data) if len(calls) == nth else real_write(fd, data)

    monkeypatch.setattr("vdsg.record.os.write", write)
    return calls


@pytest.mark.parametrize("fraction", [1.0, 0.5], ids=["after-the-line", "mid-line"])
def test_an_interrupt_during_a_write_leaves_a_chain_the_next_line_continues(tmp_path, monkeypatch, fraction):
    """A handler's exception lands between two bytecodes: right after a line's bytes went out (the
    chain not yet moved on), or between two pieces of one write. The next line still chains onto
    the last whole line; a half line is cut."""
    def cut_short(write, fd, data):
        write(fd, bytes(data[: int(len(data) * fraction)]))
        raise KeyboardInterrupt

    _write_differently(monkeypatch, 3, cut_short)
    path = tmp_path / "record.jsonl"
    with RecordWriter(path) as writer:
        for n in range(5):
            try:
                writer.write(NoteLine(text=f"line {n}"))
            except KeyboardInterrupt:
                pass
    lines = path.read_bytes().split(b"\n")
    assert lines.pop() == b"", "the file ends with a whole line"
    assert len(lines) == (5 if fraction == 1.0 else 4) == writer.lines
    assert [json.loads(line)["prev"] for line in lines] == [GENESIS] + [line_hash(line) for line in lines[:-1]]


def test_the_bench_stop_signal_during_a_decision_line_leaves_an_auditable_record(tmp_path, monkeypatch):
    """The bench's stop signal arrives as a decision line is written: the line is counted, and the
    interrupted summary and end line follow it on the chain (the audit passes)."""
    def then_stop(write, fd, data):
        done = write(fd, data)
        signal.raise_signal(STOP_SIGNAL)  # its handler runs at the next bytecode: the line is out
        return done

    calls = _write_differently(monkeypatch, 6, then_stop)

    def stop(signum, frame):
        signal.signal(STOP_SIGNAL, signal.SIG_IGN)
        raise KeyboardInterrupt

    previous = signal.signal(STOP_SIGNAL, stop)
    path = tmp_path / "record.jsonl"
    try:
        summary = build_run(RunConfig(engine="fake", timeout_s=60.0, world=ARENA), record_path=path).play()
    finally:
        signal.signal(STOP_SIGNAL, previous)
    report = audit(path)
    assert summary["outcome"] == "interrupted" and len(calls) > 6
    assert report.exit_code == PASSED and report.has_summary and report.decisions == summary["decisions"], report.sentence()


# --- signed records --------------------------------------------------------------------------------


def test_keygen_writes_a_private_key_only_its_owner_reads_and_never_overwrites(tmp_path):
    code, out, err = vdsg("keygen", "--out", str(tmp_path / "k"))
    assert code == 0, err
    private, public = tmp_path / "k" / "vdsg-record.key", tmp_path / "k" / "vdsg-record.pub"
    assert stat.S_IMODE(private.stat().st_mode) == 0o600
    assert b"PRIVATE KEY" in private.read_bytes() and b"PUBLIC KEY" in public.read_bytes()
    assert load_verifier(public).key_id in out
    before = private.read_bytes()
    code, out, err = vdsg("keygen", "--out", str(tmp_path / "k"))
    assert code == 2 and "already exists" in err and "Traceback" not in err
    assert private.read_bytes() == before


def test_a_signed_record_verifies_and_says_so(tmp_path, keys):
    path = fake_record(tmp_path, signer=load_signer(keys[0]))
    last = json.loads(path.read_bytes().split(b"\n")[-2])
    assert last["type"] == "signature" and last["key_id"] == load_verifier(keys[1]).key_id
    checked = audit(path, key=load_verifier(keys[1]))
    assert checked.exit_code == PASSED and "verified" in checked.sentence()
    unchecked = audit(path)
    assert unchecked.passed and "signature not checked" in unchecked.sentence()


def test_an_unsigned_record_says_its_integrity_rests_on_the_head(record, keys):
    report = audit(record)
    assert report.passed and "unsigned: its integrity rests on the head printed when the run ended" in report.sentence()
    with_key = audit(record, key=load_verifier(keys[1]))
    assert with_key.exit_code == FAILED and "the record is unsigned" in with_key.problem


def test_a_wrong_key_fails_naming_the_keys(tmp_path, keys):
    path = fake_record(tmp_path, signer=load_signer(keys[0]))
    _, other = generate(tmp_path / "other")
    report = audit(path, key=load_verifier(other))
    assert report.exit_code == FAILED and "not by the key given" in report.problem


def test_a_changed_signature_or_a_stripped_one_fails(tmp_path, keys):
    path = fake_record(tmp_path, signer=load_signer(keys[0]))
    raw = path.read_bytes().split(b"\n")[:-1]
    line = json.loads(raw[-1])
    line["signature"] = ("0" if line["signature"][0] != "0" else "1") + line["signature"][1:]
    raw[-1] = json.dumps(line, separators=(",", ":")).encode()
    forged = tmp_path / "forged.jsonl"
    forged.write_bytes(b"\n".join(raw) + b"\n")
    report = audit(forged, key=load_verifier(keys[1]))
    assert report.first_bad_line == len(raw) and "does not verify" in report.problem
    stripped = tmp_path / "stripped.jsonl"
    stripped.write_bytes(b"\n".join(raw[:-1]) + b"\n")
    assert "the record is unsigned" in audit(stripped, key=load_verifier(keys[1])).problem


def test_a_line_added_after_the_signature_fails(tmp_path, keys):
    path = fake_record(tmp_path, signer=load_signer(keys[0]))
    lines = tamper.load(path)
    lines.append({"type": "note", "text": "appended"})
    tamper.save(path, lines)
    report = audit(path)
    assert report.first_bad_line == len(lines) and "after the signature" in report.problem


def test_key_files_that_are_not_keys_are_one_line(tmp_path, keys):
    junk = tmp_path / "junk.pem"
    junk.write_text("not a key\n")
    for loader in (load_signer, load_verifier):
        with pytest.raises(KeyFileError, match="junk.pem"):
            loader(junk)
    with pytest.raises(KeyFileError, match="not a PEM public key"):
        load_verifier(keys[0])
    with pytest.raises(KeyFileError, match="cannot read"):
        load_signer(tmp_path / "missing.key")


def test_play_sign_and_audit_key_on_the_cli(tmp_path, keys):
    path = tmp_path / "run" / "record.jsonl"
    code, out, err = vdsg("play", "--engine", "wolf", "--timeout", "1", "--quiet", "--order", "hold fire",
                          "--record", str(path), "--sign", str(keys[0]))
    assert code == 0, err
    code, out, err = vdsg("audit", "--key", str(keys[1]), str(path))
    assert code == 0 and "verified" in out, out + err
    _, other = generate(tmp_path / "other")
    code, out, err = vdsg("audit", "--key", str(other), str(path))
    assert code == FAILED and "not by the key given" in out
    code, out, err = vdsg("play", "--engine", "wolf", "--timeout", "1", "--quiet", "--record",
                          str(tmp_path / "r2.jsonl"), "--sign", str(tmp_path / "missing.key"))
    assert code == 2 and "cannot read the private key" in err and not (tmp_path / "r2.jsonl").exists()


def test_bench_sign_signs_and_checks_every_record(tmp_path, keys):
    out_dir = tmp_path / "bench"
    code, out, err = vdsg("bench", "--engine", "wolf", "--seeds", "1", "--workers", "1", "--timeout", "1",
                          "--out", str(out_dir), "--sign", str(keys[0]), "--json")
    assert code == 0, err
    row = json.loads(out)["rows"][0]
    assert row["audit_passed"] and "verified" in row["audit"]


# --- the audit command -----------------------------------------------------------------------------


def test_audit_help_lists_the_exit_codes(capsys):
    with pytest.raises(SystemExit):
        main(["audit", "--help"])
    text = capsys.readouterr().out
    for code in (PASSED, FAILED, UNREADABLE, TORN):
        assert f"\n  {code}  " in text
    assert "torn" in text


def test_audit_exit_codes_on_the_cli(record, tmp_path, capsys):
    """Two audits through `main` in this process, two in a child process (the exit code the shell
    sees, for a torn record and for several records one of which fails)."""
    torn = tmp_path / "torn.jsonl"
    torn.write_bytes(record.read_bytes()[:-20])
    tampered = tmp_path / "tampered.jsonl"
    tamper.write_tampered(tampered, tamper.TAMPERINGS[0], tamper.load(record))
    assert main(["audit", str(record)]) == PASSED
    assert main(["audit", str(tampered)]) == FAILED
    capsys.readouterr()
    code, out, _ = vdsg("audit", str(torn))
    assert code == TORN and "torn last line" in out
    assert vdsg("audit", str(torn), str(tampered))[0] == FAILED


def test_malformed_lines_print_one_escaped_line_and_no_traceback(record, tmp_path):
    nested = tmp_path / "nested.jsonl"
    tamper.write_nested(nested, tamper.load(record))
    escaped = tmp_path / "escaped.jsonl"
    tamper.write_tampered(escaped, next(t for t in tamper.TAMPERINGS if "escape" in t.name), tamper.load(record))
    for path in (nested, escaped):
        code, out, err = vdsg("audit", str(path))
        assert code == FAILED and "Traceback" not in out + err
        assert "\x1b" not in out + err and "\x07" not in out + err
        assert len(out.strip().splitlines()) == 1
