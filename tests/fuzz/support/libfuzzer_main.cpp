// libFuzzer's entry point: a typed error is the parser's answer to a bad input; any other
// exception escapes and aborts, which libFuzzer reports as a crash (see fuzz_target.hpp).
#include <cstddef>
#include <cstdint>

#include "core/error.hpp"
#include "support/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    try {
        lidarmesh::fuzz::fuzzOne(std::string(reinterpret_cast<const char*>(data), size));
    } catch (const lidarmesh::Error&) {
    }
    return 0;
}
