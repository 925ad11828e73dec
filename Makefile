# Relativistic Springs: build, serve and test. `make help` lists the targets.
.PHONY: help setup setup-build dist serve test test-native test-unit test-wasm test-e2e bench bench-accuracy bench-web figures clean

PORT ?= 8000
# The wasm-bindgen-test suites: every tests/web*.rs file.
WASM_TESTS := $(foreach t,$(basename $(notdir $(wildcard tests/web*.rs))),--test $(t))

help:
	@echo "make serve   build the site and serve it at http://127.0.0.1:$(PORT)/"
	@echo "make test    every test: native, JavaScript units in Node, wasm in headless Chromium, end-to-end"
	@echo "make dist    the deployable static site in dist/"
	@echo "make bench   the native benchmark (steps per second)"
	@echo "make bench-accuracy  error against CPU time of the two-mass methods, RK4's convergence, memory"
	@echo "make bench-web  the page's benchmark in headless Chromium (frame time, size)"
	@echo "make figures the thesis figures as CSV and SVG in target/figures/"

setup-build:
	@scripts/setup.sh build

setup:
	@scripts/setup.sh test

dist: setup-build
	@scripts/build-dist.sh

serve: dist
	@node scripts/serve.mjs dist $(PORT)

test: setup
	@scripts/test-all.sh

test-native:
	cargo test

# The page's JavaScript modules on their own, in Node (no browser, no build).
test-unit:
	node --test tests/unit/

test-wasm: setup
	wasm-pack test --headless --chrome -- $(WASM_TESTS)

test-e2e: dist setup
	node --test --test-concurrency=1 tests/e2e/

bench:
	cargo bench --bench steps

# Work against precision (adaptive, RK4, thesis), RK4's convergence on the combined run, memory.
bench-accuracy:
	cargo bench --bench accuracy

# The page's benchmark in headless Chromium: frame time, figure recompute, wasm steps/s, size.
bench-web: dist setup
	node tests/e2e/bench-web.mjs

figures:
	cargo run --release --bin springs -- figures --out target/figures

clean:
	cargo clean
	rm -rf dist pkg
