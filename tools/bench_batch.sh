#!/usr/bin/env bash
# Batch throughput, side by side in one run (docs/PERFORMANCE.md, "Batches"): the same plans with
# graspbox-cli batch on 1 and 2 threads and python3 -m graspbox.batch on a LocalCluster of 2
# workers, for (a) the built-in scene with its five sample objects x 6 seeds, 100 samples, and
# (b) the iiwa7 + Allegro scene with the ten YCB objects of the shared models x 5 seeds, 20
# samples. Checks that the three files of each set are identical.
# usage: tools/bench_batch.sh [BUILD_DIR] [SHARED_DIR]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${1:-$root/build} shared=${2:-$root/../shared}
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
export PYTHONPATH=$build/python GRASPBOX_DATA_DIR=$root/resources
r=$root/resources/objects
# Seconds since $1 (date +%s%N), in the shell: a Python interpreter started to compute it would add
# its own start-up (about 0.2 s here) to every figure.
elapsed() { local ns=$(($(date +%s%N) - $1)); printf '%d.%02d' $((ns / 1000000000)) $((ns % 1000000000 / 10000000)); }
run_set() { # name scene seeds samples objects...
  local name=$1 scene=$2 seeds=$3 samples=$4; shift 4
  local common=(--scene "$scene" --objects "$@" --seeds $seeds --samples "$samples")
  local secs=()
  for t in 1 2; do
    local s=$(date +%s%N)
    "$build/bin/graspbox-cli" batch "${common[@]}" --threads $t --out "$out/$name.$t.jsonl" 2>/dev/null | tail -1
    secs+=("$(elapsed "$s")")
    echo "$name: graspbox-cli batch --threads $t: ${secs[-1]} s"
  done
  echo "$name: 1 thread / 2 threads = $(awk "BEGIN { printf \"%.3f\", ${secs[0]} / ${secs[1]} }")x"
  local s=$(date +%s%N)
  /usr/bin/python3 -m graspbox.batch "${common[@]}" --scheduler local --workers 2 --out "$out/$name.dask.jsonl" 2>/dev/null | tail -1
  echo "$name: python3 -m graspbox.batch --scheduler local --workers 2: $(elapsed "$s") s (cluster start included)"
  cmp "$out/$name.1.jsonl" "$out/$name.2.jsonl" && cmp "$out/$name.1.jsonl" "$out/$name.dask.jsonl" \
    && echo "$name: the three files are identical"
}
run_set builtin "$root/resources/scenes/default.scene.yaml" "1 2 3 4 5 6" 100 \
  "$r/vase.object.yaml" "$r/cellular_phone.object.yaml" "$r/shaver.object.yaml" "$r/cylinder.object.yaml" "$r/box.object.yaml"
if [[ -d $shared/models/objects/ycb/ycb ]]; then
  run_set ycb "$root/resources/scenes/iiwa7_allegro.scene.yaml" "1 2 3 4 5" 20 "$shared"/models/objects/ycb/ycb/*.urdf
fi
