#!/usr/bin/env bash
# The result store and `watch` against its targets (docs/result_store.md), on a copy of
# scenarios/, models/ and reference/ in a temporary folder, with a store of its own:
#   1. a second `make reproduce` with nothing changed            (target: 3 s wall)
#   2. `make reproduce` after one stern-plane figure's scenario changes (target: 4 s), and
#      which reports it recomputed (only figure28, and figure27, its diagram)
#   3. which reports `make reproduce` recomputes after table15.yaml changes (Table 15 and what
#      depends on it, nothing else)
#   4. `smc_repro run table16.yaml` in a fresh store, and after `run table15.yaml` in another
#      process (Table 15's calibrations taken from the store)
#   5. in `smc_repro watch`, the time from a save of figure28.yaml to its regenerated report
#      (target: 1 s), three saves
# Usage: bench_store.sh BUILD_DIR (called by `make bench`, after the build).
set -euo pipefail
build=$(cd "$1" && pwd)
src=$(cd "$(dirname "$0")/.." && pwd)
repro=$build/pipeline/smc_repro
tmp=$(mktemp -d)
watch_pid=
trap '[ -n "$watch_pid" ] && kill "$watch_pid" 2>/dev/null; rm -rf "$tmp"' EXIT
cp -r "$src/scenarios" "$src/models" "$src/reference" "$tmp/"
# The periscope tables cite the committed studies (../reports/studies/...): the copy reads them.
mkdir -p "$tmp/reports" && cp -r "$src/reports/studies" "$tmp/reports/"
export SMC_NO_STORE=0
now() { date +%s.%N; }
seconds() { awk "BEGIN { printf \"%.2f\", $2 - $1 }"; }
reproduce() {  # make reproduce on the copy, its log in $tmp/log; prints the wall time
  local t0; t0=$(now)
  make -s --no-print-directory -C "$src" reproduce BUILD="$build" SCENARIOS="$tmp/scenarios" \
    OUT="$tmp/out" STORE="$tmp/store" >"$tmp/log" 2>&1
  seconds "$t0" "$(now)"
}
computed() { grep -E '^[a-z0-9_]+ \([a-z_]+\): computed' "$tmp/log" | cut -d' ' -f1 | tr '\n' ' '; }
edit() { sed -i "s|$2|$3|" "$tmp/scenarios/$1"; }

echo "== result store and watch (docs/result_store.md), on a copy of the scenarios, $(nproc) cores"
first=$(reproduce)
echo "first make reproduce (everything computed):            ${first} s"
second=$(reproduce)
echo "second make reproduce, nothing changed:                ${second} s  (target 3 s; computed: $(computed))"
edit figure28.yaml 'sample_dt_s: 0.5' 'sample_dt_s: 0.25'
figure=$(reproduce)
echo "make reproduce after figure28.yaml changed:            ${figure} s  (target 4 s; computed: $(computed))"
edit table15.yaml 'max_evaluations: 120' 'max_evaluations: 119'
table=$(reproduce)
echo "make reproduce after table15.yaml changed:             ${table} s  (computed: $(computed))"

# A report's calibrations and optima across processes (the Session's entries in the store): Table 16
# alone in a fresh store, then Table 15 and Table 16, one process after the other, in another.
run() {  # smc_repro run of scenario $1 with the store $tmp/$2; prints the wall time
  local t0; t0=$(now)
  mkdir -p "$tmp/run/$2"
  "$repro" run --scenario "$tmp/scenarios/$1.yaml" --out "$tmp/run/$2/$1" --store "$tmp/$2" >"$tmp/run.log" 2>&1
  seconds "$t0" "$(now)"
}
alone=$(run table16 store_alone)
run table15 store_after >/dev/null
after=$(run table16 store_after)
echo "run table16 in a fresh store:                          ${alone} s"
echo "run table16 after run table15 (another process):       ${after} s  (its calibrations from the store)"

"$repro" watch --scenarios "$tmp/scenarios" --out "$tmp/out" --store "$tmp/store" >"$tmp/watch.log" 2>&1 &
watch_pid=$!
for _ in $(seq 600); do grep -q 'watch: watching' "$tmp/watch.log" && break; sleep 0.05; done
latencies=()
# Values not computed before (0.5 and 0.25 are in the store by now): each save is computed.
for dt in 0.2 0.4 0.3; do
  before=$(md5sum "$tmp/out/figure28/result.json" | cut -d' ' -f1)
  sed "s|sample_dt_s: [0-9.]*|sample_dt_s: $dt|" "$tmp/scenarios/figure28.yaml" >"$tmp/f28.new"
  t0=$(now)
  mv "$tmp/f28.new" "$tmp/scenarios/figure28.yaml"  # as an editor saves
  for _ in $(seq 3000); do
    [ "$(md5sum "$tmp/out/figure28/result.json" 2>/dev/null | cut -d' ' -f1)" != "$before" ] && break
    sleep 0.005
  done
  latencies+=("$(seconds "$t0" "$(now)")")
done
echo "watch: save of figure28.yaml -> regenerated report:    ${latencies[*]} s  (target 1 s)"
grep -E '^figure28: ' "$tmp/watch.log" | tail -1 | cut -c1-160
kill "$watch_pid"; wait "$watch_pid" 2>/dev/null || true; watch_pid=
