#!/bin/bash
# An operability study (liftplan operability, docs/operability.md) spread over a set of SSH
# hosts with GNU parallel: one shard per job, as many jobs at a time on each host as it has
# CPUs' worth of shards (parallel's -j per host), then `liftplan merge` here.
#
#   tools/parallel/operability.sh [-S HOSTS] [-n SHARDS] [-j JOBS] SCENE OUT [OPTIONS...]
#
#   -S HOSTS   parallel's --sshlogin list, e.g. "8/node1,8/node2" (N/ in front: that many jobs
#              on the host at a time) or ":" for this machine alone (the default)
#   -n SHARDS  how many shards to cut the study into (default 4 per host)
#   -j JOBS    worker processes per shard (liftplan --jobs; default 1)
#
# OPTIONS are those of `liftplan operability` except --out, --shard and --jobs. Shard K writes
# OUT/shard-K, the merge OUT/operability.json, .csv and .html. The hosts must see SCENE, OUT
# and the liftplan binary at the same paths (a shared file system) and take SSH logins without
# a password. A shard that failed or was stopped is run again by running this again: its folder
# keeps the cases it finished.
#
# Environment: LIFTPLAN (the binary, default `liftplan` on the PATH).
set -euo pipefail

liftplan=${LIFTPLAN:-liftplan}
hosts=":"
shards=""
jobs=1
usage() {
  echo "usage: $0 [-S HOSTS] [-n SHARDS] [-j JOBS] SCENE OUT [OPTIONS...]" >&2
  exit 2
}
while getopts "S:n:j:" opt; do
  case "$opt" in
    S) hosts=$OPTARG ;;
    n) shards=$OPTARG ;;
    j) jobs=$OPTARG ;;
    *) usage ;;
  esac
done
shift $((OPTIND - 1))
[ $# -ge 2 ] || usage
scene=$1 out=$2
shift 2
command -v parallel >/dev/null || { echo "$0: error: GNU parallel is not installed" >&2; exit 2; }
if [ -z "$shards" ]; then
  IFS=, read -r -a list <<<"$hosts"
  shards=$((4 * ${#list[@]}))
fi
if ! [[ "$shards" =~ ^[1-9][0-9]*$ ]]; then
  echo "$0: error: -n: expected a positive whole number, got '$shards'" >&2
  exit 2
fi
mkdir -p "$out"
out=$(cd "$out" && pwd)
scene=$(cd "$(dirname "$scene")" && pwd)/$(basename "$scene")
case "$liftplan" in */*) liftplan=$(cd "$(dirname "$liftplan")" && pwd)/$(basename "$liftplan") ;; esac

# Each job: one shard; --halt now,fail=1 stops the others when one fails. The options go through
# parallel's quoting ({=...=} is not needed: -q quotes every word for the remote shell).
seq 1 "$shards" | parallel --sshlogin "$hosts" --halt now,fail=1 -q \
  "$liftplan" operability "$scene" "$@" --shard "{}/$shards" --jobs "$jobs" --out "$out/shard-{}"
dirs=()
for ((k = 1; k <= shards; ++k)); do dirs+=("$out/shard-$k"); done
exec "$liftplan" merge "${dirs[@]}" --out "$out"
