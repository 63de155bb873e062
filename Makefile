# stenomap: one-command set-up, build, test and demo.
BUILD ?= build
JOBS ?= $(shell nproc)
STENOMAP = $(BUILD)/bin/stenomap

.PHONY: all deps configure build test demo bench clean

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

clean:
	rm -rf $(BUILD)
