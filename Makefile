# finerl: `make demo` and `make test` install the Debian dependencies if missing, configure, build and run.
BUILD ?= build
JOBS  ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release
# The interpreter of the Python module and its tests: Debian's, which has the apt packages numpy and pytest
# (a pyenv or conda python3 earlier on PATH would not).
PYTHON ?= $(shell test -x /usr/bin/python3 && echo /usr/bin/python3 || command -v python3)
# No "Entering/Leaving directory" lines from the makes that `cmake --build` runs (exported through MAKEFLAGS).
MAKEFLAGS += --no-print-directory

.PHONY: all deps configure build test demo bench clean format check-format sanitize fuzz

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS) -DPYTHON_EXECUTABLE=$(PYTHON)

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j$(JOBS)

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j$(JOBS)

# The demo needs the CLI only: build just that target, then run.
demo: configure
	@echo "== building finerl in $(BUILD) (cmake --build $(BUILD) --target finerl)"
	@cmake --build $(BUILD) -j$(JOBS) --target finerl
	@./scripts/demo.sh $(BUILD)

bench: build
	@for b in $(BUILD)/bench/bench_*; do echo "== $$b"; $$b --benchmark_min_time=0.2; done

# ASan + UBSan build of the test binaries that do not link LibTorch, in $(SANITIZE_BUILD); runs them
# (docs/testing.md). Any sanitizer report fails the run.
SANITIZE_BUILD ?= build-sanitize
SANITIZE_TESTS ?= test_core test_replay test_explore test_env test_mujoco test_train test_hrl_core
SANITIZE_ENV = ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFINERL_SANITIZE=address,undefined -DFINERL_PYTHON=OFF \
	  -DFINERL_BUILD_BENCH=OFF
	cmake --build $(SANITIZE_BUILD) -j$(JOBS) --target $(SANITIZE_TESTS)
	$(SANITIZE_ENV) ctest --test-dir $(SANITIZE_BUILD) --output-on-failure -j$(JOBS) \
	  -R "^($(shell echo $(SANITIZE_TESTS) | tr ' ' '|'))$$"

# libFuzzer targets of the parsers of user-supplied files (docs/testing.md, "Fuzzing"): built with clang in
# $(FUZZ_BUILD) (-DFINERL_FUZZ=ON: the torch-free libraries only), then each run for FUZZ_SECONDS on
# tests/fuzz/corpus/<target>; new inputs go to $(FUZZ_BUILD)/corpus/<target>, a failing one to
# $(FUZZ_BUILD)/artifacts/. A crash, sanitizer report, leak, hang (-timeout) or allocation over 2 GiB fails.
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 30
FUZZ_TARGETS ?= config set plan checkpoint metrics
FUZZ_CC ?= clang-16
FUZZ_CXX ?= clang++-16
FUZZ_FLAGS = -max_total_time=$(FUZZ_SECONDS) -rss_limit_mb=2048 -malloc_limit_mb=2048 -timeout=10 \
  -print_final_stats=1
FUZZ_ENV = ASAN_OPTIONS=detect_leaks=1:strict_string_checks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
fuzz: deps
	CC=$(FUZZ_CC) CXX=$(FUZZ_CXX) cmake -S . -B $(FUZZ_BUILD) -DFINERL_FUZZ=ON -DCMAKE_BUILD_TYPE=Release
	cmake --build $(FUZZ_BUILD) -j$(JOBS) --target fuzz_targets
	@for t in $(FUZZ_TARGETS); do \
	  log=$(FUZZ_BUILD)/fuzz_$$t.log; \
	  mkdir -p $(FUZZ_BUILD)/corpus/$$t $(FUZZ_BUILD)/artifacts; \
	  echo "== fuzz_$$t: $(FUZZ_SECONDS) s on tests/fuzz/corpus/$$t (log: $$log)"; \
	  if ! $(FUZZ_ENV) $(FUZZ_BUILD)/tests/fuzz/fuzz_$$t $(FUZZ_FLAGS) -dict=tests/fuzz/$$t.dict \
	      -artifact_prefix=$(FUZZ_BUILD)/artifacts/$$t- $(FUZZ_BUILD)/corpus/$$t tests/fuzz/corpus/$$t \
	      >$$log 2>&1; then \
	    tail -n 80 $$log; echo "fuzz: fuzz_$$t failed; the input is in $(FUZZ_BUILD)/artifacts/"; exit 1; \
	  fi; \
	  grep -a -E "^#[0-9]+[[:space:]]+DONE" $$log; \
	  grep -a -E "^stat::(average_exec_per_sec|peak_rss_mb)" $$log; \
	done

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

# Fails (and names the files) if any tracked C++ file differs from what clang-format (.clang-format) makes of it.
check-format: deps
	@bad=$$(for f in $$(git ls-files '*.cpp' '*.hpp'); do \
	  clang-format --dry-run -Werror "$$f" >/dev/null 2>&1 || echo "$$f"; done); \
	if [ -n "$$bad" ]; then echo "not clang-formatted (run make format):"; echo "$$bad"; exit 1; fi; \
	echo "check-format: $$(git ls-files '*.cpp' '*.hpp' | wc -l) files clang-formatted"

clean:
	rm -rf $(BUILD)
