// A final tile's encoding (maps/detail/tile_codec.hpp): it decodes to exactly the tile
// encodeTile() left, which holds the same triangles (corners, winding) on the same exact
// vertices, attributes within 2^-11; it is much smaller than the plain tile; damaged bytes are
// an error, not garbage.

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "core/error.hpp"
#include "maps/detail/tile_codec.hpp"

namespace lidarmesh {

namespace {

using maps_detail::TileGeometry;

// A bumpy 8 m x 8 m patch at 10 cm in fixed point (2^-20 m), triangles in a scrambled order
// (as a fusion leaves them), one attribute of metres and one of counts, the border cut.
TileGeometry patch() {
    TileGeometry tile;
    const int n = 81;
    const double units = 1048576.0;
    for (int j = 0; j < n; ++j) {
        for (int i = 0; i < n; ++i) {
            const double x = 0.1 * i + 0.0123, y = 0.1 * j + 0.0456;
            const double z = 0.05 * std::sin(3.0 * x) * std::cos(2.0 * y);
            tile.vertices.emplace_back(static_cast<int>(std::lround(x * units)),
                                       static_cast<int>(std::lround(y * units)),
                                       static_cast<int>(std::lround(z * units)));
            tile.attributes["view_distance"].push_back(static_cast<float>(10.0 + 3.7 * x + y));
            tile.attributes["density"].push_back(static_cast<float>((i * 7 + j * 3) % 40));
            tile.cut.push_back(i == 0 || j == 0 || i == n - 1 || j == n - 1);
        }
    }
    for (int j = 0; j + 1 < n; ++j) {
        for (int i = 0; i + 1 < n; ++i) {
            const std::uint32_t a = j * n + i, b = a + 1, c = a + n, d = c + 1;
            tile.triangles.emplace_back(a, b, d);
            tile.triangles.emplace_back(a, d, c);
        }
    }
    for (std::size_t t = 0; t < tile.triangles.size(); ++t) {  // a fixed scramble
        std::swap(tile.triangles[t], tile.triangles[(t * 7919) % tile.triangles.size()]);
    }
    return tile;
}

// Each triangle by its corners' positions, rotated to start at the smallest: same set = same
// triangles with the same winding.
std::multiset<std::array<int, 9>> triangles(const TileGeometry& tile) {
    std::multiset<std::array<int, 9>> out;
    for (const auto& t : tile.triangles) {
        std::array<std::array<int, 3>, 3> c;
        for (int k = 0; k < 3; ++k) {
            const Eigen::Vector3i& v = tile.vertices[t[k]];
            c[k] = {v.x(), v.y(), v.z()};
        }
        std::rotate(c.begin(), std::min_element(c.begin(), c.end()), c.end());
        out.insert(
            {c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2], c[2][0], c[2][1], c[2][2]});
    }
    return out;
}

std::size_t plainBytes(const TileGeometry& tile) {
    return tile.vertices.size() * (12 + 4 * tile.attributes.size()) + tile.triangles.size() * 12;
}

}  // namespace

TEST_CASE("an encoded tile decodes to the tile encodeTile left, the same triangles",
          "[maps][tiles]") {
    const TileGeometry input = patch();
    TileGeometry tile = input;
    const maps_detail::EncodedTile encoded = maps_detail::encodeTile(tile, false);
    const TileGeometry decoded = maps_detail::decodeTile(encoded);

    CHECK(decoded.vertices == tile.vertices);
    CHECK(decoded.triangles == tile.triangles);
    CHECK(decoded.attributes == tile.attributes);
    CHECK(decoded.cut == tile.cut);

    // Reordered, not changed: the same exact vertices and triangles, winding kept.
    CHECK(tile.triangles != input.triangles);
    CHECK(triangles(decoded) == triangles(input));
    std::size_t cut = 0;
    for (std::size_t v = 0; v < input.vertices.size(); ++v) {
        const auto at = std::find(tile.vertices.begin(), tile.vertices.end(), input.vertices[v]);
        REQUIRE(at != tile.vertices.end());
        const auto w = static_cast<std::size_t>(at - tile.vertices.begin());
        cut += tile.cut[w] == input.cut[v] ? 1 : 0;
        for (const auto& [name, column] : input.attributes) {
            const float a = column[v], b = tile.attributes.at(name)[w];
            CHECK(std::abs(a - b) <= std::abs(a) * std::ldexp(1.0f, -11));
        }
    }
    CHECK(cut == input.vertices.size());

    // About a quarter of the plain form on this patch; measured on real tiles in
    // modules/maps/README.md.
    INFO(encoded.bytes() << " encoded bytes, " << plainBytes(input) << " plain");
    CHECK(encoded.bytes() * 3 < plainBytes(input));
}

TEST_CASE("a coarse tile keeps its cut vertices exact and moves the others <= 0.21 mm",
          "[maps][tiles]") {
    const TileGeometry input = patch();
    TileGeometry exact = input, coarse = input;
    const auto exact_bytes = maps_detail::encodeTile(exact, false).bytes();
    const maps_detail::EncodedTile encoded = maps_detail::encodeTile(coarse, true);
    const TileGeometry decoded = maps_detail::decodeTile(encoded);
    CHECK(decoded.vertices == coarse.vertices);
    CHECK(decoded.triangles == coarse.triangles);
    CHECK(decoded.cut == coarse.cut);
    // Same order as the exact encoding (the order depends on the triangles only).
    REQUIRE(exact.vertices.size() == coarse.vertices.size());
    REQUIRE(exact.triangles == coarse.triangles);
    const double units = 1048576.0;
    double moved = 0.0;
    std::size_t cut_moved = 0, rounded = 0;
    for (std::size_t v = 0; v < exact.vertices.size(); ++v) {
        const double d = (exact.vertices[v] - coarse.vertices[v]).cast<double>().norm() / units;
        moved = std::max(moved, d);
        if (exact.cut[v] && d != 0.0) ++cut_moved;
        const Eigen::Vector3i& c = coarse.vertices[v];
        if (!exact.cut[v] && c.x() % 256 == 0 && c.y() % 256 == 0 && c.z() % 256 == 0) ++rounded;
    }
    CHECK(cut_moved == 0);
    CHECK(rounded ==
          static_cast<std::size_t>(std::count(exact.cut.begin(), exact.cut.end(), false)));
    CHECK(moved <= maps_detail::kCoarseError);
    CHECK(moved > 0.5 * maps_detail::kCoarseError);  // the rounding did happen
    INFO(encoded.bytes() << " coarse, " << exact_bytes << " exact");
    CHECK(encoded.bytes() < exact_bytes * 3 / 4);
}

TEST_CASE("damaged tile encodings are errors", "[maps][tiles]") {
    TileGeometry tile = patch();
    maps_detail::EncodedTile encoded = maps_detail::encodeTile(tile, true);
    maps_detail::EncodedTile cut_short = encoded;
    cut_short.vertices.resize(cut_short.vertices.size() / 2);
    CHECK_THROWS_AS(maps_detail::decodeTile(cut_short), DataError);
    cut_short = encoded;
    cut_short.triangles.resize(cut_short.triangles.size() / 2);
    CHECK_THROWS_AS(maps_detail::decodeTile(cut_short), DataError);
    cut_short = encoded;
    cut_short.attributes.at("density").clear();
    CHECK_THROWS_AS(maps_detail::decodeTile(cut_short), DataError);
    cut_short = encoded;
    cut_short.cut_low_bits.resize(cut_short.cut_low_bits.size() - 1);
    CHECK_THROWS_AS(maps_detail::decodeTile(cut_short), DataError);
}

}  // namespace lidarmesh
