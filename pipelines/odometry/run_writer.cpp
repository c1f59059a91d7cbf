#include "pipelines/odometry/run_writer.hpp"

#include <cerrno>
#include <cstdio>
#include <filesystem>

#include "core/error.hpp"
#include "core/version.hpp"
#include "io/atomic_file.hpp"
#include "io/write_error.hpp"
#include "lidarmesh_git_revision.hpp"

namespace lidarmesh {

std::string gitRevision() { return LIDARMESH_GIT_REVISION; }
bool gitDirty() { return LIDARMESH_GIT_DIRTY; }

namespace {
std::ofstream openPartial(const std::string& path) {
    std::ofstream out(path + ".partial", std::ios::trunc);
    if (!out) throw DataError(writeErrorMessage(path + ".partial", "create it", errno));
    return out;
}
// The per-frame files are flushed every frame, so their writes happen here and errno still
// holds the reason when one fails.
void flushOrThrow(std::ofstream& out, const std::string& partial) {
    errno = 0;
    out.flush();
    if (!out) throw DataError(writeErrorMessage(partial, "write it", errno));
}
void closeOrThrow(std::ofstream& out, const std::string& partial) {
    flushOrThrow(out, partial);
    errno = 0;
    out.close();
    if (!out) throw DataError(writeErrorMessage(partial, "write it", errno));
}
}  // namespace

std::string RunWriter::staged(const std::string& name) {
    const std::string partial = path(name) + ".partial";
    // Left by an earlier run that failed: it must not be promoted if this run writes none.
    std::remove(partial.c_str());
    staged_.push_back(name);
    return partial;
}

std::string RunWriter::stagedFolder(const std::string& name, bool resume) {
    const std::string partial = path(name) + ".partial";
    std::error_code ec;
    if (!resume) std::filesystem::remove_all(partial, ec);
    if (ec) throw DataError(writeErrorMessage(partial, "remove it", ec.value()));
    staged_.push_back(name);
    return partial;
}

RunWriter::RunWriter(const std::string& out_dir, const std::vector<std::string>& stage_names)
    : dir_(out_dir), stages_(stage_names) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) throw DataError(dir_ + ": cannot create the output folder: " + ec.message());
    poses_ = openPartial(path("poses.txt"));
    poses_hex_ = openPartial(path("poses_hex.txt"));
    timings_ = openPartial(path("timings.csv"));
    memory_ = openPartial(path("memory.csv"));
    timings_ << "frame,status,iterations,correspondences,gate";
    for (const auto& s : stages_) timings_ << "," << s;
    timings_ << ",total\n";
}

RunWriter::~RunWriter() = default;

void RunWriter::writeConfig(const YAML::Node& resolved) {
    AtomicFile f(staged("config.yaml"));
    YAML::Emitter e;
    e << resolved;
    f.stream() << "# Resolved lidarmesh configuration (every default filled in), revision "
               << gitRevision() << (gitDirty() ? " with uncommitted changes" : "") << "\n"
               << e.c_str() << "\n";
    f.commit();
}

namespace {
// Values in the order of `columns`, 0 for a name `values` lacks.
template <class T>
void writeColumns(std::ofstream& out, const std::vector<std::string>& columns,
                  const std::vector<std::pair<std::string, T>>& values, const char* end = "\n") {
    for (std::size_t c = 0; c < columns.size(); ++c) {
        T v{};
        if (c < values.size() && values[c].first == columns[c]) {
            v = values[c].second;
        } else {
            for (const auto& [name, value] : values) {
                if (name == columns[c]) v = value;
            }
        }
        out << "," << v;
    }
    out << end;
}
}  // namespace

