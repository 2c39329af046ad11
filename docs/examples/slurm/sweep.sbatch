#!/usr/bin/env bash
# A sweep of independent configs as a Slurm job array (docs/distributed.md): task i runs the i-th
# config on one node with threads, no MPI needed.
#   sbatch --array=0-8 docs/examples/slurm/sweep.sbatch
#SBATCH --job-name=ggk-sweep
#SBATCH --ntasks=1
#SBATCH --cpus-per-task=16
#SBATCH --time=04:00:00
#SBATCH --output=ggk-sweep-%A_%a.log
set -euo pipefail

GGK=${GGK:-ggk}
data=${DATA:-data}
configs=("$data"/experiments/*.json)
index=${SLURM_ARRAY_TASK_ID:-0}
if [ "$index" -ge "${#configs[@]}" ]; then
  echo "sweep.sbatch: array index $index, but only ${#configs[@]} configs in $data/experiments" >&2
  exit 2
fi
config=${configs[$index]}
name=$(basename "$config" .json)
"$GGK" experiment "$config" --out "${OUT:-results}/$name" --jobs "${SLURM_CPUS_PER_TASK:-1}" \
  ${QUICK:+--quick}
