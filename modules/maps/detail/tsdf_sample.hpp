#pragma once
// One TSDF sample, its truncated signed distance and its weight, packed in 32 bits, so that the
// volume is one OpenVDB grid of 4-byte values where it was two float grids: half the memory of
// the largest part of a tsdf_blocks map (modules/maps/README.md, "Baseline maps").
// - The distance is a 16-bit fixed-point fraction of the truncation: a step of
//   truncation / 32767 (9 um at 0.3 m), far below marching cubes' own interpolation error.
// - The weight is an IEEE half: exact for the integer counts of constant weighting up to
//   2048, and 11 significant bits for linear weighting's fractions. It is capped at
//   kMaxWeight, beyond which a sample's average forgets its oldest measurements slowly, as
//   voxblox's max_weight does (Oleynikova et al., IROS 2017).
// Only tsdf_volume.cpp and its tests use it: it includes OpenVDB (for its half).

#include <algorithm>
#include <cmath>
#include <cstdint>

#include <openvdb/Types.h>  // openvdb::math::half

namespace lidarmesh::maps_detail {

class TsdfSampleCodec {
public:
    using Packed = std::int32_t;  // the value of an openvdb::Int32Grid
    static constexpr float kMaxWeight = 2048.0F;
    static constexpr int kSteps = 32767;  // of the distance, from 0 to the truncation

    explicit TsdfSampleCodec(float truncation)
        : truncation_(truncation),
          to_steps_(static_cast<float>(kSteps) / truncation),
          to_metres_(truncation / static_cast<float>(kSteps)) {}

    // `distance` is clamped to +-truncation and `weight` (>= 0) to kMaxWeight.
    Packed pack(float distance, float weight) const {
        const float steps = std::clamp(distance * to_steps_, -static_cast<float>(kSteps),
                                       static_cast<float>(kSteps));
        const auto d = static_cast<std::uint16_t>(static_cast<std::int16_t>(std::lrint(steps)));
        const openvdb::math::half w(std::min(weight, kMaxWeight));
        return static_cast<Packed>((static_cast<std::uint32_t>(d) << 16) | w.bits());
    }

    // +-truncation exactly at the ends (the background is +truncation).
    float distance(Packed sample) const {
        const auto d = static_cast<std::int16_t>(static_cast<std::uint32_t>(sample) >> 16);
        if (d == kSteps) return truncation_;
        if (d == -kSteps) return -truncation_;
        return static_cast<float>(d) * to_metres_;
    }

    float weight(Packed sample) const {
        openvdb::math::half w;
        w.setBits(static_cast<unsigned short>(static_cast<std::uint32_t>(sample) & 0xFFFFU));
        return static_cast<float>(w);
    }

    // An unobserved sample: distance +truncation, weight 0.
    Packed background() const { return pack(truncation_, 0.0F); }

private:
    float truncation_;
    float to_steps_;
    float to_metres_;
};

}  // namespace lidarmesh::maps_detail
