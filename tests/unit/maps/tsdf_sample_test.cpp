// The packed TSDF sample (maps/detail/tsdf_sample.hpp): distances within half a step of
// truncation / 32767 and clamped to +-truncation, exact at the ends; weights exact for the
// integer counts of constant weighting, within half's precision for fractions, capped at
// kMaxWeight; the background is distance +truncation, weight 0.

#include <cmath>

#include <catch2/catch.hpp>

#include "maps/detail/tsdf_sample.hpp"

using lidarmesh::maps_detail::TsdfSampleCodec;

TEST_CASE("tsdf sample: distances within half a step, exact at +-truncation", "[tsdf][compact]") {
    const float truncation = 0.3F;
    const TsdfSampleCodec codec(truncation);
    const double step = truncation / TsdfSampleCodec::kSteps;
    double worst = 0.0;
    for (int i = -3000; i <= 3000; ++i) {
        const float d = truncation * static_cast<float>(i) / 3000.0F;
        worst = std::max(worst, std::abs(codec.distance(codec.pack(d, 1.0F)) - double{d}));
    }
    INFO("worst error " << worst << " m, step " << step << " m");
    CHECK(worst <= 0.5 * step + 5e-8);  // and float's rounding of the products (ulp 3e-8)
    CHECK(codec.distance(codec.pack(truncation, 3.0F)) == truncation);
    CHECK(codec.distance(codec.pack(-truncation, 3.0F)) == -truncation);
    CHECK(codec.distance(codec.pack(5.0F, 1.0F)) == truncation);
    CHECK(codec.distance(codec.pack(-5.0F, 1.0F)) == -truncation);
    CHECK(codec.distance(codec.pack(0.0F, 1.0F)) == 0.0F);
    // The distance keeps its sign next to zero: the level set's side of a sample.
    CHECK(codec.distance(codec.pack(static_cast<float>(2.0 * step), 1.0F)) > 0.0F);
    CHECK(codec.distance(codec.pack(static_cast<float>(-2.0 * step), 1.0F)) < 0.0F);
}

TEST_CASE("tsdf sample: weights exact as counts, capped at kMaxWeight", "[tsdf][compact]") {
    const TsdfSampleCodec codec(0.3F);
    for (int count = 0; count <= 2048; ++count) {
        const auto w = static_cast<float>(count);
        REQUIRE(codec.weight(codec.pack(0.1F, w)) == w);
    }
    CHECK(codec.weight(codec.pack(0.1F, 5000.0F)) == TsdfSampleCodec::kMaxWeight);
    // A fraction (linear weighting) within half's 11 significant bits.
    for (const float w : {0.013F, 0.37F, 0.5F, 1.7F, 123.45F}) {
        CHECK(std::abs(codec.weight(codec.pack(0.0F, w)) - w) <= w * std::ldexp(1.0F, -11));
    }
    // Distance and weight do not disturb each other.
    CHECK(codec.distance(codec.pack(-0.2F, 1000.0F)) == Approx(-0.2).margin(1e-5));
    CHECK(codec.weight(codec.pack(-0.2F, 1000.0F)) == 1000.0F);
}

TEST_CASE("tsdf sample: the background is +truncation, weight 0", "[tsdf][compact]") {
    const TsdfSampleCodec codec(0.25F);
    CHECK(codec.distance(codec.background()) == 0.25F);
    CHECK(codec.weight(codec.background()) == 0.0F);
}
