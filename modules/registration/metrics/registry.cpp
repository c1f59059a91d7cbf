// The built-in ICP error metrics: one line each.
#include "registration/metrics/plane_to_plane.hpp"
#include "registration/metrics/point_to_plane.hpp"
#include "registration/metrics/point_to_point.hpp"

namespace lidarmesh {

Registry<Metric>& metricRegistry() {
    static Registry<Metric> registry = [] {
        Registry<Metric> r("metric");
        r.add<PointToPoint>("point_to_point", "Euclidean distance p - q");
        r.add<PointToPlane>("point_to_plane", "distance to the target plane (PUMA)");
        r.add<PlaneToPlane>("plane_to_plane", "Generalized-ICP with disc covariances");
        return r;
    }();
    return registry;
}

}  // namespace lidarmesh
