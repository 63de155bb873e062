# stenomap: one-command set-up, build, test and demo.
BUILD ?= build
JOBS ?= $(shell nproc)
STENOMAP = $(BUILD)/bin/stenomap

.PHONY: all deps configure build test demo bench clean fuzz test-asan python

all: build

deps:
	@bash scripts/install-deps.sh

$(BUILD)/build.ninja: CMakeLists.txt | deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null

configure: deps $(BUILD)/build.ninja

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

demo: build
	@$(STENOMAP) demo -o out/demo

bench: build
	@mkdir -p out/bench
	@$(STENOMAP) bench hessian --size 256x256x128 --json out/bench/hessian.json
	@$(STENOMAP) bench map --size 512x512x300 --json out/bench/map.json
	@$(STENOMAP) bench render
	@$(STENOMAP) --threads 2 bench texture --n 256

# `import stenomap` for Debian's python3: builds the module (build/python/) and points a
# .pth file in python3's site-packages at it.
python: build
	@site=$$(/usr/bin/python3 -c 'import site; print(site.getsitepackages()[0])') && mkdir -p "$$site" && \
	  echo "$(abspath $(BUILD))/python" > "$$site/stenomap.pth" && \
	  /usr/bin/python3 -c 'import stenomap; print("import stenomap:", stenomap.__file__)'

# libFuzzer harnesses (tests/fuzz) under ASan + UBSan, FUZZ_SECONDS each (docs/reliability.md).
FUZZ_SECONDS ?= 300
fuzz:
	@bash scripts/install-deps.sh fuzz
	@CC=clang-14 CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTENOMAP_FUZZ=ON >/dev/null
	@cmake --build build-fuzz -j $(JOBS)
	@bash scripts/run-fuzzers.sh build-fuzz $(FUZZ_SECONDS)

# The whole ctest in an ASan + UBSan build (slow: a full rebuild, then every test).
test-asan: deps
	@cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSTENOMAP_SANITIZE=ON >/dev/null
	@cmake --build build-asan -j $(JOBS)
	@cd build-asan && ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizer/lsan.supp \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:suppressions=$(CURDIR)/tests/sanitizer/ubsan.supp \
	  ctest --output-on-failure -j $(JOBS) --timeout 3600

clean:
	rm -rf $(BUILD)
