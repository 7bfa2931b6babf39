#!/bin/bash
# `make run` shows the run's own output, and the build's only when the build does work
# (README.md, running a scenario). Hermetic: BUILD is a temporary folder whose build.ninja "builds" a
# stand-in smc_repro, so the Makefile's filter is exercised without touching the real build.
# Usage: make_run_test.sh SOURCE_DIR
set -u
src=$1
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; echo "--- output:"; cat "$tmp/out"; exit 1; }

mkdir -p "$tmp/build/pipeline"
cat > "$tmp/build/build.ninja" <<'NINJA'
rule stand_in
  command = printf '#!/bin/sh\necho "RUN OUTPUT $$*"\n' > $out && chmod +x $out
  description = STAND-IN BUILD STEP $out
build pipeline/smc_repro: stand_in
build smc_repro: phony pipeline/smc_repro
NINJA
touch "$tmp/build/.setup-done"  # newer than setup.sh and the dpkg database: set-up is done

run_make() {  # without the calling make's flags (jobserver) or variables from the environment
  env -u MAKEFLAGS -u MFLAGS -u MAKELEVEL -u OUT -u JOBS make -s --no-print-directory -C "$src" run BUILD="$tmp/build" SCENARIO=scenarios/table13.yaml \
    >"$tmp/out" 2>&1
}

# 1. The build does work: its step is shown, then the run's output.
run_make || fail "make run exited $? when the build did work"
grep -q 'STAND-IN BUILD STEP' "$tmp/out" || fail "the build's work was not shown"
grep -q '^RUN OUTPUT run --scenario scenarios/table13.yaml$' "$tmp/out" || fail "no run output"

# 2. Nothing to build: only the run's output, no line of Ninja's no-op check.
run_make || fail "make run exited $? with nothing to build"
[ "$(cat "$tmp/out")" = "RUN OUTPUT run --scenario scenarios/table13.yaml" ] ||
  fail "with nothing to build, make run printed more than the run's output"
echo "make run: build shown only when it works, run output always"
