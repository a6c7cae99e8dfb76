# uavtrack: the two commands a user needs are `make bench` and `make test`; both set up the
# machine (scripts/install-deps), configure and build first.
BUILD      ?= build
BUILD_ASAN ?= build-asan
BUILD_FUZZ ?= build-fuzz
JOBS       ?= $(shell nproc)
CMAKE_FLAGS ?=
ifdef CI
CMAKE_FLAGS += -DUAVTRACK_WERROR=ON
endif

.PHONY: all deps build test test-asan bench perf fuzz fuzz-long format clean

all: build

deps:
	@scripts/install-deps

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: deps $(BUILD)/CMakeCache.txt
	cmake --build $(BUILD) -j $(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The same tests under AddressSanitizer + UndefinedBehaviorSanitizer.
test-asan: deps
	cmake -S . -B $(BUILD_ASAN) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUAVTRACK_SANITIZE=ON -DUAVTRACK_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build $(BUILD_ASAN) -j $(JOBS)
	ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 UAVTRACK_SANITIZED=1 \
	  ctest --test-dir $(BUILD_ASAN) --output-on-failure -j $(JOBS)

# Default recording -> full sweep -> report -> Google Benchmark JSON, into reports/latest/.
bench: build
	@scripts/bench $(BUILD)

perf: build
	@scripts/perf $(BUILD)

# libFuzzer targets (clang, ASan + UBSan). FUZZ_SECONDS per target; `make fuzz-long` runs longer.
FUZZ_SECONDS ?= 30
fuzz: deps
	CC=clang CXX=clang++ cmake -S . -B $(BUILD_FUZZ) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DUAVTRACK_FUZZ=ON -DUAVTRACK_TESTS=OFF -DUAVTRACK_BENCH=OFF
	cmake --build $(BUILD_FUZZ) -j $(JOBS) --target uavtrack_fuzzers
	@scripts/fuzz $(BUILD_FUZZ) $(FUZZ_SECONDS)

fuzz-long:
	$(MAKE) fuzz FUZZ_SECONDS=1800

format:
	find include src tests bench -name '*.hpp' -o -name '*.cpp' | xargs clang-format -i

clean:
	rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_FUZZ)
