# Two commands do all the set-up on a fresh machine: `make test` and `make play`.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: test play check-spec bench clean

$(BIN)/python:
	$(PYTHON) -m venv $(VENV)

$(STAMP): $(BIN)/python pyproject.toml
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

# Python may keep compiled modules (__pycache__, ignored by git) even where the environment says
# not to: the suite starts ~200 Python processes, and compiling vdsg afresh in each cost ~0.5 s.
test: $(STAMP)
	env -u PYTHONDONTWRITEBYTECODE $(BIN)/python -m pytest -q -n auto

# The main job: one episode of Freedoom E1M1 (skill 3) under a standing order, then its record audited.
PLAY_ORDER ?= only use the shotgun
PLAY_SEED  ?= 1
PLAY_RUN   := runs/play-$(shell date +%Y%m%d-%H%M%S)

play: $(STAMP)
	$(BIN)/vdsg play --seed $(PLAY_SEED) --order "$(PLAY_ORDER)" --record $(PLAY_RUN)/record.jsonl
	$(BIN)/vdsg audit $(PLAY_RUN)/record.jsonl

check-spec: $(STAMP)
	$(BIN)/vdsg check-spec

bench: $(STAMP)
	$(BIN)/vdsg bench --engine doom --map E1M1 --skill 3 --seeds 10

clean:
	rm -rf $(VENV) build *.egg-info
