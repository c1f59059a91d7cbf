#pragma once
// The map metrics as JSON: one set of key names for `lidarmesh evaluate map --json` and the
// map_metrics.json of every experiment run, so a script reads either file the same way.
// NaN (no model point within truncation_accuracy; doubled_surface_percent of a point map or
// with ghost_density 0) is written as null.

#include <nlohmann/json.hpp>

#include "eval/map_metrics.hpp"

namespace lidarmesh {

nlohmann::json mapMetricsJson(const MapMetrics& m);
// The settings the metrics were computed with, key by key (the "config" of --json).
nlohmann::json mapMetricsConfigJson(const MapMetricsConfig& config);

}  // namespace lidarmesh
