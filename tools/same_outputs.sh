#!/usr/bin/env bash
# Every output of every shipped scene, written by one liftplan binary into a folder, and two such
# folders compared byte for byte: the check that a change meant to keep behaviour (a refactor, a
# move of files) keeps it. PNGs are compared as well, so both folders must come from one machine
# (OSMesa's llvmpipe and glibc's libm pick code for the CPU they run on).
#
#   tools/same_outputs.sh write LIFTPLAN DIR   # DIR must not exist
#   tools/same_outputs.sh compare DIR_A DIR_B  # exit 0 when every file is the same, else 1
#
# Per scene: `solve` (text and --json), `simulate` (text, --json and --csv), `report --out` (the
# whole folder) and `check --json`; one small operability study (two cases of the sea-state
# scene) and its tables. Each command's exit code is kept beside its output.
set -euo pipefail

usage() {
  echo "usage: tools/same_outputs.sh write LIFTPLAN DIR | compare DIR_A DIR_B" >&2
  exit 2
}

run() {  # run NAME COMMAND...: stdout to NAME.out, stderr to NAME.err, exit code to NAME.code
  local name=$1
  shift
  local code=0
  "$@" >"$name.out" 2>"$name.err" || code=$?
  echo "$code" >"$name.code"
}

write() {
  local liftplan dir scene name
  liftplan=$(realpath "$1")
  dir=$2
  [ -e "$dir" ] && { echo "same_outputs: error: $dir exists" >&2; exit 2; }
  mkdir -p "$dir"
  dir=$(realpath "$dir")
  cd "$(dirname "$0")/.."
  for scene in scenes/*.yaml; do
    name=$(basename "$scene" .yaml)
    mkdir -p "$dir/$name"
    run "$dir/$name/check" "$liftplan" check "$scene" --json
    run "$dir/$name/solve" "$liftplan" solve "$scene"
    run "$dir/$name/solve_json" "$liftplan" solve "$scene" --json
    run "$dir/$name/simulate" "$liftplan" simulate "$scene" --csv "$dir/$name/simulate.csv"
    run "$dir/$name/simulate_json" "$liftplan" simulate "$scene" --json
    run "$dir/$name/report" "$liftplan" report "$scene" --out "$dir/$name/report"
    echo "same_outputs: $name" >&2
  done
  run "$dir/operability" "$liftplan" operability scenes/fpso_lift_in_waves.yaml \
    --hs 1m:2m:1m --tp 8s:8s:1s --heading 0deg:0deg:45deg --duration 60s --jobs 2 \
    --out "$dir/operability"
  # The study records where it ran; only its results are compared.
  find "$dir" -type f ! -name "*.png" -print0 | xargs -0 sed -i "s#$dir#DIR#g"
}

compare() {
  local a=$1 b=$2
  if diff -r -q "$a" "$b"; then
    echo "same_outputs: $(find "$a" -type f | wc -l) files, every one the same"
  else
    echo "same_outputs: the outputs differ (above)" >&2
    exit 1
  fi
}

case "${1:-}" in
  write) [ $# -eq 3 ] || usage; write "$2" "$3" ;;
  compare) [ $# -eq 3 ] || usage; compare "$2" "$3" ;;
  *) usage ;;
esac
