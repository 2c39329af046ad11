#!/usr/bin/env bash
# One experiment spread over the ranks of a Slurm job (docs/distributed.md).
#   sbatch docs/examples/slurm/experiment.sbatch [CONFIG] [OUT]
# Every rank runs ggk experiment with the same config and output folder; rank 0 hands out the
# trials and writes trials.csv and summary.csv. OUT must be on a file system every node sees.
#SBATCH --job-name=ggk-fig8-9
#SBATCH --nodes=4
#SBATCH --ntasks-per-node=8
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=ggk-%j.log
set -euo pipefail

GGK=${GGK:-ggk}
config=${1:-data/experiments/fig8-9-three_room.json}
out=${2:-results/fig8-9-three_room}

# Threads inside each rank (--jobs) use the CPUs Slurm gave the task.
jobs=${SLURM_CPUS_PER_TASK:-1}
# --mpi=pmix lets Open MPI's ranks find each other without mpirun; without an MPI plugin ggk
# refuses to start (each task would run every trial). Rerunning the same line after a failure
# or a timeout completes the missing trials, with any number of tasks.
srun --mpi=pmix "$GGK" experiment "$config" --out "$out" --jobs "$jobs" --rank-timeout 300
