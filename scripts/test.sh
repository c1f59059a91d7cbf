#!/usr/bin/env bash
# The one command that installs what is missing, configures, builds and runs every test:
#   scripts/test.sh [build-dir]
# and the sanitizer builds (a separate tree each, see README "Fuzzing and sanitizers"):
#   scripts/test.sh --sanitize address,undefined [build-dir]   # default build-asan: unit suite
#   scripts/test.sh --sanitize thread [build-dir]              # default build-tsan: concurrent parts
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="$(nproc)"

sanitize=""
if [ "${1:-}" = "--sanitize" ]; then
  sanitize="${2:?--sanitize needs address,undefined or thread}"
  shift 2
fi

"$here/scripts/install_deps.sh"

if [ -z "$sanitize" ]; then
  build="${1:-$here/build}"
  cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release
  cmake --build "$build" -j "$jobs"
  ctest --test-dir "$build" --output-on-failure -j "$jobs"
  exit 0
fi

# Sanitizer trees, each separate from the normal build. Only the Catch2 suite (lidarmesh_tests,
# and the CLI it runs) and the fuzz replays are built and run: the Python module and the plugin
# test load our code into uninstrumented processes (python3, an installed prefix).
supp="$here/tests/sanitizers"
case "$sanitize" in
  address,undefined | undefined,address)
    # clang, shared with scripts/fuzz.sh (scripts/sanitize_tree.sh).
    build="${1:-$here/build-asan}"
    # shellcheck source=scripts/sanitize_tree.sh
    source "$here/scripts/sanitize_tree.sh"
    export LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0${LSAN_OPTIONS:+:$LSAN_OPTIONS}"
    configure_asan_tree "$here" "$build"
    targets=(lidarmesh_tests lidarmesh_fuzz_replay)
    # The real HDL-64E clip through all 27 shipped configurations (9 min in Release, needs
    # ../shared/data) is the one test left out: it repeats, on real scans, what the rest of the
    # suite runs on simulated ones.
    tests_regex=""
    exclude_regex="^real HDL-64E clip: every shipped odometry configuration"
    ;;
  thread)
    # gcc, as the normal build.
    build="${1:-$here/build-tsan}"
    export TSAN_OPTIONS="suppressions=$supp/tsan.supp:halt_on_error=1:second_deadlock_stack=1${TSAN_OPTIONS:+:$TSAN_OPTIONS}"
    flags="-fsanitize=thread"
    cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
      -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
      -DCMAKE_CXX_FLAGS="$flags" -DCMAKE_C_FLAGS="$flags" \
      -DCMAKE_EXE_LINKER_FLAGS="$flags" -DCMAKE_SHARED_LINKER_FLAGS="$flags" \
      -DLIDARMESH_BUILD_PYTHON=OFF -DLIDARMESH_JEMALLOC=OFF
    targets=(lidarmesh_tests)
    # The concurrent parts: async meshing, parallel association, experiment workers.
    tests_regex="$(grep -v '^#' "$supp/tsan_tests.txt" | paste -sd '|')"
    exclude_regex=""
    ;;
  *)
    echo "test.sh: --sanitize takes address,undefined or thread, not '$sanitize'" >&2
    exit 2
    ;;
esac

cmake --build "$build" -j "$jobs" --target "${targets[@]}"
# Catch2 cases (label catch2) and fuzz replays (label fuzz); not the Python, plugin, Slurm and
# plotting scripts.
args=(--test-dir "$build" --output-on-failure -j "$jobs" -L "catch2|fuzz")
[ -n "$tests_regex" ] && args+=(-R "$tests_regex")
[ -n "$exclude_regex" ] && args+=(-E "$exclude_regex")
ctest "${args[@]}"
