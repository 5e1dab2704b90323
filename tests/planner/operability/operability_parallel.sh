#!/bin/bash
# CTest operability.parallel: tools/parallel/operability.sh on this machine (GNU parallel with
# the sshlogin ":", no SSH), a study in 4 shards two at a time, merged, against a single-process
# run of the same study byte for byte.
#
#   tests/planner/operability/operability_parallel.sh LIFTPLAN SOURCE_DIR
#
# Exit 77 (CTest SKIP_RETURN_CODE) when GNU parallel is not installed (.ci/setup installs it).
set -euo pipefail

liftplan=$1
source_dir=$2
command -v parallel >/dev/null || { echo "SKIP: GNU parallel is not installed (.ci/setup installs it)"; exit 77; }
tmp=$(mktemp -d /tmp/liftplan-parallel.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

scene=$source_dir/scenes/fpso_lift_in_waves.yaml
study=(--step hold --hs 1m:2m:1m --tp 8s:10s:2s --heading 90deg:180deg:90deg --duration 20s --dt 0.01s)
LIFTPLAN=$liftplan "$source_dir/tools/parallel/operability.sh" -S 2/: -n 4 "$scene" "$tmp/out" "${study[@]}"
for k in 1 2 3 4; do
  n=$(find "$tmp/out/shard-$k" -name 'case-*.json' | wc -l)
  [ "$n" -eq 2 ] || { echo "FAIL: shard $k holds $n cases, expected 2"; exit 1; }
done
"$liftplan" operability "$scene" "${study[@]}" --out "$tmp/single" 2>"$tmp/single.log"
for f in operability.json operability.csv operability.html; do
  cmp "$tmp/out/$f" "$tmp/single/$f" || { echo "FAIL: $f differs from the single run's"; exit 1; }
done
echo "parallel: 4 shards and the merge give the single run's tables byte for byte"
