#include "io/detail/text_rows.hpp"

#include <array>
#include <charconv>
#include <fstream>
#include <sstream>

#include "core/error.hpp"

namespace lidarmesh::io_detail {

namespace {
bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; }
}  // namespace

bool parseNumbers(std::string_view text, std::vector<double>& out, std::string& bad) {
    out.clear();
    std::size_t i = 0;
    while (true) {
        while (i < text.size() && isSpace(text[i])) ++i;
        if (i == text.size()) return true;
        std::size_t end = i;
        while (end < text.size() && !isSpace(text[end])) ++end;
        // from_chars rejects a leading '+', which some writers emit.
        const std::size_t start = text[i] == '+' ? i + 1 : i;
        double value = 0.0;
        const auto [ptr, ec] = std::from_chars(text.data() + start, text.data() + end, value);
        if (ec != std::errc() || ptr != text.data() + end) {
            bad = std::string(text.substr(i, end - i));
            return false;
        }
        out.push_back(value);
        i = end;
    }
}

std::string readTextFile(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw DataError(path + ": file not found or not readable");
    std::ostringstream text;
    text << in.rdbuf();
    return text.str();
}

std::vector<NumberRow> readNumberRows(const std::string& path) {
    return parseNumberRows(readTextFile(path), path);
}

std::vector<NumberRow> parseNumberRows(const std::string& text, const std::string& path) {
    std::istringstream in(text);
    std::vector<NumberRow> rows;
    std::string line, bad;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::size_t first = line.find_first_not_of(" \t\r");
        if (first == std::string::npos || line[first] == '#') continue;
        NumberRow row;
        row.line = number;
        if (!parseNumbers(line, row.values, bad)) {
            throw DataError(path + ":" + std::to_string(number) + ": '" + bad +
                            "' is not a number");
        }
        rows.push_back(std::move(row));
    }
    return rows;
}

std::string formatExact(double value) {
    std::array<char, 32> buf{};
    const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
    return std::string(buf.data(), ptr);
}

}  // namespace lidarmesh::io_detail
