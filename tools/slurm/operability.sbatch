#!/bin/bash
# An operability study (liftplan operability, docs/operability.md) as a Slurm job array: one
# array task per shard, then `liftplan merge` as a job that depends on every task having ended
# well. Submit it by running this file (not through sbatch):
#
#   tools/slurm/operability.sbatch submit SHARDS SCENE OUT [OPTIONS...]
#
# e.g.  LIFTPLAN=$PWD/build/liftplan tools/slurm/operability.sbatch submit 16 \
#         scenes/fpso_lift_in_waves.yaml study --hs 0.5m:4m:0.5m --tp 4s:16s:1s \
#         --heading 0deg:180deg:45deg --duration 30min
#
# OPTIONS are those of `liftplan operability` except --out, --shard and --jobs. Task K of the
# array runs `--shard K/SHARDS --out OUT/shard-K` on the CPUs Slurm gives it (--cpus-per-task,
# default 1: --jobs follows SLURM_CPUS_PER_TASK); the merge job writes OUT/operability.json, .csv
# and .html. OUT holds the tasks' logs (slurm-JOB_TASK.out). Every node must see SCENE, OUT and
# the liftplan binary at the same paths (a shared file system). A task that is cancelled or
# fails can be resubmitted: a shard skips the cases its folder already holds.
#
# Environment: LIFTPLAN (the binary, default `liftplan` on the PATH); SBATCH_OPTIONS (more
# options for both sbatch calls, e.g. "--partition=long --time=2:00:00 --cpus-per-task=8").
# Prints the array's and the merge job's ids ("array JOB", "merge JOB").
#SBATCH --job-name=liftplan-operability
#SBATCH --cpus-per-task=1
set -euo pipefail

liftplan=${LIFTPLAN:-liftplan}
mode=${1:-}

case "$mode" in
  submit)
    if [ $# -lt 4 ]; then
      echo "usage: $0 submit SHARDS SCENE OUT [OPTIONS...]" >&2
      exit 2
    fi
    shards=$2 scene=$3 out=$4
    shift 4
    if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
      echo "$0: error: SHARDS: expected a positive whole number, got '$shards'" >&2
      exit 2
    fi
    mkdir -p "$out"
    out=$(cd "$out" && pwd)
    scene=$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")
    # shellcheck disable=SC2086  # SBATCH_OPTIONS is a list of options
    array=$(sbatch --parsable ${SBATCH_OPTIONS:-} --array=1-"$shards" \
      --output="$out/slurm-%A_%a.out" "$0" shard "$shards" "$scene" "$out" "$@")
    array=${array%%;*}
    # shellcheck disable=SC2086
    merge=$(sbatch --parsable ${SBATCH_OPTIONS:-} --dependency=afterok:"$array" \
      --job-name=liftplan-merge --output="$out/slurm-%j-merge.out" "$0" merge "$shards" "$out")
    merge=${merge%%;*}
    echo "array $array"
    echo "merge $merge"
    ;;
  shard)
    shards=$2 scene=$3 out=$4
    shift 4
    k=${SLURM_ARRAY_TASK_ID:?"shard: not run as a Slurm array task"}
    exec "$liftplan" operability "$scene" "$@" --shard "$k/$shards" \
      --jobs "${SLURM_CPUS_PER_TASK:-1}" --out "$out/shard-$k"
    ;;
  merge)
    shards=$2 out=$3
    dirs=()
    for ((k = 1; k <= shards; ++k)); do dirs+=("$out/shard-$k"); done
    exec "$liftplan" merge "${dirs[@]}" --out "$out"
    ;;
  *)
    echo "usage: $0 submit SHARDS SCENE OUT [OPTIONS...]" >&2
    exit 2
    ;;
esac
