#pragma once
// Typed errors. Each carries what was wrong, where (file, frame, key) and what would be valid;
// the CLI turns them into one line and an exit code (ConfigError: 2, DataError: 1).

#include <stdexcept>
#include <string>

namespace lidarmesh {

class Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

// A configuration or usage problem: unknown stage type or key, wrong YAML type, stages that
// do not fit together. Detected before any data is read.
class ConfigError : public Error {
public:
    using Error::Error;
};

// Bad input data: unreadable, truncated or inconsistent files, NaN points, empty scans.
class DataError : public Error {
public:
    using Error::Error;
};

}  // namespace lidarmesh
