#pragma once
// The entry point each fuzz target (tests/fuzz/<name>.cpp) defines, and what the fuzzer
// treats as a bug in it. fuzzOne() hands the input to the parser the way the program would;
// the parser may throw lidarmesh::Error (ConfigError, DataError) - the typed errors the CLI
// turns into one line - and nothing else. Everything else is a bug:
//   - any crash, and any AddressSanitizer or UndefinedBehaviorSanitizer report;
//   - any other exception (std::bad_alloc, YAML::Exception, std::out_of_range, ...);
//   - an input that takes more than 5 s (-timeout=5) or makes the process exceed 2 GB of RSS or
//     ask malloc for more (-rss_limit_mb=2048; libFuzzer's -malloc_limit_mb follows it).
//
// Two drivers call it: libfuzzer_main.cpp in the clang fuzz tree (scripts/fuzz.sh), and
// replay_main.cpp in the normal build, which replays tests/fuzz/corpus/<name> (each must
// parse) and tests/fuzz/regressions/<name> (each must give a typed error) as a ctest.

#include <string>

namespace lidarmesh::fuzz {

// Throws lidarmesh::Error for an input the parser rejects; returns for one it accepts.
void fuzzOne(const std::string& bytes);

}  // namespace lidarmesh::fuzz
