# eps-fmu: the README's two commands are `make demo` and `make test`; each does all set-up first.
SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
CARGO ?= cargo

.PHONY: all examples docs grip planted-bugs plant-family setup system-deps fmus platform-hosts platform-hosts-build spread spread-scaling soak demo docs-check ecu steady-sine test test-rust test-python bench error-budget tune model-descriptions memcheck memcheck-short memcheck-run pytest mutants clean

all: demo

system-deps:
	@tools/ensure-system-deps.sh

$(VENV)/.installed: requirements.txt | system-deps
	python3 -m venv $(VENV)
	$(PY) -m pip install --quiet --no-compile --disable-pip-version-check -r requirements.txt
	touch $@

setup: system-deps $(VENV)/.installed

# The packaging tool, in the tools profile (Cargo.toml) with the Rust tests' features: the tests,
# the memcheck host and this tool then share one build of the library crate and its dependencies
# (the test-only panic probe it carries is never packaged: each FMU's library is built on its own).
TEST_FEATURES := --profile tools --features eps-fmu/panic-probe
PACKAGING := $(CARGO) run --quiet -p packaging $(TEST_FEATURES)

# Builds the FMUs' libraries and writes target/fmu/*.fmu. Three things at once, cold: the Python
# environment installs (mostly downloads), fmu-libs (packaging/libs, a crate without dependencies,
# in a target folder of its own) builds the libraries into their cache, and the packaging tool
# compiles; then the tool packs the FMUs from the cache. The venv is there when this target is done.
fmus: system-deps
	$(MAKE) --no-print-directory $(VENV)/.installed & venv=$$!; \
	$(CARGO) run --profile tools --quiet --target-dir target/fmu-build/tool -p fmu-libs & libs=$$!; \
	$(CARGO) build --quiet -p packaging $(TEST_FEATURES); tool=$$?; \
	wait $$libs; libs=$$?; \
	if [ $$tool = 0 ] && [ $$libs = 0 ]; then $(PACKAGING); built=$$?; else built=1; fi; \
	wait $$venv && exit $$built

# The replay host (tests/replay-host, a crate of its own that knows the FMUs through the C ABI alone) for each platform the FMUs carry, which the platform
# tests run natively, under Wine and under qemu-aarch64.
platform-hosts: fmus
	$(MAKE) --no-print-directory platform-hosts-build

# The same without the FMUs as a prerequisite: make test runs it beside valgrind, which reads the
# packaged FMUs; through `fmus` it re-packaged them there, rewriting the zips under the memcheck
# host ("FMU is a zip: InvalidArchive", seen on a fresh clone 2026-12-25).
platform-hosts-build:
	$(PACKAGING) -- --platform-hosts

# The coupled validation: every scenario, its table and plots under results/, then the grip runs.
demo: fmus
	$(PY) validation/run.py all --write-docs
	$(PY) validation/grip.py --population $(GRIP_SAMPLES) --write-docs

# Grip from the rack force (validation/grip.py, issue 28): the grip scenarios on the car with a
# Magic Formula tyre, cold and warm, and GRIP_SAMPLES samples of the tolerances (two processes,
# about 12 s per sample); tables into docs/grip.md and the README, plots in results/grip/.
GRIP_SAMPLES ?= 40
grip: fmus
	$(PY) validation/grip.py --population $(GRIP_SAMPLES) --write-docs

# valgrind runs on one core: the replay hosts of the platforms build on the other meanwhile (make
# -j2, each target's output kept together; the memcheck host is built first, as cargo builds one
# thing at a time in a target folder).
test: fmus test-rust
	$(CARGO) build --quiet --example memcheck_host $(TEST_FEATURES)
	$(MAKE) --no-print-directory -j2 --output-sync=target memcheck-run MEMCHECK_CYCLES=50 platform-hosts-build examples
	$(MAKE) --no-print-directory pytest

