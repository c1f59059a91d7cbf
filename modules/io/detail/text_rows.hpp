#pragma once
// Whitespace-separated numbers, one record per line: KITTI poses, TUM poses, times.txt. Parsing
// uses std::from_chars, which is exact and ignores the process locale (a German locale would
// otherwise turn "1.5" into 1).

#include <string>
#include <string_view>
#include <vector>

namespace lidarmesh::io_detail {

struct NumberRow {
    int line = 0;  // 1-based line in the file, for messages
    std::vector<double> values;
};

// Every non-blank line that does not start with '#'. A token that is not a finite number is a
// DataError "path:line: 'abc' is not a number".
std::vector<NumberRow> readNumberRows(const std::string& path);
// The same for the text of such a file; `path` names it in messages.
std::vector<NumberRow> parseNumberRows(const std::string& text, const std::string& path);

// The whole text of a file; DataError "path: file not found or not readable", or a folder.
std::string readTextFile(const std::string& path);

// Parses the numbers of one line; false at the first token that is not a finite number, which
// is returned in `bad`.
bool parseNumbers(std::string_view text, std::vector<double>& out, std::string& bad);

// "'abc' is not a number", or for "nan" / "inf" that it is not finite.
std::string notANumber(const std::string& token);
// `text` for a message: bytes outside printable ASCII as \xHH, cut after 80 characters.
std::string printable(const std::string& text);

// The shortest decimal text that reads back as exactly `value` (std::to_chars).
std::string formatExact(double value);

}  // namespace lidarmesh::io_detail
