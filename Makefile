# Entry points of the README: `make report` and `make test` do all set-up on a fresh machine.
PRESET ?= release
BUILD := build/$(PRESET)
JOBS ?= 2

.PHONY: deps configure build report test bench clean

deps:
	@bash scripts/deps.sh

configure: deps
	@test -f $(BUILD)/build.ninja || cmake --preset $(PRESET)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

report: build
	$(BUILD)/smcverify report --out out/report

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) -LE slow

bench: build
	mkdir -p out/bench
	$(BUILD)/bench/smcv_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true \
	  --benchmark_out=out/bench/smcv_bench.json --benchmark_out_format=json

clean:
	rm -rf build out
