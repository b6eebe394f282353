# fowt_mdao: `make demo` and `make test` work on a fresh clone with only Python 3.11 installed.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
DEMO   := $(VENV)/.installed-demo

.PHONY: demo test test-slow lint bench bench-speed bench-mpi clean

# `make demo` needs only what `run` needs; `make test` adds the extras the tests use.
$(DEMO): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e .
	touch $(DEMO)

$(STAMP): pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -e ".[test,train,mpi]"
	touch $(STAMP) $(DEMO)

demo: $(DEMO)
	$(VENV)/bin/fowt-mdao run cases/verification.yaml --design inputs/oc3_reference.yaml --save-timeseries \
		--out results/verification

test: $(STAMP)
	$(VENV)/bin/ruff check fowt_mdao tests benchmarks examples
	$(PY) -m pytest

test-slow: $(STAMP)
	$(PY) -m pytest -m slow

bench: $(STAMP)
	$(PY) benchmarks/bench_c1.py $(if $(RAFT_PYTHON),--raft-python $(RAFT_PYTHON),)

bench-speed: $(STAMP)
	$(PY) benchmarks/bench_speed.py $(if $(RAFT_PYTHON),--raft-python $(RAFT_PYTHON),)

bench-mpi: $(STAMP)
	$(PY) benchmarks/bench_mpi.py

clean:
	rm -rf $(VENV) results .pytest_cache
