#pragma once
// fuser: {type: mesh_window} - every M scans the local mesh joins the global mesh (PUMA, Vizzo
// et al. 2021, Sec. III-C). The reference only removes bit-identical duplicates, so a wall
// seen by two windows ends up as two sheets a few centimetres apart. Here overlapping surface
// is merged (`merge`):
//
//   nearest_view (default): where a triangle of the new window and a triangle of the global
//     mesh are the same surface - the new one's centroid within `distance` of the old one, their
//     normals within `normal_angle` - only the one seen from closer survives, judged by the
//     per-vertex "view_distance" (distance to the nearest sensor position of its window, which
//     the mesh map attaches; without it the global mesh wins). Closer views are denser and
//     less noisy, so the global mesh keeps the best observation of each surface.
//   first_window: the global mesh always wins; the new window only adds surface not yet
//     covered (clipping the new window to uncovered space).
//   none: stack the windows (the reference).
//
// Each triangle is judged against the nearest triangle of the other mesh that is the same
// surface (exact point-triangle distance through a voxel hash, fusion/detail/surface_index.hpp),
// and only if its centroid lies over that triangle (within 0.2 x distance of its edges), so
// the hand-over line between two windows leaves neither a gap nor an overlap. Where windows
// overlap, no two same-facing sheets closer than `distance` remain.
// In every mode bit-identical vertices are then merged and repeated triangles dropped, as the
// reference does. Opposite faces of a thin wall have opposite normals and are both kept.
//
// With max_error > 0 the window is first welded and decimated within that bound
// (fusion/mesh_decimation.hpp): flat road and walls need few triangles, and the global mesh
// keeps what the window's surface needs rather than one triangle per Poisson cell. Off by
// default: the overlap test above judges a triangle by its centroid, and a decimated
// window's large triangles can reach past the other window's edge with their centroid over
// it (measured on the two-window wall of mesh_map_test: 34 of 1118 rays through two sheets,
// against none undecimated). Decimating the finished mesh (`lidarmesh decimate`) is exact.

#include <string>

#include "fusion/fuser.hpp"

namespace lidarmesh {

class MeshWindowFuser : public Fuser {
public:
    struct Config : lidarmesh::Config<Config> {
        int every = 30;  // M
        std::string merge = "nearest_view";
        double distance = 0.1;       // metres: closer surfaces are one surface
        double normal_angle = 45.0;  // degrees
        double max_error = 0.0;      // metres, 0 = no decimation
        template <class V>
        void fields(V& v) {
            v("every", every, "fuse the local mesh every M scans");
            v("merge", merge, Choices{"nearest_view", "first_window", "none"},
              "overlapping surface: keep the nearer view, keep the first, or stack (reference)");
            v("distance", distance, "surfaces closer than this are the same surface [m]");
            v("normal_angle", normal_angle, "... if their normals differ by less than this [deg]");
            v("max_error", max_error,
              "decimate each window within this distance of its surface before fusing [m], "
              "0 = off");
        }
        void validate(const ConfigNode& node) const {
            require(every >= 1, node, "every", ">= 1", every);
            require(distance > 0.0, node, "distance", "> 0", distance);
            require(normal_angle > 0.0 && normal_angle < 90.0, node, "normal_angle", "in (0, 90)",
                    normal_angle);
            require(max_error >= 0.0, node, "max_error", ">= 0 m (0 = no decimation)", max_error);
        }
    };
    explicit MeshWindowFuser(const Config& config) : config_(config) {}

    int every() const override { return config_.every; }
    void fuse(TriangleMesh& global, const TriangleMesh& window) const override;
    double reach() const override { return config_.distance; }

private:
    Config config_;
};

}  // namespace lidarmesh
