# Quick start: `make run` (main job) and `make test` (test suite). Each sets up .venv itself.
# `make run` needs only the light core install; `make test` adds every extra ([test,all]).
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
CORE := $(VENV)/.core-installed
STAMP := $(VENV)/.installed

.PHONY: run test lint bench clean

$(CORE): pyproject.toml
	$(PY) -m venv $(VENV)
	$(BIN)/pip install --quiet --upgrade pip
	$(BIN)/pip install --quiet -e .
	touch $(CORE)

# [all]: console, exports, sweeps and the local LLM (llama.cpp built portably: a native
# build segfaults on AVX-512/AMX machines)
$(STAMP): $(CORE)
	CMAKE_ARGS="-DGGML_NATIVE=OFF" $(BIN)/pip install --quiet -e ".[test,all]"
	touch $(STAMP)

run: $(CORE)
	$(BIN)/uavgent run police-chase-1 --out runs/police-chase-1

test: $(STAMP)
	$(BIN)/python -m pytest -q -n 2

lint: $(STAMP)
	$(BIN)/ruff check . && $(BIN)/ruff format --check .

bench: $(CORE)
	$(BIN)/python benchmarks/inner_loop.py

clean:
	rm -rf $(VENV) runs .pytest_cache
