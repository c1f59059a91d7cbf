#include "pipelines/evaluation/map_metrics_json.hpp"

namespace lidarmesh {

nlohmann::json mapMetricsJson(const MapMetrics& m) {
    return {{"accuracy_m", m.accuracy},
            {"completeness_m", m.completeness},
            {"chamfer_l1_m", m.chamfer_l1},
            {"chamfer_l2_m", m.chamfer_l2},
            {"precision_percent", m.precision},
            {"recall_percent", m.recall},
            {"fscore_percent", m.fscore},
            {"far_percent", m.far_fraction},
            {"doubled_surface_percent", m.doubled_surface},
            {"doubled_area_m2", m.doubled_area},
            {"mesh_area_m2", m.mesh_area},
            {"reconstruction_points", m.reconstruction_points},
            {"ground_truth_points", m.ground_truth_points}};
}

namespace {
struct JsonFields {
    nlohmann::json& out;
    template <class T>
    void operator()(const char* key, const T& value, const char* /*help*/ = "") {
        out[key] = value;
    }
};
}  // namespace

nlohmann::json mapMetricsConfigJson(const MapMetricsConfig& config) {
    nlohmann::json settings;
    JsonFields writer{settings};
    MapMetricsConfig copy = config;  // fields() visits mutable members
    copy.fields(writer);
    return settings;
}

}  // namespace lidarmesh
