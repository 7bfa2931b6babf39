#!/usr/bin/env bash
# A Slurm job array without MPI: task i of n writes shard i/n of the members (its own
# checkpoint: a re-queued task resumes), and one dependent job merges the shards into the
# report. Submit from the repository root:
#   sbatch --array=0-99 scripts/slurm_ensemble_array.sh scenarios/robustness_stern.yaml 10000 shards/
#   sbatch --dependency=afterok:JOBID --wrap \
#     "build/pipeline/smc_repro merge --scenario scenarios/robustness_stern.yaml --out reports/robustness_stern shards/shard-*-of-100.jsonl"
# Options after the third argument go to every task (e.g. --wave-loads vectorised); give the
# merge the same --wave-loads / --sea-redraw (they are part of the shards' fingerprint).
#SBATCH --job-name=smc_ensemble
#SBATCH --cpus-per-task=2
#SBATCH --requeue
set -euo pipefail
scenario=$1
members=$2
out=${3:-shards}
n=${SLURM_ARRAY_TASK_COUNT:?run as a Slurm array (sbatch --array=0-N)}
exec "${SMC_REPRO:-build/pipeline/smc_repro}" ensemble --scenario "$scenario" --members "$members" \
  --shard "${SLURM_ARRAY_TASK_ID}/${n}" --threads "${SLURM_CPUS_PER_TASK:-2}" --out "$out" --quiet "${@:4}"
