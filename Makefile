# Entry points, each doing its own set-up on a fresh machine (the install: requirements.lock's exact
# versions and hashes; `make lock` writes it again from pyproject.toml's ranges):
#   make repro   install the project into .venv, then `dvc repro`: every figure at the paper's sizes
#   make quick   install, then the figure pipeline at the quick profile's sizes (figures/quick/)
#   make test    install the project into .venv, then lint and the fast tests (`-m "not slow"`)
#   make test-all  the quick pipeline, then lint and every test: the slow ones, and those that read
#                the quick pipeline's outputs (CI runs all of these)
#   make rl-reference  the learners against published results on standard tasks (minutes; not CI)
#   make tune    the tuning search of every learned scheme (tuning/dvc.yaml, figures/tuning.*; about an
#                hour, not part of `make repro`: its winners are in params.yaml's learning.tuned)
#   make push    send the run stores and expert data of both profiles to the DVC remote (.dvc/config)
#   make pull    fetch them: `dvc repro` then redraws a figure without recomputing its runs
#   make metrics every figure's headline numbers as small tables (both profiles)
VENV ?= .venv
BIN := $(VENV)/bin

.PHONY: install lock repro quick tune test test-all rl-reference lint push pull metrics

install: $(VENV)/.installed

# the exact versions and hashes of requirements.lock (the CPU build of torch among them: no
# resolver can swap in a CUDA build; pip finds torch 2.13.0+cpu through the machine's find-links,
# /opt/wheels here, elsewhere PIP_FIND_LINKS=https://download.pytorch.org/whl/cpu/torch/, and the
# hash pins that file), then the project itself without its dependencies; pip check fails if the
# lock misses one
$(VENV)/.installed: pyproject.toml requirements.lock
	python3 -m venv $(VENV)
	{ $(BIN)/python -m pip install -q --require-hashes --no-deps -r requirements.lock && \
	  $(BIN)/python -m pip install -q --no-deps --no-build-isolation -e . && \
	  $(BIN)/python -m pip check; } > $(VENV)/pip.log 2>&1 || { tail -n 40 $(VENV)/pip.log; exit 1; }
	touch $@

# requirements.lock again from pyproject.toml's ranges (pip-tools in a venv of its own, so that the
# project's venv holds the lock and nothing else): the newest versions the ranges admit, torch
# held at the CPU build (found through the machine's find-links), every file's sha256
lock:
	python3 -m venv .venv-lock
	.venv-lock/bin/python -m pip install -q "pip-tools>=7.4"
	echo "torch==2.13.0+cpu" > .venv-lock/torch-cpu.txt
	CUSTOM_COMPILE_COMMAND="make lock" .venv-lock/bin/pip-compile --quiet --upgrade --extra dev --generate-hashes \
	  --allow-unsafe --strip-extras --no-emit-index-url --no-emit-find-links -c .venv-lock/torch-cpu.txt \
	  -o requirements.lock pyproject.toml

repro: install
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/dvc repro

quick: install
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/dvc repro quick/dvc.yaml

tune: install
	PATH="$(abspath $(BIN)):$$PATH" $(BIN)/dvc repro tuning/dvc.yaml

lint: install
	$(BIN)/ruff check aisle tests benchmarks notebooks
	$(BIN)/ruff format --check aisle tests benchmarks

test: lint
	$(BIN)/python -m pytest -m "not slow"

test-all: lint quick
	$(BIN)/python -m pytest

# the learners against published results on standard tasks (CartPole, Pendulum): minutes, not CI
rl-reference: install
	$(BIN)/python -m pytest -m rl_reference -v

push: install
	$(BIN)/dvc push
	$(BIN)/dvc push quick/dvc.yaml
	$(BIN)/dvc push tuning/dvc.yaml

# the remote must exist and hold objects: dvc pull from a missing one says "Everything is up to
# date" and exits 0 having fetched nothing
pull: install
	$(BIN)/aisle experiments remote
	$(BIN)/dvc pull --allow-missing
	$(BIN)/dvc pull --allow-missing quick/dvc.yaml
	$(BIN)/dvc pull --allow-missing tuning/dvc.yaml

metrics: install
	$(BIN)/aisle experiments metrics --profile paper
	$(BIN)/aisle experiments metrics --profile quick