void RunWriter::addFrame(std::size_t index, const SE3& pose, const FrameTimings& timings,
                         const FrameTrack& track, const MapFrame& map) {
    if (first_frame_) {
        first_frame_ = false;
        memory_ << "frame,map_bytes";
        for (const auto& [name, bytes] : map.memory_parts) {
            memory_columns_.push_back(name);
            memory_ << "," << name;
        }
        memory_ << ",process_rss\n";
        if (!map.statistics.empty()) {
            stats_ = openPartial(path("map_stats.csv"));
            stats_ << "frame";
            for (const auto& [name, value] : map.statistics) {
                stats_columns_.push_back(name);
                stats_ << "," << name;
            }
            stats_ << "\n";
            stats_.precision(9);
        }
    }
    const Eigen::Matrix4d T = pose.matrix();
    char line[512];
    int n = 0;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) {
            n += std::snprintf(line + n, sizeof(line) - static_cast<std::size_t>(n), "%s%.9e",
                               (r == 0 && c == 0) ? "" : " ", T(r, c));
        }
    }
    poses_ << line << "\n";
    n = 0;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 4; ++c) {
            n += std::snprintf(line + n, sizeof(line) - static_cast<std::size_t>(n), "%s%a",
                               (r == 0 && c == 0) ? "" : " ", T(r, c));
        }
    }
    poses_hex_ << line << "\n";
    timings_ << index << "," << track.status << "," << track.iterations << ","
             << track.correspondences << "," << track.gate;
    for (const auto& s : stages_) timings_ << "," << timings.get(s);
    timings_ << "," << timings.total() << "\n";
    memory_ << index << "," << map.bytes;
    writeColumns(memory_, memory_columns_, map.memory_parts, "");
    memory_ << "," << map.process_rss << "\n";
    if (stats_.is_open()) {
        stats_ << index;
        writeColumns(stats_, stats_columns_, map.statistics);
        stats_.flush();
    }
    flushOrThrow(poses_, path("poses.txt.partial"));
    flushOrThrow(poses_hex_, path("poses_hex.txt.partial"));
    flushOrThrow(timings_, path("timings.csv.partial"));
    flushOrThrow(memory_, path("memory.csv.partial"));
    if (stats_.is_open()) flushOrThrow(stats_, path("map_stats.csv.partial"));
}

void RunWriter::finish(nlohmann::json run_info) {
    if (first_frame_) memory_ << "frame,map_bytes,process_rss\n";
    std::vector<std::string> names{"poses.txt", "poses_hex.txt", "timings.csv", "memory.csv"};
    closeOrThrow(poses_, path("poses.txt.partial"));
    closeOrThrow(poses_hex_, path("poses_hex.txt.partial"));
    closeOrThrow(timings_, path("timings.csv.partial"));
    closeOrThrow(memory_, path("memory.csv.partial"));
    if (stats_.is_open()) {
        closeOrThrow(stats_, path("map_stats.csv.partial"));
        names.push_back("map_stats.csv");
    }
    run_info["version"] = LIDARMESH_VERSION;
    run_info["revision"] = gitRevision();
    run_info["revision_dirty"] = gitDirty();
    AtomicFile f(staged("run.json"));
    f.stream() << run_info.dump(2) << "\n";
    f.commit();
    // Only now, with every file of the run written, does any of them replace an earlier run's:
    // a full disk or any failure before this point leaves that run's folder as it was.
    // run.json, the mark of a complete run, comes last.
    names.insert(names.end(), staged_.begin(), staged_.end());
    for (const std::string& name : names) {
        const std::string partial = path(name) + ".partial";
        std::error_code ec;
        if (!std::filesystem::exists(partial, ec)) continue;  // e.g. mesh.ply of a point map
        // rename() replaces a file, not a folder that holds any.
        if (std::filesystem::is_directory(partial, ec)) {
            std::filesystem::remove_all(path(name), ec);
            if (ec) throw DataError(writeErrorMessage(path(name), "remove it", ec.value()));
        }
        if (std::rename(partial.c_str(), path(name).c_str()) != 0) {
            throw DataError(writeErrorMessage(path(name), "rename " + partial + " to it", errno));
        }
    }
}

}  // namespace lidarmesh
