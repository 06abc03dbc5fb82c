# One virtual environment per checkout, created from the project's own files.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: run test bench clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e ".[test]"
	touch $(STAMP)

## run: set up and run the main job on the digital twin, writing its report
run: $(STAMP)
	$(BIN)/fogwind reproduce chapter4 --out reports/chapter4

## test: set up and run the whole test suite
test: $(STAMP)
	$(BIN)/python -m pytest -q

## bench: run every benchmark (prints its figures and its peers')
bench: $(STAMP)
	for b in benchmarks/*.py; do echo "== $$b"; $(BIN)/python $$b; done

clean:
	rm -rf $(VENV) reports runs
