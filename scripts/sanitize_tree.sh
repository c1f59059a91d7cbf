# Sourced by scripts/test.sh and scripts/fuzz.sh: the one clang tree with AddressSanitizer and
# UndefinedBehaviorSanitizer that both use (default build-asan). Everything is built with
#   -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
# at -O1 with line tables, the CLI without jemalloc (the sanitizer runtime owns malloc);
# LIDARMESH_FUZZ adds libFuzzer's coverage instrumentation
# (-fsanitize=fuzzer-no-link) to the libraries holding the parsers (core, io, pipeline) and
# builds tests/fuzz as libFuzzer binaries too (linked with -fsanitize=fuzzer). One tree serves
# the unit suite and the fuzz targets, so CI compiles the project with sanitizers once.
# Debian's libraries (PCL, yaml-cpp, TBB, Embree, Open3D, ...) are not instrumented, but their
# header templates compiled into our code are: tests/sanitizers/ubsan_ignorelist.txt names the
# third-party headers whose UBSan reports are not ours (compile-time, as -fno-sanitize-recover
# leaves UBSan's runtime suppressions no effect).
asan_flags="-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer"
asan_flags+=" -fsanitize-ignorelist=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/sanitizers/ubsan_ignorelist.txt"

configure_asan_tree() {
  local src="$1" build="$2"
  CC=clang CXX=clang++ cmake -S "$src" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" \
    -DCMAKE_CXX_FLAGS="$asan_flags" -DCMAKE_C_FLAGS="$asan_flags" \
    -DCMAKE_EXE_LINKER_FLAGS="$asan_flags" -DCMAKE_SHARED_LINKER_FLAGS="$asan_flags" \
    -DLIDARMESH_FUZZ=ON -DLIDARMESH_BUILD_PYTHON=OFF -DLIDARMESH_JEMALLOC=OFF
}

# Sanitizer reports end the process (and the test) with a non-zero exit.
export ASAN_OPTIONS="detect_leaks=1:abort_on_error=1:strict_string_checks=1:check_initialization_order=1${ASAN_OPTIONS:+:$ASAN_OPTIONS}"
export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1${UBSAN_OPTIONS:+:$UBSAN_OPTIONS}"
