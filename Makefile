# fowt_mdao: `make demo` and `make test` work on a fresh clone with only Python 3.11 installed.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
DEMO   := $(VENV)/.installed-demo

.PHONY: demo test test-slow lint bench bench-speed bench-mpi mooring-datasets clean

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

# The mooring surrogate's three training datasets (not committed): each run resumes where it stopped,
# and mooring-report refuses records that are not the shipped model's samples.
mooring-datasets: $(STAMP)
	for name in "" _taut _swell; do \
		$(VENV)/bin/fowt-mdao mooring-dataset datasets/mooring_dataset$$name.yaml --out datasets/mooring$$name || exit 1; \
	done
	$(VENV)/bin/fowt-mdao mooring-report --out reports/mooring_surrogate.md --figures reports/figures

clean:
	rm -rf $(VENV) results .pytest_cache
