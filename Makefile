# Set-up and the entry points. Each creates .venv on first use and installs the project into it.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
JOBS ?= 2

.PHONY: demo test check lint format bench clean

# Python writes the bytecode of what it imports, once, even where the environment says not to
# (PYTHONDONTWRITEBYTECODE): each process would otherwise recompile its imports (~5 s each), and
# compiling every installed package up front instead takes 21 s (1.4 GB of packages, most
# never imported by a run).
unexport PYTHONDONTWRITEBYTECODE

# uv installs the wheels in a few seconds (pip takes 51 s here, its bytecode included); pip does
# it where uv cannot be installed.
$(STAMP): pyproject.toml
	test -d $(VENV) || $(PY) -m venv $(VENV)
	($(BIN)/python -m pip install --quiet uv && $(BIN)/uv pip install --quiet --python $(BIN)/python \
		-e ".[dev]") \
		|| $(BIN)/python -m pip install --quiet -e ".[dev]"
	touch $(STAMP)

# The main job: the paper's three studies on both backends, cross-validated; report in out/.
demo: $(STAMP)
	MUJOCO_GL=$${MUJOCO_GL:-egl} $(BIN)/softsnake paper --out out/

# One BLAS thread per test process: $(JOBS) workers on as many cores, each with OpenBLAS's own
# spinning threads, slow its small eigenvalue problems (the step derivation) a hundredfold.
ONE_THREAD := OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 MKL_NUM_THREADS=1

# Everything: lint, then every test on $(JOBS) cores (CI runs this); tests of one xdist_group
# (the Warp tests: warp compiles its kernels once per process) share a worker.
test: lint
	$(ONE_THREAD) $(BIN)/python -m pytest -q -n $(JOBS) --dist loadgroup

# The edit loop: lint and the fast tier (tests not marked slow), on $(JOBS) cores.
check: lint
	$(ONE_THREAD) $(BIN)/python -m pytest -q -n $(JOBS) -m "not slow"

lint: $(STAMP)
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

format: $(STAMP)
	$(BIN)/ruff format .
	$(BIN)/ruff check --fix .

bench: $(STAMP)
	for b in reference mujoco mujoco_tradeoff volume ground instructions env warp render sweep; do MUJOCO_GL=$${MUJOCO_GL:-egl} $(BIN)/python benchmarks/$$b.py || exit 1; done

clean:
	rm -rf $(VENV) out .pytest_cache .ruff_cache
