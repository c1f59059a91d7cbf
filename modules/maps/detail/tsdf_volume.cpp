#include "maps/detail/tsdf_volume.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <unordered_map>

#include <openvdb/math/DDA.h>
#include <openvdb/math/Ray.h>
#include <openvdb/openvdb.h>
#include <openvdb/tools/Clip.h>
#include <openvdb/tools/Prune.h>
#include <openvdb/tools/VolumeToMesh.h>

namespace lidarmesh::maps_detail {

namespace {

void initializeOpenVdb() {
    static std::once_flag once;
    std::call_once(once, [] { openvdb::initialize(); });
}

// The weight of a sample `sdf` in front of (> 0) or behind (< 0) the measured point. Linear:
// full weight up to one voxel behind the surface, then falling to 0 at -truncation (the
// linear drop-off of Bylow et al., "Real-Time Camera Tracking and 3D Reconstruction Using
// Signed Distance Functions", RSS 2013): the far side of a thin object counts less.
float sampleWeight(float sdf, const TsdfParams& p) {
    if (!p.linear_weighting) return 1.0F;
    const auto epsilon = static_cast<float>(p.voxel_size);
    const auto truncation = static_cast<float>(p.truncation);
    if (sdf >= -epsilon) return 1.0F;
    return std::max(0.0F, (truncation + sdf) / (truncation - epsilon));
}

// The blocks whose cells a scan changed, gathered sample by sample: a block's entry records
// which of its low faces (bit 0: x, 1: y, 2: z) had a sample changed. The last block is
// cached, as the samples of a ray come a block at a time.
class ChangedBlocks {
public:
    void touch(const openvdb::Coord& c) {
        const BlockKey key =
            blockKey(c.x() >> kBlockShift, c.y() >> kBlockShift, c.z() >> kBlockShift);
        if (key != last_ || !faces_of_last_) {
            faces_of_last_ = &faces_[key];
            last_ = key;
        }
        constexpr int low = kBlockSize - 1;
        *faces_of_last_ |=
            static_cast<std::uint8_t>(((c.x() & low) == 0 ? 1 : 0) | ((c.y() & low) == 0 ? 2 : 0) |
                                      ((c.z() & low) == 0 ? 4 : 0));
    }
    // Each block, and the neighbours below each combination of its touched low faces.
    void addTo(std::unordered_set<BlockKey>& out) const {
        for (const auto& [key, faces] : faces_) {
            const Eigen::Vector3i b = blockCoord(key);
            for (int s = 0; s < 8; ++s) {
                if ((s & faces) != s) continue;
                out.insert(
                    blockKey(b.x() - (s & 1), b.y() - ((s >> 1) & 1), b.z() - ((s >> 2) & 1)));
            }
        }
    }

private:
    std::unordered_map<BlockKey, std::uint8_t> faces_;  // references stay valid on rehash
    BlockKey last_ = 0;
    std::uint8_t* faces_of_last_ = nullptr;
};

}  // namespace

struct TsdfVolume::Grids {
    openvdb::FloatGrid::Ptr distance;
    openvdb::FloatGrid::Ptr weight;
};

TsdfVolume::TsdfVolume(const TsdfParams& params) : params_(params), grids_(new Grids) {
    initializeOpenVdb();
    const auto transform = openvdb::math::Transform::createLinearTransform(params.voxel_size);
    grids_->distance = openvdb::FloatGrid::create(static_cast<float>(params.truncation));
    grids_->distance->setTransform(transform);
    grids_->distance->setGridClass(openvdb::GRID_LEVEL_SET);
    grids_->weight = openvdb::FloatGrid::create(0.0F);
    grids_->weight->setTransform(transform);
}

TsdfVolume::~TsdfVolume() = default;

void TsdfVolume::integrate(const std::vector<Eigen::Vector3d>& points,
                           const Eigen::Vector3d& origin) {
    integrateRays(points, nullptr, origin, [](const openvdb::Coord&) {});
}

void TsdfVolume::integrate(const std::vector<Eigen::Vector3d>& points,
                           const std::vector<Eigen::Vector3d>& normals,
                           const Eigen::Vector3d& origin, std::unordered_set<BlockKey>& changed) {
    ChangedBlocks blocks;
    const bool use_normals = params_.min_cosine < 1.0 && normals.size() == points.size();
    integrateRays(points, use_normals ? &normals : nullptr, origin,
                  [&blocks](const openvdb::Coord& c) { blocks.touch(c); });
    blocks.addTo(changed);
}

template <class OnSample>
void TsdfVolume::integrateRays(const std::vector<Eigen::Vector3d>& points,
                               const std::vector<Eigen::Vector3d>* normals,
                               const Eigen::Vector3d& origin, OnSample&& on_sample) {
    const double vs = params_.voxel_size;
    const double truncation = params_.truncation;
    auto distance = grids_->distance->getAccessor();
    auto weight = grids_->weight->getAccessor();
    // In index space a sample (i, j, k) is at (i, j, k); the DDA visits the cells [i, i+1), so
    // the ray is shifted by half a voxel to visit the samples nearest to it.
    const openvdb::Vec3d eye(origin.x() / vs + 0.5, origin.y() / vs + 0.5, origin.z() / vs + 0.5);
    using Ray = openvdb::math::Ray<double>;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const Eigen::Vector3d ray = points[i] - origin;
        const double depth = ray.norm();
        const Eigen::Vector3d dir = ray / depth;
        double cosine = 1.0;  // of the incidence angle, when the point has a normal
        if (normals) {
            const Eigen::Vector3d& n = (*normals)[i];
            const double length = n.norm();
            if (length > 0.0) cosine = std::max(std::abs(n.dot(dir)) / length, params_.min_cosine);
        }
        const double extent = truncation / cosine;  // along the ray
        if (depth <= extent) continue;
        const double t0 = params_.space_carving ? 0.0 : depth - extent;
        const double t1 = depth + extent;
        const Ray index_ray(eye, openvdb::Vec3d(dir.x(), dir.y(), dir.z()), t0 / vs, t1 / vs);
        openvdb::math::DDA<Ray, 0> dda(index_ray);
        do {
            const openvdb::Coord c = dda.voxel();
            const Eigen::Vector3d sample(c.x() * vs, c.y() * vs, c.z() * vs);
            const double sdf = cosine * (depth - (sample - origin).dot(dir));
            if (sdf <= -truncation) continue;
            const auto d = static_cast<float>(std::min(truncation, sdf));
            const float w = sampleWeight(static_cast<float>(sdf), params_);
            if (w <= 0.0F) continue;
            const float last_w = weight.getValue(c);
            const float last_d = distance.getValue(c);
            const float new_w = last_w + w;
            distance.setValue(c, (last_d * last_w + d * w) / new_w);
            weight.setValue(c, new_w);
            on_sample(c);
        } while (dda.step());
    }
}

