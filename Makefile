# Two commands do everything on a fresh Debian 12 machine:
#   make reproduce   install packages, build, regenerate reports/ from scenarios/ [OUT=dir]
#   make test        install packages, build, run the test suite (ctest)
#   make check       regenerate every report into a temporary folder and diff it against
#                    the committed reports/ (smc_repro diff; exit 1 on a changed cell)
BUILD    ?= build
JOBS     ?= 2
RUNNER    = $(BUILD)/pipeline/smc_repro
SCENARIO ?=
OUT      ?=
SCENARIOS ?= scenarios
# The result store of run and reproduce (docs/result_store.md); empty: the build's, build/store.
STORE    ?=
STORE_FLAG = $(if $(STORE),--store $(STORE),)

.PHONY: all setup configure build test reproduce check run watch bench bench-process bench-store build-time clean fuzz sanitize

all: build

setup:
	@bash scripts/setup.sh

# Packages are checked again only when setup.sh or the dpkg database changed since.
SETUP_STAMP = $(BUILD)/.setup-done
$(SETUP_STAMP): scripts/setup.sh $(wildcard /var/lib/dpkg/status)
	@bash scripts/setup.sh
	@mkdir -p $(BUILD) && touch $@

# Configured once, with Ninja (its no-op check takes milliseconds); afterwards the
# build itself re-runs CMake when a CMakeLists.txt changes. A build folder that
# another generator configured is used as it is.
configure: $(SETUP_STAMP)
	@test -f $(BUILD)/build.ninja || test -f $(BUILD)/Makefile || \
	  cmake -S . -B $(BUILD) $$(test -f $(BUILD)/CMakeCache.txt || echo -G Ninja) -DCMAKE_BUILD_TYPE=Release -DSMC_WERROR=ON >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# Builds the given targets, showing the build's output only when it does work or fails
# (the lines of a no-op build, Ninja's or Make's, are dropped).
NOOP_NINJA = ninja: no work to do\.|ninja: Entering directory .*|\[[0-9]+/[0-9]+\] Re-checking globbed directories\.\.\.
NOOP_MAKE = \[ *[0-9]+%\] Built target .*|Consolidate compiler generated dependencies of target .*
NOOP_LINES = $(NOOP_NINJA)|$(NOOP_MAKE)
# Ninja is called directly when it is the generator (one process fewer than cmake --build).
QUIET_BUILD = bash -c 'set -o pipefail; \
  if [ -f "$$0/build.ninja" ]; then ninja -C "$$0" -j "$$1" "$${@:3}"; else cmake --build "$$0" -j "$$1" --target "$${@:3}"; fi 2>&1 | \
  { grep -v -x -E "$$2" || true; }' $(BUILD) $(JOBS) '$(NOOP_LINES)'


test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

REPRODUCE_START := $(if $(filter reproduce,$(MAKECMDGOALS)),$(shell date +%s.%N))
reproduce: configure
	@$(QUIET_BUILD) smc_repro
	@$(RUNNER) reproduce --scenarios $(SCENARIOS) --out $(or $(OUT),reports) --jobs $(JOBS) $(STORE_FLAG)
	@echo "make reproduce: $$(awk "BEGIN { printf \"%.1f\", $$(date +%s.%N) - $(REPRODUCE_START) }") s wall time"

check: build
	@tmp=$$(mktemp -d) && trap 'rm -rf "$$tmp"' EXIT && \
	  $(RUNNER) reproduce --scenarios scenarios --out "$$tmp/reports" --jobs $(JOBS) --no-store >/dev/null && \
	  $(RUNNER) diff reports "$$tmp/reports"

run: configure
	@test -n "$(SCENARIO)" || { echo "usage: make run SCENARIO=scenarios/NAME.yaml [OUT=dir]" >&2; exit 2; }
	@$(QUIET_BUILD) smc_repro
	@$(RUNNER) run --scenario $(SCENARIO) $(if $(OUT),--out $(OUT),) $(STORE_FLAG)

# Keeps reports/ up to date while scenarios/ and models/ are edited (docs/result_store.md).
watch: configure
	@$(QUIET_BUILD) smc_repro
	@$(RUNNER) watch --scenarios $(SCENARIOS) --out $(or $(OUT),reports) --jobs $(JOBS) $(STORE_FLAG)

