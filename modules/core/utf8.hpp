#pragma once
// UTF-8 validation for text that must be UTF-8, such as YAML (YAML 1.2, 5.2): yaml-cpp takes
// any bytes, so a Latin-1 "é" would pass into keys, names and error messages as it is.

#include <cstddef>
#include <optional>
#include <string_view>

namespace lidarmesh {

// The offset of the first byte that does not belong to a valid UTF-8 sequence (a stray
// continuation byte, a truncated sequence, an overlong form, a surrogate, past U+10FFFF).
std::optional<std::size_t> firstInvalidUtf8(std::string_view text);

}  // namespace lidarmesh
