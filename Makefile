# uavtrack: the two commands a user needs are `make bench` and `make test`; both set up the
# machine (scripts/install-deps), configure and build first.
BUILD      ?= build
# One clang sanitizer tree for the tests under ASan + UBSan and the libFuzzer targets: the
# project's sources are compiled once for both (docs/perf.md, "Build time").
BUILD_SAN  ?= build-san
JOBS       ?= $(shell nproc)
CMAKE_FLAGS ?=
ifdef CI
CMAKE_FLAGS += -DUAVTRACK_WERROR=ON
endif

.PHONY: all deps build test test-asan test-slurm bench perf fuzz fuzz-long format clean

all: build

deps:
	@scripts/install-deps

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

# Builds what ctest runs (the CLI, the test and corpus-replay binaries), not the benchmarks:
# `make bench` and `make perf` build those, and CI's perf smoke compiles them with -Werror.
# Under CI a skipped or disabled test fails too (ctest exits 0 on those): a clean clone has
# everything every test needs, so a skip there is a test that silently stopped testing.
test: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS) --target uavtrack_tests
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS) --output-junit ctest-junit.xml
ifdef CI
	@scripts/no-skipped-tests $(BUILD)/ctest-junit.xml
endif

# The same tests under AddressSanitizer + UndefinedBehaviorSanitizer (clang, -O1, line tables
# only: 40 % of the CPU time of GCC's RelWithDebInfo sanitizer build per TU, docs/perf.md), in
# the tree the fuzzers share. Without -Werror: GCC's Release build is the warnings gate. The gtest
# executables run whole, in shards (scripts/test-in-process): ASan's start-up per process was
# most of a ctest of one process per test; `make test` keeps ctest's isolation.
SAN_CONFIGURE = CC=clang CXX=clang++ cmake -S . -B $(BUILD_SAN) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" \
  "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" \
  -DUAVTRACK_SANITIZE=ON -DUAVTRACK_FUZZ=ON -DUAVTRACK_BENCH=OFF

test-asan: deps
	$(SAN_CONFIGURE)
	cmake --build $(BUILD_SAN) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 UAVTRACK_SANITIZED=1 \
	  scripts/test-in-process $(BUILD_SAN) $(JOBS)

# The sweep as a Slurm job array + merge job on a single-node cluster started (and stopped) here;
# installs Debian's slurm-wlm and munge when missing.
test-slurm: build
	@scripts/install-deps --slurm
	@scripts/test-slurm $(BUILD)

# Default recording -> full sweep -> report -> Google Benchmark JSON, into reports/latest/.
bench: build
	@scripts/bench $(BUILD)

perf: build
	@scripts/perf $(BUILD)

# libFuzzer targets (clang, ASan + UBSan) in the sanitizer tree. FUZZ_SECONDS per target,
# FUZZ_JOBS targets at a time (default: one per core); `make fuzz-long` runs longer.
FUZZ_SECONDS ?= 30
fuzz: deps
	$(SAN_CONFIGURE)
	cmake --build $(BUILD_SAN) -j $(JOBS) --target uavtrack_fuzzers
	@scripts/fuzz $(BUILD_SAN) $(FUZZ_SECONDS)

fuzz-long:
	$(MAKE) fuzz FUZZ_SECONDS=1800

format:
	find include src tests bench -name '*.hpp' -o -name '*.cpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD) $(BUILD_SAN)
