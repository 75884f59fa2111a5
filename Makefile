# brittle: the two commands of the README, and the pieces they are made of.
#   make reproduce   set up, build, run every study, write reports/ (up-to-date runs are skipped)
#   make test        set up, build, run the whole test suite
#   make test-portable  the golden hashes and kernel comparisons in a build without -march=native (one-node packs)
#   make quick       every study on the coarse grid (203 x 82), same code path, into runs-quick/ and reports-quick/
#   make table1 fig4 fig6 fig7 fig9 fig10 fig11 preload   one study each (preload: a quasi-static preload, then a pulse)
#   make audit       the precision audit (every scalar x order x accumulator x frame, stretch forms, double-double references; not part of reproduce: it takes longer)
#   make sensitivity controlled perturbations of the exactly symmetric computation (not part of reproduce)
#   make conventions the authors' code's unstated conventions, each alone and all together (not part of reproduce)
#   make conventions-paper-grids  the authors' code's set and single conventions on the paper's grids (not part of reproduce)
#   make convergence Fig. 7's delta-convergence to 3203 x 1282 (under mpirun if present; not part of reproduce)
#   make puzzle      Table 1 in double: each candidate mechanism of the paper's magnitudes alone, both frames (not part of reproduce)
#   make statements  the paper's statements no figure page tests (probe, fixed-s0 speeds, the crack's waves; part of reproduce)
#   make symmetry-sources  the in-loop damage update and a random grid as sources of asymmetry, 404 x 162 (not part of reproduce)
#   make load-sweep  Sec. 4.1's loads below and above 12 MPa on Fig. 9's grid (not part of reproduce)
#   make m-convergence  Sec. 3.2's m = 2 to 6 at a fixed horizon (not part of reproduce)
#   make report-html the report pages as one HTML site (pandoc) in reports-html/, the ledger figure on its index
#   make test-clients the outputs in ParaView (both XDMF readers), h5py and headless Chromium (not part of test)
# Studies are independent, so `make -j2 reproduce` runs two at a time; THREADS sets the OpenMP
# threads of each run (default: all cores; with -j2 on two cores, THREADS=1 avoids oversubscription).
#   make bench       benchmarks of the bond loop and whole runs -> reports/performance.md
#   make bench-peer  the same case in LAMMPS PERI and brittle, alternating -> the speed ratio
#   make bench-mpi   1 rank x 2 threads against 2 ranks x 1 thread (404x162, 1603x642) alone -> reports/performance.md
BUILD   ?= build
JOBS    ?= $(shell nproc)
BRITTLE := $(BUILD)/bin/brittle
RUNS    ?= runs
REPORTS ?= reports
THREADS ?=
STUDIES := table1 fig4 fig6 fig7 fig9 fig10 fig11 preload statements
OWN_TARGETS := symmetry-sources load-sweep m-convergence roundoff digits
QUICK_SET := --set grid.nx=203 --set grid.ny=82

STUDY_FLAGS = --out $(RUNS) --reports $(REPORTS) $(if $(THREADS),--threads $(THREADS))

.PHONY: all deps configure build test test-portable test-clients reproduce audit sensitivity conventions conventions-paper-grids convergence puzzle quick report-html bench bench-peer bench-mpi clean $(STUDIES) $(OWN_TARGETS) $(addprefix quick-,$(STUDIES))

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

# The same bits on every instruction set, as a test: a build without -march=native (one-node
# packs) must give the golden hashes (reference/golden_hashes.json) that the native build gives.
PORTABLE_BUILD ?= build-portable
PORTABLE_TESTS ?= *GoldenHash*:*FastKernel*:Packs.*:LaneSums.*:BuildFlags.*:*Stochastic*
test-portable: deps
	cmake -S . -B $(PORTABLE_BUILD) -DCMAKE_BUILD_TYPE=Release -DBRITTLE_NATIVE=OFF
	cmake --build $(PORTABLE_BUILD) -j $(JOBS)
	$(PORTABLE_BUILD)/tests/brittle_tests --gtest_filter='$(PORTABLE_TESTS)'

# One target per study; each writes REPORTS/STUDY.md and REPORTS/STUDY/ and refreshes REPORTS/README.md.
$(STUDIES): build
	$(BRITTLE) study studies/$@.json $(STUDY_FLAGS)

reproduce: $(STUDIES)

# The statements' studies too heavy for reproduce (cost measured in reports/ on their pages): the
# in-loop update runs sequentially on the reference kernel, the load sweep is nine 803 x 322 runs,
# the round-off study twelve stochastic-rounding runs, one node at a time.
$(OWN_TARGETS): build
	$(BRITTLE) study studies/$@.json $(STUDY_FLAGS)

# The precision audit: 72 runs, float128 and double-double among them (the runs' wall times sum
# to about 10 minutes on 2 idle cores, README.md), so it is its own target.
audit: build
	$(BRITTLE) study studies/audit.json $(STUDY_FLAGS)

# Controlled perturbations of the exactly symmetric computation: 25 runs on 404 x 162.
sensitivity: build
	$(BRITTLE) study studies/sensitivity.json $(STUDY_FLAGS)

# The authors' code's conventions: 45 runs on 203 x 82, most on the reference kernel.
conventions: build
	$(BRITTLE) study studies/conventions.json $(STUDY_FLAGS)

# The same conventions on the grids the paper ran each figure on (404 x 162, 803 x 322): 61 runs,
# 35 of them on the reference kernel, so it is its own target.
conventions-paper-grids: build
	$(BRITTLE) study studies/conventions-paper-grids.json $(STUDY_FLAGS)

