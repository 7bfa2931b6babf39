#!/usr/bin/env bash
# Measures the build as `make test` does it, without ccache:
#   1. a clean build (configure + build everything) in a fresh folder,
#   2. an incremental rebuild after touching one stage's .cc (default pipeline/simulate/simulate.cc).
# Prints wall time and the CPU time of the compilers and linkers (user + sys of all children),
# and the load average before and after: on a shared machine the wall time depends on what
# else runs, the CPU total much less.
#
#   scripts/build_time.sh [--keep] [BUILD_DIR [TOUCHED_SOURCE]]
#   make build-time
# BUILD_DIR defaults to build-time/ (removed first; removed at the end unless --keep).
set -euo pipefail
cd "$(dirname "$0")/.."

keep=0
if [ "${1:-}" = "--keep" ]; then keep=1; shift; fi
dir=${1:-build-time}
touched=${2:-pipeline/simulate/simulate.cc}
[ -f "$touched" ] || { echo "build_time: no such source: $touched" >&2; exit 2; }

export CCACHE_DISABLE=1
loadavg() { cut -d' ' -f1-3 /proc/loadavg; }
others() { pgrep -c -x 'cc1plus|cc1' 2>/dev/null || true; }
TIMEFORMAT='%R %U %S'

measure() {  # label, command...: prints wall and CPU time of the command, and the load
  local label=$1; shift
  local load_before log=$dir/build_time.log times
  load_before="$(loadavg), $(others) compilers running"
  if ! { time "$@" >"$log" 2>&1; } 2>"$dir/build_time.times"; then
    tail -30 "$log" >&2
    echo "build_time: $label failed (log: $log)" >&2
    exit 1
  fi
  times=$(tail -1 "$dir/build_time.times")
  awk -v label="$label:" -v t="$times" 'BEGIN {
    split(t, a, " ");
    printf "%-40s %7.1f s wall  %7.1f s CPU (%.1f user + %.1f sys)\n", label, a[1], a[2] + a[3], a[2], a[3]
  }'
  printf '%-40s load before %s; after %s\n' "" "$load_before" "$(loadavg)"
  rm -f "$log" "$dir/build_time.times"
}

rm -rf "$dir" && mkdir -p "$dir"
echo "build_time: $(nproc) cores, $(git rev-parse --short HEAD 2>/dev/null || echo '?'), BUILD=$dir"
measure "clean build (make build)" make --no-print-directory build BUILD="$dir"
# Where the clean build's time went, from Ninja's log (a step's wall time, so under load it
# grows with what else runs): the sum of all steps, and the ten slowest.
if [ -f "$dir/.ninja_log" ]; then
  awk 'NR > 1 { t = ($2 - $1) / 1000; sum += t; n++ } END {
    printf "%-40s %7.1f s over %d steps (sum of the steps'"'"' wall times)\n", "clean build steps:", sum, n }' "$dir/.ninja_log"
  awk 'NR > 1 { printf "%8.1f s  %s\n", ($2 - $1) / 1000, $4 }' "$dir/.ninja_log" | sort -rn | head -10
fi
touch "$touched"
measure "rebuild after touching $(basename "$touched")" make --no-print-directory build BUILD="$dir"
[ "$keep" = 1 ] || rm -rf "$dir"
