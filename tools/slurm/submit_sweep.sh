#!/bin/bash
# Submit a study as a SLURM job array plus a collect job that waits for it:
#   tools/slurm/submit_sweep.sh STUDY OUT [sbatch options for the array job...]
# OUT must be on a file system the nodes share; `scour` must be on the jobs' PATH
# (sbatch passes the submitting shell's environment on). Prints the two job ids.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
study=$1; out=$2; shift 2
# `--list` prints "study NAME: ... = N runs" first, then one line per row
n=$(scour sweep "$study" --list | sed -n '1s/.* = \([0-9][0-9]*\) runs$/\1/p')
[ -n "$n" ] || { echo "submit_sweep: cannot count the rows of $study" >&2; exit 2; }
array=$(sbatch --parsable --array=0-$((n - 1)) "$@" "$here/sweep_array.sbatch" "$study" "$out")
array=${array%%;*}                   # --parsable prints "id[;cluster]"
# afterany: collect also when a row failed, so results.csv says which one
collect=$(sbatch --parsable --dependency=afterany:"$array" "$here/sweep_collect.sbatch" "$study" "$out")
echo "array job ${array} (rows 0-$((n - 1))), collect job ${collect%%;*}"
