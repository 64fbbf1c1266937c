# The README's two commands: `make demo` (build everything, run the main job) and
# `make test` (build everything, run every test). Both set up .venv/ first.
.PHONY: all setup demo test test-rust test-python clean

all: demo

setup:
	bash scripts/setup.sh

demo: setup
	.venv/bin/mapless demo --out out

test:
	bash scripts/test.sh

test-rust:
	cargo test --workspace --release --exclude mapless-py

test-python: setup
	.venv/bin/python -m pytest tests/python -q

clean:
	rm -rf .venv out python/mapless/_core*.so
