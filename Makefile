# Two commands do everything on a fresh Debian 12 machine:
#   make reproduce   install packages, build, regenerate reports/ from scenarios/
#   make test        install packages, build, run the test suite (ctest)
#   make check       regenerate every report into a temporary folder and diff it against
#                    the committed reports/ (smc_repro diff; exit 1 on a changed cell)
BUILD    ?= build
JOBS     ?= 2
RUNNER    = $(BUILD)/pipeline/smc_repro
SCENARIO ?=
OUT      ?=

.PHONY: all setup configure build test reproduce check run bench clean

all: build

setup:
	@bash scripts/setup.sh

configure: setup
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

reproduce: build
	@$(RUNNER) reproduce --scenarios scenarios --out reports --jobs $(JOBS)

check: build
	@tmp=$$(mktemp -d) && trap 'rm -rf "$$tmp"' EXIT && \
	  $(RUNNER) reproduce --scenarios scenarios --out "$$tmp/reports" --jobs $(JOBS) >/dev/null && \
	  $(RUNNER) diff reports "$$tmp/reports"

run: build
	@test -n "$(SCENARIO)" || { echo "usage: make run SCENARIO=scenarios/NAME.yaml [OUT=dir]" >&2; exit 2; }
	@$(RUNNER) run --scenario $(SCENARIO) $(if $(OUT),--out $(OUT),)

bench: build
	@$(BUILD)/pipeline/smc_bench

clean:
	rm -rf $(BUILD)
