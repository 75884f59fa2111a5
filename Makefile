# brittle: the two commands of the README, and the pieces they are made of.
#   make reproduce   set up, build, run the studies, write reports/
#   make test        set up, build, run the whole test suite
#   make bench       benchmarks of the bond loop and whole runs -> reports/performance.md
#   make bench-peer  the same case in LAMMPS PERI and brittle, alternating -> the speed ratio
BUILD   ?= build
JOBS    ?= $(shell nproc)
BRITTLE := $(BUILD)/bin/brittle
RUNS    ?= runs

.PHONY: all deps configure build test reproduce bench bench-peer clean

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

# Benchmarks: never part of `make test`. Results in bench/results/, the report from them.
bench: build
	@scripts/install-deps.sh core bench
	cmake -S . -B $(BUILD) > /dev/null  # finds Google Benchmark if it was just installed
	cmake --build $(BUILD) --target bench_programs -j $(JOBS)
	python3 bench/run_bench.py --build $(BUILD)
	python3 bench/report.py

# The LAMMPS deck is not part of this repository: PEER_DIR (default ../shared/peers/lammps).
bench-peer: build
	@scripts/install-deps.sh core peer
	python3 bench/peer.py --build $(BUILD)
	python3 bench/report.py

clean:
	rm -rf $(BUILD)
