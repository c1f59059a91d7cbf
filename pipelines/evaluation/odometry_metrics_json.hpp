#pragma once
// The odometry metrics as JSON: the keys of `lidarmesh evaluate odometry --json`, shared with
// the Python module's evaluate_odometry, so a script reads either the same way.

#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "eval/odometry_metrics.hpp"

namespace lidarmesh {

nlohmann::json odometryJson(const OdometryErrors& e);

// The whole report: the pooled "kitti" and "kitti_per_length", and "sequences", each with the
// figures of odometryJson, its `frames` and the keys of its `labels` entry (e.g. file names).
// A single sequence's keys are also at the top level, as in run.json's "metrics".
nlohmann::json odometryReportJson(const PooledOdometryErrors& p,
                                  const std::vector<std::size_t>& frames,
                                  const std::vector<nlohmann::json>& labels);

}  // namespace lidarmesh
