# The README's two commands: `make demo` (build everything, run the main job) and
# `make test` (build everything, run every test). Both set up .venv/ first.
.PHONY: all setup demo test test-rust test-python clean

all: demo

setup:
	bash scripts/setup.sh

# The main job: the example pictures (mapless demo), then the default experiment spec shipped
# with the package into out/results.sqlite (resumable: a second `make demo` finishes what is
# missing) and its report, out/report.html (plots embedded) and out/report.md.
demo: setup
	.venv/bin/mapless demo --out out
	.venv/bin/mapless bench --default --db out/results.sqlite --resume --report out/report.html
	.venv/bin/mapless report out/results.sqlite -o out/report.md

test:
	bash scripts/test.sh

test-rust:
	cargo test --workspace --release --exclude mapless-py

test-python: setup
	.venv/bin/python -m pytest tests/python -q

clean:
	rm -rf .venv out python/mapless/_core*.so
