# Entry points, each doing its own set-up on a fresh machine:
#   make repro   install the project into .venv, then `dvc repro`: every figure at the paper's sizes
#   make quick   install, then the figure pipeline at the quick profile's sizes (figures/quick/)
#   make test    install the project into .venv, then lint and the fast tests (`-m "not slow"`)
#   make test-all  the quick pipeline, then lint and every test: the slow ones, and those that read
#                the quick pipeline's outputs (CI runs all of these)
#   make push    send the run stores and expert data of both profiles to the DVC remote (.dvc/config)
#   make pull    fetch them: `dvc repro` then redraws a figure without recomputing its runs
#   make metrics every figure's headline numbers as small tables (both profiles)
VENV ?= .venv
BIN := $(VENV)/bin

.PHONY: install repro quick test test-all lint push pull metrics

install: $(VENV)/.installed

$(VENV)/.installed: pyproject.toml
	python3 -m venv $(VENV)
	$(BIN)/python -m pip install -q -e ".[dev]" > $(VENV)/pip.log 2>&1 || { tail -n 40 $(VENV)/pip.log; exit 1; }
	touch $@

repro: install
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/dvc repro

quick: install
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/dvc repro quick/dvc.yaml

lint: install
	$(BIN)/ruff check aisle tests benchmarks notebooks
	$(BIN)/ruff format --check aisle tests benchmarks

test: lint
	$(BIN)/python -m pytest -m "not slow"

test-all: lint quick
	$(BIN)/python -m pytest

push: install
	$(BIN)/dvc push
	$(BIN)/dvc push quick/dvc.yaml

pull: install
	$(BIN)/dvc pull --allow-missing
	$(BIN)/dvc pull --allow-missing quick/dvc.yaml

metrics: install
	$(BIN)/aisle experiments metrics --profile paper
	$(BIN)/aisle experiments metrics --profile quick
