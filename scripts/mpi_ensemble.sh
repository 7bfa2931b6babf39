#!/usr/bin/env bash
# Runs an ensemble scenario on MPI ranks (OpenMPI: this machine, or a cluster's mpirun /
# srun): every rank computes its share of the members, rank 0 gathers them and writes the
# report, with the same numbers as one process.
#   scripts/mpi_ensemble.sh SCENARIO [MEMBERS] [RANKS] [OUT] [smc_repro ensemble options...]
#   e.g. scripts/mpi_ensemble.sh scenarios/robustness_stern.yaml 10000 2
#        scripts/mpi_ensemble.sh scenarios/robustness_periscope.yaml 10000 64 reports/p --wave-loads vectorised
# On Slurm with MPI: srun build/pipeline/smc_repro ensemble --scenario S --members N --threads 1
# Without MPI on a scheduler: scripts/slurm_ensemble_array.sh.
set -euo pipefail
if [ $# -lt 1 ]; then
  echo "usage: $0 SCENARIO [MEMBERS] [RANKS] [OUT] [smc_repro ensemble options...]" >&2
  exit 2
fi
scenario=$1
members=${2:-0}
ranks=${3:-2}
out=${4:-}
bin=${SMC_REPRO:-build/pipeline/smc_repro}
args=(ensemble --scenario "$scenario" --threads 1)
[ "$members" != 0 ] && args+=(--members "$members")
[ -n "$out" ] && args+=(--out "$out")
args+=("${@:5}")  # e.g. --wave-loads vectorised --sea-redraw phases
if [ "$(id -u)" -eq 0 ]; then  # OpenMPI refuses root unless told
  export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
fi
exec mpirun -np "$ranks" --oversubscribe "$bin" "${args[@]}"
