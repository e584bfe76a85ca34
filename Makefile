# make run   : install what is missing, build, reproduce the paper's examples, write build/report/index.html
# make test  : install what is missing, build, run the whole test suite
BUILD ?= build
JOBS ?= 2

.PHONY: deps configure build run test bench clean

deps:
	@bash scripts/install-deps.sh

configure: deps
	@if [ ! -f $(BUILD)/CMakeCache.txt ]; then \
	  cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release; fi

build: configure
	cmake --build $(BUILD) -j$(JOBS)

run: build
	$(BUILD)/pbound reproduce --tight --max-seconds 900
	$(BUILD)/pbound report examples/triple_integrator.json examples/harmonic_oscillator.json -o $(BUILD)/report

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS)

bench: build
	$(BUILD)/pbound_bench

clean:
	rm -rf $(BUILD)
