#!/bin/bash
# One tight certificate on several nodes: `pbound certify --tight` as one MPI job under Slurm.
# Every rank runs the same command line; rank 0 keeps the search and writes the result and the
# proof log, all ranks evaluate boxes (README, "Tight certificates across machines").
#   sbatch scripts/slurm-mpi-tight.sh SPEC [pbound options...]
# e.g. sbatch --nodes=4 --ntasks-per-node=32 scripts/slurm-mpi-tight.sh spec.json --gap 0.005
#SBATCH --job-name=pbound-tight
#SBATCH --nodes=2
#SBATCH --ntasks-per-node=16
#SBATCH --cpus-per-task=1
#SBATCH --time=02:00:00
#SBATCH --output=pbound-tight-%j.out
#SBATCH --error=pbound-tight-%j.err
set -euo pipefail
SPEC=${1:?usage: sbatch scripts/slurm-mpi-tight.sh SPEC [pbound options...]}
shift
PBOUND=${PBOUND:-pbound}
SECONDS_BUDGET=${PBOUND_MAX_SECONDS:-7000}  # keep below --time, so that pbound reports its bracket
# One rank per core (each rank evaluates with one thread). mpirun reads the allocation from
# Slurm; `srun --mpi=pmix "$PBOUND" ...` works as well where Open MPI was built with PMIx.
mpirun --quiet "$PBOUND" certify "$SPEC" --tight --json --max-seconds "$SECONDS_BUDGET" \
  --time-limit "$SECONDS_BUDGET" --proof-log "tight-$SLURM_JOB_ID.jsonl" "$@" > "tight-$SLURM_JOB_ID.json"
"$PBOUND" check "tight-$SLURM_JOB_ID.jsonl"