std::vector<BlockKey> TsdfVolume::blockKeys() const {
    std::vector<BlockKey> keys;
    for (auto leaf = grids_->distance->tree().cbeginLeaf(); leaf; ++leaf) {
        const openvdb::Coord o = leaf->origin();
        keys.push_back(blockKey(o.x() >> kBlockShift, o.y() >> kBlockShift, o.z() >> kBlockShift));
    }
    std::sort(keys.begin(), keys.end());
    return keys;
}

void TsdfVolume::readBlock(const Eigen::Vector3i& block, float* distance, float* weight) const {
    using Leaf = openvdb::FloatGrid::TreeType::LeafNodeType;
    constexpr int n = kBlockSamples;
    const auto background = static_cast<float>(params_.truncation);
    std::fill(distance, distance + n * n * n, background);
    std::fill(weight, weight + n * n * n, 0.0F);
    const openvdb::Coord base(block.x() * kBlockSize, block.y() * kBlockSize,
                              block.z() * kBlockSize);
    // The block's own leaf and its 7 neighbours above, each read where it overlaps the cells.
    for (int s = 0; s < 8; ++s) {
        const int ox = s & 1, oy = (s >> 1) & 1, oz = (s >> 2) & 1;
        const openvdb::Coord leaf_origin =
            base.offsetBy(ox * kBlockSize, oy * kBlockSize, oz * kBlockSize);
        const Leaf* d_leaf = grids_->distance->tree().probeConstLeaf(leaf_origin);
        const Leaf* w_leaf = grids_->weight->tree().probeConstLeaf(leaf_origin);
        if (!d_leaf || !w_leaf) continue;
        const int x1 = ox ? 1 : kBlockSize, y1 = oy ? 1 : kBlockSize, z1 = oz ? 1 : kBlockSize;
        for (int x = 0; x < x1; ++x) {
            for (int y = 0; y < y1; ++y) {
                for (int z = 0; z < z1; ++z) {
                    const openvdb::Index offset =
                        Leaf::coordToOffset(leaf_origin.offsetBy(x, y, z));
                    const int i = ((x + ox * kBlockSize) * n + (y + oy * kBlockSize)) * n +
                                  (z + oz * kBlockSize);
                    distance[i] = d_leaf->getValue(offset);
                    weight[i] = w_leaf->getValue(offset);
                }
            }
        }
    }
}

