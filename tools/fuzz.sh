#!/usr/bin/env bash
# Builds the loaders' libFuzzer harnesses (clang, ASan + UBSan) in a tree of their own and runs them
# (docs/fuzzing.md):
#   tools/fuzz.sh                     build, replay every regression input, fuzz each target 60 s
#   tools/fuzz.sh urdf mesh_dae       the same for the named targets only
#   tools/fuzz.sh --list              the target names
# Each target first replays tests/fuzz/regressions/<target>/, then fuzzes a working corpus seeded
# from tests/fuzz/corpus/<target>/, the matching resource files and, when present, the public
# models in ../shared/models. Exits non-zero when any input crashes, hangs, leaks or runs out of
# memory; the input is kept in BUILD/fuzz/<target>/artifacts/ and the log's tail is printed.
# Environment:
#   FUZZ_SECONDS   fuzzing time per target (default 60; 0 replays the regressions and corpus only)
#   FUZZ_PARALLEL  how many targets run at a time (default 1)
#   FUZZ_BUILD_DIR the build tree (default build-fuzz)
#   FUZZ_FRESH=1   start from the seeds again instead of the corpus grown by earlier runs
#   FUZZ_NEW_FINDINGS_FATAL=0  a new finding of the timed fuzzing is reported (its input and log
#                  kept) but does not fail the run; a failing regression input or seed always does.
#                  CI sets it: the regressions decide its verdict, not what 60 random seconds find.
#   JOBS           build jobs (default: number of cores)
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
build=${FUZZ_BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-60}
parallel=${FUZZ_PARALLEL:-1}
jobs=${JOBS:-$(nproc)}
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1
all_targets=(mesh_stl mesh_obj mesh_ply mesh_off mesh_dae mesh_gltf mesh_glb
  urdf hand scene object contacts scenario)

if [[ ${1:-} == --list ]]; then
  printf '%s\n' "${all_targets[@]}"
  exit 0
fi
targets=("$@")
((${#targets[@]})) || targets=("${all_targets[@]}")
for t in "${targets[@]}"; do
  [[ " ${all_targets[*]} " == *" $t "* ]] || { echo "fuzz.sh: unknown target '$t'" >&2; exit 2; }
done

build_fuzzers() {
  mkdir -p "$build"
  CC=clang CXX=clang++ cmake -S . -B "$build" -G Ninja -DGRASPBOX_FUZZ=ON \
    -DGRASPBOX_BUILD_UI=OFF -DGRASPBOX_BUILD_TESTS=OFF -DGRASPBOX_BUILD_BENCHMARKS=OFF \
    -DGRASPBOX_CLI_TESTS=OFF -DCMAKE_BUILD_TYPE=None \
    "-DCMAKE_CXX_FLAGS=-O1 -DEIGEN_DONT_VECTORIZE" >"$build/configure.log" 2>&1 ||
    { cat "$build/configure.log"; exit 1; }
  local bins=()
  for t in "${targets[@]}"; do bins+=("fuzz_$t"); done
  ninja -C "$build" -j "$jobs" "${bins[@]}"
}

# Longest input libFuzzer makes for a target (bytes): binary meshes need more.
max_len() {
  case $1 in
    mesh_stl | mesh_ply | mesh_glb) echo 65536 ;;
    mesh_*) echo 16384 ;; # text formats: larger inputs only slow the runs down
    urdf) echo 32768 ;;
    *) echo 16384 ;;
  esac
}

# Files under the given folders whose names match a pattern; nothing when a folder is absent.
files() {
  local pattern=$1; shift
  find "$@" -type f -name "$pattern" 2>/dev/null || true
}

# Seed files of a target, one path a line: its own corpus, resource files and shared models.
seeds() {
  local t=$1 shared=../shared/models limit
  limit=$(max_len "$t")
  {
    files '*' "tests/fuzz/corpus/$t"
    case $t in
      mesh_stl) files '*.stl' resources/objects "$shared" ;;
      mesh_obj) files '*.obj' "$shared" ;;
      urdf) files '*.urdf' resources "$shared" ;;
      hand) files '*.yaml' resources/robots ;;
      scene) files '*.yaml' resources/scenes ;;
      object) files '*.yaml' resources/objects ;;
      scenario) files '*.yaml' resources/scenarios ;;
    esac
  } | while read -r f; do
    if (($(stat -c %s "$f") <= limit)); then echo "$f"; fi
  done
}

