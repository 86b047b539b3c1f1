"""`vdsg report`: one PNG page from a play record and from a bench folder (opened with Pillow); bad input."""

from __future__ import annotations

import json

import numpy as np
import pytest
from PIL import Image

from tests.runtime.fixtures import ARENA, fake_run
from vdsg.bench.table import report_json, row_from_summary, summarise
from vdsg.cli import main
from vdsg.report import DPI, PAGE_INCHES

PAGE = (int(PAGE_INCHES[0] * DPI), int(PAGE_INCHES[1] * DPI))


def opened(path) -> np.ndarray:
    image = Image.open(path)
    assert image.format == "PNG" and image.size == PAGE
    pixels = np.asarray(image.convert("RGB"))
    assert (pixels.min(axis=2) < 200).mean() > 0.01  # drawn on, not a blank page
    return pixels


def test_a_play_record_gives_one_page(tmp_path, capsys):
    summary, record = fake_run(tmp_path, ["hold fire", "only use the shotgun"], max_decisions=120)
    out = tmp_path / "page.png"
    capsys.readouterr()  # the fake run's own summary
    assert main(["report", str(record), "-o", str(out)]) == 0
    assert capsys.readouterr().out.strip() == f"report: {out}"
    opened(out)


def test_a_record_without_decisions_or_orders_still_draws(tmp_path):
    _, record = fake_run(tmp_path, max_decisions=1)
    assert main(["report", str(record)]) == 0
    opened(tmp_path / "record.png")


def test_a_bench_folder_gives_one_page_with_a_row_per_map(tmp_path, capsys):
    rows = []
    for m, things in (("ARENA", ARENA), ("EMPTY", ())):
        for seed in (1, 2):
            summary, record = fake_run(tmp_path / f"{m}-{seed}", things=things, seed=seed, max_decisions=60)
            rows.append(row_from_summary(seed, summary, record=str(record), map=m))
    (tmp_path / "bench.json").write_text(json.dumps(report_json(rows, summarise(rows), {
        "config": {"engine": "fake", "actor": "rules"}, "seeds": [1, 2], "maps": ["ARENA", "EMPTY"]})))
    capsys.readouterr()
    assert main(["report", str(tmp_path)]) == 0
    assert capsys.readouterr().out.strip() == f"report: {tmp_path / 'bench.png'}"
    opened(tmp_path / "bench.png")


@pytest.mark.parametrize("content, said", [
    (None, "holds no bench.json"),
    ("{not json", "is not JSON"),
    ('{"rows": [{"seed": 1}]}', "is not a bench report"),
])
def test_a_folder_that_is_not_a_bench_is_one_line(tmp_path, capsys, content, said):
    if content is not None:
        (tmp_path / "bench.json").write_text(content)
    assert main(["report", str(tmp_path)]) == 2
    err = capsys.readouterr().err
    assert err.startswith("vdsg: ") and said in err and err.count("\n") == 1


def test_a_missing_source_or_a_bad_record_is_one_line(tmp_path, capsys):
    assert main(["report", str(tmp_path / "nothing.jsonl")]) == 2
    assert "does not exist" in capsys.readouterr().err
    (tmp_path / "r.jsonl").write_text('{"type": "header", "format": "vdsg-record/1"}\n')
    assert main(["report", str(tmp_path / "r.jsonl")]) == 2
    err = capsys.readouterr().err
    assert "`vdsg-record/1` record" in err and err.count("\n") == 1


def test_an_output_that_is_no_image_format_is_one_line(tmp_path, capsys):
    _, record = fake_run(tmp_path, max_decisions=2)
    capsys.readouterr()
    assert main(["report", str(record), "-o", str(tmp_path / "page.txt")]) == 2
    err = capsys.readouterr().err
    assert err.startswith("vdsg: cannot write `") and err.count("\n") == 1