TriangleMesh TsdfVolume::extractMesh(double min_weight,
                                     const std::optional<Eigen::AlignedBox3d>& region) const {
    openvdb::FloatGrid::ConstPtr grid = grids_->distance;
    if (region) {
        const Eigen::Vector3d lo = region->min(), hi = region->max();
        grid = openvdb::tools::clip(*grids_->distance,
                                    openvdb::BBoxd(openvdb::Vec3d(lo.x(), lo.y(), lo.z()),
                                                   openvdb::Vec3d(hi.x(), hi.y(), hi.z())));
    }
    std::vector<openvdb::Vec3s> points;
    std::vector<openvdb::Vec3I> triangles;
    std::vector<openvdb::Vec4I> quads;
    openvdb::tools::volumeToMesh(*grid, points, triangles, quads, 0.0, 0.0);

    TriangleMesh mesh;
    mesh.vertices.reserve(points.size());
    std::vector<double> cell_weight(points.size());
    std::vector<bool> keep(points.size());
    auto weight = grids_->weight->getConstAccessor();
    const double vs = params_.voxel_size;
    for (std::size_t i = 0; i < points.size(); ++i) {
        const openvdb::Vec3s& v = points[i];
        mesh.vertices.emplace_back(v.x(), v.y(), v.z());
        // The cell of 8 samples around the vertex.
        const openvdb::Coord base(static_cast<int>(std::floor(v.x() / vs)),
                                  static_cast<int>(std::floor(v.y() / vs)),
                                  static_cast<int>(std::floor(v.z() / vs)));
        float w = std::numeric_limits<float>::max();
        for (int k = 0; k < 8; ++k) {
            w = std::min(w, weight.getValue(base.offsetBy(k & 1, (k >> 1) & 1, (k >> 2) & 1)));
        }
        cell_weight[i] = w;
        keep[i] = w >= min_weight;
    }
    // volumeToMesh winds its polygons so that their normals point to the negative side;
    // reversing them makes the normals point to free space (positive distances).
    mesh.triangles.reserve(triangles.size() + 2 * quads.size());
    for (const auto& t : triangles) mesh.triangles.emplace_back(t[2], t[1], t[0]);
    for (const auto& q : quads) {
        mesh.triangles.emplace_back(q[2], q[1], q[0]);
        mesh.triangles.emplace_back(q[3], q[2], q[0]);
    }
    mesh.vertex_attributes["weight"] = std::move(cell_weight);
    mesh.keepVertices(keep);
    mesh.removeUnreferencedVertices();
    mesh.computeTriangleNormals();
    mesh.computeVertexNormals();
    return mesh;
}

void TsdfVolume::prune(double min_weight) {
    auto distance = grids_->distance->getAccessor();
    std::vector<openvdb::Coord> drop;
    for (auto it = grids_->weight->cbeginValueOn(); it.test(); ++it) {
        if (*it < min_weight) drop.push_back(it.getCoord());
    }
    auto weight = grids_->weight->getAccessor();
    for (const openvdb::Coord& c : drop) {
        distance.setValueOff(c, static_cast<float>(params_.truncation));
        weight.setValueOff(c, 0.0F);
    }
    openvdb::tools::pruneInactive(grids_->distance->tree());
    openvdb::tools::pruneInactive(grids_->weight->tree());
}

std::optional<double> TsdfVolume::signedDistance(const Eigen::Vector3d& p,
                                                 double min_weight) const {
    const double vs = params_.voxel_size;
    const Eigen::Vector3d x = p / vs;
    const Eigen::Vector3d f = x.array().floor();
    const Eigen::Vector3d t = x - f;
    const openvdb::Coord base(static_cast<int>(f.x()), static_cast<int>(f.y()),
                              static_cast<int>(f.z()));
    auto distance = grids_->distance->getConstAccessor();
    auto weight = grids_->weight->getConstAccessor();
    double value = 0.0;
    for (int k = 0; k < 8; ++k) {
        const int dx = k & 1, dy = (k >> 1) & 1, dz = (k >> 2) & 1;
        const openvdb::Coord c = base.offsetBy(dx, dy, dz);
        if (weight.getValue(c) < min_weight) return std::nullopt;
        const double w =
            (dx ? t.x() : 1.0 - t.x()) * (dy ? t.y() : 1.0 - t.y()) * (dz ? t.z() : 1.0 - t.z());
        value += w * distance.getValue(c);
    }
    return value;
}

std::size_t TsdfVolume::activeVoxels() const {
    return static_cast<std::size_t>(grids_->distance->activeVoxelCount());
}

std::size_t TsdfVolume::distanceBytes() const {
    return static_cast<std::size_t>(grids_->distance->memUsage());
}

std::size_t TsdfVolume::weightBytes() const {
    return static_cast<std::size_t>(grids_->weight->memUsage());
}

}  // namespace lidarmesh::maps_detail