# The full staleness check of the validation's and the ECU's tables: reruns `validation/run.py all`
# (about 4 min) and `validation/ecu.py --check-docs` (about 2 min) and compares every generated
# table; make test compares the sources' fingerprints only.
docs-check: fmus
	EPS_DOCS_RERUN=1 $(PY) -m pytest tests/python/test_validation_suite.py tests/python/test_ecu.py -q \
		-k 'readme_validation_tables or ecu_tables_of_the_readme'

# The Rust tests build the library with the test-only model that panics on purpose (feature
# panic-probe, never packaged), so the panic guard's tests load the library cargo built beside
# them; the packaging tool and the memcheck host are built with the same profile and features and
# reuse that build.
test-rust: setup
	$(CARGO) test --workspace $(TEST_FEATURES)

# The long run inside make test covers 4 simulated minutes (6 until 2026-12-25: make test's 10 minutes); `make soak` the full hour. Two pytest
# workers (pytest-xdist; the tests that share a costly fixture one group on one worker), the slowest
# tests first (tests/python/conftest.py); the ten slowest are printed.
test-python: fmus platform-hosts examples
	$(MAKE) --no-print-directory pytest

# The Python tests alone, on what is built (make test has built it just before).
pytest:
	EPS_SOAK_MINUTES=4 $(PY) -m pytest tests/python -q -n 2 --dist loadgroup --durations=10

soak: fmus
	EPS_SOAK_MINUTES=60 $(PY) -m pytest tests/python/test_soak.py -q -s

# valgrind memcheck over a coupled run and MEMCHECK_CYCLES instantiate/free cycles of each packaged
# FMU (1,000; `make test` runs 50, about 8 s instead of 2.5 min here).
MEMCHECK_CYCLES ?= 1000
memcheck: fmus
	$(CARGO) build --quiet --example memcheck_host $(TEST_FEATURES)
	$(MAKE) --no-print-directory memcheck-run

# valgrind over the memcheck host as built (by `make memcheck`, or by make test's Rust tests).
memcheck-run:
	MEMCHECK_CYCLES=$(MEMCHECK_CYCLES) valgrind --quiet --error-exitcode=3 --leak-check=full \
		--show-leak-kinds=definite,indirect --errors-for-leak-kinds=definite,indirect target/tools/examples/memcheck_host

memcheck-short: fmus
	$(MAKE) --no-print-directory memcheck MEMCHECK_CYCLES=50

# The parameter-spread study on Dask (validation/spread.py): SPREAD_SAMPLES samples of the plant's
# tolerances (validation/tolerances.toml), every scenario at full length, both observers; a
# LocalCluster with one worker per core. Summary and plots in results/spread/ and the README.
SPREAD_SAMPLES ?= 200
spread: fmus
	$(PY) validation/spread.py --samples $(SPREAD_SAMPLES) --write-docs

# Runs per second of a 10-sample study on 1 and 2 workers (README).
spread-scaling: fmus
	$(PY) validation/spread.py --samples 10 --scaling --write-docs

# The observer's core on the ECU targets (rfo-core, its C API rfo-ecu, ecu/run.c): built for a
# Cortex-M7 and a Cortex-M4F, run under qemu-system-arm on a recorded car and bench run and compared
# bit for bit with linux64 and the FMU, in f64 and in f32; one hour of the car on linux64, f32 against
# f64; prints footprint, stack and instructions per sample.
# ECU_DOCS=1 writes the table into docs/ecu.md and the README; make test runs a short form.
ecu: fmus
	$(PY) validation/ecu.py --hour $(if $(ECU_DOCS),--write-docs)

# The C host of examples/c (dlopen, no FMI header); tests/python/test_examples.py runs it.
examples: target/examples/host

target/examples/host: examples/c/host.c examples/c/fmi2_host.h
	mkdir -p target/examples
	$(CC) -O2 -std=c11 -Wall -Wextra -Werror -o $@ $< -ldl -lm

# The real-time mode's timing host (benches/realtime_host.c), run by make bench.
target/examples/realtime_host: benches/realtime_host.c examples/c/fmi2_host.h
	mkdir -p target/examples
	$(CC) -O2 -std=c11 -Wall -Wextra -Werror -o $@ $< -ldl -lm

