# brittle: the two commands of the README, and the pieces they are made of.
#   make reproduce   set up, build, run the studies, write reports/
#   make test        set up, build, run the whole test suite
BUILD   ?= build
JOBS    ?= $(shell nproc)
BRITTLE := $(BUILD)/bin/brittle
RUNS    ?= runs

.PHONY: all deps configure build test reproduce clean

all: reproduce

deps:
	@scripts/install-deps.sh core

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# For now the main job is the Fig. 4a scene on the coarse grid.
reproduce: build
	$(BRITTLE) run studies/scenes/fig4a.json --set grid.nx=203 --set grid.ny=82 --out $(RUNS)/fig4a-coarse --force

clean:
	rm -rf $(BUILD)
