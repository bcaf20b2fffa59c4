# Quick start: `make run` (main job) and `make test` (test suite). Each sets up .venv itself.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: run test lint bench clean

$(STAMP): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	# [all]: console, exports, sweeps and the local LLM (llama.cpp built portably: a native
	# build segfaults on AVX-512/AMX machines)
	CMAKE_ARGS="-DGGML_NATIVE=OFF" $(BIN)/pip install --quiet -e ".[test,all]"
	touch $(STAMP)

run: $(STAMP)
	$(BIN)/uavgent run police-chase-1 --out runs/police-chase-1

test: $(STAMP)
	$(BIN)/python -m pytest -q -n 2

lint: $(STAMP)
	$(BIN)/ruff check . && $(BIN)/ruff format --check .

bench: $(STAMP)
	$(BIN)/python benchmarks/inner_loop.py

clean:
	rm -rf $(VENV) runs .pytest_cache