# smc_bench is not in the default build (a benchmark, not a test): built here. Then the
# result store's timings and the Python module's 1000-s simulation against SciPy's solve_ivp
# (python/bench/, issue 23); all run, and the status is 1 when one misses its targets.
bench: build
	@$(QUIET_BUILD) smc_bench
	@status=0; $(BUILD)/pipeline/smc_bench || status=1; \
	  bash scripts/bench_store.sh $(BUILD) || status=1; \
	  if [ -x $(BUILD)/python/smc-python ]; then \
	    $(BUILD)/python/smc-python python/bench/bench_vs_solve_ivp.py || status=1; fi; \
	  exit $$status

# Only the whole-process timings of make bench (seconds instead of minutes; docs/building.md).
bench-process: build
	@$(QUIET_BUILD) smc_bench
	@$(BUILD)/pipeline/smc_bench whole-process

# Only the result-store and watch timings (scripts/bench_store.sh, docs/result_store.md).
bench-store: build
	@bash scripts/bench_store.sh $(BUILD)

build-time:
	@bash scripts/build_time.sh

# make fuzz and make sanitize share one build folder, $(FUZZ_BUILD): clang, -O1 -g1,
# AddressSanitizer and UndefinedBehaviorSanitizer everywhere, and libFuzzer's coverage
# instrumentation (fuzzer-no-link; the fuzzers need it in the loaders they link, the tests
# only run a little slower). One sanitizer build instead of two on a shared machine. Without the
# Python module (SMC_PYTHON=OFF): an ASan-instrumented extension cannot be loaded by Debian's
# uninstrumented interpreter.
FUZZ_SECONDS ?= 60
FUZZ_BUILD   ?= build-fuzz
FUZZ_FLAGS    = -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
FUZZ_CONFIGURE = CC=clang CXX=clang++ cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
  -DSMC_FUZZ=ON -DSMC_PYTHON=OFF -DSMC_WERROR=OFF -DCMAKE_C_FLAGS="$(FUZZ_FLAGS)" -DCMAKE_CXX_FLAGS="$(FUZZ_FLAGS)" \
  -DCMAKE_EXE_LINKER_FLAGS="$(FUZZ_FLAGS)" >/dev/null

# Fuzz each of FUZZ_TARGETS for FUZZ_SECONDS (the scenario and model loaders, the members-file
# readers of merge (shard) and of a resume (checkpoint), and result.json in diff); new inputs
# go to $(FUZZ_BUILD)/corpus-*, crashes to $(FUZZ_BUILD)/crash-*, and each target's last line
# (its execution count) to $(FUZZ_BUILD)/fuzz-<target>.log. Copy a crash into
# fuzz/corpus/<target>/ when it is fixed: `make test` replays that corpus.
FUZZ_TARGETS ?= scenario model shard checkpoint result_json
fuzz: setup
	@$(FUZZ_CONFIGURE)
	@cmake --build $(FUZZ_BUILD) -j $(JOBS) --target $(addsuffix _fuzzer,$(FUZZ_TARGETS))
	@for t in $(FUZZ_TARGETS); do mkdir -p $(FUZZ_BUILD)/corpus-$$t; \
	  ASAN_OPTIONS=detect_leaks=0 $(FUZZ_BUILD)/fuzz/$${t}_fuzzer -max_total_time=$(FUZZ_SECONDS) \
	    -timeout=20 -rss_limit_mb=4096 -artifact_prefix=$(FUZZ_BUILD)/crash-$$t- \
	    $(FUZZ_BUILD)/corpus-$$t fuzz/corpus/$$t > $(FUZZ_BUILD)/fuzz-$$t.log 2>&1; status=$$?; \
	  grep -E "^#[0-9]+.*DONE|^Done [0-9]+ runs|ERROR|SUMMARY" $(FUZZ_BUILD)/fuzz-$$t.log | sed "s/^/$$t: /"; \
	  test $$status -eq 0 || { tail -40 $(FUZZ_BUILD)/fuzz-$$t.log; exit 1; }; done

# The test suite under AddressSanitizer (leaks included) and UndefinedBehaviorSanitizer, in
# the same build (SANITIZE_TESTS=regex runs a part of it). Leaks that third-party libraries
# keep for the process (font caches, Graphviz labels, OSMesa) are suppressed by
# tests/lsan_suppressions.txt, each with its reason.
sanitize: setup
	@$(FUZZ_CONFIGURE)
	@cmake --build $(FUZZ_BUILD) -j $(JOBS)
	@cd $(FUZZ_BUILD) && UBSAN_OPTIONS=print_stacktrace=1 ASAN_OPTIONS=detect_leaks=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan_suppressions.txt \
	  ctest --output-on-failure -j $(JOBS) $(if $(SANITIZE_TESTS),-R '$(SANITIZE_TESTS)',)

clean:
	rm -rf $(BUILD)
