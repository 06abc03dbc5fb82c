# One virtual environment per checkout, created from the project's own files.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: run test studies docs docs-serve bench clean chromium postgresql node-opcua

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e ".[test,docs]"
	touch $(STAMP)

## run: set up, then plan, compile and wind the example 1 km quadrupole on the twin and write its report
SPEC := examples/strategic_quadrupole.toml
RUN_DIR := reports/quadrupole
run: $(STAMP)
	rm -rf $(RUN_DIR) && mkdir -p $(RUN_DIR)
	$(BIN)/fogwind coil plan $(SPEC) --json > $(RUN_DIR)/plan.json
	$(BIN)/fogwind program $(SPEC) --out $(RUN_DIR)/strategic_quadrupole.wind
	$(BIN)/fogwind wind $(RUN_DIR)/strategic_quadrupole.wind --out $(RUN_DIR)/run
	$(BIN)/fogwind report $(RUN_DIR)/run --out $(RUN_DIR)/tension
	@echo "report: $(RUN_DIR)/run/report.html (wind), $(RUN_DIR)/tension (tension analysis)"

## chromium: Debian's chromium, which the console's browser tests drive (installed when missing; needs root)
CHROMIUM := /usr/bin/chromium
chromium:
	@if [ ! -x $(CHROMIUM) ]; then \
	  echo "installing Debian's chromium for the console's browser tests (log: chromium-install.log)"; \
	  (apt-get install -y -q chromium || (apt-get update -q && apt-get install -y -q chromium)) \
	    > chromium-install.log 2>&1 || echo "chromium could not be installed: the browser tests will be skipped"; \
	fi

## postgresql: Debian's PostgreSQL server, which the coil database's tests start a throwaway cluster of
## (installed when missing; needs root); the tests skip with the reason only if it could not be installed
postgresql:
	@if ! ls /usr/lib/postgresql/*/bin/initdb > /dev/null 2>&1; then \
	  echo "installing Debian's postgresql for the coil database's tests (log: postgresql-install.log)"; \
	  (apt-get install -y -q postgresql || (apt-get update -q && apt-get install -y -q postgresql)) \
	    > postgresql-install.log 2>&1 || echo "postgresql could not be installed: the PostgreSQL tests will be skipped"; \
	fi

## node-opcua: the foreign OPC UA stack the interop tests drive, from tests/opcua/node's lockfile (npm ci;
## installed when missing; without npm the interop tests are skipped, saying so)
NODE_OPCUA := tests/opcua/node
node-opcua:
	@if [ ! -d $(NODE_OPCUA)/node_modules/node-opcua ]; then \
	  if command -v npm > /dev/null; then \
	    echo "installing node-opcua from $(NODE_OPCUA)/package-lock.json (log: $(NODE_OPCUA)/npm-install.log)"; \
	    (cd $(NODE_OPCUA) && npm ci --no-audit --no-fund > npm-install.log 2>&1) \
	      || echo "npm ci failed (see $(NODE_OPCUA)/npm-install.log): the node-opcua tests will fail"; \
	  else echo "npm is not installed: the node-opcua interop tests will be skipped"; fi; \
	fi

## test: set up, run the whole test suite (the browser tests on Debian's chromium, the coil database's on a
## PostgreSQL server they start, the OPC UA interop tests on node-opcua), then build the docs site (--strict)
test: $(STAMP) chromium postgresql node-opcua
	$(BIN)/python -m pytest -q
	$(MAKE) --no-print-directory docs

## studies: the thesis model's calibration (ABC-SMC on 2 local dask workers, about 20 min; results in
## reports/calibration, `--ship` to make them the model's), then the long tests only (marked slow: the
## reduced calibration end to end, both thesis reproductions); `make test` runs those tests too
studies: $(STAMP)
	$(BIN)/python studies/calibrate_thesis.py --out reports/calibration
	$(BIN)/python -m pytest -q -m slow

## docs: regenerate the reference pages from the code, then build the site into build/site (--strict)
docs: $(STAMP)
	$(BIN)/python tools/gen_reference.py > /dev/null
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs build --strict --quiet
	@echo "docs: build/site/index.html"

## docs-serve: build and serve the site on http://127.0.0.1:8000 (reloads on edits)
docs-serve: $(STAMP)
	$(BIN)/python tools/gen_reference.py > /dev/null
	NO_MKDOCS_2_WARNING=1 $(BIN)/mkdocs serve --strict -a 127.0.0.1:8000

## bench: run every benchmark (prints its figures and its peers')
bench: $(STAMP)
	for b in benchmarks/*.py; do echo "== $$b"; $(BIN)/python $$b; done

clean:
	rm -rf $(VENV) reports runs build serve chromium-install.log postgresql-install.log $(NODE_OPCUA)/node_modules $(NODE_OPCUA)/npm-install.log
