#include "io/point_layout.hpp"

#include "core/error.hpp"

namespace lidarmesh {

const std::vector<std::string>& pointLayoutNames() {
    static const std::vector<std::string> names{"velodyne", "ouster", "hesai", "livox", "xyzi"};
    return names;
}

std::string toString(PointLayout layout) {
    return pointLayoutNames()[static_cast<std::size_t>(layout)];
}

PointLayout parsePointLayout(const std::string& name) {
    const auto& names = pointLayoutNames();
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == name) return static_cast<PointLayout>(i);
    }
    std::string valid;
    for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
    throw ConfigError("unknown point layout '" + name + "'; valid: " + valid);
}

bool hasPointTimes(PointLayout layout) { return layout != PointLayout::xyzi; }

}  // namespace lidarmesh