# Replays the regression inputs, then fuzzes for $seconds. Writes the verdict to
# BUILD/fuzz/<target>/status ("ok" or what failed).
run_target() {
  local t=$1 dir="$build/fuzz/$t" bin="$build/bin/fuzz_$t"
  if [[ ${FUZZ_FRESH:-0} == 1 ]]; then rm -rf "$dir"; fi
  mkdir -p "$dir/corpus" "$dir/artifacts" "$dir/tmp"
  seeds "$t" | while read -r f; do cp -f "$f" "$dir/corpus/seed_$(basename "$f")"; done
  local opts=(-rss_limit_mb=2048 -timeout=10 -max_len="$(max_len "$t")"
    -artifact_prefix="$dir/artifacts/" -print_final_stats=1)
  local dict="tests/fuzz/dict/$t.dict"
  [[ -f $dict ]] && opts+=(-dict="$dict")
  # Leaks inside assimp, qhull and OMPL are suppressed as in the sanitizer tests (tools/lsan.supp).
  export TMPDIR="$dir/tmp" ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
    LSAN_OPTIONS=suppressions=$root/tools/lsan.supp
  local regressions=()
  [[ -d tests/fuzz/regressions/$t ]] &&
    mapfile -t regressions < <(find "tests/fuzz/regressions/$t" -type f | sort)
  # No quarantine while replaying: assimp is not instrumented, and a heap block it overwrites is
  # only noticed when ASan recycles it; recycled at once, the fault shows on the input that made it.
  if ((${#regressions[@]})) &&
    ! ASAN_OPTIONS=detect_leaks=1:quarantine_size_mb=0:thread_local_quarantine_size_kb=0 \
      "$bin" "${opts[@]}" "${regressions[@]}" >"$dir/regressions.log" 2>&1; then
    echo "regression input fails (log: $dir/regressions.log)" >"$dir/status"
    return 0
  fi
  local time=(-max_total_time="$seconds")
  ((seconds > 0)) || time=(-runs=0) # libFuzzer reads 0 s as "no limit": replay the corpus only
  if ! "$bin" "${opts[@]}" "${time[@]}" "$dir/corpus" >"$dir/fuzz.log" 2>&1; then
    echo "finding (log: $dir/fuzz.log, input in $dir/artifacts/)" >"$dir/status"
    return 0
  fi
  echo ok >"$dir/status"
}

build_fuzzers
start=$(date +%s)
for t in "${targets[@]}"; do
  rm -f "$build/fuzz/$t/status"
  run_target "$t" &
  while (($(jobs -rp | wc -l) >= parallel)); do wait -n || true; done
done
wait
status=0
for t in "${targets[@]}"; do
  verdict=$(cat "$build/fuzz/$t/status" 2>/dev/null || echo "did not finish")
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$build/fuzz/$t/fuzz.log" 2>/dev/null |
    tail -1)
  printf 'fuzz %-10s %s (%s runs)\n' "$t" "$verdict" "${execs:-0}"
  if [[ $verdict != ok ]]; then
    if [[ $verdict == finding* && ${FUZZ_NEW_FINDINGS_FATAL:-1} == 0 ]]; then
      echo "fuzz $t: NEW FINDING, not fatal here (FUZZ_NEW_FINDINGS_FATAL=0): fix it and keep the input in tests/fuzz/regressions/$t/"
    else
      status=1
    fi
    log=$(sed -n 's/.*log: \([^,)]*\).*/\1/p' <<<"$verdict")
    [[ -n $log && -f $log ]] && tail -n 40 "$log"
  fi
done
echo "tools/fuzz.sh: ${#targets[@]} targets, $seconds s each, $parallel at a time:" \
  "$(($(date +%s) - start)) s after the build, status $status"
exit $status
