# Set-up and the two entry points. Both create .venv on first use and install the project into it.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test lint format bench clean

$(STAMP): pyproject.toml
	test -d $(VENV) || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

# Until the cross-validation report (issue 4) exists, the main job runs the paper's three
# studies on the reference model and saves their trajectories under out/.
demo: $(STAMP)
	for s in drop gait1 gait2; do $(BIN)/softsnake simulate --backend reference --scenario $$s --out out/$$s-reference.npz || exit 1; done

test: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .
	$(BIN)/python -m pytest -q

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

format: $(STAMP)
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

bench: $(STAMP)
	$(BIN)/python benchmarks/reference.py

clean:
	rm -rf $(VENV) out .pytest_cache .ruff_cache
