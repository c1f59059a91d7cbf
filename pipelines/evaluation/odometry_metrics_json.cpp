#include "pipelines/evaluation/odometry_metrics_json.hpp"

namespace lidarmesh {

namespace {

nlohmann::json kittiJson(const KittiErrors& e) {
    return {{"segments", e.segments}, {"t_err_percent", e.t_err}, {"r_err_deg_per_100m", e.r_err}};
}

nlohmann::json perLengthJson(const std::vector<KittiLengthErrors>& per_length) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& l : per_length) {
        nlohmann::json j = kittiJson(l.errors);
        j["length_m"] = l.length;
        out.push_back(j);
    }
    return out;
}

}  // namespace

nlohmann::json odometryJson(const OdometryErrors& e) {
    return {{"kitti_t_err_percent", e.kitti_t_err},
            {"kitti_r_err_deg_per_100m", e.kitti_r_err},
            {"kitti_segments", e.segments},
            {"kitti_per_length", perLengthJson(e.per_length)},
            {"ate_rmse_m", e.ate_rmse},
            {"rpe_t_mean_m", e.rpe_t_mean},
            {"rpe_t_rmse_m", e.rpe_t_rmse},
            {"rpe_t_max_m", e.rpe_t_max},
            {"rpe_r_mean_deg", e.rpe_r_mean},
            {"rpe_r_rmse_deg", e.rpe_r_rmse},
            {"rpe_r_max_deg", e.rpe_r_max},
            {"path_length_m", e.path_length}};
}

nlohmann::json odometryReportJson(const PooledOdometryErrors& p,
                                  const std::vector<std::size_t>& frames,
                                  const std::vector<nlohmann::json>& labels) {
    nlohmann::json sequences = nlohmann::json::array();
    for (std::size_t i = 0; i < p.per_sequence.size(); ++i) {
        nlohmann::json j = odometryJson(p.per_sequence[i]);
        if (i < labels.size() && labels[i].is_object()) j.update(labels[i]);
        j["frames"] = frames.at(i);
        sequences.push_back(j);
    }
    nlohmann::json out = {{"kitti", kittiJson(p.kitti)},
                          {"kitti_per_length", perLengthJson(p.per_length)},
                          {"sequences", sequences}};
    if (sequences.size() == 1) out.update(sequences[0]);
    return out;
}

}  // namespace lidarmesh
