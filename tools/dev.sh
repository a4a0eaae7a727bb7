#!/usr/bin/env bash
# Graspbox's two developer commands, for a fresh Debian 12 machine:
#   tools/dev.sh run    install what is missing, build, start the graspbox window on the built-in scene
#   tools/dev.sh test   install what is missing, build, run the whole test suite with ctest (GUI and
#                       render tests under Xvfb), then the core unit tests under ASan + UBSan, the
#                       threaded planning and batch tests under TSan, and the loaders' fuzzers
# Environment: BUILD_DIR (default build), JOBS (default: number of cores), GRASPBOX_SKIP_ASAN=1,
# GRASPBOX_SKIP_TSAN=1,
# GRASPBOX_SKIP_FUZZ=1, FUZZ_SECONDS (default 60 per fuzz target).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
cmd=${1:-}
build=${BUILD_DIR:-build}
jobs=${JOBS:-$(nproc)}
export CCACHE_BASEDIR="$root" CCACHE_NOHASHDIR=1

configure_and_build() {
  local dir=$1; shift
  cmake -S . -B "$dir" -G Ninja "$@" >"$dir.configure.log" 2>&1 || { cat "$dir.configure.log"; exit 1; }
  ninja -C "$dir" -j "$jobs"
}

case "$cmd" in
  run)
    packaging/install-deps.sh
    configure_and_build "$build" -DCMAKE_BUILD_TYPE=Release
    shift
    exec "$build/bin/graspbox" "$@"
    ;;
  test)
    packaging/install-deps.sh
    start=$(date +%s)
    # RelWithDebInfo's -O2 without the debug info: the ~40 test executables link fast against the
    # static core, and the code is what the golden images were rendered with.
    configure_and_build "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -DNDEBUG"
    # Render and GUI tests need an X server: run the whole suite under Xvfb (Mesa llvmpipe).
    # -noreset: by default the server resets whenever its last client leaves, and a test that
    # connects during the reset aborts ("bad X server connection"; 9 of 10 runs of one render
    # test with both cores busy, none with -noreset).
    status=0
    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" ctest --test-dir "$build" --output-on-failure -j "$jobs" || status=$?
    if [[ ${GRASPBOX_SKIP_ASAN:-0} != 1 ]]; then
      # Core and its unit tests again, under AddressSanitizer + UndefinedBehaviorSanitizer.
      configure_and_build "$build-asan" -DGRASPBOX_SANITIZE=ON -DGRASPBOX_BUILD_UI=OFF \
        -DGRASPBOX_BUILD_BENCHMARKS=OFF -DGRASPBOX_CLI_TESTS=OFF \
        -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1 -g1 -DEIGEN_DONT_VECTORIZE"
      # EIGEN_DONT_VECTORIZE: under ASan, Eigen's packet path asserted "data is not aligned" on
      # row sums of heap matrices (it trusts malloc's 16-byte alignment); the scalar path keeps
      # Eigen's other assertions on. Leaks inside OMPL's own state allocations are suppressed
      # (tools/lsan.supp: Debian's libompl has no frame pointers, so the reports stop there).
      # Instrumented code runs several times slower; no test verdict depends on the clock (tests
      # bound planners by samples and roadmap size: tests/unit/BoundedRequests.h).
      LSAN_OPTIONS=suppressions=$root/tools/lsan.supp \
      ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
        ctest --test-dir "$build-asan" -L unit --output-on-failure -j "$jobs" || status=$?
    fi
    if [[ ${GRASPBOX_SKIP_TSAN:-0} != 1 ]]; then
      # The threaded planning and batch tests under ThreadSanitizer: core and those two tests only.
      cmake -S . -B "$build-tsan" -G Ninja -DGRASPBOX_TSAN=ON -DGRASPBOX_BUILD_UI=OFF \
        -DGRASPBOX_BUILD_BENCHMARKS=OFF -DGRASPBOX_CLI_TESTS=OFF -DGRASPBOX_BUILD_PYTHON=OFF \
        -DCMAKE_BUILD_TYPE=None "-DCMAKE_CXX_FLAGS=-O1 -g1" >"$build-tsan.configure.log" 2>&1 \
        || { cat "$build-tsan.configure.log"; exit 1; }
      ninja -C "$build-tsan" -j "$jobs" test_threads test_batch
      for t in test_threads test_batch; do
        GRASPBOX_DATA_DIR=$root/resources TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
          "$build-tsan/bin/$t" || status=$?
      done
    fi
    if [[ ${GRASPBOX_SKIP_FUZZ:-0} != 1 ]]; then
      # The loaders' libFuzzer harnesses (docs/fuzzing.md): every regression input and seed, then
      # 60 s of fuzzing per target, two targets at a time (one per core). A failing regression input
      # or seed fails the run; a new finding of the 60 s is printed, not fatal (tools/fuzz.sh).
      FUZZ_PARALLEL=2 FUZZ_SECONDS=${FUZZ_SECONDS:-60} FUZZ_FRESH=1 FUZZ_NEW_FINDINGS_FATAL=0 JOBS=$jobs \
        tools/fuzz.sh || status=$?
    fi
    echo "tools/dev.sh test: $(( $(date +%s) - start )) s after package install, status $status"
    exit $status
    ;;
  *)
    echo "usage: tools/dev.sh run|test" >&2
    exit 2
    ;;
esac
