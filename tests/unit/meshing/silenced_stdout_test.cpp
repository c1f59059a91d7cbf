// SilencedStdout, which keeps pcl::Poisson's diagnostics off a run's standard output: what is
// printed inside the scope is dropped, what is printed after it arrives, nested scopes
// restore stdout only when the outermost ends.

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include <catch2/catch.hpp>

#include "meshing/detail/silenced_stdout.hpp"
#include "support/test_data.hpp"

using lidarmesh::meshing_detail::SilencedStdout;

TEST_CASE("silenced stdout drops what is printed inside the scope only", "[meshing][poisson]") {
    const auto file = lidarmesh::test::scratchDir("silenced_stdout") / "stdout.txt";
    // Capture this process's stdout in a file for the duration of the test.
    std::fflush(stdout);
    const int real = ::dup(STDOUT_FILENO);
    REQUIRE(real >= 0);
    std::FILE* capture = std::fopen(file.c_str(), "w");
    REQUIRE(capture != nullptr);
    REQUIRE(::dup2(::fileno(capture), STDOUT_FILENO) >= 0);

    std::printf("before\n");
    {
        const SilencedStdout outer;
        std::printf("hidden 1\n");
        {
            const SilencedStdout inner;
            std::printf("hidden 2\n");
        }
        std::printf("hidden 3\n");
    }
    std::printf("after\n");

    std::fflush(stdout);
    ::dup2(real, STDOUT_FILENO);
    ::close(real);
    std::fclose(capture);
    std::stringstream text;
    text << std::ifstream(file).rdbuf();
    CHECK(text.str() == "before\nafter\n");
}
