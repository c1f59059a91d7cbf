#include "pipelines/experiment/experiment_curves.hpp"

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "io/atomic_file.hpp"

namespace lidarmesh {

namespace {

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string f; std::getline(ss, f, ',');) out.push_back(f);
    return out;
}

// frame -> the column's text, as the run wrote it; `header` gets the file's columns.
std::map<long, std::string> readColumn(const std::filesystem::path& file, const std::string& column,
                                       std::set<std::string>& header) {
    std::map<long, std::string> out;
    std::ifstream in(file);
    std::string line;
    if (!std::getline(in, line)) return out;
    const auto names = split(line);
    header.insert(names.begin(), names.end());
    std::size_t col = names.size();
    for (std::size_t i = 0; i < names.size(); ++i) {
        if (names[i] == column) col = i;
    }
    if (col == names.size() || names.empty() || names[0] != "frame") return out;
    while (std::getline(in, line)) {
        const auto f = split(line);
        if (col < f.size() && !f[0].empty()) out[std::stol(f[0])] = f[col];
    }
    return out;
}

}  // namespace

void writeCurves(const std::string& dir, const ExperimentConfig& config,
                 const std::vector<CurveRun>& runs) {
    if (config.curves.empty()) return;
    std::filesystem::create_directories(dir + "/curves");
    for (const CurveSpec& curve : config.curves) {
        std::vector<std::map<long, std::string>> series;
        std::set<long> frames;
        std::set<std::string> header;
        bool found = false;
        for (const auto& run : runs) {
            series.push_back(
                readColumn(std::filesystem::path(run.run_dir) / curve.file, curve.column, header));
            for (const auto& [frame, value] : series.back()) frames.insert(frame);
            found = found || !series.back().empty();
        }
        if (!found && !runs.empty()) {
            std::string valid;
            for (const auto& h : header) {
                if (h != "frame") valid += (valid.empty() ? "" : ", ") + h;
            }
            throw ConfigError(config.file + ": curve '" + curve.name + "': no run's " + curve.file +
                              " has a column '" + curve.column +
                              "' (columns: " + (valid.empty() ? "none" : valid) + ")");
        }
        AtomicFile f(dir + "/curves/" + curve.name + ".csv");
        auto& out = f.stream();
        out << "frame";
        for (const auto& run : runs) out << "," << run.label;
        out << "\n";
        for (const long frame : frames) {
            out << frame;
            for (const auto& s : series) {
                const auto it = s.find(frame);
                out << "," << (it == s.end() ? "" : it->second);
            }
            out << "\n";
        }
        f.commit();
    }
}

}  // namespace lidarmesh
