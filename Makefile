# make run   : install what is missing, build, reproduce the paper's examples, write build/report/index.html
# make test  : install what is missing, build, run the whole test suite
# make install: build, then install pbound, its man page, bash completion, examples, JSON
#              schemas under PREFIX (default /usr/local; e.g. make install PREFIX=$HOME/.local), and the
#              Python package pbound in PBOUND_PYTHON_INSTALL_DIR (default: python3's site-packages)
BUILD ?= build
JOBS ?= 2
PREFIX ?= /usr/local

.PHONY: deps configure build run test bench install clean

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

install: build
	cmake -S . -B $(BUILD) -DCMAKE_INSTALL_PREFIX=$(PREFIX) > /dev/null
	cmake --build $(BUILD) -j$(JOBS) --target pbound pbound_docs pbound_python
	cmake --install $(BUILD)

clean:
	rm -rf $(BUILD)
