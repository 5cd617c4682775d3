# Two set-up commands for a newcomer: `make lab` (the main job) and `make test`.
# Both create, or refresh when pyproject.toml or environment.txt changed, the same .venv,
# installed with environment.txt as pip constraints so notebook outputs are reproducible.
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed

.PHONY: venv lab test test-fast bench clean

$(STAMP): pyproject.toml environment.txt
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -c environment.txt pip
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -c environment.txt -e ".[test,units]"
	touch $(STAMP)

venv: $(STAMP)

lab: $(STAMP)
	$(BIN)/jupyter lab --ip=127.0.0.1 --no-browser --notebook-dir=notebooks

# The whole suite: unit, property and data tests, doctests of the package, and the stored
# outputs of every notebook under strict nbval.
test: $(STAMP)
	$(BIN)/python -m pytest
	$(BIN)/python -m pytest --nbval --nbval-sanitize-with notebooks/sanitize.cfg notebooks/ -p no:cacheprovider

test-fast: $(STAMP)
	$(BIN)/python -m pytest -m "not slow"

bench: $(STAMP)
	$(BIN)/python tests/benchmarks/run.py

clean:
	rm -rf $(VENV) dist build
