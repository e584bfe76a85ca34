#!/bin/bash
# A tight certificate as N independent jobs: slab K of N of the domain per array task
# (`--shard K/N`), for schedulers or clusters without MPI. The slabs do not share their best
# witness and are not balanced (the work sits near the maximizers); an MPI run
# (scripts/slurm-mpi-tight.sh) is. When all tasks are done, check and combine the parts:
#   pbound check part-*-of-16.jsonl     # each log checked, the slabs must tile the domain
#   sbatch --array=1-16 scripts/slurm-array-shards.sh SPEC [pbound options...]
#SBATCH --job-name=pbound-shard
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=4
#SBATCH --time=02:00:00
#SBATCH --output=pbound-shard-%A-%a.out
set -euo pipefail
SPEC=${1:?usage: sbatch --array=1-N scripts/slurm-array-shards.sh SPEC [pbound options...]}
shift
PBOUND=${PBOUND:-pbound}
K=${SLURM_ARRAY_TASK_ID:?run as a job array: sbatch --array=1-N}
N=${SLURM_ARRAY_TASK_COUNT:?run as a job array: sbatch --array=1-N}
SECONDS_BUDGET=${PBOUND_MAX_SECONDS:-7000}
"$PBOUND" certify "$SPEC" --tight --json --threads "${SLURM_CPUS_PER_TASK:-0}" --shard "$K/$N" \
  --max-seconds "$SECONDS_BUDGET" --time-limit "$SECONDS_BUDGET" --proof-log "part-$K-of-$N.jsonl" "$@" > "part-$K-of-$N.json"
