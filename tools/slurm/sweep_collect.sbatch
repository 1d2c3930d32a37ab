#!/bin/bash
# The last job of a study on a cluster: results.csv, plots and bed profiles of the
# rows the array finished (unfinished ones are reported as such, exit 1).
#SBATCH --job-name=scour-collect
#SBATCH --ntasks=1
#SBATCH --time=00:10:00
#SBATCH --output=slurm-%x-%j.out
set -euo pipefail
scour sweep "$1" --out "$2" --collect