# The double-precision puzzle: Table 1's scene with one candidate mechanism at a time, 42 runs on
# 404 x 162, 22 of them on the reference kernel, so it is its own target.
puzzle: build
	$(BRITTLE) study studies/puzzle.json $(STUDY_FLAGS)

# Fig. 7's delta-convergence past the paper: up to 3203 x 1282, so it is its own target;
# under mpirun when there is one, a run per rank (one thread each; as root mpirun needs --allow-run-as-root).
MPIRUN := $(shell command -v mpirun 2>/dev/null)
MPI_RANKS ?= $(JOBS)
convergence: build
	$(if $(MPIRUN),mpirun -np $(MPI_RANKS) --oversubscribe $(if $(filter 0,$(shell id -u)),--allow-run-as-root) \
	  --mca mpi_yield_when_idle 1 -x OMP_WAIT_POLICY=PASSIVE) \
	  $(BRITTLE) study studies/convergence.json $(STUDY_FLAGS) $(if $(MPIRUN),$(if $(THREADS),,--threads 1))

# The same studies on the coarse grid, into their own directories (the committed reports/ stay as they are).
$(addprefix quick-,$(STUDIES)): build
	$(BRITTLE) study studies/$(@:quick-%=%).json --out runs-quick --reports reports-quick $(QUICK_SET) \
	  $(if $(THREADS),--threads $(THREADS))

quick: $(addprefix quick-,$(STUDIES))

# pandoc turns each page into HTML; a Lua filter points the .md links at the .html pages.
report-html:
	@scripts/install-deps.sh html
	@test -f $(REPORTS)/README.md || { echo "no $(REPORTS)/README.md: run make reproduce (or REPORTS=reports-quick make quick) first" >&2; exit 2; }
	rm -rf $(REPORTS)-html && mkdir -p $(REPORTS)-html
	for item in $(REPORTS)/*; do case $$item in *.md) ;; *) cp -r $$item $(REPORTS)-html/ ;; esac; done  # figures, data
	for page in $(REPORTS)/*.md; do \
	  name=$$(basename $$page .md); out=$$([ $$name = README ] && echo index || echo $$name); \
	  pandoc --standalone --lua-filter scripts/md-links-to-html.lua --metadata pagetitle="brittle: $$name" \
	    --css style.css -o $(REPORTS)-html/$$out.html $$page || exit 1; \
	done
	cp scripts/report-style.css $(REPORTS)-html/style.css
	@echo "open $(REPORTS)-html/index.html"

# Opens coarse runs of every scalar in ParaView's XDMF and XDMF3 readers and in h5py, renders a
# damage map to clients/, and checks make report-html's site in headless Chromium, the ledger figure
# of index.html included.
test-clients: build
	@scripts/install-deps.sh core clients html
	scripts/test-clients/run.sh $(BRITTLE) clients

# Benchmarks: never part of `make test`. Results in bench/results/, the report from them.
bench: build
	@scripts/install-deps.sh core bench
	cmake -S . -B $(BUILD) > /dev/null  # finds Google Benchmark if it was just installed
	cmake --build $(BUILD) --target bench_programs -j $(JOBS)
	python3 bench/run_bench.py --build $(BUILD)
	python3 bench/report.py

# The 1 rank x 2 threads against 2 ranks x 1 thread row alone (part of `make bench` too).
bench-mpi: build
	python3 bench/run_bench.py --build $(BUILD) --only-mpi
	python3 bench/report.py

# The LAMMPS deck is bench/lammps/ (Debian's lammps package runs it); checked against brittle first.
bench-peer: build
	@scripts/install-deps.sh core peer
	python3 bench/peer.py --build $(BUILD)
	python3 bench/report.py

clean:
	rm -rf $(BUILD)

# ---- the sanitizers and the fuzzers ----
.PHONY: sanitize-build test-sanitize test-sanitize-quick fuzz
SANITIZE_BUILD ?= build-sanitize
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 600

# The suite under AddressSanitizer, UndefinedBehaviorSanitizer and LeakSanitizer. LeakSanitizer
# ignores Open MPI's own never-freed allocations and nothing else (tests/sanitize/openmpi.supp);
# its rules match a library anywhere in an allocation's stack, so the stacks must be whole
# (fast_unwind_on_malloc=0: Debian's Open MPI has no frame pointers, and the fast unwinder stops
# at its first frame). ctest's tests, and mpirun's ranks (a local launch passes its environment
# on), inherit these variables.
SANITIZER_ENV = ASAN_OPTIONS=detect_leaks=1:fast_unwind_on_malloc=0 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/openmpi.supp:print_suppressions=0 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
sanitize-build: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DBRITTLE_SANITIZE=ON
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)

test-sanitize: sanitize-build
	$(SANITIZER_ENV) ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS)

# The same build, only the tests where memory, MPI and the sanitizers' suppressions meet: the MPI
# runs, checkpoints, HDF5 files, the kernels, the fuzz corpus and the leak probe (the README says
# which changes run it). The names are test suites (with their typed and parameterized
# instances); tests/sanitize/test_sanitizers.cpp checks that each one exists.
SANITIZE_QUICK_SUITES := MpiRun MpiStudy RowStarts Checkpoint CheckpointSignals Hdf5File Xdmf FuzzCorpus LeakSuppressions \
  FastKernel FastKernelMatchesReference StableStretchMatchesReference ReferenceKernel KernelTyped BondConventions \
  BondStretch StencilGeometry MoveEdges ScheduleRows LaneSums Packs
empty :=
space := $(empty) $(empty)
test-sanitize-quick: sanitize-build
	$(SANITIZER_ENV) ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j $(JOBS) \
	  -R '(^|/)($(subst $(space),|,$(strip $(SANITIZE_QUICK_SUITES))))(/[0-9]+)?\.'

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
