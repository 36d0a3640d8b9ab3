# Two commands do everything from a fresh clone:
#   make book   render the book into _build/html
#   make test   run every test (unit tests, doctests, notebooks)
# Both create .venv from environment.txt (plus an editable batlib) when it is missing.

PYTHON ?= $(shell command -v python3.11 || command -v python3)
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: book test bench clean venv

venv: $(STAMP)

$(STAMP): environment.txt pyproject.toml
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet -r environment.txt
	$(PY) -m pip install --quiet --no-deps --no-build-isolation -e .
	$(PY) -m ipykernel install --sys-prefix --name python3 --display-name "Python 3 (batlib)"
	touch $(STAMP)

book: $(STAMP)
	$(VENV)/bin/jupyter-book build . --all --warningiserror --keep-going --path-output .

test: $(STAMP)
	$(PY) -m pytest -v

bench: $(STAMP)
	$(PY) benchmarks/bench_analyze.py

clean:
	rm -rf _build .pytest_cache .hypothesis
