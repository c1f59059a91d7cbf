#include "pipelines/view/run_files.hpp"

#include <cmath>
#include <fstream>
#include <sstream>
#include <system_error>
#include <vector>

namespace lidarmesh::view {

namespace fs = std::filesystem;

std::optional<fs::path> runFile(const fs::path& dir, const std::string& name) {
    std::error_code ec;
    if (fs::is_regular_file(dir / name, ec)) return dir / name;
    if (fs::is_regular_file(dir / (name + ".partial"), ec)) return dir / (name + ".partial");
    return std::nullopt;
}

bool runInProgress(const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / "poses.txt.partial", ec) &&
           !fs::is_regular_file(dir / "poses.txt", ec);
}

std::optional<fs::path> runMeshFile(const fs::path& dir) {
    std::error_code ec;
    for (const char* name : {"mesh.ply", "live_mesh.ply"}) {
        if (fs::is_regular_file(dir / name, ec) && fs::file_size(dir / name, ec) > 0) {
            return dir / name;
        }
    }
    return std::nullopt;
}

std::string fileStamp(const fs::path& file) {
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    const auto time = fs::last_write_time(file, ec).time_since_epoch().count();
    return file.filename().string() + ":" + std::to_string(size) + ":" + std::to_string(time);
}

std::optional<fs::path> groundTruthCloud(const fs::path& dir) {
    std::ifstream in(dir / "run.json");
    if (!in) return std::nullopt;
    const nlohmann::json info = nlohmann::json::parse(in, nullptr, false);
    if (info.is_discarded() || !info.contains("data_path") || !info["data_path"].is_string()) {
        return std::nullopt;
    }
    fs::path data = info["data_path"].get<std::string>();
    if (data.is_relative()) data = dir / data;  // runs record it as given on the command line
    std::error_code ec;
    for (const fs::path& candidate : {fs::path(info["data_path"].get<std::string>()), data}) {
        if (fs::is_regular_file(candidate / "ground_truth.ply", ec)) {
            return candidate / "ground_truth.ply";
        }
    }
    return std::nullopt;
}

namespace {

// Translations of the complete KITTI 3x4 lines.
std::vector<double> readTranslations(const fs::path& file) {
    std::vector<double> xyz;
    std::ifstream in(file);
    std::string line;
    while (std::getline(in, line)) {
        std::istringstream words(line);
        double m[12];
        int n = 0;
        while (n < 12 && words >> m[n]) ++n;
        std::string rest;
        if (n != 12 || (words >> rest)) break;  // a line still being written
        xyz.insert(xyz.end(), {m[3], m[7], m[11]});
    }
    return xyz;
}

std::vector<std::string> splitCsv(const std::string& line) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream in(line);
    while (std::getline(in, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    return cells;
}

// The "total" and "status" columns of timings.csv, complete rows only.
void readTimings(const fs::path& file, nlohmann::json& time, nlohmann::json& status) {
    std::ifstream in(file);
    std::string line;
    if (!std::getline(in, line)) return;
    const auto header = splitCsv(line);
    int total = -1, state = -1;
    for (std::size_t i = 0; i < header.size(); ++i) {
        if (header[i] == "total") total = static_cast<int>(i);
        if (header[i] == "status") state = static_cast<int>(i);
    }
    if (total < 0) return;
    time = nlohmann::json::array();
    status = nlohmann::json::array();
    while (std::getline(in, line)) {
        const auto cells = splitCsv(line);
        if (cells.size() != header.size()) break;
        try {
            time.push_back(std::stod(cells[static_cast<std::size_t>(total)]));
        } catch (const std::exception&) {
            break;
        }
        status.push_back(state >= 0 ? cells[static_cast<std::size_t>(state)] : "");
    }
}

}  // namespace

nlohmann::json runTrajectory(const fs::path& dir) {
    nlohmann::json j;
    std::vector<double> estimate, truth;
    if (const auto poses = runFile(dir, "poses.txt")) estimate = readTranslations(*poses);
    if (const auto gt = runFile(dir, "ground_truth.txt")) truth = readTranslations(*gt);
    j["frames"] = estimate.size() / 3;
    j["live"] = runInProgress(dir);
    j["estimate"] = estimate;
    j["ground_truth"] = nullptr;
    j["error_m"] = nullptr;
    if (!truth.empty()) {
        j["ground_truth"] = truth;
        nlohmann::json error = nlohmann::json::array();
        for (std::size_t i = 0; i + 2 < estimate.size() && i + 2 < truth.size(); i += 3) {
            error.push_back(std::hypot(estimate[i] - truth[i], estimate[i + 1] - truth[i + 1],
                                       estimate[i + 2] - truth[i + 2]));
        }
        j["error_m"] = error;
    }
    nlohmann::json time = nullptr, status = nullptr;
    if (const auto timings = runFile(dir, "timings.csv")) readTimings(*timings, time, status);
    j["time_s"] = time;
    j["status"] = status;
    const auto mesh = runMeshFile(dir);
    j["mesh"] = mesh ? nlohmann::json(fileStamp(*mesh)) : nlohmann::json(nullptr);
    return j;
}

nlohmann::json runStatus(const fs::path& dir) {
    std::size_t frames = 0;
    if (const auto poses = runFile(dir, "poses.txt")) frames = readTranslations(*poses).size() / 3;
    const auto mesh = runMeshFile(dir);
    return {{"frames", frames},
            {"live", runInProgress(dir)},
            {"mesh", mesh ? nlohmann::json(fileStamp(*mesh)) : nlohmann::json(nullptr)}};
}

}  // namespace lidarmesh::view
