# All set-up goes through here: each target installs missing Debian packages
# (scripts/install_deps.sh, a no-op when everything is present), configures
# CMake in Release and builds with every core before it runs.

BUILD_DIR ?= build
SANITIZE_DIR ?= build-sanitize
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

.PHONY: all deps configure build run test test-sanitize fuzz bench clean

all: build

deps:
	@bash scripts/install_deps.sh

configure: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD_DIR) -j$(JOBS)

# The main job on the built-in default.
# The main job: the paper's Table 1 (4 scenarios x dwa, teb, mpteb x 10
# seeds) into out/table1/.
run: build
	./$(BUILD_DIR)/experiments/mpteb table --out out/table1 --jobs $(JOBS)

test: build
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS)

# AddressSanitizer + UndefinedBehaviorSanitizer over the tests of every part
# that does not link libtorch.  -O1 -g1 (line tables, enough for the
# sanitizers' stack traces) instead of RelWithDebInfo's -O2 -g: a test file
# compiles in about half the time (edge_obstacle_test.cc: 19-26 s against
# 35-50 s), and the sanitizer build was most of CI's time.  The two install
# checks are left out: they build a project against the installed libraries
# without the sanitizers' runtime.
SANITIZE_FLAGS ?= -O1 -g1 -DNDEBUG
test-sanitize: deps
	cmake -S . -B $(SANITIZE_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(SANITIZE_FLAGS)" \
	  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$(SANITIZE_FLAGS)" \
	  -DMPTEB_SANITIZE=ON -DMPTEB_WITH_TORCH=OFF -DMPTEB_BUILD_BENCHMARKS=OFF
	cmake --build $(SANITIZE_DIR) -j$(JOBS)
	cd $(SANITIZE_DIR) && ASAN_OPTIONS=detect_leaks=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  ctest --output-on-failure -j$(JOBS) -E 'InstallAndFindPackage|CustomTermExample' -LE 'long|slurm'

# libFuzzer targets of the readers of user files (scenario, params,
# experiment, model file) under AddressSanitizer, each for FUZZ_SECONDS from
# the seed corpus in tests/fuzz/corpus/ (scripts/run_fuzzers.sh).  Only the
# libraries those readers need are built, with clang, in FUZZ_DIR.
FUZZ_DIR ?= build-fuzz
FUZZ_SECONDS ?= 30
FUZZ_FLAGS ?= -O1 -g1
fuzz: deps
	cmake -S . -B $(FUZZ_DIR) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14 \
	  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(FUZZ_FLAGS)" \
	  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$(FUZZ_FLAGS)" \
	  -DMPTEB_BUILD_FUZZERS=ON -DMPTEB_WITH_TORCH=OFF \
	  -DMPTEB_BUILD_BENCHMARKS=OFF -DMPTEB_BUILD_TESTS=OFF
	cmake --build $(FUZZ_DIR) -j$(JOBS) --target mpteb_fuzzers
	bash scripts/run_fuzzers.sh $(FUZZ_DIR) $(FUZZ_SECONDS)

bench: build
	./$(BUILD_DIR)/experiments/mpteb_bench --benchmark_repetitions=5 \
	  --benchmark_report_aggregates_only=true

clean:
	rm -rf $(BUILD_DIR) $(SANITIZE_DIR) $(FUZZ_DIR)
