# Two commands do everything on a fresh Debian 12 machine:
#   make reproduce   install packages, build, regenerate reports/ from scenarios/
#   make test        install packages, build, run the test suite (ctest)
BUILD    ?= build
JOBS     ?= 2
RUNNER    = $(BUILD)/pipeline/smc_repro
SCENARIO ?=
OUT      ?=

.PHONY: all setup configure build test reproduce run bench clean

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

run: build
	@test -n "$(SCENARIO)" || { echo "usage: make run SCENARIO=scenarios/NAME.yaml [OUT=dir]" >&2; exit 2; }
	@$(RUNNER) run --scenario $(SCENARIO) $(if $(OUT),--out $(OUT),)

bench: build
	@$(BUILD)/pipeline/smc_bench

clean:
	rm -rf $(BUILD)
