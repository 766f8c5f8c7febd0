# Entry points of the README: `make report` and `make test` do all set-up on a fresh machine.
PRESET ?= release
BUILD := build/$(PRESET)
JOBS ?= 2
FUZZ_SECONDS ?= 30

# ccache hits across clones: paths relative to the checkout, the working directory not hashed.
export CCACHE_BASEDIR := $(CURDIR)
export CCACHE_NOHASHDIR := 1

.PHONY: deps test-deps configure build report test sanitize fuzz bench bench-check scenario-docs cli-docs equation-docs clean

deps:
	@bash scripts/deps.sh

# The test suite's extra: the browser test's npm package (into tests/browser/node_modules, ignored by git).
test-deps:
	@bash scripts/deps.sh --browser

configure: deps
	@test -f $(BUILD)/build.ninja || cmake --preset $(PRESET)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

report: build
	$(BUILD)/smcverify report --out out/report

# The test suite: the Release build's ctest, all labels but slow. CI (.ci/run) runs it, then the
# unit and property suites under ASan + UBSan (sanitize) and the scenario-reader fuzzer (fuzz).
test: test-deps build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -LE slow

sanitize: deps
	@test -f build/asan/build.ninja || cmake --preset asan
	cmake --build build/asan -j $(JOBS) --target unit_property_tests
	ASAN_OPTIONS=detect_leaks=1:abort_on_error=0 \
	UBSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizers/ubsan.supp:print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir build/asan --output-on-failure -j $(JOBS) -L 'unit|property' -E bench_dry_run

# The seed corpus once (every input found so far, within the time and memory limits), then fork mode: one
# fuzzing process per core, timeouts and OOMs kept as findings (fork mode ignores them by default).
fuzz: deps
	@test -f build/fuzz/build.ninja || cmake --preset fuzz
	cmake --build build/fuzz --target scenario_reader_fuzzer -j $(JOBS)
	mkdir -p build/fuzz/corpus
	build/fuzz/tests/fuzz/scenario_reader_fuzzer -runs=0 -timeout=10 -rss_limit_mb=2048 tests/fuzz/corpus
	build/fuzz/tests/fuzz/scenario_reader_fuzzer -fork=$(JOBS) -ignore_timeouts=0 -ignore_ooms=0 \
	  -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 build/fuzz/corpus tests/fuzz/corpus

bench: build
	mkdir -p out/bench
	$(BUILD)/bench/smcv_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
	  --benchmark_out=out/bench/smcv_bench.json --benchmark_out_format=json

# A fresh benchmark run against bench/baseline.json: what got slower beyond its recorded spread (exit 1).
bench-check: bench
	python3 scripts/bench_check.py bench/baseline.json out/bench/smcv_bench.json

# The scenario reference docs/scenarios/KIND.md, generated from the parameter declarations.
scenario-docs: build
	for kind in $$($(BUILD)/smcverify schema --kinds); do \
	  $(BUILD)/smcverify schema $$kind --markdown > docs/scenarios/$$kind.md || exit 1; done

# The command-line reference docs/cli-reference.md, generated from the program's --help.
cli-docs: build
	python3 scripts/cli_reference.py $(BUILD)/smcverify docs/cli-reference.md

# The equation map docs/equations.md, generated from the equations the sources cite.
equation-docs:
	python3 scripts/equation_map.py . docs/equations.md

clean:
	rm -rf build out