# The variable tables of README.md and docs/ from the models' tables (a test holds them to it).
docs: setup
	$(PACKAGING) -- --write-docs

# Speed figures (printed; nothing is asserted on time): the Rust bench, then the real-time mode in
# a plain C host (validation/realtime_bench.py). BENCH_DOCS=1 writes both into docs/plant.md.
bench: fmus target/examples/realtime_host
	$(CARGO) bench --bench speed
	$(PY) validation/realtime_bench.py $(if $(BENCH_DOCS),--write-docs)

# The plant's accuracy promise on more members of the property family than make test's 50 (the
# worst seen, printed and written into the README), then solver configurations compared on 36
# members (docs/plant.md).
PLANT_FAMILY_MEMBERS ?= 500
plant-family: fmus
	$(PY) validation/plant_family.py --promise-members $(PLANT_FAMILY_MEMBERS) --members 36 --write-docs

# Why the bench torque sweep misses 3 %: the observer's error budget (printed, results/error_budget.md).
error-budget: fmus
	$(PY) validation/error_budget.py

# The learning observer on long runs of one steering frequency, a check held out of every tuning
# (validation/steady_sine.py; 30 s per case; STEADY_ARGS=--realism: sensors and mismatch, --worn: the
# worn gear, --write-docs: all three into docs/observer.md).
steady-sine: fmus
	$(PY) validation/steady_sine.py $(STEADY_ARGS)

# The extended observer's weights by Nelder-Mead search on replays through the FMU (about 6 min;
# see validation/tuning.py --help for the objectives and the parameters it can search).
tune: fmus
	$(PY) validation/tuning.py $(TUNE_ARGS)

# The planted-bug audit (tools/planted-bugs.py, the bugs in tests/planted-bugs/bugs.toml): each
# bug applied to a clean tree, rebuilt, the test expected to catch it run (and the rest of the suite
# if it does not); the table goes into docs/robustness.md.
planted-bugs: fmus
	$(PY) tools/planted-bugs.py --write-docs

# Mutation testing: cargo-mutants (crates.io), time-boxed by MUTANTS_MINUTES (default 30) on this
# 2-core machine, in cargo-mutants' shuffled order so that a time-boxed run is a random sample; prints
# the score and the missed mutants. Two runs: src/models and src/numerics against the Rust unit tests
# and the FMU-level Rust tests (the C-ABI hosts of FMI 2.0, FMI 3.0 and Model Exchange, the
# no-allocation test, plant and observer coupled in process), which run the code cargo rebuilds for
# every mutant (EPS_FMU_CARGO_LIBRARY=1; the packaging-only checks skip themselves), two thirds of the
# time; then the observers' core (rfo-core) against its own tests (cargo-mutants tests the mutated
# package there), the last third. The Python tests load the packaged FMUs, which cargo-mutants does
# not rebuild.
MUTANTS_MINUTES ?= 30
MUTANTS_TESTS = --lib --test c_abi_host --test fmi3_host --test model_exchange_host --test no_alloc --test coupled_in_process
mutants: setup
	command -v cargo-mutants >/dev/null 2>&1 || $(CARGO) install --locked cargo-mutants
	-EPS_FMU_CARGO_LIBRARY=1 timeout $$(( $(MUTANTS_MINUTES) * 40 )) $(CARGO) mutants \
		--shuffle -f 'src/models/**/*.rs' -f 'src/numerics/*.rs' --timeout 120 -- $(MUTANTS_TESTS)
	$(PY) tools/mutants-score.py mutants.out
	-timeout $$(( $(MUTANTS_MINUTES) * 20 )) $(CARGO) mutants --workspace --shuffle -f 'rfo-core/src/*.rs' \
		--timeout 120 -o target/mutants-core
	$(PY) tools/mutants-score.py target/mutants-core/mutants.out

# Rewrites modelDescription/*.xml from the variable tables (packaging checks they agree).
model-descriptions: setup
	$(PACKAGING) -- --write-model-descriptions

clean:
	rm -rf target results $(VENV)
