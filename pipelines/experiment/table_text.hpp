#pragma once
// Text of the experiment tables: the escaping of a LaTeX or CSV field and the full-precision
// CSV form of a number, shared by the long summary and the papers' layout tables.

#include <string>

namespace lidarmesh {

// `s` with LaTeX's special characters _ % & # $ escaped.
std::string texEscape(const std::string& s);
// `s` as one CSV field: quoted (with doubled quotes) when it holds a comma, quote or newline.
std::string csvField(const std::string& s);
// A value as CSV: 9 significant digits, empty when it is not finite (no result).
std::string csvNumber(double value);

}  // namespace lidarmesh
