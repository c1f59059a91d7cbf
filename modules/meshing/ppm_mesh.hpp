#pragma once
// The probabilistic polygonal mesh (Cahier et al., "A probabilistic polygonal mesh from
// time-of-flight depth images", IPSJ 2011): a mesh built online from organised range images.
// Per frame S_t seen from the optical centre O:
//   1. every pixel's ray O -> S(x, y) is cast onto the current mesh (Embree);
//   2. a ray that hits a face near its measurement (|t - 1| <= match_gate) updates the face's
//      vertices V with the angular gain gamma = 1 - min(alpha / rho, 1), alpha = angle(V, O, S),
//      and the innovation I = (|OS| - |OV|) OV / |OV| as the maximum-likelihood running mean
//      Gamma_n = Gamma_{n-1} + gamma_n,  V_n = (Gamma_{n-1} V_{n-1} + gamma_n (V_{n-1} + I_n)) /
//      Gamma_n (Gamma = 1 for a new vertex; kept per vertex as the attribute "observations");
//   3. pixels whose rays miss the mesh are triangulated: S(x,y) S(x,y+1) S(x+1,y) and
//      S(x+1,y) S(x,y+1) S(x+1,y+1), when all three rays missed and every edge passes the
//      continuity test (d_max - d_min) / d_min <= continuity (d = distance to O).
// A ray whose hit lies well in front of its measurement (the mesh occludes what the sensor
// sees) neither updates nor triangulates. Unorganised scans are projected to a spherical range
// image first (meshing/range_image.hpp).

#include <cstdint>
#include <memory>
#include <vector>

#include "core/config.hpp"
#include "core/scan.hpp"
#include "core/se3.hpp"
#include "core/triangle_mesh.hpp"
#include "meshing/range_image.hpp"

namespace lidarmesh {

class PpmMesh {
public:
    struct Config : lidarmesh::Config<Config> {
        double continuity = 0.025;        // the paper's 2.5 %
        double match_gate = 0.05;         // a hit within this fraction of the range observes
        double angular_resolution = 0.0;  // rho [deg]; 0 = the image's pixel pitch
        double max_observations = 0.0;    // cap on Gamma (forgetting); 0 = none (the paper)
        double local_radius = 0.0;        // ray-cast and publish only the mesh within [m]; 0 = all
        int width = 1024;                 // spherical image of unorganised scans
        int height = 64;
        double fov_up = 3.0;
        double fov_down = -25.0;
        template <class V>
        void fields(V& v) {
            v("continuity", continuity, "largest relative range step along a triangle edge");
            v("match_gate", match_gate, "a ray hit within this fraction of the range updates");
            v("angular_resolution", angular_resolution,
              "rho of the angular gain [deg], 0 = the range image's pixel pitch");
            v("max_observations", max_observations,
              "cap on a vertex's effective observation count, 0 = none");
            v("local_radius", local_radius,
              "ray cast against (and offer as target) only the mesh within this range [m], 0 = "
              "all");
            v("width", width, "spherical range image columns (unorganised scans)");
            v("height", height, "spherical range image rows (unorganised scans)");
            v("fov_up", fov_up, "spherical image: upper edge [deg]");
            v("fov_down", fov_down, "spherical image: lower edge [deg]");
        }
        void validate(const ConfigNode& node) const;
    };

    explicit PpmMesh(const Config& config) : config_(config) {
        mesh_.vertex_attributes["observations"];
    }

    // Adds a frame (sensor frame) seen at `pose`.
    void integrate(const Scan& scan, const SE3& pose);

    // World frame, triangle normals facing the sensors, vertex attribute "observations".
    const TriangleMesh& mesh() const { return mesh_; }
    // What the last integrate() did, for tests and the log.
    struct FrameStats {
        std::size_t pixels = 0, observed = 0, occluded = 0, new_triangles = 0, updates = 0;
        double rho_deg = 0.0;
    };
    const FrameStats& lastFrame() const { return stats_; }

    // The part of the mesh within local_radius of `centre` (all of it for 0), with the
    // original index of each of its triangles.
    TriangleMesh localMesh(const Eigen::Vector3d& centre, std::vector<int>* triangle_ids) const;

private:
    Config config_;
    TriangleMesh mesh_;
    FrameStats stats_;
};

}  // namespace lidarmesh
