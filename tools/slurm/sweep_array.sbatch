#!/bin/bash
# One row of a study per array task (docs/studies.md, "On a cluster"). Submitted by
# submit_sweep.sh as: sbatch --array=0-<N-1> sweep_array.sbatch STUDY OUT
# --ntasks: the cores of one run, fluid ranks + YADE threads (2 for the tiny cases);
# options given to sbatch on its command line override these lines.
#SBATCH --job-name=scour-sweep
#SBATCH --ntasks=2
#SBATCH --time=00:30:00
#SBATCH --output=slurm-%x-%A_%a.out
set -euo pipefail
# a finished row is skipped, a killed one resumed; no aggregation here
scour sweep "$1" --out "$2" --only-run "$SLURM_ARRAY_TASK_ID"
