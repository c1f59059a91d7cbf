#include "io/detail/text_rows.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <filesystem>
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
        // "nan" and "inf" parse, but no pose, stamp or calibration is valid with them.
        if (ec != std::errc() || ptr != text.data() + end || !std::isfinite(value)) {
            bad = std::string(text.substr(i, end - i));
            return false;
        }
        out.push_back(value);
        i = end;
    }
}

std::string readTextFile(const std::string& path) {
    // A folder opens and reads as empty text, which would be reported as "no poses".
    std::error_code ec;
    if (std::filesystem::is_directory(path, ec)) {
        throw DataError(path + ": a folder; expected a text file");
    }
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
            throw DataError(path + ":" + std::to_string(number) + ": " + notANumber(bad));
        }
        rows.push_back(std::move(row));
    }
    return rows;
}

std::string notANumber(const std::string& token) {
    double value = 0.0;
    const char* first = token.data() + (!token.empty() && token[0] == '+' ? 1 : 0);
    const char* last = token.data() + token.size();
    const auto [ptr, ec] = std::from_chars(first, last, value);
    const bool non_finite = ec == std::errc() && ptr == last && !std::isfinite(value);
    return "'" + printable(token) + "' is not " +
           (non_finite ? "a finite number (NaN or Inf is not valid here)" : "a number");
}

std::string printable(const std::string& text) {
    static const char* kHex = "0123456789abcdef";
    std::string out;
    for (const char c : text.substr(0, 80)) {
        const auto b = static_cast<unsigned char>(c);
        if (b >= 0x20 && b < 0x7f) {
            out += c;
        } else {
            out += std::string("\\x") + kHex[b >> 4] + kHex[b & 15];
        }
    }
    return text.size() > 80 ? out + "..." : out;
}

std::string formatExact(double value) {
    std::array<char, 32> buf{};
    const auto [ptr, ec] = std::to_chars(buf.data(), buf.data() + buf.size(), value);
    return std::string(buf.data(), ptr);
}

}  // namespace lidarmesh::io_detail
