#!/usr/bin/env bash
# Builds the libFuzzer targets of tests/fuzz in a clang tree and runs each for SECONDS:
#   scripts/fuzz.sh [SECONDS] [TARGET...]      # default 60 s, every target
# Environment: FUZZ_BUILD (default build-asan), FUZZ_JOBS (targets run at once, default 1),
# FUZZ_TIMEOUT (seconds an input may take, default 5), FUZZ_NO_BUILD (run what is built).
#
# The tree is the AddressSanitizer + UBSan tree of `scripts/test.sh --sanitize
# address,undefined` (scripts/sanitize_tree.sh): the parsers' libraries carry libFuzzer's
# coverage instrumentation (-fsanitize=fuzzer-no-link) and each target is linked with
# -fsanitize=fuzzer (Debian's clang and libfuzzer-14-dev; PCL, yaml-cpp and the other Debian
# libraries are not instrumented). Only what the targets need is built. Each target starts from its seeds
# (tests/fuzz/corpus/<t>) and replays its regression inputs (tests/fuzz/regressions/<t>); what
# it finds grows FUZZ_BUILD/corpus/<t>. A crash, sanitizer report, exception other than
# lidarmesh::Error, an input slower than 5 s or above 2 GB is written to
# FUZZ_BUILD/artifacts/<t>/ and fails the script (tests/fuzz/support/fuzz_target.hpp). The
# last lines are a table: target, seconds, executions, cov and ft (libFuzzer's coverage and
# feature counts at the end), result.
set -euo pipefail
here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
seconds="${1:-60}"
shift || true
build="${FUZZ_BUILD:-$here/build-asan}"
parallel="${FUZZ_JOBS:-1}"

targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then
  for f in "$here"/tests/fuzz/*.cpp; do targets+=("$(basename "$f" .cpp)"); done
fi

# shellcheck source=scripts/sanitize_tree.sh
source "$here/scripts/sanitize_tree.sh"
[ -f "$build/CMakeCache.txt" ] || configure_asan_tree "$here" "$build"
# FUZZ_NO_BUILD=1: run the targets as they are built (e.g. while the tree rebuilds).
[ -n "${FUZZ_NO_BUILD:-}" ] || cmake --build "$build" -j "$(nproc)" --target "${targets[@]/#/fuzz_}"

run_one() {
  local t="$1" bin="$build/tests/fuzz/fuzz_$1"
  local work="$build/corpus/$t" art="$build/artifacts/$t/" log="$build/logs/$t.log"
  local seeds="$here/tests/fuzz/corpus/$t" regressions="$here/tests/fuzz/regressions/$t"
  mkdir -p "$work" "$art" "$(dirname "$log")"
  local dirs=("$work" "$seeds")
  [ -d "$regressions" ] && dirs+=("$regressions")
  local dict=()
  [ -f "$here/tests/fuzz/$t.dict" ] && dict=(-dict="$here/tests/fuzz/$t.dict")
  local rc=0
  # -timeout: an input slower than 5 s is a hang (wall time: on a loaded machine replay a
  # timeout-* artifact alone before calling it one, or raise FUZZ_TIMEOUT); -rss_limit_mb: 2 GB
  # (malloc_limit follows).
  "$bin" "${dirs[@]}" "${dict[@]}" -max_total_time="$seconds" -timeout="${FUZZ_TIMEOUT:-5}" \
    -rss_limit_mb=2048 \
    -artifact_prefix="$art" -print_final_stats=1 >"$log" 2>&1 || rc=$?
  echo "$rc" >"$log.rc"
}

pids=()
for t in "${targets[@]}"; do
  run_one "$t" &
  pids+=($!)
  while [ "$(jobs -rp | wc -l)" -ge "$parallel" ]; do sleep 1; done
done
wait "${pids[@]}" || true

status=0
printf '\n%-20s %8s %12s %8s %8s  %s\n' target seconds executions cov ft result
for t in "${targets[@]}"; do
  log="$build/logs/$t.log"
  rc="$(cat "$log.rc")"
  # The last status line, e.g. "#123456 DONE cov: 812 ft: 3021 corp: ...".
  last="$(grep -aE '^#[0-9]+' "$log" | tail -1 || true)"
  execs="$(sed -nE 's/^stat::number_of_executed_units: *([0-9]+)/\1/p' "$log" | tail -1)"
  cov="$(sed -nE 's/.* cov: ([0-9]+).*/\1/p' <<<"$last")"
  ft="$(sed -nE 's/.* ft: ([0-9]+).*/\1/p' <<<"$last")"
  result=ok
  if [ "$rc" != 0 ]; then
    result="FAILED (exit $rc): $(grep -am1 -E 'ERROR: |SUMMARY: |runtime error' "$log" || true) see $log"
    status=1
  fi
  printf '%-20s %8s %12s %8s %8s  %s\n' "$t" "$seconds" "${execs:-?}" "${cov:-?}" "${ft:-?}" "$result"
done
exit $status
