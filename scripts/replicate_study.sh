#!/usr/bin/env bash
# The full-size replicate study (docs/periscope_depth.md; Tables 15-17 x 4 cases x R searches per protocol,
# Table 18's verdict over them) as shards: on MPI ranks, or as n independent processes (a
# scheduler's array, several machines), then one merge into the reports. The merged reports
# equal those of one threaded `smc_repro reproduce` of the same folder bit for bit
# (tests/runner/replicate_shard_test.cc).
#   scripts/replicate_study.sh [SHARDS] [OUT] [SCENARIOS]
#   e.g. scripts/replicate_study.sh 2 /tmp/replicates          (this machine: 2 ranks, 1 thread each)
# SHARDS ranks under mpirun when it is installed, else SHARDS processes one after another;
# shard files in OUT/shards, the reports in OUT/reports. On a cluster run shard i of n anywhere:
#   smc_repro replicates --scenarios scenarios/variants/replicates --shard i/n --threads 1 --out OUT/shards
# and merge once every shard file is there (each search is saved; the merge searches none again):
#   smc_repro merge --scenarios scenarios/variants/replicates --out OUT/reports OUT/shards/replicates-shard-*.jsonl
set -euo pipefail
shards=${1:-2}
out=${2:-/tmp/replicates}
scenarios=${3:-scenarios/variants/replicates}
bin=${SMC_REPRO:-build/pipeline/smc_repro}
mkdir -p "$out/shards"
if command -v mpirun >/dev/null; then
  if [ "$(id -u)" -eq 0 ]; then  # OpenMPI refuses root unless told
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
  fi
  mpirun -np "$shards" --oversubscribe "$bin" replicates --scenarios "$scenarios" --threads 1 --out "$out/shards"
else
  for ((i = 0; i < shards; i++)); do
    "$bin" replicates --scenarios "$scenarios" --shard "$i/$shards" --threads 1 --out "$out/shards"
  done
fi
files=()
for ((i = 0; i < shards; i++)); do files+=("$out/shards/replicates-shard-$i-of-$shards.jsonl"); done
exec "$bin" merge --scenarios "$scenarios" --out "$out/reports" "${files[@]}"
