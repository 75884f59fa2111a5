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

# ---- hard-case tooling (issue 5) ----
.PHONY: test-sanitize fuzz
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 600

# The unit tests under AddressSanitizer + UndefinedBehaviorSanitizer.
test-sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBRITTLE_SANITIZE=ON
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS)

# libFuzzer on every target for FUZZ_SECONDS each, starting from the kept corpus; new inputs
# go to $(FUZZ_BUILD)/corpus-*, crashers to $(FUZZ_BUILD)/artifacts (add them to tests/fuzz/corpus).
fuzz:
	@scripts/install-deps.sh core fuzz
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBRITTLE_FUZZ=ON -DBRITTLE_NATIVE=OFF
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz_targets
	mkdir -p $(FUZZ_BUILD)/artifacts
	# HDF5 1.10.8 leaks and may request huge allocations on crafted files (tests/fuzz/lsan.supp).
	for t in $$(ls tests/fuzz/corpus); do \
	  mkdir -p $(FUZZ_BUILD)/corpus-$$t; \
	  ASAN_OPTIONS=allocator_may_return_null=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/fuzz/lsan.supp \
	  $(FUZZ_BUILD)/tests/fuzz_$$t -max_total_time=$(FUZZ_SECONDS) -max_len=65536 -timeout=10 -rss_limit_mb=4096 \
	    -malloc_limit_mb=4096 -artifact_prefix=$(FUZZ_BUILD)/artifacts/ $(FUZZ_BUILD)/corpus-$$t tests/fuzz/corpus/$$t || exit 1; \
	done
