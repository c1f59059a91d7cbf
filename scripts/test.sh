#!/usr/bin/env bash
# The one command that installs what is missing, configures, builds and runs every test:
#   scripts/test.sh [build-dir]
# and the sanitizer builds, a separate tree each (tests/README.md "Fuzzing and sanitizers"):
#   scripts/test.sh --sanitize address,undefined [build-dir]   # default build-asan: unit suite
#   scripts/test.sh --sanitize thread [build-dir]              # default build-tsan: concurrent parts
#   TSAN_SUITE=all scripts/test.sh --sanitize thread           # ... the whole Catch2 suite
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"

# Runs a phase and says how long it took (tests/README.md, "CI steps and their time").
timed() {
  local what="$1" start=$SECONDS
  shift
  "$@"
  echo "test.sh: $what took $((SECONDS - start)) s"
}

sanitize=""
if [ "${1:-}" = "--sanitize" ]; then
  sanitize="${2:?--sanitize needs address,undefined or thread}"
  shift 2
fi

timed install "$here/scripts/install_deps.sh"

if [ -z "$sanitize" ]; then
  build="${1:-$here/build}"
  timed configure cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
  timed build cmake --build "$build" -j "$jobs"
  timed test ctest --test-dir "$build" --output-on-failure -j "$jobs"
  exit 0
fi

# Sanitizer trees, each separate from the normal build. Only the Catch2 suite (lidarmesh_tests,
# and the CLI it runs) and the fuzz replays are built and run: the Python module and the plugin
# test load our code into uninstrumented processes (python3, an installed prefix).
supp="$here/tests/sanitizers"
# The real HDL-64E clip through every shipped configuration (two tests, about a minute each in
# Release, needs ../shared/data) is what the whole-suite sanitizer runs leave out: it repeats,
# on real scans, what the rest of the suite runs on simulated ones.
real_clip_test="^real HDL-64E clip: (every other shipped|the KITTI configurations)"
case "$sanitize" in
  address,undefined | undefined,address)
    # clang, shared with scripts/fuzz.sh (scripts/sanitize_tree.sh).
    build="${1:-$here/build-asan}"
    # shellcheck source=scripts/sanitize_tree.sh
    source "$here/scripts/sanitize_tree.sh"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
    timed configure configure_asan_tree "$here" "$build"
    targets=(lidarmesh_tests lidarmesh_fuzz_replay)
    # Catch2 cases and the fuzz replays.
    labels="catch2|fuzz"
    tests_regex=""
    exclude_regex="$real_clip_test"
    ;;
  thread)
    # gcc, as the normal build.
    build="${1:-$here/build-tsan}"
    # history_size 7 (the most): a suppression matches only a stack TSan could restore, and
    # the scheduler's reads that tsan.supp names are often old by the time they are reported.
    export TSAN_OPTIONS="suppressions=$supp/tsan.supp:halt_on_error=1:second_deadlock_stack=1:history_size=7${TSAN_OPTIONS:+:$TSAN_OPTIONS}"
    flags="-fsanitize=thread"
    timed configure cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" \
      -DLIDARMESH_BUILD_PYTHON=OFF -DLIDARMESH_JEMALLOC=OFF
    targets=(lidarmesh_tests)
    labels="catch2"  # the fuzz replays are built in the ASan tree
    # TSan sees TBB's synchronisation only in an instrumented oneTBB (scripts/onetbb_tsan.sh);
    # it keeps libtbb12's soname, so it replaces Debian's in every library of the process.
    # shellcheck source=scripts/onetbb_tsan.sh
    source "$here/scripts/onetbb_tsan.sh"
    tbb_start=$SECONDS
    tbb_lib="$(onetbb_tsan_libdir "$build/onetbb-tsan")"
    echo "test.sh: onetbb-tsan took $((SECONDS - tbb_start)) s"
    export LD_LIBRARY_PATH="$tbb_lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}"
    # OpenMP (PoissonRecon's loops, Open3D) runs in Debian's libgomp, whose barriers TSan cannot
    # see either. mesher.threads 0 (puma.yaml) follows OMP_NUM_THREADS, which holds PoissonRecon
    # on one thread here (async meshing still solves on its worker thread).
    export OMP_NUM_THREADS=1
    # The concurrent parts: async meshing, parallel association, experiment workers; with
    # TSAN_SUITE=all the whole Catch2 suite, less the ASan run's one exclusion.
    if [ "${TSAN_SUITE:-}" = all ]; then
      tests_regex=""
      exclude_regex="$real_clip_test"
    else
      tests_regex="$(grep -v '^#' "$supp/tsan_tests.txt" | paste -sd '|')"
      exclude_regex=""
    fi
    ;;
  *)
    echo "test.sh: --sanitize takes address,undefined or thread, not '$sanitize'" >&2
    exit 2
    ;;
esac

timed build cmake --build "$build" -j "$jobs" --target "${targets[@]}"
if [ "$sanitize" = thread ]; then
  if ! ldd "$build/tests/lidarmesh_tests" | grep -q "libtbb.so.12 => $tbb_lib/"; then
    echo "test.sh: lidarmesh_tests does not load the TSan oneTBB of $tbb_lib:" >&2
    ldd "$build/tests/lidarmesh_tests" | grep libtbb >&2
    exit 1
  fi
  # A run that cannot fail proves nothing: TSan must pass a clean fork and join and report a
  # race in a body (tests/sanitizers/tsan_canary.cpp).
  g++ -std=c++17 -O1 -g -fsanitize=thread "$supp/tsan_canary.cpp" -lembree3 -ltbb \
    -o "$build/tsan_canary"
  "$build/tsan_canary" clean ||
    { echo "test.sh: TSan reported the canary's clean fork and join (above)" >&2; exit 1; }
  if "$build/tsan_canary" race >"$build/tsan_canary_race.log" 2>&1 ||
    ! grep -q "ThreadSanitizer: data race" "$build/tsan_canary_race.log"; then
    cat "$build/tsan_canary_race.log" >&2
    echo "test.sh: TSan did not report the canary's race" >&2
    exit 1
  fi
  echo "test.sh: TSan canary: clean fork and join silent, the race reported"
fi
# Not the Python, plugin, Slurm and plotting scripts.
args=(--test-dir "$build" --output-on-failure -j "$jobs" -L "$labels")
[ -n "$tests_regex" ] && args+=(-R "$tests_regex")
[ -n "$exclude_regex" ] && args+=(-E "$exclude_regex")
timed test ctest "${args[@]}"
