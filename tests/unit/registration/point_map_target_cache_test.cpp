// PointMapAssociation keeps its kd-tree while the target is the same map at the same version.
// "The same map" is the same object, not the same address: a map made after the old one was
// freed can sit at its address with the same version (the point map rebuilt after a loop
// closure, modules/loop_closure), and must get a tree of its own.

#include <cstddef>
#include <memory>
#include <new>

#include <catch2/catch.hpp>

#include "association/point_map_association.hpp"
#include "core/voxel_hash_map.hpp"

using namespace lidarmesh;

namespace {

// Each map is made in one static slot (its control block elsewhere), so two maps made one
// after the other share an address, as a new map may take a freed map's memory.
alignas(VoxelHashMap) unsigned char slot[sizeof(VoxelHashMap)];

std::shared_ptr<const VoxelHashMap> mapAt(const Eigen::Vector3d& point) {
    auto* map = new (slot) VoxelHashMap(0.5, 20);
    map->insert({point}, {});
    return std::shared_ptr<const VoxelHashMap>(map, [](const VoxelHashMap* m) { m->~VoxelHashMap(); });
}

}  // namespace

TEST_CASE("point map association: a new map at a freed map's address gets its own tree",
          "[association][point_map]") {
    PointMapAssociation::Config gate;
    gate.max_distance = 1.0;
    PointMapAssociation association(gate);
    const void* first_address = nullptr;
    {
        const auto first = mapAt({0.0, 0.0, 0.0});
        first_address = first.get();
        association.setTarget(RegistrationTarget::ofVoxels(first, 7));
    }
    const auto second = mapAt({10.0, 0.0, 0.0});
    REQUIRE(second.get() == first_address);  // what the test is about
    association.setTarget(RegistrationTarget::ofVoxels(second, 7));
    Correspondences pairs;
    association.associate({{10.2, 0.0, 0.0}, {0.2, 0.0, 0.0}}, Eigen::Vector3d::Zero(), pairs);
    REQUIRE(pairs.size() == 1);
    CHECK(pairs.target[0].x() == Approx(10.0));
}
