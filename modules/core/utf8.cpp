#include "core/utf8.hpp"

namespace lidarmesh {

std::optional<std::size_t> firstInvalidUtf8(std::string_view text) {
    std::size_t i = 0;
    const std::size_t n = text.size();
    auto at = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
    while (i < n) {
        const unsigned char b = at(i);
        if (b < 0x80) {
            ++i;
            continue;
        }
        // The sequence's length and the range of its second byte (RFC 3629's table), which
        // rules out overlong forms, surrogates and code points past U+10FFFF.
        std::size_t len = 0;
        unsigned char lo = 0x80, hi = 0xbf;
        if (b >= 0xc2 && b <= 0xdf) {
            len = 2;
        } else if (b >= 0xe0 && b <= 0xef) {
            len = 3;
            if (b == 0xe0) lo = 0xa0;
            if (b == 0xed) hi = 0x9f;
        } else if (b >= 0xf0 && b <= 0xf4) {
            len = 4;
            if (b == 0xf0) lo = 0x90;
            if (b == 0xf4) hi = 0x8f;
        } else {
            return i;
        }
        if (i + len > n || at(i + 1) < lo || at(i + 1) > hi) return i;
        for (std::size_t k = 2; k < len; ++k) {
            if (at(i + k) < 0x80 || at(i + k) > 0xbf) return i;
        }
        i += len;
    }
    return std::nullopt;
}

}  // namespace lidarmesh
