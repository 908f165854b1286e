# The two set-up commands of the README, for a fresh clone on Debian 12 (as root).
#   make run   install dependencies, build Release, run the default paper scenario
#   make test  install dependencies, build, run the test suite through ctest
#   make test-portable  the kernels built without -march=native, and their bit-for-bit tests (CI runs it)
#   make test-sanitize  the unit tests under AddressSanitizer and UndefinedBehaviorSanitizer (CI runs it)
#   make fuzz  libFuzzer on the scenario loader and the packing reader (FUZZ_SECONDS each; CI runs 60)
#   make bench the engines' speed on the paper scenario (Google Benchmark), not part of make test
BUILD_DIR ?= build
SCENARIO  ?= scenarios/paper/two-curved-shanks.toml
JOBS      ?= $(shell nproc)
DEBIAN_PACKAGES = build-essential cmake libbox2d-dev libeigen3-dev catch2 libfccp-dev \
                  libtomlplusplus-dev nlohmann-json3-dev libcli11-dev libcairo2-dev libpng-dev pkg-config libbenchmark-dev \
                  libopenmpi-dev openmpi-bin libnlopt-cxx-dev python3-vtk9 clang-14 libfuzzer-14-dev chromium clang-format
# Debian's nodejs and npm, only where no node/npm is installed: a Node.js from
# elsewhere (NodeSource bundles npm) conflicts with Debian's npm package.
NODE_PACKAGES = nodejs npm

.PHONY: deps build run test test-portable test-sanitize fuzz viewer-test-deps bench clean

deps:
	@missing=$$(for p in $(DEBIAN_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q '^install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $$missing; \
	fi

build: deps
	cmake -S . -B $(BUILD_DIR) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD_DIR) -j $(JOBS)

run: build
	$(BUILD_DIR)/soilbin run $(SCENARIO) --threads $(JOBS)

# playwright-core for the viewer's browser test (tests/viewer/), from its lock file.
viewer-test-deps: deps
	@if ! command -v node >/dev/null || ! command -v npm >/dev/null; then \
	  echo "installing: $(NODE_PACKAGES)"; \
	  SUDO=$$( [ "$$(id -u)" = 0 ] || echo sudo ); \
	  $$SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq $(NODE_PACKAGES); \
	fi
	cd tests/viewer && npm ci --no-audit --no-fund --loglevel=error

test: viewer-test-deps build  # node first: CMake looks for it when it configures
	cd $(BUILD_DIR) && ctest --output-on-failure -j $(JOBS)

# The kernels built without -march=native (the portable build a package
# would ship), and their tests: the same bits as the plain loop there too.
test-portable: deps
	cmake -S . -B $(BUILD_DIR)-portable -DCMAKE_BUILD_TYPE=Release -DSOILBIN_NATIVE=OFF
	cmake --build $(BUILD_DIR)-portable -j $(JOBS) --target soilbin_tests
	$(BUILD_DIR)-portable/soilbin_tests "[reference],[micro],[symmetry]"

# AddressSanitizer and UndefinedBehaviorSanitizer over the unit tests, in a
# second build folder, with clang (GCC takes several times longer to build
# with the sanitizers); the paper-scale runs are left out: under the
# sanitizers they take an hour (docs/reliability.md; CI runs it).
SANITIZE_TESTS = "~[slow]~[teaching]~[mpi]~[viewer]~[docs]~[paper]~[same-bits]~[threads]~[stability]~[compare]"
test-sanitize: deps
	CXX=clang++-14 CC=clang-14 cmake -S . -B $(BUILD_DIR)-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DSOILBIN_SANITIZE=ON -DSOILBIN_NATIVE=OFF
	cmake --build $(BUILD_DIR)-sanitize -j $(JOBS) --target soilbin soilbin_tests
	ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitizer/lsan.supp \
	  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 $(BUILD_DIR)-sanitize/soilbin_tests $(SANITIZE_TESTS)

# libFuzzer on the scenario loader (with --set overrides) and on the packing
# reader, FUZZ_SECONDS each from the committed corpora (docs/reliability.md);
# a crash, hang or sanitizer report fails, and leaves its input in $(BUILD_DIR)-fuzz/.
FUZZ_SECONDS ?= 600
fuzz: deps
	CXX=clang++-14 CC=clang-14 cmake -S . -B $(BUILD_DIR)-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DSOILBIN_FUZZ=ON -DSOILBIN_TESTS=OFF -DSOILBIN_NATIVE=OFF
	cmake --build $(BUILD_DIR)-fuzz -j $(JOBS) --target soilbin_fuzz_scenario soilbin_fuzz_packing
	for target in scenario packing; do \
	  mkdir -p $(BUILD_DIR)-fuzz/corpus-$$target && cp tests/fuzz/corpus/$$target/* $(BUILD_DIR)-fuzz/corpus-$$target/ && \
	  $(BUILD_DIR)-fuzz/soilbin_fuzz_$$target -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=4096 \
	    -artifact_prefix=$(BUILD_DIR)-fuzz/crash-$$target- $(BUILD_DIR)-fuzz/corpus-$$target || exit 1; \
	done

# Benchmarks (not part of make test): medians of 5 repetitions, interleaved in random order so that
# the machine's drift spreads over all of them, to bench/results.json.
bench: build
	cmake --build $(BUILD_DIR) -j $(JOBS) --target soilbin_bench soilbin_step_hash soilbin_restitution
	mkdir -p bench
	$(BUILD_DIR)/soilbin_bench --benchmark_repetitions=5 --benchmark_enable_random_interleaving=true \
	  --benchmark_report_aggregates_only=true --benchmark_out=bench/results.json --benchmark_out_format=json
	tests/benchmarks/sweep_overhead.sh $(BUILD_DIR)

clean:
	rm -rf $(BUILD_DIR)
